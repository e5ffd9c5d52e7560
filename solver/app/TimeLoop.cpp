#include "app/TimeLoop.hpp"

#include "app/RunCase.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include <atomic>
#include <cmath>
#include <ostream>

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

// The stability checks of the last step: whether one failed, and which and at which particle. In a decomposed run
// the checks are over all processes, and only the process holding the particle named has the message.
struct Check {
    bool failed = false;
    std::string message;
};

template <int D> Check failedCheck(const Simulation<D>& sim, const ControlDict& control) {
    const StepStatistics& s = sim.statistics();
    const auto& P = sim.particles();
    auto at = [&](std::size_t i) { return fmt::format("particle {} at [{:.6g}]", P.id[i], fmt::join(P.pos[i], ", ")); };
    // Failed, with the message where this process holds particle i.
    auto failed = [](std::size_t i, const auto& message) {
        return Check{true, i != StepStatistics::none ? message(i) : std::string()};
    };
    if (!s.finite)
        return failed(s.firstNonFinite, [&](std::size_t i) {
            return fmt::format("the solution became non-finite (NaN or Inf): {} has rho = {}, |v| = {}", at(i),
                               P.rho[i], P.vel[i].norm());
        });
    if (s.escaped > 0)
        return failed(s.firstEscaped, [&](std::size_t i) {
            return fmt::format("{} fluid particle(s) left the domain [{:.6g}] to [{:.6g}], the first {}", s.escaped,
                               fmt::join(sim.grid().lo, ", "), fmt::join(sim.grid().hi, ", "), at(i));
        });
    if (s.densityError > control.maxDensityError)
        return failed(s.densityWorst, [&](std::size_t i) {
            return fmt::format("the density error |rho/rho0 - 1| = {:.3g} at {} exceeds maxDensityError {} of "
                               "system/controlDict", s.densityError, at(i), control.maxDensityError);
        });
    return {};
}

template <int D> TimeInfo info(const Simulation<D>& sim) {
    return {sim.time(), sim.step(), sim.lastAdvectionStep(), sim.setup().dx};
}

} // namespace

void requestStop(int signal) { stopSignal.store(signal); }

template <int D>
TimeLoop<D>::TimeLoop(const fs::path& caseDir, const ControlDict& control, LoadedCase<D>& loaded, std::ostream& log) :
    caseDir_(caseDir), case_(loaded), sim_(*loaded.simulation), runTime_(caseDir, control, sim_.time(), sim_.step()),
    log_(log), writtenTime_(sim_.time()), lastGood_{info(sim_), {}, sim_.grid(), {}}, wallStart_(Clock::now()),
    lastLog_(wallStart_), t0_(sim_.time()), acoustic0_(sim_.statistics().acousticSteps),
    world_(sim_.decomposition() ? &sim_.decomposition()->communicator() : nullptr),
    fluidParticles_(static_cast<double>(sim_.particles().nFluid)) {
    if (world_) fluidParticles_ = world_->sum(fluidParticles_);
    for (auto& f : case_.functions)
        if (f->followsSubSteps()) subStepFunctions_.push_back(f.get());
}

template <int D> int TimeLoop<D>::run() {
    sample();
    fmt::print(log_, "\nStarting time loop\n");
    log_.flush();
    wallStart_ = lastLog_ = Clock::now();
    while (!runTime_.finished(sim_.time())) {
        if (sim_.step() % lastGoodEvery == 0) keepLastGood();
        if (subStepFunctions_.empty()) sim_.advance(runTime_.nextStop());
        else sim_.advance(runTime_.nextStop(), [this](double t) { sampleSubStep(t); });
        if (const Check check = failedCheck(sim_, runTime_.control()); check.failed)
            return stopOnFailedCheck(world_ ? world_->firstMessage(check.message) : check.message);
        sample();
        const int signal = world_ ? static_cast<int>(world_->max(stopSignal.load())) : stopSignal.load();
        if (rootSays(runTime_.controlChanged()))
            if (const auto message = runTime_.reread(sim_.time()); !message.empty()) fmt::print(log_, "{}\n", message);
        const StopAt stopAt = runTime_.control().stopAt;
        if (rootSays(runTime_.writeTime(sim_.time(), sim_.step())) || runTime_.finished(sim_.time()) || signal != 0 ||
            stopAt == StopAt::writeNow)
            writeCurrent();
        logProgress();
        if (signal != 0) {
            fmt::print(log_, "Stopped by signal {} at time {}\n", signal, sim_.time());
            return 128 + signal;
        }
        if (stopAt != StopAt::endTime) {
            fmt::print(log_, "Stopped: stopAt {} in system/controlDict\n", stopAt == StopAt::writeNow ? "writeNow" : "noWriteNow");
            break;
        }
    }
    logEnd();
    return 0;
}

