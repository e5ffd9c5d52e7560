#pragma once
// An effect is one physical term beyond the core pressure/continuity interaction, as an OpenFOAM fvModel or a
// LAMMPS fix: it reads and checks its own dictionary, registers itself by name from its own source file
// (RegisterEffect), and acts in named stages of the advection step, never per pair. It is built only when the
// case names its dictionary or implies it (a fluid with nu > 0 implies viscosity, wall particles the walls).
#include "case/CaseFiles.hpp"
#include "core/Registry.hpp"

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sluice {

template <int D> class Simulation;

// Everything that decides which effects run: the case files as parsed and as read.
struct CaseSetup {
    PhysicalProperties physics;
    SphSchemes schemes;
    Dict physicsDict = Dict::parse("", "constant/physicalProperties");
    Dict schemesDict = Dict::parse("", "system/sphSchemes");
    std::filesystem::path caseDir = ".";  // where effects find the files their dictionaries name
    double dx = 0;              // particle spacing
    std::optional<double> acousticStep;   // controlDict deltaT: a fixed acoustic step instead of the CFL one
    bool hasWalls = false;

    // Reads constant/physicalProperties and system/sphSchemes and checks every effect's dictionary.
    static CaseSetup read(const std::filesystem::path& caseDir);
    static CaseSetup parse(const Dict& physics, const Dict& schemes, const std::filesystem::path& caseDir = ".");
};

// The advection step that the stages belong to: it starts at `time` and is `dt` long (the step actually taken,
// shortened to land on a write time).
struct StepContext {
    double time = 0;
    double dt = 0;
};

template <int D> class Effect {
public:
    virtual ~Effect() = default;
    virtual std::string name() const = 0;
    virtual std::string parameters() const = 0;             // for the log, "nu = 1e-06 m2/s"
    virtual double maxAdvectionStep(const Simulation<D>&) const { return std::numeric_limits<double>::infinity(); }
    // The fastest of the wall particles it drives: the time step sees the walls' speed as it sees the fluid's.
    virtual double maxWallSpeed() const { return 0; }
    // False when its dictionary, once read, turns it off (a density filter of type none): it is then not built.
    virtual bool active() const { return true; }

    // 0. Once, when the simulation is built from its start time: state the effect owns (the walls' kinematics).
    virtual void initialise(Simulation<D>&) {}
    // The stages of an advection step, in the order the solver runs them (DESIGN.md section 4). Within a stage
    // the effects commute, so their order there (by name) changes round-off only. Stages 1-4 return whether the
    // effect acted (false: it left every particle as it was this step), by a rule that no process's particles
    // decide, so that a decomposed run skips the ghosts' update after a stage where none acted on any process.
    // 1. After the neighbour lists are refreshed: density filters and reinitialisation.
    virtual bool filterDensity(Simulation<D>&, const StepContext&) { return false; }
    // 2. Small position corrections (shifting), before the pair geometry is taken.
    virtual bool shiftPositions(Simulation<D>&, const StepContext&) { return false; }
    // 3. Velocity impulses between fluid pairs (collisions), from the velocities before any impulse.
    virtual bool collide(Simulation<D>&, const StepContext&) { return false; }
    // 4. Velocity impulses from the walls (wall functions), after the collisions have settled the pairs.
    virtual bool applyWallStress(Simulation<D>&, const StepContext&) { return false; }
    // 5. Body forces into Simulation::priorAcceleration() (gravity, a frame's acceleration).
    virtual void addBodyForce(Simulation<D>&, const StepContext&) {}
    // 6. Viscous forces into the prior acceleration, from the velocities after every impulse.
    virtual void addViscousForce(Simulation<D>&, const StepContext&) {}
    // 7. Every acoustic sub-step, at its start t, before the pair passes: the bodies' kinematics (the velocity and
    //    acceleration of their wall particles, which the wall model reads).
    virtual void subStep(Simulation<D>&, double /*t*/, double /*dt*/) {}
    // 8. Every acoustic sub-step, after the momentum pass, before the fluid moves on: a floating body takes the
    //    fluid's force on it (Simulation::addBodyLoads, the reaction to the wall terms just applied) and moves to
    //    the end of the sub-step.
    virtual void respondToFluid(Simulation<D>&, double /*dt*/) {}
};

// One key of an effect's dictionary, with its default (empty: the key is required) and meaning.
struct EffectKey {
    std::string name, defaultValue, meaning;
};

// Where an effect's dictionary lives: a key of system/sphSchemes (numerics), an entry of physicalProperties
// `effects` (physics), or nowhere (implied by the case alone).
enum class EffectHome { sphSchemes, physicalProperties, implied };

// An effect's own dictionary: the case's entry, over the preset's (sphSchemes preset), over the keys' defaults.
// Only the effect's keys are allowed.
class EffectDict {
public:
    EffectDict(Dict own, const std::vector<EffectKey>& keys, std::optional<Dict> preset = std::nullopt);
    template <class T> T get(const std::string& key) const { return layer(key).template get<T>(key); }
    double positive(const std::string& key) const { return layer(key).positive(key); }
    std::string choice(const std::string& key, std::initializer_list<const char*> choices) const {
        return layer(key).choice(key, choices);
    }
    [[noreturn]] void fail(const std::string& key, const std::string& message) const { own_.fail(key, message); }
    const Dict& own() const { return own_; }

private:
    const Dict& layer(const std::string& key) const;
    Dict own_;
    std::optional<Dict> preset_;
    Dict defaults_;
};

// Members with default initialisers, so that a registration names only what it sets.
struct EffectType {
    std::string name{};
    std::string description{};
    EffectHome home = EffectHome::implied;
    std::string key{};                      // the key of its dictionary in its home (default: the name)
    std::vector<EffectKey> keys{};
    std::function<bool(const CaseSetup&)> implied{};   // runs without a dictionary in this case
    std::function<std::unique_ptr<Effect<2>>(const CaseSetup&, const EffectDict&)> make2{};
    std::function<std::unique_ptr<Effect<3>>(const CaseSetup&, const EffectDict&)> make3{};
};

using EffectRegistry = Registry<EffectType>;

// The effects a case calls for, in name order; checks each one's dictionary. An effect may decline to run once it
// has read its dictionary (Effect::active).
template <int D> std::vector<std::unique_ptr<Effect<D>>> buildEffects(const CaseSetup& setup);
// The keys of system/sphSchemes and of physicalProperties `effects` that effects own.
std::vector<std::string> effectKeys(EffectHome home);
// `sluice -listEffects`: every effect, where its dictionary lives, its keys with their defaults.
std::string effectListing();

// `static const RegisterEffect<Gravity> registered{{.name = ..., ...}}` in an effect's source file adds it.
template <template <int> class E> struct RegisterEffect {
    explicit RegisterEffect(EffectType type) {
        if (type.key.empty()) type.key = type.name;
        if (!type.implied) type.implied = [](const CaseSetup&) { return false; };
        type.make2 = [](const CaseSetup& s, const EffectDict& d) -> std::unique_ptr<Effect<2>> {
            return std::make_unique<E<2>>(s, d);
        };
        type.make3 = [](const CaseSetup& s, const EffectDict& d) -> std::unique_ptr<Effect<3>> {
            return std::make_unique<E<3>>(s, d);
        };
        EffectRegistry::add(std::move(type));
    }
};

} // namespace sluice
