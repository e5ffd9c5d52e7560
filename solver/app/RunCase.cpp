#include "app/RunCase.hpp"

#include "app/CaseLoader.hpp"
#include "app/TimeLoop.hpp"
#include "case/CaseError.hpp"
#include "BuildId.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <optional>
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
    const auto& P = sim.particles();
    fmt::print(log, "Case       : {}\nStart time : {} (directory {})\n", fs::absolute(caseDir).string(), sim.time(),
               c.startName);
    std::int64_t fluid = static_cast<std::int64_t>(P.nFluid), walls = static_cast<std::int64_t>(P.nOwned() - P.nFluid);
    if (const Decomposition<D>* d = sim.decomposition()) {
        const Communicator& world = d->communicator();
        const double mine = static_cast<double>(P.nFluid);
        fluid = world.sum(fluid), walls = world.sum(walls);
        const double least = world.min(mine), most = world.max(mine);
        fmt::print(log, "Processes  : {} (recursive coordinate bisection by Zoltan), {} threads each; fluid "
                        "particles per process {:.0f} to {:.0f}\n", world.size(), threads, least, most);
    } else {
        fmt::print(log, "Threads    : {}\n", threads);
    }
    fmt::print(log, "Particles  : {} fluid, {} wall, {}-D, dx = {} m\nScheme     : {}\n", fluid, walls, D, setup.dx,
               schemeLine(setup.schemes, sim.kernel().h()));
    for (const auto& f : setup.physics.fluids)
        fmt::print(log, "Fluid      : {}: rho0 = {} kg/m3, c0 = {} m/s, {} EOS\n", f.name, f.rho0, f.soundSpeed(),
                   f.eos == EosType::linear ? "linear" : "Tait");
    fmt::print(log, "Effects    :{}\n", sim.effects().empty() ? " none" : "");
    for (const auto& e : sim.effects()) fmt::print(log, "  {:<28} {}\n", e->name(), e->parameters());
    for (const auto& [name, entry] : control.functions)
        fmt::print(log, "Function   : {} ({})\n", name, entry.template get<std::string>("type"));
}

// Runs `setup`. In a decomposed run every process reads the case, and an error in it stops them all alike: the
// root throws the lowest process's message, the others return false.
template <class Setup> bool agreeOnSetup(const Communicator* world, Setup&& setup) {
    if (!world) {
        setup();
        return true;
    }
    std::string error;
    try {
        setup();
    } catch (const std::exception& e) {
        error = *e.what() ? e.what() : "unknown error";
    }
    if (!world->any(!error.empty())) return true;
    const std::string first = world->firstMessage(error);
    if (world->root()) throw CaseError(first);
    return false;
}

template <int D>
int run(const fs::path& caseDir, const ControlDict& control, const CaseSetup& setup, const std::string& startName,
        int threads, const RunOptions& options, std::ostream& log) {
    std::optional<LoadedCase<D>> loaded;
    if (!agreeOnSetup(options.world, [&] {
            const DecomposeParDict decomposition =
                options.world ? DecomposeParDict::read(caseDir, options.world->size()) : DecomposeParDict{};
            loaded.emplace(loadCase<D>(caseDir, control, setup, startName, log, options.world, decomposition));
            logCase(caseDir, control, *loaded, threads, log);
        }))
        return 1;
    TimeLoop<D> loop(caseDir, control, *loaded, log);
    if (!options.world) return loop.run();
    try {
        return loop.run();
    } catch (const std::exception& e) {   // met by this process alone: the others would wait for it
        fmt::print(stderr, "error: process {}: {}\n", options.world->rank(), e.what());
        options.world->abort(1);
    }
    return 1;   // not reached: abort ends the process
}

} // namespace

int runCase(const fs::path& caseDir, const RunOptions& options, std::ostream& rootLog) {
    std::ostream silent(nullptr);
    std::ostream& log = !options.world || options.world->root() ? rootLog : silent;
    std::optional<ControlDict> control;
    std::optional<CaseSetup> setup;
    std::string startName;
    if (!agreeOnSetup(options.world, [&] {
            control.emplace(ControlDict::read(caseDir));
            setup.emplace(CaseSetup::read(caseDir));
            startName = startDirectory(caseDir, *control);
        }))
        return 1;
    const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    fmt::print(log, "Sluice {} - Riemann SPH solver\nBuild      : {}\n", SLUICE_VERSION, SLUICE_BUILD);
    return setup->physics.dimension == 2 ? run<2>(caseDir, *control, *setup, startName, threads, options, log)
                                         : run<3>(caseDir, *control, *setup, startName, threads, options, log);
}

} // namespace sluice
