#pragma once
// Run control as OpenFOAM's Time: when to write, when to stop, and the controlDict re-read while running
// (runTimeModifiable).
#include "case/CaseFiles.hpp"

#include <chrono>
#include <filesystem>

namespace sluice {

class RunTime {
public:
    RunTime(std::filesystem::path caseDir, ControlDict control, double startTime, long startStep);

    // The time the next advection step must not pass: the next write time or endTime.
    double nextStop() const;
    // After an advection step: is this a write time?
    bool writeTime(double time, long step);
    bool finished(double time) const;
    // Whether controlDict changed on disk since it was last read, with runTimeModifiable on.
    bool controlChanged();
    // Re-reads controlDict; returns a message for the log. A controlDict made invalid while running is reported
    // and ignored.
    std::string reread(double time);
    const ControlDict& control() const { return control_; }

private:
    double nextWriteTime() const;

    std::filesystem::path caseDir_;
    ControlDict control_;
    long lastWriteStep_;
    long writeIndex_ = 0;                // adjustableRunTime: writes happen at k writeInterval
    std::chrono::steady_clock::time_point lastWriteClock_;
    std::filesystem::file_time_type controlStamp_;
};

} // namespace sluice