// Every function records one snapshot of the solver's own state: the searches it needs are built once, over
// the regions the functions read where each names them. A decomposed run gathers on the root the particles in
// those regions, or all where one reads all.
template <int D> void TimeLoop<D>::record(double t, const std::vector<FunctionObject<D>*>& functions) {
    if (functions.empty()) return;
    // The regions from the time and the bodies alone, alike on every process: a snapshot without particles.
    const Particles<D> none;
    const Snapshot<D> placed(t, none, sim_.kernel(), sim_.grid(), sim_.setup(), sim_.bodies());
    std::optional<std::vector<Region<D>>> regions = std::vector<Region<D>>{};
    for (auto* f : functions) {
        const auto reads = f->reads(placed);
        if (!reads) {
            regions.reset();
            break;
        }
        regions->insert(regions->end(), reads->begin(), reads->end());
    }
    if (!world_) {
        const Snapshot<D> state(t, sim_.particles(), sim_.kernel(), sim_.grid(), sim_.setup(), sim_.bodies(), regions);
        for (auto* f : functions) f->record(state);
        return;
    }
    const Particles<D> all = sim_.decomposition()->gather(sim_.particles(), regions ? &*regions : nullptr);
    if (!world_->root()) return;
    const Snapshot<D> gathered(t, all, sim_.kernel(), sim_.grid(), sim_.setup(), sim_.bodies());
    for (auto* f : functions) f->record(gathered);
}

template <int D> void TimeLoop<D>::sample() {
    // A function that follows the sub-steps has recorded an advection step's end as its last sub-step already.
    const bool subStepsRecorded = sim_.statistics().acousticSteps > acoustic0_;
    std::vector<FunctionObject<D>*> due;
    for (auto& f : case_.functions)
        if (!(subStepsRecorded && f->followsSubSteps()) && f->due(sim_.time())) due.push_back(f.get());
    record(sim_.time(), due);
}

template <int D> void TimeLoop<D>::sampleSubStep(double t) { record(t, subStepFunctions_); }

template <int D> std::string TimeLoop<D>::write(const TimeStateView<D>& state) {
    const double time = state.info.time;
    // Two times that round to one name would overwrite each other: add digits, as OpenFOAM does.
    const int asked = runTime_.control().writePrecision;
    int precision = asked;
    std::string name = timeName(time, precision);
    while (precision < 17 && (name == case_.startName || (!written_.empty() && name == written_.back())))
        name = timeName(time, ++precision);
    if (precision != asked)
        fmt::print(log_, "warning: writePrecision {} cannot tell time {} from the previous one; wrote it as {}\n",
                   asked, time, name);
    if (!world_) {
        writeTimeDirectory(caseDir_, name, state);
    } else {   // one dataset, as a serial run writes it: a restart may take any number of processes
        const Particles<D> all = sim_.decomposition()->gather(state.particles, nullptr);
        if (world_->root()) writeTimeDirectory<D>(caseDir_, name, {state.info, all, state.grid, state.bodies});
    }
    written_.push_back(name);
    writtenTime_ = time;
    const auto keep = static_cast<std::size_t>(runTime_.control().purgeWrite);
    std::vector<std::string> purged;
    while (keep > 0 && written_.size() > keep) {
        purged.push_back(written_.front());
        written_.pop_front();
    }
    if (!world_ || world_->root()) removeTimes(caseDir_, purged);   // rewrites the series, then removes what purgeWrite lets go
    fmt::print(log_, "Writing time {} (step {})\n", name, state.info.step);
    return name;
}

