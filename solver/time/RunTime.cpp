#include "time/RunTime.hpp"

#include <fmt/format.h>

#include <cmath>

namespace sluice {

namespace fs = std::filesystem;

namespace {
// Times closer than this fraction of a write interval (or of endTime) are the same time: round-off of summed
// steps.
constexpr double timeTolerance = 1e-9;
}

RunTime::RunTime(fs::path caseDir, ControlDict control, double startTime, long startStep) :
    caseDir_(std::move(caseDir)), control_(control), lastWriteStep_(startStep),
    lastWriteClock_(std::chrono::steady_clock::now()) {
    std::error_code ec;
    controlStamp_ = fs::last_write_time(caseDir_ / "system/controlDict", ec);
    writeIndex_ = static_cast<long>(std::floor(startTime / control_.writeInterval * (1 + timeTolerance) + timeTolerance));
}

double RunTime::nextWriteTime() const {
    // Write times are k * writeInterval, as OpenFOAM's adjustableRunTime, so a restart keeps the same grid.
    return static_cast<double>(writeIndex_ + 1) * control_.writeInterval;
}

double RunTime::nextStop() const {
    if (control_.writeControl == WriteControl::adjustableRunTime) {
        // An end time on the write grid (0.15, where 3 x 0.05 = 0.15000000000000002) stops where that write time
        // does, so that a run stopped there and continued steps exactly as the run that went through it.
        const double write = nextWriteTime();
        if (std::abs(write - control_.endTime) <= timeTolerance * control_.writeInterval) return write;
        return std::min(write, control_.endTime);
    }
    return control_.endTime;
}

bool RunTime::writeTime(double time, long step) {
    bool write = false;
    switch (control_.writeControl) {
    case WriteControl::adjustableRunTime:
        write = time >= nextWriteTime() - timeTolerance * control_.writeInterval;
        if (write) writeIndex_ = static_cast<long>(std::llround(time / control_.writeInterval));
        break;
    case WriteControl::timeStep:
        write = step - lastWriteStep_ >= static_cast<long>(control_.writeInterval);
        break;
    case WriteControl::clockTime: {
        const auto now = std::chrono::steady_clock::now();
        write = std::chrono::duration<double>(now - lastWriteClock_).count() >= control_.writeInterval;
        if (write) lastWriteClock_ = now;
        break;
    }
    }
    if (write) lastWriteStep_ = step;
    return write;
}

bool RunTime::finished(double time) const {
    // Relative to endTime: writeInterval is a step count or wall seconds under the other writeControls.
    return time >= control_.endTime - timeTolerance * std::abs(control_.endTime);
}

bool RunTime::controlChanged() {
    if (!control_.runTimeModifiable) return false;
    std::error_code ec;
    const auto stamp = fs::last_write_time(caseDir_ / "system/controlDict", ec);
    if (ec || stamp == controlStamp_) return false;
    controlStamp_ = stamp;
    return true;
}

std::string RunTime::reread(double time) {
    try {
        control_ = ControlDict::read(caseDir_);
    } catch (const CaseError& e) {
        return fmt::format("system/controlDict changed but is invalid, keeping the previous settings: {}", e.what());
    }
    writeIndex_ = static_cast<long>(std::floor(time / control_.writeInterval + timeTolerance));
    return fmt::format("re-read system/controlDict: endTime {}, writeInterval {}", control_.endTime,
                       control_.writeInterval);
}

} // namespace sluice
