#include "core/Simulation.hpp"

#include "case/CaseError.hpp"
#include "core/ParallelLoops.hpp"
#include "core/Storage.hpp"

#include <Eigen/LU>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace sluice {

namespace {

// max over i of f(i), together with whether every value was finite (NaN compares false, so it is caught here).
template <class F> std::pair<double, bool> maxOf(std::size_t n, F&& f) {
    return parallelReduce(
        n, std::pair<double, bool>{0.0, true},
        [&](std::size_t i, std::pair<double, bool> acc) {
            const double v = f(i);
            if (!std::isfinite(v)) acc.second = false;
            else acc.first = std::max(acc.first, v);
            return acc;
        },
        [](auto a, auto b) { return std::pair<double, bool>{std::max(a.first, b.first), a.second && b.second}; });
}

template <class F> double minOf(std::size_t n, F&& f) {
    return parallelReduce(
        n, std::numeric_limits<double>::infinity(), [&](std::size_t i, double acc) { return std::min(acc, f(i)); },
        [](double a, double b) { return std::min(a, b); });
}

// The statistics of one pass over the fluid.
struct Watch {
    double maxSpeed = 0, densityError = 0;
    std::size_t densityWorst = StepStatistics::none, firstNonFinite = StepStatistics::none;
    std::size_t escaped = 0, firstEscaped = StepStatistics::none;

    static Watch join(const Watch& a, const Watch& b) {
        Watch w = a;
        w.maxSpeed = std::max(a.maxSpeed, b.maxSpeed);
        if (b.densityError > a.densityError) w.densityError = b.densityError, w.densityWorst = b.densityWorst;
        w.firstNonFinite = std::min(a.firstNonFinite, b.firstNonFinite);
        w.escaped = a.escaped + b.escaped;
        w.firstEscaped = std::min(a.firstEscaped, b.firstEscaped);
        return w;
    }
};

} // namespace

Kernel caseKernel(const CaseSetup& setup, int dimension) {
    Kernel kernel(setup.schemes.kernel, dimension, setup.schemes.hOverDx * setup.dx);
    if (setup.schemes.latticeCorrection) kernel.correctGradientOnLattice(dimension, setup.dx);
    return kernel;
}

template <int D> Box<D> caseGrid(const PhysicalProperties& physics, const Particles<D>& P, double support) {
    Box<D> box;
    if (physics.domainMin) {
        for (int k = 0; k < D; ++k) {
            box.lo[k] = (*physics.domainMin)[k];
            box.hi[k] = (*physics.domainMax)[k];
            box.periodic[k] = physics.periodic[k];
        }
        return box;
    }
    box.lo = P.pos[0];
    box.hi = P.pos[0];
    for (const auto& x : P.pos) {
        box.lo = box.lo.cwiseMin(x);
        box.hi = box.hi.cwiseMax(x);
    }
    // Particles that leave the box are binned into its border cells: correct, only slower.
    box.lo.array() -= support;
    box.hi.array() += support;
    return box;
}

template Box<2> caseGrid<2>(const PhysicalProperties&, const Particles<2>&, double);
template Box<3> caseGrid<3>(const PhysicalProperties&, const Particles<3>&, double);

template <int D>
Simulation<D>::Simulation(const CaseSetup& setup, Particles<D> particles, const Box<D>& grid, double time, long step,
                          std::vector<RigidBodyState> bodies, std::unique_ptr<Decomposition<D>> decomposition) :
    setup_(setup), particles_(std::move(particles)), grid_(grid),
    kernel_(caseKernel(setup, D)),
    eos_(setup.physics.equationsOfState()),
    // Frozen geometry is exact for the whole advection step; updated geometry needs a skin that the particles
    // cannot cross within a step (dual criteria: |v| dt_ad <= 0.25 h, checked after every sub-step).
    neighbours_(grid, kernel_.support() + (setup.schemes.geometry == GeometryMode::updated ? 0.5 * kernel_.h() : 0.0)),
    effects_(buildEffects<D>(setup)), time_(time), step_(step), bodies_(std::move(bodies)),
    decomposition_(std::move(decomposition)) {
    if (decomposition_) decomposition_->share(particles_);
    skin_ = neighbours_.cutoff() - kernel_.support();
    accPrior_.assign(particles_.nFluid, Vec<D>::Zero());
    for (int k = 0; k < D; ++k) gravity_[k] = setup.physics.gravity[k];
    hydrostaticGravity_ = gravity_;
    wallOmega_.assign(setup_.physics.walls.size(), Eigen::Vector3d::Zero());
    for (auto& e : effects_) e->initialise(*this);
    bodyOfWall_.assign(setup_.physics.walls.size(), -1);
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        const int wall = setup_.physics.wallIndex(bodies_[b].name);
        if (wall < 0 || !setup_.physics.walls[static_cast<std::size_t>(wall)].floating)
            throw CaseError(fmt::format("constant/physicalProperties: the start time holds the state of body '{}', "
                                        "which is not a floating wall of the case", bodies_[b].name));
        bodyOfWall_[static_cast<std::size_t>(wall)] = static_cast<int>(b);
    }
    updateWallSpeed();
    updateFromDensity();
    watch([](std::size_t) {});
}

