#include "app/CaseLoader.hpp"

#include "io/TimeDirectory.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include <cmath>
#include <ostream>

namespace sluice {

namespace fs = std::filesystem;

// "file:line: key 'k'" of a controlDict key, for errors found after reading.
std::string controlKey(const fs::path& caseDir, const std::string& key) {
    return Dict::read(caseDir / "system/controlDict", "system/controlDict").where(key);
}

// The time directory to start from. Starting from a time with later times on disk would overwrite them one by
// one as the run passes them: the user may mean to continue (latestTime) or to redo; refuse rather than guess.
std::string startDirectory(const fs::path& caseDir, const ControlDict& control) {
    const auto times = listTimes(caseDir);
    if (times.empty())
        throw CaseError(fmt::format("{}: no time directory to start from (run sluiceParticles to write 0/)",
                                    caseDir.string()));
    if (control.startFrom == StartFrom::latestTime) return times.back().second;
    for (std::size_t k = 0; k < times.size(); ++k) {
        if (std::abs(times[k].first - control.startTime) > 1e-12 * std::max(1.0, std::abs(times[k].first))) continue;
        if (k + 1 < times.size())
            throw CaseError(fmt::format("{}: starting from time {} would overwrite the later time{} {} in {}; "
                                        "continue with 'startFrom: latestTime', or remove them first (sluiceListTimes "
                                        "-rmAfter {})", controlKey(caseDir, "startTime"), times[k].second,
                                        k + 2 == times.size() ? "" : "s",
                                        k + 2 == times.size() ? times.back().second
                                                              : times[k + 1].second + " .. " + times.back().second,
                                        caseDir.string(), times[k].second));
        return times[k].second;
    }
    throw CaseError(fmt::format("{}: no time directory {} in {}", controlKey(caseDir, "startTime"), control.startTime,
                                caseDir.string()));
}

namespace {

// Checks of the particles against the case before any work: particles inside the domain, and the speed of
// sound against the speed the flow can reach (weak compressibility needs Mach <= 0.1: density errors ~ Ma^2).
template <int D>
void checkParticles(const CaseSetup& setup, const Particles<D>& P, const std::string& startName, std::ostream& log) {
    const auto& physics = setup.physics;
    if (physics.domainMin)
        for (std::size_t i = 0; i < P.size(); ++i)
            for (int k = 0; k < D; ++k)
                if (P.pos[i][k] < (*physics.domainMin)[k] || P.pos[i][k] > (*physics.domainMax)[k])
                    throw CaseError(fmt::format("{}/particles.vtp: particle {} at [{}] lies outside the domain of "
                                                "constant/physicalProperties ({} in [{}, {}])", startName, P.id[i],
                                                fmt::join(P.pos[i], ", "), "xyz"[k], (*physics.domainMin)[k],
                                                (*physics.domainMax)[k]));
    // The expected speed: the fluid's Umax where the case states it, else the speed of a column falling its own
    // height, sqrt(2 g H); and at least the fastest initial speed.
    Vec<D> g;
    for (int k = 0; k < D; ++k) g[k] = physics.gravity[k];
    double lo = 0, hi = 0, vmax = 0;
    if (g.norm() > 0) {
        const Vec<D> up = -g.normalized();
        lo = hi = up.dot(P.pos[0]);
        for (std::size_t i = 0; i < P.nFluid; ++i) lo = std::min(lo, up.dot(P.pos[i])), hi = std::max(hi, up.dot(P.pos[i]));
    }
    for (std::size_t i = 0; i < P.nFluid; ++i) vmax = std::max(vmax, P.vel[i].norm());
    for (const auto& fluid : physics.fluids) {
        const double expected = std::max(fluid.Umax ? *fluid.Umax : std::sqrt(2.0 * g.norm() * (hi - lo)), vmax);
        if (fluid.soundSpeed() < 10.0 * expected)
            fmt::print(log, "warning: constant/physicalProperties: fluid '{}': c0 = {:.4g} m/s is less than 10 times "
                            "the speed the flow can reach, {:.4g} m/s (Mach {:.2f} > 0.1: density errors above 1 %)\n",
                       fluid.name, fluid.soundSpeed(), expected, expected / fluid.soundSpeed());
    }
}

// Each particle's material names a fluid or a wall body of the case.
template <int D> void checkMaterials(const CaseSetup& setup, const Particles<D>& P, const std::string& startName) {
    for (std::size_t i = 0; i < P.size(); ++i) {
        const bool fluid = P.kind[i] == Kind::fluid;
        const std::size_t count = fluid ? setup.physics.fluids.size() : setup.physics.walls.size();
        if (P.material[i] < 0 || P.material[i] >= static_cast<int>(count))
            throw CaseError(fmt::format("{}/particles.vtp: {} particle {} is of {} {}, but constant/physicalProperties "
                                        "lists {} {}(s)", startName, fluid ? "fluid" : "wall", P.id[i],
                                        fluid ? "fluid" : "body", P.material[i], count, fluid ? "fluid" : "wall"));
    }
}

} // namespace

template <int D>
CaseTime<D> readCaseTime(const fs::path& caseDir, const CaseSetup& base, const std::string& timeName) {
    CaseTime<D> t{base, readTimeDirectory<D>(caseDir / timeName), {}};
    const auto& P = t.state.particles;
    t.setup.dx = t.state.info.spacing;
    if (!(t.setup.dx > 0)) throw CaseError(fmt::format("{}/time: key 'spacing': missing or not positive", timeName));
    t.setup.hasWalls = P.nWall() > 0;
    if (P.nFluid == 0) throw CaseError(fmt::format("{}: the case has no fluid particles", timeName));
    checkMaterials(t.setup, P, timeName);
    // A domain in physicalProperties is the grid; otherwise the grid the run started with, kept in every time
    // directory, so that a restart bins the particles as the straight run did.
    const double support = caseKernel(t.setup, D).support();
    t.grid = t.setup.physics.domainMin || !t.state.grid ? caseGrid(t.setup.physics, P, support) : *t.state.grid;
    return t;
}

template <int D>
LoadedCase<D> loadCase(const fs::path& caseDir, const ControlDict& control, const CaseSetup& base,
                       const std::string& startName, std::ostream& log, const Communicator* world,
                       const DecomposeParDict& decomposeParDict) {
    auto [setup, start, grid] = readCaseTime<D>(caseDir, base, startName);
    LoadedCase<D> c{startName, nullptr, {}};
    setup.acousticStep = control.deltaT;
    checkParticles(setup, start.particles, startName, log);
    std::unique_ptr<Decomposition<D>> decomposition;
    if (world) decomposition = makeDecomposition<D>(*world, grid, decomposeParDict);
    try {
        c.simulation = std::make_unique<Simulation<D>>(setup, std::move(start.particles), grid, start.info.time,
                                                       start.info.step, std::move(start.bodies),
                                                       std::move(decomposition));
    } catch (const std::invalid_argument& e) {   // a grid the neighbour search cannot build
        throw CaseError(fmt::format("constant/physicalProperties: key 'domain': {}", e.what()));
    }
    const Simulation<D>& sim = *c.simulation;
    if (control.deltaT && *control.deltaT > sim.acousticLimit())
        throw CaseError(fmt::format("{}: {} s is above the acoustic stability limit {:.4g} s (acousticCFL h / (c0 + "
                                    "|v|max)); use a smaller step or 'deltaT: auto'", controlKey(caseDir, "deltaT"),
                                    *control.deltaT, sim.acousticLimit()));
    // The functions keep a pointer to the setup: the one the loaded case owns, which outlives them.
    for (const auto& [name, entry] : control.functions)
        c.functions.push_back(makeFunction<D>(entry, {name, caseDir, startName, &c.simulation->setup()}));
    return c;
}

template CaseTime<2> readCaseTime<2>(const fs::path&, const CaseSetup&, const std::string&);
template CaseTime<3> readCaseTime<3>(const fs::path&, const CaseSetup&, const std::string&);
template LoadedCase<2> loadCase<2>(const fs::path&, const ControlDict&, const CaseSetup&, const std::string&,
                                   std::ostream&, const Communicator*, const DecomposeParDict&);
template LoadedCase<3> loadCase<3>(const fs::path&, const ControlDict&, const CaseSetup&, const std::string&,
                                   std::ostream&, const Communicator*, const DecomposeParDict&);

} // namespace sluice
