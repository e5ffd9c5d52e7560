#pragma once
// The state of a running simulation and its time integration: dual-criteria time stepping (Zhang, Rezavand &
// Hu 2020) with position-Verlet acoustic sub-steps. Everything beyond the pressure/continuity pair interaction
// is an Effect, built only when the case calls for it.
#include "case/CaseFiles.hpp"
#include "core/BodyLoads.hpp"
#include "core/Particles.hpp"
#include "core/RigidBody.hpp"
#include "effects/Effect.hpp"
#include "eos/EquationOfState.hpp"
#include "interaction/PairPasses.hpp"
#include "kernels/Kernel.hpp"
#include "neighbours/NeighbourSearch.hpp"
#include "parallel/Decomposition.hpp"

#include <functional>
#include <limits>
#include <memory>
#include <vector>

namespace sluice {

// What the run watches after every acoustic step, from one reduction over the fluid folded into the last loop of
// the step. Particles are named by index into the current order; `none` when there is none.
struct StepStatistics {
    static constexpr std::size_t none = static_cast<std::size_t>(-1);
    long acousticSteps = 0;    // since construction
    double maxSpeed = 0;
    bool finite = true;
    std::size_t firstNonFinite = none;     // a particle with a NaN or Inf density or velocity
    double densityError = 0;               // max |rho/rho0 - 1|
    std::size_t densityWorst = none;
    std::size_t escaped = 0;               // fluid particles outside the grid box (on its non-periodic axes)
    std::size_t firstEscaped = none;
    double closestPair = std::numeric_limits<double>::infinity();   // m, over the starts of all advection steps
};

// The kernel of a case: its type and h = hOverDx dx, with the lattice gradient correction when enabled.
Kernel caseKernel(const CaseSetup& setup, int dimension);

// The neighbour grid of a case: the domain of physicalProperties where it gives one, else the particles' bounding
// box grown by the kernel support (for a case started from 0/, which keeps no grid).
template <int D> Box<D> caseGrid(const PhysicalProperties& physics, const Particles<D>& particles, double support);

template <int D> class Simulation {
public:
    // With a decomposition, `particles` are the whole case on every process, which keeps its share of them.
    Simulation(const CaseSetup& setup, Particles<D> particles, const Box<D>& grid, double time, long step,
               std::vector<RigidBodyState> bodies = {}, std::unique_ptr<Decomposition<D>> decomposition = nullptr);

    // One advection step, ending no later than `tStop`. `afterSubStep(t)`, when given, runs after every acoustic
    // sub-step with the time it reached: function objects that record a signal faster than the advection steps.
    void advance(double tStop, const std::function<void(double)>& afterSubStep = {});

    double time() const { return time_; }
    long step() const { return step_; }
    double lastAdvectionStep() const { return lastDt_; }
    const StepStatistics& statistics() const { return stats_; }
    double acousticLimit() const;       // the acoustic CFL step at the current maximum speed
    double advectionStepSize() const;   // the coming advection step
    const Particles<D>& particles() const { return particles_; }
    const Box<D>& grid() const { return grid_; }
    const std::vector<std::unique_ptr<Effect<D>>>& effects() const { return effects_; }
    // The floating bodies: part of the state, as the particles are. The floating effect adds each body when it
    // is first built and moves it; a written time keeps them.
    const std::vector<RigidBodyState>& bodies() const { return bodies_; }
    std::size_t memoryBytes() const;
    // The processes of a decomposed run; null in a serial run.
    const Decomposition<D>* decomposition() const { return decomposition_.get(); }
    const Communicator* communicator() const { return decomposition_ ? &decomposition_->communicator() : nullptr; }

    // What effects and passes use.
    Particles<D>& mutableParticles() { return particles_; }
    const NeighbourSearch<D>& neighbours() const { return neighbours_; }
    const Kernel& kernel() const { return kernel_; }
    // The equation of state of each fluid, and of particle i (by its material).
    const std::vector<EquationOfState>& equationsOfState() const { return eos_; }
    // With one fluid no material is read (the pair loops are compiled apart for it: OneFluid).
    const EquationOfState& eosOf(std::size_t i) const { return eos_[eos_.size() > 1 ? particles_.material[i] : 0]; }
    FluidStates fluidStates() const { return FluidStates::make(eos_, particles_.material.data()); }
    const CaseSetup& setup() const { return setup_; }
    std::vector<Vec<D>>& priorAcceleration() { return accPrior_; }
    // The uniform acceleration that still water balances, which the continuity pass's hydrostatic correction
    // takes: gravity, to which an effect that adds a uniform body force may add its own in addBodyForce.
    Vec<D>& hydrostaticGravity() { return hydrostaticGravity_; }
    std::vector<double>& scratch() { return scratch_; }
    std::vector<RigidBodyState>& mutableBodies() { return bodies_; }
    // Per wall body, its angular velocity (rad/s; about z in 2-D), which the effect that moves the body sets with
    // its particles' velocity (zero for a body that stays): the no-slip viscous mirror reads it.
    const std::vector<Eigen::Vector3d>& wallAngularVelocity() const { return wallOmega_; }
    std::vector<Eigen::Vector3d>& mutableWallAngularVelocity() { return wallOmega_; }
    // The reaction to the wall terms of the last momentum pass on each body, as each owned fluid particle near a
    // body exerts it (respondToFluid sums them).
    void addBodyLoads(OrderedBodyLoads& loads) const;
    // The fluid particles with a floating body's particle in their support, as the neighbour lists last found.
    const std::vector<std::uint32_t>& fluidNearBodies() const { return nearBodies_; }
    // Pressure and volume from the density, after anything changed the density.
    void updateFromDensity();
    // Wraps periodic positions, reorders by cell when due, and rebuilds the neighbour lists.
    void refreshNeighbours();
    // Takes the pair geometry of the advection step (frozen mode) or the positions the lists were built at.
    void freezeGeometry();

private:
    double acousticStepSize() const;
    void updateWallSpeed();   // from the bodies' last sub-step
    void acousticStep(double dt);
    // Applies `update(i)` to every fluid particle and gathers the step statistics in the same pass.
    template <class Update> void watch(const Update& update);
    // The pair loops compiled for the geometry's source and for one fluid or several (OneFluid, FluidStates).
    template <class Geometry, class Fluids> void acousticStep(double dt, const Geometry& geometry, const Fluids& fluids);
    void cachePairGeometry();
    void buildNeighbourLists();      // and the fluid next to floating bodies
    template <class Fluids, class Scheme, class Geometry>
    void takeBodyLoads(const PairInputs<D, Fluids>& in, const Scheme& scheme, const Geometry& geometry);
    void computeDivergenceCorrection();
    // A decomposed run's ghosts take `fields` from their owners (then their volumes follow their densities).
    void updateGhosts(unsigned fields);
    // A decomposed run's seconds in the decomposition and in the reductions since the start: its waits.
    double secondsCommunicating() const;
    double maxOverProcesses(double value) const { return decomposition_ ? decomposition_->communicator().max(value) : value; }
    double minOverProcesses(double value) const { return decomposition_ ? decomposition_->communicator().min(value) : value; }

    CaseSetup setup_;
    Particles<D> particles_;
    Box<D> grid_;
    Kernel kernel_;
    std::vector<EquationOfState> eos_;   // one per fluid
    NeighbourSearch<D> neighbours_;
    std::vector<std::unique_ptr<Effect<D>>> effects_;
    std::vector<double> volume_;         // m / rho, updated with rho
    std::vector<Vec<D>> accPrior_;       // acceleration without pressure (gravity, viscosity), per advection step
    Vec<D> gravity_;
    Vec<D> hydrostaticGravity_;          // of the advection step
    PairCache<D> pairCache_;   // frozen mode: the pair geometry of the advection step
    std::vector<Vec<D>> posAtBuild_;           // updated mode: positions the lists were built at
    std::vector<Eigen::Matrix<double, D, D>> correction_;   // divergence correction B_i of the advection step
    std::vector<Vec<D>> wallNormal_;           // unit normal from the walls into the fluid, per fluid particle
    std::vector<double> scratch_;
    double time_;
    long step_;
    double lastDt_ = 0;
    double skin_ = 0;
    bool unsorted_ = true;                     // read, shared out or repartitioned since the last sort by cell
    double wallSpeed_ = 0;                     // the fastest wall particle (Effect::maxWallSpeed)
    std::vector<RigidBodyState> bodies_;
    std::vector<int> bodyOfWall_;              // per wall body: its entry in bodies_, or -1
    std::vector<Eigen::Vector3d> wallOmega_;   // per wall body
    std::vector<std::uint32_t> nearBodies_;    // the fluid particles with a floating body's particle in support
    std::vector<BodyLoad> nearLoads_;          // per particle of nearBodies_ and body: its reaction, of the last pass
    StepStatistics stats_;
    std::unique_ptr<Decomposition<D>> decomposition_;
    Workload work_;                            // decomposed: the work since the last migration
};

} // namespace sluice