template <int D> template <class Update> void Simulation<D>::watch(const Update& update) {
    const auto& P = particles_;
    const Watch w = parallelReduce(
        P.nFluid, Watch{},
        [&](std::size_t i, Watch acc) {
            update(i);
            const double speed = P.vel[i].norm(), error = std::abs(P.rho[i] / eosOf(i).rho0() - 1.0);
            if (!std::isfinite(speed) || !std::isfinite(error)) {   // NaN compares false below: caught here
                acc.firstNonFinite = std::min(acc.firstNonFinite, i);
                return acc;
            }
            acc.maxSpeed = std::max(acc.maxSpeed, speed);
            if (error > acc.densityError) acc.densityError = error, acc.densityWorst = i;
            bool inside = true;
            for (int k = 0; k < D; ++k)
                inside = inside && (grid_.periodic[k] || (P.pos[i][k] >= grid_.lo[k] && P.pos[i][k] <= grid_.hi[k]));
            if (!inside) acc.firstEscaped = std::min(acc.firstEscaped, i), ++acc.escaped;
            return acc;
        },
        Watch::join);
    stats_.maxSpeed = w.maxSpeed;
    stats_.finite = w.firstNonFinite == StepStatistics::none;
    stats_.firstNonFinite = w.firstNonFinite;
    stats_.densityError = w.densityError;
    stats_.densityWorst = w.densityWorst;
    stats_.escaped = w.escaped;
    stats_.firstEscaped = w.firstEscaped;
    if (!decomposition_) return;
    // Over the processes: the step sizes and the checks are the serial run's; the particles named stay this
    // process's own (none where another process holds the worst).
    const Communicator& world = decomposition_->communicator();
    double most[] = {w.maxSpeed, w.densityError, stats_.finite ? 0.0 : 1.0, static_cast<double>(w.escaped)};
    world.max(most, 4);   // one message a sub-step; the count of escaped particles only when some escaped
    stats_.maxSpeed = most[0];
    stats_.densityError = most[1];
    if (w.densityError < stats_.densityError) stats_.densityWorst = StepStatistics::none;
    stats_.finite = most[2] == 0;
    if (most[3] > 0) stats_.escaped = static_cast<std::size_t>(world.sum(static_cast<std::int64_t>(w.escaped)));
}

template <int D> void Simulation<D>::updateFromDensity() {
    auto& P = particles_;
    volume_.resize(P.size());
    parallelFor(P.size(), [&](std::size_t i) {
        if (i < P.nFluid) P.p[i] = eosOf(i).pressure(P.rho[i]);
        volume_[i] = P.mass[i] / P.rho[i];
    });
}

template <int D> void Simulation<D>::updateWallSpeed() {
    wallSpeed_ = 0;
    for (const auto& e : effects_) wallSpeed_ = std::max(wallSpeed_, e->maxWallSpeed());
    wallSpeed_ = maxOverProcesses(wallSpeed_);
}

template <int D> double Simulation<D>::secondsCommunicating() const {
    return decomposition_->traffic().overheadSeconds() + decomposition_->communicator().seconds();
}

