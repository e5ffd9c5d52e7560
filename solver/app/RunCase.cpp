#include "app/RunCase.hpp"

#include "core/Simulation.hpp"
#include "functions/FunctionObject.hpp"
#include "io/TimeDirectory.hpp"
#include "time/RunTime.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fmt/ostream.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <ostream>

#ifndef SLUICE_VERSION
#define SLUICE_VERSION "unknown"
#endif

namespace sluice {

namespace fs = std::filesystem;

namespace {

std::atomic<int> stopSignal{0};

std::string duration(double seconds) {
    const long s = std::lround(seconds);
    if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s / 60) % 60);
    if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
    return fmt::format("{}s", s);
}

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

// The stability checks of the last step: which failed, and at which particles; empty when all pass.
template <int D> std::string failedCheck(const Simulation<D>& sim, const ControlDict& control) {
    const StepStatistics& s = sim.statistics();
    const auto& P = sim.particles();
    auto at = [&](std::size_t i) { return fmt::format("particle {} at [{:.6g}]", P.id[i], fmt::join(P.pos[i], ", ")); };
    if (!s.finite)
        return fmt::format("the solution became non-finite (NaN or Inf): {} has rho = {}, |v| = {}",
                           at(s.firstNonFinite), P.rho[s.firstNonFinite], P.vel[s.firstNonFinite].norm());
    if (s.escaped > 0)
        return fmt::format("{} fluid particle(s) left the domain [{:.6g}] to [{:.6g}], the first {}", s.escaped,
                           fmt::join(sim.grid().lo, ", "), fmt::join(sim.grid().hi, ", "), at(s.firstEscaped));
    if (s.densityError > control.maxDensityError)
        return fmt::format("the density error |rho/rho0 - 1| = {:.3g} at {} exceeds maxDensityError {} of "
                           "system/controlDict", s.densityError, at(s.densityWorst), control.maxDensityError);
    return "";
}

std::string schemeLine(const SphSchemes& s, double h) {
    const std::string scheme =
        s.scheme == SchemeType::riemann
            ? (s.limiter ? fmt::format("riemann, low-dissipation limiter (eta = {})", s.eta) : "riemann, plain acoustic solver")
            : fmt::format("weighted (alpha = {})", s.alpha);
    return fmt::format("{}{}; kernel {} (h = {:.4g} m); time stepping {}, pair geometry {}",
                       s.preset.empty() ? "" : "preset " + s.preset + ": ", scheme,
                       Kernel::name(s.kernel), h, s.dualCriteria ? "dual-criteria" : "single-criterion",
                       s.geometry == GeometryMode::frozen ? "frozen per advection step" : "updated per sub-step");
}

