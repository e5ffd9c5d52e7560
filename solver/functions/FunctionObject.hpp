#pragma once
// Function objects, as OpenFOAM's: named entries of system/controlDict `functions`, { type: T, interval: dt, ... },
// that sample the fluid during the solve (sluice) and afterwards from the written times (sluicePostProcess
// -func NAME). Each reads one read-only Snapshot of the state and appends to
// postProcessing/<name>/<startTime>/, so the run and the post-processing write the same files. A type registers
// itself by name in its own source file (RegisterFunction), as effects do.
#include "case/Dict.hpp"
#include "core/Registry.hpp"
#include "core/RigidBody.hpp"
#include "effects/Effect.hpp"
#include "functions/CsvFile.hpp"
#include "interaction/WallModel.hpp"
#include "kernels/Kernel.hpp"
#include "motion/RigidMotion.hpp"
#include "neighbours/NeighbourSearch.hpp"
#include "neighbours/PointSearch.hpp"

#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace sluice {

// The state a function samples: the solver's own arrays during the run, a time directory read back afterwards.
// The searches are built on first use and shared by every function sampling this snapshot.
template <int D> class Snapshot {
public:
    // With `reads`, the regions that every function sampling the snapshot reads (FunctionObject::reads), the
    // search of the fluid holds only the fluid in them.
    Snapshot(double time, const Particles<D>& particles, const Kernel& kernel, const Box<D>& grid,
             const CaseSetup& setup, const std::vector<RigidBodyState>& bodies,
             std::optional<std::vector<Region<D>>> reads = std::nullopt);

    double time() const { return time_; }
    const Particles<D>& particles() const { return particles_; }
    const Kernel& kernel() const { return kernel_; }
    const Box<D>& grid() const { return grid_; }              // for the minimum image on periodic axes
    const CaseSetup& setup() const { return setup_; }          // physics (gravity, rho0, EOS, walls), schemes, dx
    const std::vector<RigidBodyState>& bodies() const { return bodies_; }   // the floating bodies' states
    // The equation of state of fluid particle i's fluid.
    const EquationOfState& eosOf(std::size_t i) const { return eos_[eos_.size() > 1 ? particles_.material[i] : 0]; }
    FluidStates fluidStates() const { return FluidStates::make(eos_, particles_.material.data()); }
    const Vec<D>& gravity() const { return gravity_; }
    // Fluid rows with their fluid and wall neighbours within the kernel support.
    const NeighbourSearch<D>& neighbours() const;
    // The fluid particles, for sums at arbitrary points within the kernel support.
    const PointSearch<D>& fluid() const;
    // The solver's wall model at this state: the normals from the wall particles in each support, as the solver
    // takes them, and gravity as the acceleration without pressure (the viscous part, zero at rest, and a body
    // force table are left out: a written time does not hold them, and the run samples what post-processing does).
    const WallModel<D>& walls() const;

private:
    double time_;
    const Particles<D>& particles_;
    const Kernel& kernel_;
    const Box<D>& grid_;
    const CaseSetup& setup_;
    const std::vector<RigidBodyState>& bodies_;
    std::vector<EquationOfState> eos_;   // one per fluid
    Vec<D> gravity_;
    std::optional<std::vector<Region<D>>> reads_;
    // Built once even when threads ask at the same time (a parallel loop over stations or grid nodes).
    mutable std::once_flag neighboursBuilt_, fluidBuilt_, wallsBuilt_;
    mutable std::unique_ptr<NeighbourSearch<D>> neighbours_;
    mutable std::unique_ptr<PointSearch<D>> fluid_;
    mutable WallModel<D> walls_;
    mutable std::vector<Vec<D>> wallNormal_, accPrior_;
};

// What a function knows besides its entry.
struct FunctionContext {
    std::string name;                     // the entry's name, the folder under postProcessing/
    std::filesystem::path caseDir;
    std::string startName;                // the first time sampled: postProcessing/<name>/<startName>/
    const CaseSetup* setup = nullptr;     // the case (dimension, walls, gravity, dx), for checks at construction
    bool everyTime = false;               // sluicePostProcess: sample every time given, whatever the interval
};