template <int D> void Simulation<D>::updateGhosts(unsigned fields) {
    auto& P = particles_;
    decomposition_->updateGhosts(P, fields);
    if (fields & ghostDensities)
        for (std::size_t g = P.nOwned(); g < P.size(); ++g) volume_[g] = P.mass[g] / P.rho[g];
}

template <int D> double Simulation<D>::advectionStepSize() const {
    const double h = kernel_.h();
    double dt = setup_.schemes.advectionCFL * h / std::max({stats_.maxSpeed, wallSpeed_, setup_.physics.referenceSpeed()});
    for (const auto& e : effects_) dt = std::min(dt, e->maxAdvectionStep(*this));
    if (!setup_.schemes.dualCriteria) dt = std::min(dt, acousticStepSize());
    return dt;
}

template <int D> double Simulation<D>::acousticStepSize() const {
    return setup_.acousticStep ? *setup_.acousticStep : acousticLimit();
}

template <int D> double Simulation<D>::acousticLimit() const {
    return setup_.schemes.acousticCFL * kernel_.h() / (setup_.physics.maxSoundSpeed() + std::max(stats_.maxSpeed, wallSpeed_));
}

template <int D> void Simulation<D>::refreshNeighbours() {
    auto& P = particles_;
    for (int k = 0; k < D; ++k)
        if (grid_.periodic[k]) {
            const double lo = grid_.lo[k], L = grid_.hi[k] - grid_.lo[k];
            parallelFor(P.nFluid, [&](std::size_t i) { P.pos[i][k] = lo + std::fmod(std::fmod(P.pos[i][k] - lo, L) + L, L); });
        }
    if (decomposition_) {
        // A fluid particle's load: the pairs of its row, which the passes walk, and its own update.
        if (neighbours_.rows() == P.nFluid) {
            work_.load.resize(P.nFluid);
            parallelFor(P.nFluid, [&](std::size_t i) {
                work_.load[i] = static_cast<float>(neighbours_.rowEnd(i) - neighbours_.rowBegin(i) + 1);
            });
        }
        const long partitions = decomposition_->partitions();
        decomposition_->migrate(P, work_);
        unsorted_ = unsorted_ || decomposition_->partitions() != partitions;
        work_ = {};
    }
    // Particles read from a time directory, or brought by a repartition, lie in file or arrival order: sorted by
    // cell, the pair passes read neighbours that lie near in memory. The order changes no result.
    const bool sort = unsorted_ || step_ % setup_.schemes.sortEvery == 0;
    if (sort) neighbours_.sortByCell(P);
    unsorted_ = false;
    if (decomposition_) decomposition_->addGhosts(P, neighbours_.cutoff());
    if (decomposition_ || sort) updateFromDensity();
    buildNeighbourLists();
}

template <int D> void Simulation<D>::buildNeighbourLists() {
    const auto& P = particles_;
    neighbours_.build(P);
    if (bodies_.empty()) return;
    std::vector<std::uint8_t> near(P.nFluid, 0);
    parallelFor(P.nFluid, [&](std::size_t i) {
        neighbours_.forEachNeighbour(i, P.pos, Row::walls, [&](const Neighbour<D>& n) {
            near[i] = near[i] || bodyOfWall_[static_cast<std::size_t>(P.material[n.j])] >= 0;
        });
    });
    nearBodies_.clear();
    for (std::size_t i = 0; i < P.nFluid; ++i)
        if (near[i]) nearBodies_.push_back(static_cast<std::uint32_t>(i));
}

