#pragma once
// The dictionaries of a case directory, read and checked before any work starts.
#include "case/Dict.hpp"
#include "eos/EquationOfState.hpp"
#include "kernels/Kernel.hpp"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sluice {

// constant/physicalProperties
struct PhysicalProperties {
    int dimension = 2;
    std::array<double, 3> gravity{0, 0, 0};
    // A fluid phase, the material of fluid particles. Each has its own density, viscosity and EOS; the physics
    // between phases of different density (interface terms, surface tension) belongs to the multiphase model.
    struct Fluid {
        std::string name{};
        double rho0 = 1000;
        double nu = 0;                      // kinematic viscosity; > 0 implies laminar viscosity
        EosType eos = EosType::linear;
        std::optional<double> c0{};         // absent: 10 U_max
        double pBackground = 0;             // background pressure of the EOS
        std::optional<double> Umax{};       // the expected maximum speed (needed when c0 is absent)

        double soundSpeed() const { return c0 ? *c0 : 10.0 * *Umax; }
        EquationOfState equationOfState() const { return {eos, rho0, soundSpeed(), pBackground}; }
        double referenceSpeed() const { return Umax ? *Umax : soundSpeed() / 10.0; }
    };
    std::vector<Fluid> fluids;          // in the order of the file: a fluid particle's material indexes it
    // A wall's particles stay where they are; a wall may slide along its own surface (a plate along itself, a
    // cylinder about its axis), which leaves its shape in place: its particles then carry that velocity.
    struct Wall {
        std::string name;
        bool noSlip = true;
        std::array<double, 3> velocity{0, 0, 0};
        bool logLawFriction = false;   // friction: logLaw, the shear stress of a smooth turbulent wall
        bool moving = false;           // it has a `motion` entry, which the bodyMotion effect reads
        bool floating = false;         // it has a `floating` entry, which the floatingBodies effect reads
    };
    std::vector<Wall> walls;
    std::array<bool, 3> periodic{false, false, false};
    std::optional<std::array<double, 3>> domainMin, domainMax;

    std::vector<EquationOfState> equationsOfState() const;   // one per fluid
    double maxViscosity() const;        // over the fluids
    double referenceSpeed() const;      // the largest of the fluids'
    double maxSoundSpeed() const;
    int fluidIndex(const std::string& name) const;  // -1 when there is no such fluid
    std::string fluidNames() const;                 // "water, oil"
    int wallIndex(const std::string& name) const;   // -1 when there is no such wall
    static PhysicalProperties read(const std::filesystem::path& caseDir);
    static PhysicalProperties parse(const Dict& d);   // the same checks on a dictionary already read
};

// system/sphSchemes
enum class SchemeType { riemann, weighted };
// The laminar viscous pair term: Morris et al. (1997), the pair force along v_ij; or central (Monaghan 1997,
// Cleary 1998), (d + 2) (v_ij . e_ij) e_ij in place of v_ij, the pair force along e_ij, which conserves angular
// momentum and gives mu (lap v + 2 grad div v).
enum class ViscousTerm { morris, central };
enum class GeometryMode { frozen, updated };
// The wall's part of the continuity: kinematic, the wall particles move with their body, so the term is the rate
// of change of their part of the summation density, the sum that freeSurfaceReinitialisation and
// densitySummation reset the density to each advection step; mirrored (Zhang 2017), the wall answers with the
// velocity reflected at its surface, so a particle approaching a wall compresses at twice its approach speed,
// and the reinitialisation, which keeps the larger of the two densities, raises the density next to walls.
enum class WallContinuity { mirrored, kinematic };

struct SphSchemes {
    std::string preset;                 // fast, balanced, accurate: the defaults of the keys below; empty: none
    SchemeType scheme = SchemeType::riemann;
    bool limiter = true;                // riemann: low-dissipation limiter (false: plain acoustic solver)
    double eta = 3.0;
    double alpha = 0.02;                // weighted: artificial viscosity
    KernelType kernel = KernelType::wendlandC2;
    double hOverDx = 1.3;
    bool latticeCorrection = true;      // scale the kernel gradient to be exact on the initial lattice
    // The preset's entries for effects at home in sphSchemes, as YAML ("densityFilter" -> "{ type: instant }"):
    // each effect reads the case's entry over these (effects/Effect.hpp, EffectDict).
    std::vector<std::pair<std::string, std::string>> presetEffects;
    bool divergenceCorrection = false;  // continuity with the corrected kernel gradient B_i grad W
    double advectionCFL = 0.25, acousticCFL = 0.6;
    bool dualCriteria = true;           // false: one acoustic step per advection step
    GeometryMode geometry = GeometryMode::frozen;
    WallContinuity wallContinuity = WallContinuity::kinematic;
    int sortEvery = 50;                 // advection steps between reorderings by cell
    ViscousTerm viscousTerm = ViscousTerm::morris;

    static SphSchemes read(const std::filesystem::path& caseDir);
    static SphSchemes parse(const Dict& d);   // the same checks on a dictionary already read
    static SphSchemes fromPreset(const std::string& name);
};

// system/controlDict
enum class StartFrom { startTime, latestTime };
enum class StopAt { endTime, writeNow, noWriteNow };
enum class WriteControl { adjustableRunTime, timeStep, clockTime };

struct ControlDict {
    StartFrom startFrom = StartFrom::latestTime;
    double startTime = 0;
    StopAt stopAt = StopAt::endTime;
    double endTime = 0;
    std::optional<double> deltaT;       // absent ("auto"): the dual-criteria step
    WriteControl writeControl = WriteControl::adjustableRunTime;
    double writeInterval = 0;
    int purgeWrite = 0;
    int writePrecision = 6;
    bool runTimeModifiable = true;
    double logInterval = 5.0;           // wall-clock seconds between progress lines
    // The run stops when max |rho/rho0 - 1| exceeds this. An impact at speed U compresses by U / c0 (water hammer),
    // 0.1 at c0 = 10 Umax, on single particles at a corner: three times that is a blow-up, not an impact.
    double maxDensityError = 0.3;
    std::vector<std::pair<std::string, Dict>> functions;   // function objects run during the solve, by name

    static ControlDict read(const std::filesystem::path& caseDir);
    static ControlDict parse(const Dict& d);   // the same checks on a dictionary already read
};

// How a decomposed run shares the work out: `time`, each process a share of the pairs in proportion to the speed
// its pair passes are measured at, so that a slower or busier core gets less and the processes reach each exchange
// together; `pairs`, equal shares of the pairs.
enum class Balance { time, pairs };

// system/decomposeParDict, which a run with -parallel reads where the case has one (OpenFOAM's file; its
// defaults otherwise). `method` is rcb, recursive coordinate bisection, the one offered.
struct DecomposeParDict {
    std::optional<int> numberOfSubdomains;   // where given, the number of processes the run must have
    Balance balance = Balance::time;
    double imbalanceTolerance = 0.05;        // repartition when a process's time (or load) is this much above its share

    static DecomposeParDict read(const std::filesystem::path& caseDir, int processes);
    static DecomposeParDict parse(const Dict& d, int processes);
};

} // namespace sluice
