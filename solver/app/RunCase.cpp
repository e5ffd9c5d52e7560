#include "app/RunCase.hpp"

#include "app/CaseLoader.hpp"
#include "app/TimeLoop.hpp"
#include "BuildId.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <ostream>

#ifndef SLUICE_VERSION
#define SLUICE_VERSION "unknown"
#endif

namespace sluice {

namespace fs = std::filesystem;

namespace {

std::string schemeLine(const SphSchemes& s, double h) {
    const std::string scheme =
        s.scheme == SchemeType::riemann
            ? (s.limiter ? fmt::format("riemann, low-dissipation limiter (eta = {})", s.eta) : "riemann, plain acoustic solver")
            : fmt::format("weighted (alpha = {})", s.alpha);
    return fmt::format("{}{}; kernel {} (h = {:.4g} m); time stepping {}, pair geometry {}, wall continuity {}",
                       s.preset.empty() ? "" : "preset " + s.preset + ": ", scheme,
                       Kernel::name(s.kernel), h, s.dualCriteria ? "dual-criteria" : "single-criterion",
                       s.geometry == GeometryMode::frozen ? "frozen per advection step" : "updated per sub-step",
                       s.wallContinuity == WallContinuity::mirrored ? "mirrored" : "kinematic");
}

// The log's header: the case, the particles, the scheme, the fluids, the effects that run and the functions.
template <int D>
void logCase(const fs::path& caseDir, const ControlDict& control, const LoadedCase<D>& c, int threads, std::ostream& log) {
    const Simulation<D>& sim = *c.simulation;
    const CaseSetup& setup = sim.setup();
    fmt::print(log, "Case       : {}\nStart time : {} (directory {})\nThreads    : {}\n", fs::absolute(caseDir).string(),
               sim.time(), c.startName, threads);
    fmt::print(log, "Particles  : {} fluid, {} wall, {}-D, dx = {} m\nScheme     : {}\n", sim.particles().nFluid,
               sim.particles().nWall(), D, setup.dx, schemeLine(setup.schemes, sim.kernel().h()));
    for (const auto& f : setup.physics.fluids)
        fmt::print(log, "Fluid      : {}: rho0 = {} kg/m3, c0 = {} m/s, {} EOS\n", f.name, f.rho0, f.soundSpeed(),
                   f.eos == EosType::linear ? "linear" : "Tait");
    fmt::print(log, "Effects    :{}\n", sim.effects().empty() ? " none" : "");
    for (const auto& e : sim.effects()) fmt::print(log, "  {:<28} {}\n", e->name(), e->parameters());
    for (const auto& [name, entry] : control.functions)
        fmt::print(log, "Function   : {} ({})\n", name, entry.template get<std::string>("type"));
}

template <int D>
int run(const fs::path& caseDir, const ControlDict& control, const CaseSetup& setup, const std::string& startName,
        int threads, std::ostream& log) {
    LoadedCase<D> loaded = loadCase<D>(caseDir, control, setup, startName, log);
    logCase(caseDir, control, loaded, threads, log);
    return TimeLoop<D>(caseDir, control, loaded, log).run();
}

} // namespace

int runCase(const fs::path& caseDir, const RunOptions& options, std::ostream& log) {
    const ControlDict control = ControlDict::read(caseDir);
    const CaseSetup setup = CaseSetup::read(caseDir);
    const std::string startName = startDirectory(caseDir, control);
    const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    fmt::print(log, "Sluice {} - Riemann SPH solver\nBuild      : {}\n", SLUICE_VERSION, SLUICE_BUILD);
    return setup.physics.dimension == 2 ? run<2>(caseDir, control, setup, startName, threads, log)
                                        : run<3>(caseDir, control, setup, startName, threads, log);
}

} // namespace sluice
