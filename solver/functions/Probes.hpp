#pragma once
// The `probes` function object of controlDict: pressure and velocity at fixed points, sampled at a fixed rate
// during the run and appended to postProcessing/<name>/<startTime>/probes.csv, as OpenFOAM's probes. A value
// is the Shepard-normalised kernel average over the fluid particles within the kernel support of the point,
//   f(x) = sum_j f_j V_j W(|x - x_j|) / sum_j V_j W(|x - x_j|),
// so a probe on a wall averages over a sensor of radius 2h; a probe with no fluid in reach reads NaN.
#include "case/Dict.hpp"
#include "core/Simulation.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace sluice {

template <int D> class Probes {
public:
    // Reads the entry `functions.<name>` of system/controlDict: { type: probes, points: [[x, y], ...], interval: dt }.
    Probes(const Dict& entry, const std::string& name, const std::filesystem::path& caseDir,
           const std::string& startName);

    // Samples when the time has reached the next sampling instant.
    void execute(const Simulation<D>& sim);

private:
    std::string name_;
    std::vector<Vec<D>> points_;
    double interval_ = 0;
    double nextTime_ = -1;
    std::ofstream out_;
};

} // namespace sluice