template <int D> class FunctionObject {
public:
    // Reads `interval` (required, except for a function sluicePostProcess builds from its type name alone).
    FunctionObject(const Dict& entry, const FunctionContext& context);
    virtual ~FunctionObject() = default;
    FunctionObject(const FunctionObject&) = delete;
    FunctionObject& operator=(const FunctionObject&) = delete;

    const std::string& name() const { return context_.name; }
    // Samples at the first call and then once the time has reached the next sampling instant (every call when
    // post-processing): due, then record. Output goes to disk before it returns: appended and flushed, or written
    // atomically.
    void execute(const Snapshot<D>& snapshot) {
        if (due(snapshot.time())) record(snapshot);
    }
    // The schedule alone: whether a sample at time t is due, moving on to the next instant when it is. In a
    // decomposed run every process keeps it, and the root records.
    bool due(double t);
    // Samples the snapshot now, whatever the schedule.
    void record(const Snapshot<D>& snapshot) { sample(snapshot); }
    // True for a function that records a signal faster than the advection steps (a pressure transducer): the run
    // then also records the state after every acoustic sub-step, which post-processing, with only the written
    // times, cannot.
    virtual bool followsSubSteps() const { return false; }
    // The regions of space whose particles, fluid and wall, are all that a sample at the snapshot's time reads,
    // found from the time and the bodies' states alone (a decomposed run hands a snapshot without particles, so
    // that every process finds the same); none for a function that reads the whole state. A decomposed run gathers
    // only these on the root.
    virtual std::optional<std::vector<Region<D>>> reads(const Snapshot<D>& snapshot) const {
        (void)snapshot;
        return std::nullopt;
    }

protected:
    virtual void sample(const Snapshot<D>& snapshot) = 0;
    const FunctionContext& context() const { return context_; }
    double interval() const { return interval_; }   // 0 for a function sluicePostProcess built from its type alone
    // postProcessing/<name>/<startName>/, created on first use.
    std::filesystem::path outputDirectory() const;
    // "sampled every 0.01 s" or "sampled at each time directory sluicePostProcess was given", for the headers.
    std::string sampling() const;
    // The CSV file <outputDirectory>/<file>, opened (truncated) on the first sample with the `#` header lines
    // and the column line.
    CsvFile& csv(const std::string& file, const std::string& header, const std::string& columns);

private:
    FunctionContext context_;
    double interval_ = 0;
    double nextTime_ = 0;
    bool started_ = false;
    CsvFile csv_;
};

struct FunctionType {
    std::string name;
    std::string description;
    bool needsParameters = true;          // false: `sluicePostProcess -func TYPE` runs it with its defaults
    std::function<std::unique_ptr<FunctionObject<2>>(const Dict&, const FunctionContext&)> make2;
    std::function<std::unique_ptr<FunctionObject<3>>(const Dict&, const FunctionContext&)> make3;
};

using FunctionRegistry = Registry<FunctionType>;

// Builds the function of an entry whose `type` names a registered type (ControlDict::parse checked it).
template <int D> std::unique_ptr<FunctionObject<D>> makeFunction(const Dict& entry, const FunctionContext& context);

template <template <int> class F> struct RegisterFunction {
    RegisterFunction(std::string name, std::string description, bool needsParameters) {
        FunctionRegistry::add(
            {std::move(name), std::move(description), needsParameters,
             [](const Dict& e, const FunctionContext& c) -> std::unique_ptr<FunctionObject<2>> {
                 return std::make_unique<F<2>>(e, c);
             },
             [](const Dict& e, const FunctionContext& c) -> std::unique_ptr<FunctionObject<3>> {
                 return std::make_unique<F<3>>(e, c);
             }});
    }
};

// Helpers the functions share.
// "[0.5, 0.25]"
template <int D> std::string pointText(const Vec<D>& x);
// The points of a `points:` key, each of D coordinates.
template <int D> std::vector<Vec<D>> readPoints(const Dict& entry, const std::string& key);

// The wall body that an entry's `body` names, which must move by a `motion` or float (else the entry's error at
// `body`, naming those that do): its index, and its motion (null for a floating body).
struct MovingBody {
    int index = -1;
    std::unique_ptr<RigidMotion> motion;
};
MovingBody readMovingBody(const Dict& entry, const CaseSetup& setup, int dimension);
// The prescribed motion of wall body `wall` of the case, or null for a wall without one.
std::unique_ptr<RigidMotion> wallMotion(const CaseSetup& setup, std::size_t wall, int dimension);
// Where such a body has carried its starting pose at the snapshot's time, with its rates: its motion's pose, or a
// floating body's state (which a time written before it floated does not hold: then the starting pose, at rest).
template <int D> RigidPose bodyPose(const Snapshot<D>& s, const std::string& body, const RigidMotion* motion);
// A point given in the starting pose, where the pose has carried it; a direction, turned with it.
template <int D> Vec<D> carried(const RigidPose& pose, const Vec<D>& X) {
    Vec3 x = Vec3::Zero();
    x.template head<D>() = X;
    return (pose.centre() + pose.rotation * (x - pose.origin)).template head<D>();
}
template <int D> Vec<D> turned(const RigidPose& pose, const Vec<D>& n) {
    Vec3 x = Vec3::Zero();
    x.template head<D>() = n;
    return (pose.rotation * x).template head<D>();
}
// The cube of half-width `reach` about x.
template <int D> Region<D> around(const Vec<D>& x, double reach) { return {x, Vec<D>::Constant(reach)}; }
// Sums over the fluid within the kernel support of x of V_j W, V_j W p_j, V_j W rho_j and V_j W v_j.
template <int D> struct KernelSums {
    double w = 0, p = 0, rho = 0;
    Vec<D> U = Vec<D>::Zero();
};
template <int D> KernelSums<D> kernelSums(const Snapshot<D>& s, const Vec<D>& x);
// sum_j V_j W at x, over the fluid.
template <int D> double kernelVolume(const Snapshot<D>& s, const Vec<D>& x);

} // namespace sluice