// The reaction to the wall terms of the momentum pass on each floating body: the same pair pressures from the
// same geometry, so that fluid and bodies exchange momentum exactly (to round-off). Each fluid particle's terms
// are summed in the order of its row, which is the same on every process.
template <int D>
template <class Fluids, class Scheme, class Geometry>
void Simulation<D>::takeBodyLoads(const PairInputs<D, Fluids>& in, const Scheme& scheme, const Geometry& geometry) {
    const auto& P = particles_;
    const auto& ns = neighbours_;
    const std::uint32_t* list = ns.neighbours();
    const std::size_t nBodies = bodies_.size();
    nearLoads_.assign(nearBodies_.size() * nBodies, BodyLoad{});
    parallelFor(nearBodies_.size(), [&](std::size_t q) {
        const std::size_t i = nearBodies_[q];
        const PairState L{P.rho[i], P.p[i], in.eos.of(i).soundSpeed(P.rho[i])};
        for (std::size_t k = ns.wallBegin(i), end = ns.rowEnd(i); k < end; ++k) {
            const std::uint32_t w = list[k];
            const int b = bodyOfWall_[static_cast<std::size_t>(P.material[w])];
            if (b < 0) continue;
            const auto& g = geometry(i, k, w);
            const Vec<D> onFluid = (P.mass[i] / L.rho * in.volume[w] * in.wall.pairPressure(scheme, i, w, L, P.vel[i], g) * g.dW) * g.e;
            Eigen::Vector3d f = Eigen::Vector3d::Zero(), arm = Eigen::Vector3d::Zero();
            f.template head<D>() = -onFluid;
            arm.template head<D>() = P.pos[w];
            BodyLoad& load = nearLoads_[q * nBodies + static_cast<std::size_t>(b)];
            load.force += f;
            load.moment += (arm - bodies_[static_cast<std::size_t>(b)].centre).cross(f);
        }
    });
}

template <int D> void Simulation<D>::addBodyLoads(OrderedBodyLoads& loads) const {
    const std::size_t nBodies = bodies_.size();
    for (std::size_t q = 0; q < nearBodies_.size(); ++q)
        for (std::size_t b = 0; b < nBodies; ++b)
            loads.add(particles_.id[nearBodies_[q]], -1, static_cast<int>(b), nearLoads_[q * nBodies + b]);
}

template <int D> void Simulation<D>::freezeGeometry() {
    if (setup_.schemes.geometry == GeometryMode::frozen) {
        cachePairGeometry();
    } else {
        posAtBuild_ = particles_.pos;   // walls included: a moving body's particles may cross the skin too
        const auto& P = particles_;
        const auto& ns = neighbours_;
        const double closest = minOf(P.nFluid, [&](std::size_t i) {
            double r = std::numeric_limits<double>::infinity();
            ns.forEachNeighbour(i, P.pos, Row::all, [&](const Neighbour<D>& n) { r = std::min(r, n.d.norm()); });
            return r;
        });
        stats_.closestPair = std::min(stats_.closestPair, minOverProcesses(closest));
    }
    if (setup_.schemes.divergenceCorrection) computeDivergenceCorrection();
    if (setup_.hasWalls) wallNormals(particles_, neighbours_, kernel_, wallNormal_);
}

// B_i = -(sum_j V_j r_ij (x) grad_i W_ij)^-1 = -(sum_j V_j r W'(r) e e^T)^-1, walls included. Where the kernel
// support is cut (a free surface) the moment is singular: B_i falls back to the identity there.
template <int D> void Simulation<D>::computeDivergenceCorrection() {
    const auto& P = particles_;
    const auto& ns = neighbours_;
    correction_.resize(P.nFluid);
    parallelFor(P.nFluid, [&](std::size_t i) {
        Eigen::Matrix<double, D, D> M = Eigen::Matrix<double, D, D>::Zero();
        ns.forEachNeighbour(i, P.pos, Row::all, [&](const Neighbour<D>& n) {
            const auto g = pairGeometry(n.d, kernel_);
            M += (P.mass[n.j] / P.rho[n.j] * g.r * g.dW) * (g.e * g.e.transpose());
        });
        const Eigen::Matrix<double, D, D> B = -M.inverse();
        const double trace = B.trace() / D;
        correction_[i] = (trace > 0.5 && trace < 2.0 && B.allFinite()) ? B : Eigen::Matrix<double, D, D>::Identity();
    });
}