// Assigned member by member: the copy reuses the last one's arrays rather than holding two while it is made.
template <int D> void TimeLoop<D>::keepLastGood() {
    lastGood_.info = info(sim_);
    lastGood_.particles = sim_.particles();
    lastGood_.grid = sim_.grid();
    lastGood_.bodies = sim_.bodies();
}

template <int D> void TimeLoop<D>::writeCurrent() { write({info(sim_), sim_.particles(), &sim_.grid(), sim_.bodies()}); }

// A failed check ends the run on the last good time: written, unless a later time is on disk already.
template <int D> int TimeLoop<D>::stopOnFailedCheck(const std::string& failure) {
    fmt::print(log_, "error: at time {} (step {}) {}\n", sim_.time(), sim_.step(), failure);
    if (lastGood_.info.time > writtenTime_)
        fmt::print(log_, "error: wrote the last good time {} (step {}); restart from it with other settings\n",
                   write(lastGood_), lastGood_.info.step);
    else
        fmt::print(log_, "error: the last written time, {:.6g}, is the last good one\n", writtenTime_);
    return 1;
}

template <int D> void TimeLoop<D>::logProgress() {
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - lastLog_).count() < runTime_.control().logInterval) return;
    lastLog_ = now;
    const double wall = std::chrono::duration<double>(now - wallStart_).count();
    const double done = (sim_.time() - t0_) / (runTime_.control().endTime - t0_);
    const double rate = fluidParticles_ * static_cast<double>(sim_.statistics().acousticSteps - acoustic0_) / wall;
    fmt::print(log_, "Time = {:.6g}  dt = {:.3g}  {:5.1f}%  {:.3g} particle-steps/s  remaining {}\n", sim_.time(),
               sim_.lastAdvectionStep(), 100.0 * done, rate, duration(wall * (1.0 - done) / std::max(done, 1e-12)));
    log_.flush();
}

template <int D> void TimeLoop<D>::logEnd() const {
    const double wall = std::chrono::duration<double>(Clock::now() - wallStart_).count();
    const long steps = sim_.statistics().acousticSteps - acoustic0_;
    fmt::print(log_, "End: time {}, {} advection steps, {} acoustic steps, {} wall, {:.3g} particle-steps/s\n",
               sim_.time(), sim_.step(), steps, duration(wall),
               fluidParticles_ * static_cast<double>(steps) / std::max(wall, 1e-9));
    fmt::print(log_, "Closest particle pair of the run: {:.3f} dx (at the starts of the advection steps)\n",
               sim_.statistics().closestPair / sim_.setup().dx);
    if (const Decomposition<D>* d = sim_.decomposition()) {
        // Each process's traffic, as a mean over the processes.
        const Communicator& world = d->communicator();
        const Traffic t = d->traffic();
        const double reductions = world.seconds();   // before the sums below add theirs
        auto mean = [&](double x) { return world.sum(x) / world.size(); };
        const double builds = std::max<double>(1.0, static_cast<double>(t.ghostBuilds));
        fmt::print(log_, "Decomposition: {} processes balanced by {}, partitioned {} time(s); imbalance last measured "
                         "{:.2f} %\n", world.size(), d->balance() == Balance::time ? "time" : "pairs", d->partitions(),
                   100 * d->imbalance());
        fmt::print(log_, "Halo: per process and advection step (means over the processes) {:.0f} ghosts, {:.3g} MB "
                         "sent in {:.3g} messages of {:.3g} exchanges, {:.3g} MB migrated; of the {:.3g} s wall, "
                         "{:.3g} s in ghost exchanges, {:.3g} s finding the ghosts, {:.3g} s migrating, "
                         "{:.3g} s in reductions\n",
                   mean(t.ghosts) / builds, mean(t.bytes) / builds / 1e6, mean(static_cast<double>(t.messages)) / builds,
                   static_cast<double>(t.exchanges) / builds, mean(t.migratedBytes) / builds / 1e6, wall,
                   mean(t.seconds), mean(t.ghostSeconds), mean(t.migrationSeconds), mean(reductions));
    }
}

template class TimeLoop<2>;
template class TimeLoop<3>;

} // namespace sluice
