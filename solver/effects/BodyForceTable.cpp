// A body force that varies in time, read from a table: rows t, ax, ay[, az] of a CSV file under constant/,
// linearly interpolated in t and held at the first and last rows outside the table. This is how nanoFluidX drives
// a sloshing tank in the tank's own frame: the walls stay where they are and the fluid feels the frame's
// acceleration reversed (a tank accelerated at A(t) is given -A(t)). It joins the prior acceleration, as gravity
// does, at the advection step's midpoint, so that the wall pressure's extrapolation sees it too.
//   effects: { bodyForceTable: { file: constant/acceleration.csv } }
#include "core/Simulation.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sluice {

namespace {

// The numbers of one CSV line, or nullopt when a field is not a finite number (a header line).
std::optional<std::vector<double>> numbersOf(const std::string& line) {
    std::vector<double> out;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) {
        const auto first = field.find_first_not_of(" \t\r"), last = field.find_last_not_of(" \t\r");
        if (first == std::string::npos) return std::nullopt;
        const std::string text = field.substr(first, last - first + 1);
        char* end = nullptr;
        errno = 0;
        const double value = std::strtod(text.c_str(), &end);
        if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) return std::nullopt;
        out.push_back(value);
    }
    return out;
}

} // namespace

template <int D> class BodyForceTable : public Effect<D> {
public:
    BodyForceTable(const CaseSetup& s, const EffectDict& d) : file_(d.get<std::string>("file")) {
        const std::filesystem::path path = s.caseDir / file_;
        std::ifstream in(path);
        if (!std::filesystem::is_regular_file(path) || !in) d.fail("file", fmt::format("cannot read the table '{}'", file_));
        const std::string columns = D == 2 ? "t, ax, ay" : "t, ax, ay, az";
        std::string line;
        for (int number = 1; std::getline(in, line); ++number) {
            if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#')
                continue;
            const auto row = numbersOf(line);
            if (!row) {
                if (times_.empty() && !header_) {   // one header line of column names may lead the rows
                    header_ = true;
                    continue;
                }
                throw CaseError(fmt::format("{}:{}: expected {} numbers ({}), got '{}'", file_, number, D + 1, columns, line));
            }
            if (row->size() != D + 1)
                throw CaseError(fmt::format("{}:{}: expected {} numbers ({}), got {}", file_, number, D + 1, columns, row->size()));
            if (!times_.empty() && !((*row)[0] > times_.back()))
                throw CaseError(fmt::format("{}:{}: the times must increase: t = {} after t = {}", file_, number,
                                            (*row)[0], times_.back()));
            times_.push_back((*row)[0]);
            Vec<D> a;
            for (int k = 0; k < D; ++k) a[k] = (*row)[static_cast<std::size_t>(k) + 1];
            values_.push_back(a);
        }
        if (times_.empty()) throw CaseError(fmt::format("{}: the table has no rows ({})", file_, columns));
    }
    std::string name() const override { return "bodyForceTable"; }
    std::string parameters() const override {
        return fmt::format("{}: {} rows, t in [{}, {}] s, linear", file_, times_.size(), times_.front(), times_.back());
    }

    // The body force at time t.
    Vec<D> at(double t) const {
        if (t <= times_.front()) return values_.front();
        if (t >= times_.back()) return values_.back();
        const auto k = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
        const double w = (t - times_[k - 1]) / (times_[k] - times_[k - 1]);
        return (1 - w) * values_[k - 1] + w * values_[k];
    }

    void addBodyForce(Simulation<D>& sim, const StepContext& step) override {
        const Vec<D> a = at(step.time + 0.5 * step.dt);
        for (auto& acc : sim.priorAcceleration()) acc += a;
    }

private:
    std::string file_;
    bool header_ = false;
    std::vector<double> times_;
    std::vector<Vec<D>> values_;
};

namespace {
const RegisterEffect<BodyForceTable> registered{{
    .name = "bodyForceTable",
    .description = "a time-dependent body force from a CSV table t, ax, ay[, az] (a sloshing tank in its own frame)",
    .home = EffectHome::physicalProperties,
    .keys = {{"file", "", "the table, relative to the case directory (constant/acceleration.csv)"}}}};
}

} // namespace sluice