// Caches the pair geometry and, from the same distances, keeps the closest pair of the run (the clumping monitor).
// Without a periodic axis a row is one loop over plain numbers, which vectorises: the square root and the
// division of each pair are then four at a time.
template <int D> void Simulation<D>::cachePairGeometry() {
    const auto& P = particles_;
    const auto& ns = neighbours_;
    auto& offset = pairCache_.offset;
    offset.resize(P.nFluid);
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < P.nFluid; ++i) {
        offset[i] = ns.rowBegin(i) - pairs;
        pairs += ns.rowEnd(i) - ns.rowBegin(i);
    }
    resizeToOverwrite(pairCache_.pairs, pairs, pairs / 32);   // the pair count drifts from step to step
    const bool periodic = grid_.anyPeriodic();
    const double closest = minOf(P.nFluid, [&](std::size_t i) {
        double rMin = std::numeric_limits<double>::infinity();
        if (periodic) {
            ns.forEachNeighbour(i, P.pos, Row::all, [&](const Neighbour<D>& n) {
                const auto g = pairGeometry(n.d, kernel_);
                pairCache_.pairs[n.k - offset[i]] = CompactGeometry<D>::from(g);
                rMin = std::min(rMin, g.r);
            });
            return rMin;
        }
        const std::uint32_t* list = ns.neighbours();
        const double* x = P.pos.data()->data();
        CompactGeometry<D>* cache = pairCache_.pairs.data();
        const std::size_t shift = offset[i];
        const Kernel kernel = kernel_;
        double xi[D];
        for (int d = 0; d < D; ++d) xi[d] = x[D * i + d];
#pragma omp simd reduction(min : rMin)
        for (std::size_t k = ns.rowBegin(i); k < ns.rowEnd(i); ++k) {
            const std::uint32_t j = list[k];
            double sep[D], r2 = 0;
            for (int d = 0; d < D; ++d) sep[d] = xi[d] - x[D * j + d], r2 += sep[d] * sep[d];
            const double r = std::sqrt(r2), inverse = -1.0 / r;
            CompactGeometry<D>& c = cache[k - shift];
            for (int d = 0; d < D; ++d) c.e[d] = float(sep[d] * inverse);
            c.r = float(r), c.dW = float(kernel.dW(r));
            rMin = std::min(rMin, r);
        }
        return rMin;
    });
    stats_.closestPair = std::min(stats_.closestPair, minOverProcesses(closest));
}

template <int D> void Simulation<D>::advance(double tStop, const std::function<void(double)>& afterSubStep) {
    // A decomposed run's time balance measures the work of the whole step, each sub-step's function objects
    // included, not its waits: whatever one process does more than another is then shared out.
    const auto start = std::chrono::steady_clock::now();
    const double communicated = decomposition_ ? secondsCommunicating() : 0;
    updateWallSpeed();
    const StepContext step{time_, std::min(advectionStepSize(), tStop - time_)};
    refreshNeighbours();
    // In a decomposed run the ghosts take the field a stage changed, which the stages after it read.
    auto stage = [&](auto act, unsigned changes) {
        bool acted = false;
        for (auto& e : effects_) acted = ((*e).*act)(*this, step) || acted;
        if (decomposition_ && acted) updateGhosts(changes);
    };
    stage(&Effect<D>::filterDensity, ghostDensities);
    // The position corrections move particles by a small fraction of dx after the lists are built; the pairs
    // they bring into the support enter at the support's edge, where W' = 0, and are picked up next step.
    stage(&Effect<D>::shiftPositions, ghostPositions);
    stage(&Effect<D>::collide, ghostVelocities);
    stage(&Effect<D>::applyWallStress, ghostVelocities);
    freezeGeometry();
    accPrior_.resize(particles_.nFluid);
    parallelFor(particles_.nFluid, [&](std::size_t i) { accPrior_[i].setZero(); });
    hydrostaticGravity_ = gravity_;
    for (auto& e : effects_) e->addBodyForce(*this, step);
    for (auto& e : effects_) e->addViscousForce(*this, step);

    const double dtAd = step.dt, tEnd = time_ + dtAd;
    double t = time_;
    while (t < tEnd) {
        double dt = acousticStepSize();
        if (t + dt >= tEnd) dt = tEnd - t;
        for (auto& e : effects_) e->subStep(*this, t, dt);
        acousticStep(dt);
        t = t + dt >= tEnd ? tEnd : t + dt;
        if (!stats_.finite) break;
        if (afterSubStep) afterSubStep(t);
    }
    time_ = stats_.finite ? tEnd : t;
    lastDt_ = dtAd;
    ++step_;
    if (decomposition_) {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        work_.seconds += wall - (secondsCommunicating() - communicated);
        ++work_.steps;
    }
}