template <int D> int run(const fs::path& caseDir, const ControlDict& control, const CaseSetup& base,
                         const std::string& startName, int threads, std::ostream& log) {
    TimeState<D> start = readTimeDirectory<D>(caseDir / startName);
    CaseSetup setup = base;
    setup.dx = start.info.spacing;
    if (!(setup.dx > 0)) throw CaseError(fmt::format("{}/time: key 'spacing': missing or not positive", startName));
    setup.hasWalls = start.particles.nWall() > 0;
    setup.acousticStep = control.deltaT;
    if (start.particles.nFluid == 0) throw CaseError(fmt::format("{}: the case has no fluid particles", startName));
    for (std::size_t i = 0; i < start.particles.nFluid; ++i)
        if (start.particles.material[i] < 0 || start.particles.material[i] >= static_cast<int>(setup.physics.fluids.size()))
            throw CaseError(fmt::format("{}/particles.vtp: fluid particle {} is of fluid {}, but "
                                        "constant/physicalProperties lists {} fluid(s)",
                                        startName, start.particles.id[i], start.particles.material[i],
                                        setup.physics.fluids.size()));
    for (std::size_t w = start.particles.nFluid; w < start.particles.size(); ++w)
        if (start.particles.material[w] < 0 || start.particles.material[w] >= static_cast<int>(setup.physics.walls.size()))
            throw CaseError(fmt::format("{}/particles.vtp: wall particle {} belongs to body {}, but "
                                        "constant/physicalProperties lists {} wall(s)",
                                        startName, start.particles.id[w], start.particles.material[w], setup.physics.walls.size()));

    checkParticles(setup, start.particles, startName, log);
    const double support = setup.schemes.hOverDx * setup.dx * 2.0;
    // A domain in physicalProperties is the grid; otherwise the grid the run started with, kept in every time
    // directory, so that a restart bins the particles as the straight run did.
    const Box<D> grid = setup.physics.domainMin || !start.grid ? caseGrid(setup.physics, start.particles, support)
                                                             : *start.grid;
    const std::size_t nFluid = start.particles.nFluid, nWall = start.particles.nWall();
    auto simulation = [&] {
        try {
            return Simulation<D>(setup, std::move(start.particles), grid, start.info.time, start.info.step);
        } catch (const std::invalid_argument& e) {   // a grid the neighbour search cannot build
            throw CaseError(fmt::format("constant/physicalProperties: key 'domain': {}", e.what()));
        }
    };
    Simulation<D> sim = simulation();
    if (control.deltaT && *control.deltaT > sim.acousticLimit())
        throw CaseError(fmt::format("{}: {} s is above the acoustic stability limit {:.4g} s (acousticCFL h / (c0 + "
                                    "|v|max)); use a smaller step or 'deltaT: auto'", controlKey(caseDir, "deltaT"),
                                    *control.deltaT, sim.acousticLimit()));
    RunTime runTime(caseDir, control, sim.time(), sim.step());
    std::vector<std::unique_ptr<FunctionObject<D>>> functions;
    for (const auto& [name, entry] : control.functions)
        functions.push_back(makeFunction<D>(entry, {name, caseDir, startName, &setup}));
    // Every function samples one snapshot of the solver's own state: the searches it needs are built once.
    auto executeFunctions = [&] {
        if (functions.empty()) return;
        const Snapshot<D> snapshot(sim.time(), sim.particles(), sim.kernel(), sim.grid(), sim.setup());
        for (auto& f : functions) f->execute(snapshot);
    };

    fmt::print(log, "Case       : {}\nStart time : {} (directory {})\nThreads    : {}\n", fs::absolute(caseDir).string(),
               sim.time(), startName, threads);
    fmt::print(log, "Particles  : {} fluid, {} wall, {}-D, dx = {} m\nScheme     : {}\n", nFluid, nWall, D, setup.dx,
               schemeLine(setup.schemes, sim.kernel().h()));
    for (const auto& f : setup.physics.fluids)
        fmt::print(log, "Fluid      : {}: rho0 = {} kg/m3, c0 = {} m/s, {} EOS\n", f.name, f.rho0, f.soundSpeed(),
                   f.eos == EosType::linear ? "linear" : "Tait");
    fmt::print(log, "Effects    :{}\n", sim.effects().empty() ? " none" : "");
    for (const auto& e : sim.effects()) fmt::print(log, "  {:<28} {}\n", e->name(), e->parameters());
    for (const auto& [name, entry] : control.functions) fmt::print(log, "Function   : {} ({})\n", name, entry.template get<std::string>("type"));
    executeFunctions();
    fmt::print(log, "\nStarting time loop\n");
    log.flush();

    std::deque<std::string> written;   // the times this run wrote, oldest first: purgeWrite removes only these
    double writtenTime = sim.time();   // the latest time on disk
    auto writeState = [&](const TimeState<D>& out) {
        const double time = out.info.time;
        // Two times that round to one name would overwrite each other: add digits, as OpenFOAM does.
        int precision = runTime.control().writePrecision;
        std::string name = timeName(time, precision);
        while (precision < 17 && (name == startName || (!written.empty() && name == written.back())))
            name = timeName(time, ++precision);
        if (precision != runTime.control().writePrecision)
            fmt::print(log, "warning: writePrecision {} cannot tell time {} from the previous one; wrote it as {}\n",
                       runTime.control().writePrecision, time, name);
        writeTimeDirectory(caseDir, name, out);
        written.push_back(name);
        writtenTime = time;
        const auto keep = static_cast<std::size_t>(runTime.control().purgeWrite);
        std::vector<std::string> purged;
        while (keep > 0 && written.size() > keep) {
            purged.push_back(written.front());
            written.pop_front();
        }
        removeTimes(caseDir, purged);   // rewrites the series, then removes what purgeWrite lets go
        fmt::print(log, "Writing time {} (step {})\n", name, out.info.step);
        return name;
    };
    auto write = [&] {
        writeState({{sim.time(), sim.step(), sim.lastAdvectionStep(), setup.dx}, sim.particles(), sim.grid()});
    };
    // A recent state that passed the checks: when a step goes bad, the run ends by writing it, the last good time.
    TimeState<D> lastGood{{sim.time(), sim.step(), sim.lastAdvectionStep(), setup.dx}, {}, sim.grid()};

    using clock = std::chrono::steady_clock;
    const auto wallStart = clock::now();
    auto lastLog = wallStart;
    const double t0 = sim.time();
    const long acoustic0 = sim.statistics().acousticSteps;
    while (!runTime.finished(sim.time())) {
        if (sim.step() % lastGoodEvery == 0) {
            lastGood.info = {sim.time(), sim.step(), sim.lastAdvectionStep(), setup.dx};
            lastGood.particles = sim.particles();
        }
        sim.advance(runTime.nextStop());
        if (const std::string failure = failedCheck(sim, runTime.control()); !failure.empty()) {
            fmt::print(log, "error: at time {} (step {}) {}\n", sim.time(), sim.step(), failure);
            if (lastGood.info.time > writtenTime)
                fmt::print(log, "error: wrote the last good time {} (step {}); restart from it with other settings\n",
                           writeState(lastGood), lastGood.info.step);
            else
                fmt::print(log, "error: the last written time, {:.6g}, is the last good one\n", writtenTime);
            return 1;
        }
        executeFunctions();
        const bool stopNow = stopSignal.load() != 0;
        if (const auto message = runTime.reread(sim.time()); !message.empty()) fmt::print(log, "{}\n", message);
        const StopAt stopAt = runTime.control().stopAt;
        if (runTime.writeTime(sim.time(), sim.step()) || runTime.finished(sim.time()) || stopNow ||
            stopAt == StopAt::writeNow)
            write();
        const auto now = clock::now();
        const double wall = std::chrono::duration<double>(now - wallStart).count();
        if (std::chrono::duration<double>(now - lastLog).count() >= runTime.control().logInterval) {
            lastLog = now;
            const double done = (sim.time() - t0) / (runTime.control().endTime - t0);
            const double rate = static_cast<double>(nFluid) * static_cast<double>(sim.statistics().acousticSteps - acoustic0) / wall;
            fmt::print(log, "Time = {:.6g}  dt = {:.3g}  {:5.1f}%  {:.3g} particle-steps/s  remaining {}\n", sim.time(),
                       sim.lastAdvectionStep(), 100.0 * done, rate, duration(wall * (1.0 - done) / std::max(done, 1e-12)));
            log.flush();
        }
        if (stopNow) {
            fmt::print(log, "Stopped by signal {} at time {}\n", stopSignal.load(), sim.time());
            return 128 + stopSignal.load();
        }
        if (stopAt != StopAt::endTime) {
            fmt::print(log, "Stopped: stopAt {} in system/controlDict\n", stopAt == StopAt::writeNow ? "writeNow" : "noWriteNow");
            break;
        }
    }
    const double wall = std::chrono::duration<double>(clock::now() - wallStart).count();
    const long steps = sim.statistics().acousticSteps - acoustic0;
    fmt::print(log, "End: time {}, {} advection steps, {} acoustic steps, {} wall, {:.3g} particle-steps/s\n", sim.time(),
               sim.step(), steps, duration(wall), static_cast<double>(nFluid) * static_cast<double>(steps) / std::max(wall, 1e-9));
    fmt::print(log, "Closest particle pair of the run: {:.3f} dx (at the starts of the advection steps)\n",
               sim.statistics().closestPair / setup.dx);
    return 0;
}

} // namespace

void requestStop(int signal) { stopSignal.store(signal); }

int runCase(const fs::path& caseDir, const RunOptions& options, std::ostream& log) {
    const ControlDict control = ControlDict::read(caseDir);
    CaseSetup setup = CaseSetup::read(caseDir);
    const std::string startName = startDirectory(caseDir, control);
    const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    fmt::print(log, "Sluice {} - Riemann SPH solver\nBuild      : {}\n", SLUICE_VERSION, SLUICE_BUILD);
    return setup.physics.dimension == 2 ? run<2>(caseDir, control, setup, startName, threads, log)
                                        : run<3>(caseDir, control, setup, startName, threads, log);
}

} // namespace sluice
