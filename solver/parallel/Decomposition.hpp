#pragma once
// Domain decomposition over processes: each owns the particles in its region of space and stores past them the
// ghosts (Particles::nGhost), copies of the other processes' particles within reach of its region. A fluid
// particle's row then holds the same neighbours as in a serial run, in the same order (by id within a cell), so
// that its sums, and the run, are the serial run's (to round-off where the compiler fused a multiply-add in one
// form of a loop and not in the other; DESIGN.md section 8). Simulation calls it at the points of the step where
// particles move between processes and where a pass reads fields that the owners have changed.
#include "case/CaseFiles.hpp"
#include "core/Particles.hpp"
#include "neighbours/NeighbourSearch.hpp"
#include "parallel/Communicator.hpp"

#include <memory>

namespace sluice {

// The fields of the ghosts that a pass reads: positions, velocities, density with pressure.
enum GhostFields : unsigned { ghostPositions = 1, ghostVelocities = 2, ghostDensities = 4, ghostState = 7 };

// What a process sent and how long it waited, since the start of the run: the measure of the halo's cost.
struct Traffic {
    double bytes = 0;              // sent in ghost exchanges (new ghosts and field updates)
    long messages = 0;             // sent in them
    long exchanges = 0;
    double seconds = 0;            // in the exchanges, packing included
    double ghosts = 0;             // summed over the ghost builds (one per advection step)
    long ghostBuilds = 0;
    double ghostSeconds = 0;       // finding the new ghosts (sending them is an exchange, counted above)
    double migrationSeconds = 0;   // migrating and repartitioning (the gather of the loads is the communicator's)
    double migratedBytes = 0;
    // The decomposition's own seconds, its waits for the other processes included.
    double overheadSeconds() const { return seconds + ghostSeconds + migrationSeconds; }
};

// A process's work since the last migration, the measure of its load and speed: each fluid particle's load in a
// step (its row's pairs and one), the advection steps, and the seconds the process worked in them (0: none
// measured yet): their wall time less its time in the decomposition and in the reductions, which is waiting.
struct Workload {
    std::vector<float> load;
    double steps = 0;
    double seconds = 0;
};

template <int D> class Decomposition {
public:
    virtual ~Decomposition() = default;
    virtual const Communicator& communicator() const = 0;
    // From particles that every process holds alike (a case's start time): keeps this process's share.
    virtual void share(Particles<D>& particles) = 0;
    // Removes the ghosts; sends the particles that left this process's region to their owners and takes those that
    // entered it. Repartitions instead when the work is out of balance by more than the tolerance (`work.load` is
    // empty where no lists were built yet).
    virtual void migrate(Particles<D>& particles, const Workload& work) = 0;
    // Appends the ghosts: the particles of other processes within `reach` of this process's region.
    virtual void addGhosts(Particles<D>& particles, double reach) = 0;
    // Refreshes `fields` (GhostFields) of the ghosts from their owners.
    virtual void updateGhosts(Particles<D>& particles, unsigned fields) = 0;
    // Every process's own particles, fluid first, on the root; nothing elsewhere. With `within`, only those that
    // lie in one of its regions.
    virtual Particles<D> gather(const Particles<D>& particles, const std::vector<Region<D>>* within) const = 0;
    // How the work is shared out, how many times the partition was computed, and the imbalance last measured
    // (parallel/Balance.hpp).
    virtual Balance balance() const = 0;
    virtual long partitions() const = 0;
    virtual double imbalance() const = 0;
    virtual Traffic traffic() const = 0;
};

// Recursive coordinate bisection by Zoltan, balanced and repartitioned as `options` say. In builds with MPI.
template <int D>
std::unique_ptr<Decomposition<D>> makeDecomposition(const Communicator& world, const Box<D>& grid,
                                                    const DecomposeParDict& options);

} // namespace sluice