template <int D> void Simulation<D>::acousticStep(double dt) {
    const bool periodic = grid_.anyPeriodic();
    auto withGeometry = [&](const auto& fluids) {
        if (setup_.schemes.geometry == GeometryMode::frozen) acousticStep(dt, CachedGeometry<D>(pairCache_), fluids);
        else if (periodic) acousticStep(dt, LiveGeometry<D, true>{particles_.pos.data(), &grid_, &kernel_}, fluids);
        else acousticStep(dt, LiveGeometry<D, false>{particles_.pos.data(), &grid_, &kernel_}, fluids);
    };
    if (eos_.size() == 1) withGeometry(OneFluid{eos_.data()});
    else withGeometry(fluidStates());
}

template <int D>
template <class Geometry, class Fluids>
void Simulation<D>::acousticStep(double dt, const Geometry& geometry, const Fluids& fluids) {
    auto& P = particles_;
    const std::size_t n = P.nFluid;
    const WallModel<D, Fluids> walls{&P, fluids, accPrior_.data(), setup_.hasWalls ? wallNormal_.data() : nullptr,
                                     setup_.schemes.wallContinuity == WallContinuity::kinematic};
    const PairInputs<D, Fluids> in{P, volume_.data(), accPrior_.data(), neighbours_, fluids, walls,
                                   setup_.schemes.divergenceCorrection ? correction_.data() : nullptr, hydrostaticGravity_};

    parallelFor(n, [&](std::size_t i) {
        P.rho[i] += 0.5 * dt * P.drho[i];
        P.p[i] = fluids.of(i).pressure(P.rho[i]);
        volume_[i] = P.mass[i] / P.rho[i];
        P.pos[i] += 0.5 * dt * P.vel[i];
    });
    // The ghosts' pair geometry is frozen with the fluid's, or read from their positions.
    const unsigned moving = setup_.schemes.geometry == GeometryMode::updated ? ghostPositions : 0u;
    if (decomposition_) updateGhosts(ghostDensities | moving);
    auto passes = [&](const auto& scheme) {
        parallelFor(n, [&](std::size_t i) { P.acc[i] = momentum(in, scheme, geometry, i); });
        if (!bodies_.empty()) {
            takeBodyLoads(in, scheme, geometry);
            for (auto& e : effects_) e->respondToFluid(*this, dt);
        }
        parallelFor(n, [&](std::size_t i) {
            P.vel[i] += dt * P.acc[i];
            P.pos[i] += 0.5 * dt * P.vel[i];
        });
        if (decomposition_) updateGhosts(ghostVelocities | moving);
        parallelFor(n, [&](std::size_t i) { P.drho[i] = continuity(in, scheme, geometry, i); });
    };
    if (setup_.schemes.scheme == SchemeType::riemann)
        passes(RiemannScheme{{setup_.schemes.eta, setup_.schemes.limiter}});
    else
        passes(WeightedScheme{setup_.schemes.alpha, kernel_.h()});

    watch([&](std::size_t i) {
        P.rho[i] += 0.5 * dt * P.drho[i];
        P.p[i] = fluids.of(i).pressure(P.rho[i]);     // written and probed with the density it belongs to
        volume_[i] = P.mass[i] / P.rho[i];
    });
    ++stats_.acousticSteps;

    if (setup_.schemes.geometry == GeometryMode::updated) {
        const auto [moved, ok] = maxOf(P.size(), [&](std::size_t i) { return (P.pos[i] - posAtBuild_[i]).norm(); });
        if (ok && maxOverProcesses(moved) > 0.5 * skin_) {
            buildNeighbourLists();
            posAtBuild_ = P.pos;
        }
    }
}

template <int D> std::size_t Simulation<D>::memoryBytes() const {
    const std::size_t perParticle = 3 * sizeof(Vec<D>) + 4 * sizeof(double) + 8 + 4 + 1;   // ... id, material, kind
    return particles_.size() * perParticle + neighbours_.memoryBytes() +
           (accPrior_.capacity() + posAtBuild_.capacity()) * sizeof(Vec<D>) +
           pairCache_.pairs.capacity() * sizeof(CompactGeometry<D>) + pairCache_.offset.capacity() * sizeof(std::size_t) + correction_.capacity() * sizeof(correction_[0]) + (scratch_.capacity() + volume_.capacity()) * sizeof(double);
}

template class Simulation<2>;
template class Simulation<3>;

} // namespace sluice
