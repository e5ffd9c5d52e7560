#include "case/CaseFiles.hpp"

#include "effects/Effect.hpp"
#include "functions/FunctionObject.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

namespace sluice {

namespace fs = std::filesystem;

std::vector<EquationOfState> PhysicalProperties::equationsOfState() const {
    std::vector<EquationOfState> out;
    for (const auto& f : fluids) out.push_back(f.equationOfState());
    return out;
}

double PhysicalProperties::maxViscosity() const {
    double nu = 0;
    for (const auto& f : fluids) nu = std::max(nu, f.nu);
    return nu;
}

double PhysicalProperties::referenceSpeed() const {
    double u = 0;
    for (const auto& f : fluids) u = std::max(u, f.referenceSpeed());
    return u;
}

double PhysicalProperties::maxSoundSpeed() const {
    double c = 0;
    for (const auto& f : fluids) c = std::max(c, f.soundSpeed());
    return c;
}

int PhysicalProperties::fluidIndex(const std::string& name) const {
    for (std::size_t k = 0; k < fluids.size(); ++k)
        if (fluids[k].name == name) return static_cast<int>(k);
    return -1;
}

std::string PhysicalProperties::fluidNames() const {
    std::vector<std::string> names;
    for (const auto& f : fluids) names.push_back(f.name);
    return fmt::format("{}", fmt::join(names, ", "));
}

int PhysicalProperties::wallIndex(const std::string& name) const {
    for (std::size_t k = 0; k < walls.size(); ++k)
        if (walls[k].name == name) return static_cast<int>(k);
    return -1;
}

PhysicalProperties PhysicalProperties::read(const fs::path& caseDir) {
    return parse(Dict::read(caseDir / "constant/physicalProperties", "constant/physicalProperties"));
}

namespace {

PhysicalProperties::Fluid parseFluid(const Dict& fluid, const std::string& name) {
    fluid.allowOnly({"rho0", "nu", "eos", "Umax"});
    PhysicalProperties::Fluid f;
    f.name = name;
    f.rho0 = fluid.positive("rho0");
    f.nu = fluid.getOr<double>("nu", 0.0);
    if (f.nu < 0) fluid.fail("nu", fmt::format("must not be negative, got {}", f.nu));
    if (fluid.has("Umax")) f.Umax = fluid.positive("Umax");
    const Dict eos = fluid.sub("eos");
    eos.allowOnly({"type", "c0", "pBackground"});
    f.pBackground = eos.getOr<double>("pBackground", 0.0);
    if (f.pBackground < 0) eos.fail("pBackground", fmt::format("must not be negative, got {}", f.pBackground));
    f.eos = eos.choice("type", {"linear", "tait"}) == "linear" ? EosType::linear : EosType::tait;
    if (eos.has("c0")) f.c0 = eos.positive("c0");
    if (!f.c0 && !f.Umax) eos.failHere("give 'c0', or 'Umax' in the fluid so that c0 = 10 Umax");
    return f;
}

PhysicalProperties::Wall parseWall(const Dict& w, const std::string& name, const PhysicalProperties& pp) {
    w.allowOnly({"noSlip", "velocity", "friction", "motion", "floating"});
    PhysicalProperties::Wall wall{name, w.getOr<bool>("noSlip", true)};
    wall.moving = w.has("motion");
    wall.floating = w.has("floating");
    if (wall.moving && wall.floating)
        w.fail("floating", "a body either follows its 'motion' or floats: give one of them");
    if ((wall.moving || wall.floating) && w.has("velocity"))
        w.fail("velocity", fmt::format("a {} wall's velocity comes from its {}: drop 'velocity'",
                                       wall.moving ? "moving" : "floating", wall.moving ? "motion" : "dynamics"));
    if (w.has("velocity")) {
        const auto v = w.numbers("velocity", static_cast<std::size_t>(pp.dimension));
        std::copy(v.begin(), v.end(), wall.velocity.begin());
    }
    wall.logLawFriction = w.choiceOr("friction", {"none", "logLaw"}, "none") == "logLaw";
    if (wall.logLawFriction && wall.floating)
        w.fail("friction", "a floating body takes the pressure and the laminar viscous force of the fluid; the "
                           "logLaw wall function does not act on it yet");
    if (wall.logLawFriction) {   // the wall function gives the wall's whole shear stress: the wall slips
        if (w.has("noSlip") && wall.noSlip)
            w.fail("noSlip", "a wall with 'friction: logLaw' slips: the log law gives its shear stress");
        for (const auto& f : pp.fluids)
            if (f.nu <= 0) w.fail("friction", fmt::format("logLaw needs the fluids' viscosity 'nu' > 0 ('{}')", f.name));
        wall.noSlip = false;
    }
    return wall;
}

// The domain (its box) and the periodic axes, which need it.
void parseDomain(const Dict& d, PhysicalProperties& pp) {
    const auto n = static_cast<std::size_t>(pp.dimension);
    if (d.has("domain")) {
        const Dict dom = d.sub("domain");
        dom.allowOnly({"min", "max"});
        const auto lo = dom.numbers("min", n), hi = dom.numbers("max", n);
        std::array<double, 3> a{}, b{};
        for (std::size_t k = 0; k < n; ++k) {
            a[k] = lo[k];
            b[k] = hi[k];
            if (!(hi[k] > lo[k])) dom.fail("max", fmt::format("must exceed min on every axis (axis {})", "xyz"[k]));
        }
        pp.domainMin = a;
        pp.domainMax = b;
    }
    if (d.has("periodic")) {
        for (const auto& axis : d.names("periodic")) {
            const auto k = axis == "x" ? 0u : axis == "y" ? 1u : axis == "z" ? 2u : 3u;
            if (k >= n) d.fail("periodic", fmt::format("unknown axis '{}'; valid axes: {}", axis,
                                                       n == 2 ? "x, y" : "x, y, z"));
            pp.periodic[k] = true;
        }
        if (!pp.domainMin) d.fail("periodic", "periodic axes need 'domain: { min: [...], max: [...] }'");
    }
}

} // namespace

PhysicalProperties PhysicalProperties::parse(const Dict& d) {
    d.allowOnly({"dimension", "gravity", "fluids", "walls", "periodic", "domain", "effects"});
    PhysicalProperties pp;
    pp.dimension = d.get<int>("dimension");
    if (pp.dimension != 2 && pp.dimension != 3) d.fail("dimension", fmt::format("must be 2 or 3, got {}", pp.dimension));
    if (d.has("gravity")) {
        const auto g = d.numbers("gravity", static_cast<std::size_t>(pp.dimension));
        std::copy(g.begin(), g.end(), pp.gravity.begin());
    }
    const Dict fluids = d.sub("fluids");
    if (fluids.keys().empty()) fluids.failHere("give at least one fluid, as 'water: { rho0: 1000, eos: { ... } }'");
    for (const auto& name : fluids.keys()) pp.fluids.push_back(parseFluid(fluids.sub(name), name));
    const Dict walls = d.subOrEmpty("walls");
    for (const auto& name : walls.keys()) pp.walls.push_back(parseWall(walls.sub(name), name, pp));
    parseDomain(d, pp);

    // The entries of `effects` are read by their effects (CaseSetup::parse); here only their names are checked.
    const Dict effects = d.subOrEmpty("effects");
    const auto valid = effectKeys(EffectHome::physicalProperties);
    for (const auto& name : effects.keys())
        if (std::find(valid.begin(), valid.end(), name) == valid.end())
            effects.fail(name, fmt::format("unknown effect '{}'; effects with a dictionary here: {} (sluice "
                                           "-listEffects lists every effect)", name,
                                           valid.empty() ? "none" : fmt::format("{}", fmt::join(valid, ", "))));
    return pp;
}

SphSchemes SphSchemes::read(const fs::path& caseDir) {
    return parse(Dict::read(caseDir / "system/sphSchemes", "system/sphSchemes"));
}

// The presets, chosen from the Pareto fronts of the accuracy-cost study (docs/accuracy-cost, where each is also
// measured): Riemann with the low-dissipation limiter and the INSTANT filter every 20 steps in all three. The
// plain solver and INCREMENTAL (its 1 % density bias) reach the fronts only as cheap coarse points, and WEIGHTED,
// though on several fronts, goes non-finite in the still tank at H/dx = 120. The cubic spline lowers the
// Taylor-Green and Poiseuille errors for a few percent more time; single-criterion stepping halves the
// Taylor-Green and still-tank errors for twice the time. A key the case names overrides its preset.
SphSchemes SphSchemes::fromPreset(const std::string& name) {
    SphSchemes s;
    s.preset = name;
    s.presetEffects = {{"densityFilter", "{ type: instant, every: 20 }"}};
    if (name == "balanced" || name == "accurate") s.kernel = KernelType::cubicSpline;
    if (name == "accurate") s.dualCriteria = false;
    return s;
}

SphSchemes SphSchemes::parse(const Dict& d) {
    std::vector<std::string> valid{"preset", "interaction", "kernel", "divergenceCorrection", "timeStepping",
                                   "pairGeometry", "wallContinuity", "sortEvery", "viscousTerm"};
    for (const auto& key : effectKeys(EffectHome::sphSchemes)) valid.push_back(key);   // read by the effects
    d.allowOnly(valid);
    SphSchemes s = d.has("preset") ? fromPreset(d.choice("preset", {"fast", "balanced", "accurate"})) : SphSchemes{};
    const Dict in = d.has("preset") ? d.subOrEmpty("interaction") : d.sub("interaction");
    const auto schemeName = in.choiceOr("scheme", {"riemann", "weighted"}, s.scheme == SchemeType::riemann ? "riemann" : "weighted");
    s.scheme = schemeName == "riemann" ? SchemeType::riemann : SchemeType::weighted;
    if (s.scheme == SchemeType::riemann) {
        in.allowOnly({"scheme", "limiter", "eta"});
        s.limiter = in.choiceOr("limiter", {"lowDissipation", "none"}, s.limiter ? "lowDissipation" : "none") == "lowDissipation";
        s.eta = in.positiveOr("eta", s.eta);
    } else {
        in.allowOnly({"scheme", "alpha"});
        s.alpha = in.getOr<double>("alpha", s.alpha);
        if (s.alpha < 0) in.fail("alpha", fmt::format("must not be negative, got {}", s.alpha));
    }
    const Dict k = d.subOrEmpty("kernel");
    k.allowOnly({"type", "hOverDx", "latticeCorrection"});
    s.kernel = k.choiceOr("type", {"wendlandC2", "cubicSpline"}, Kernel::name(s.kernel)) == "wendlandC2"
                   ? KernelType::wendlandC2 : KernelType::cubicSpline;
    s.hOverDx = k.positiveOr("hOverDx", s.hOverDx);
    s.latticeCorrection = k.getOr<bool>("latticeCorrection", s.latticeCorrection);

    s.divergenceCorrection = d.getOr<bool>("divergenceCorrection", false);

    const Dict t = d.subOrEmpty("timeStepping");
    t.allowOnly({"scheme", "advectionCFL", "acousticCFL"});
    s.dualCriteria = t.choiceOr("scheme", {"dualCriteria", "singleCriterion"}, s.dualCriteria ? "dualCriteria" : "singleCriterion") == "dualCriteria";
    s.advectionCFL = t.positiveOr("advectionCFL", s.advectionCFL);
    s.acousticCFL = t.positiveOr("acousticCFL", s.acousticCFL);
    if (s.acousticCFL > 1.0) t.fail("acousticCFL", fmt::format("{} is above the stability limit 1", s.acousticCFL));
    s.geometry = d.choiceOr("pairGeometry", {"frozen", "updated"}, "frozen") == "frozen" ? GeometryMode::frozen
                                                                                           : GeometryMode::updated;
    s.wallContinuity = d.choiceOr("wallContinuity", {"kinematic", "mirrored"}, "kinematic") == "kinematic"
                           ? WallContinuity::kinematic : WallContinuity::mirrored;
    s.viscousTerm = d.choiceOr("viscousTerm", {"morris", "central"}, "morris") == "morris" ? ViscousTerm::morris
                                                                                         : ViscousTerm::central;
    s.sortEvery = d.getOr<int>("sortEvery", 50);
    if (s.sortEvery < 1) d.fail("sortEvery", fmt::format("must be a positive number of steps, got {}", s.sortEvery));
    return s;
}

DecomposeParDict DecomposeParDict::read(const fs::path& caseDir, int processes) {
    const fs::path file = caseDir / "system/decomposeParDict";
    if (!fs::exists(file)) return {};
    return parse(Dict::read(file, "system/decomposeParDict"), processes);
}

DecomposeParDict DecomposeParDict::parse(const Dict& d, int processes) {
    d.allowOnly({"numberOfSubdomains", "method", "balance", "imbalanceTolerance"});
    DecomposeParDict c;
    (void)d.choiceOr("method", {"rcb"}, "rcb");
    c.balance = d.choiceOr("balance", {"time", "pairs"}, "time") == "time" ? Balance::time : Balance::pairs;
    if (d.has("numberOfSubdomains")) {
        c.numberOfSubdomains = d.get<int>("numberOfSubdomains");
        if (*c.numberOfSubdomains != processes)
            d.fail("numberOfSubdomains", fmt::format("the case is decomposed into {}, but the run has {} process(es) "
                                                     "(mpirun -np {})", *c.numberOfSubdomains, processes, processes));
    }
    c.imbalanceTolerance = d.positiveOr("imbalanceTolerance", c.imbalanceTolerance);
    return c;
}

ControlDict ControlDict::read(const fs::path& caseDir) {
    return parse(Dict::read(caseDir / "system/controlDict", "system/controlDict"));
}

ControlDict ControlDict::parse(const Dict& d) {
    d.allowOnly({"application", "startFrom", "startTime", "stopAt", "endTime", "deltaT", "writeControl",
                 "writeInterval", "purgeWrite", "writeFormat", "writePrecision", "runTimeModifiable", "logInterval",
                 "maxDensityError", "functions"});
    ControlDict c;
    c.startFrom = d.choiceOr("startFrom", {"startTime", "latestTime"}, "latestTime") == "startTime"
                      ? StartFrom::startTime : StartFrom::latestTime;
    c.startTime = d.getOr<double>("startTime", 0.0);
    const auto stop = d.choiceOr("stopAt", {"endTime", "writeNow", "noWriteNow"}, "endTime");
    c.stopAt = stop == "endTime" ? StopAt::endTime : stop == "writeNow" ? StopAt::writeNow : StopAt::noWriteNow;
    c.endTime = d.get<double>("endTime");
    if (!(c.endTime > c.startTime))
        d.fail("endTime", fmt::format("endTime {} must be after startTime {}", c.endTime, c.startTime));
    if (d.has("deltaT")) {
        // 'auto' or a positive number; a list is "expected a number", not "expected a string".
        bool automatic = false;
        try { automatic = d.get<std::string>("deltaT") == "auto"; } catch (const CaseError&) {}
        if (!automatic) c.deltaT = d.positive("deltaT");
    }
    const auto wc = d.choiceOr("writeControl", {"adjustableRunTime", "runTime", "timeStep", "clockTime"},
                               "adjustableRunTime");
    c.writeControl = wc == "timeStep" ? WriteControl::timeStep : wc == "clockTime" ? WriteControl::clockTime
                                                                                   : WriteControl::adjustableRunTime;
    c.writeInterval = d.positive("writeInterval");
    if (c.writeControl == WriteControl::timeStep && c.writeInterval != std::floor(c.writeInterval))
        d.fail("writeInterval", fmt::format("writeControl timeStep needs a whole number of steps, got {}", c.writeInterval));
    c.purgeWrite = d.getOr<int>("purgeWrite", 0);
    if (c.purgeWrite < 0) d.fail("purgeWrite", fmt::format("must not be negative, got {}", c.purgeWrite));
    if (d.has("writeFormat")) d.choice("writeFormat", {"binary"});
    c.writePrecision = d.getOr<int>("writePrecision", 6);
    if (c.writePrecision < 1 || c.writePrecision > 17)
        d.fail("writePrecision", fmt::format("must be between 1 and 17, got {}", c.writePrecision));
    c.runTimeModifiable = d.getOr<bool>("runTimeModifiable", true);
    c.logInterval = d.positiveOr("logInterval", 5.0);
    c.maxDensityError = d.positiveOr("maxDensityError", 0.3);
    const Dict functions = d.subOrEmpty("functions");
    for (const auto& name : functions.keys()) {
        const Dict entry = functions.sub(name);
        const auto type = entry.get<std::string>("type");
        if (!FunctionRegistry::find(type))
            entry.fail("type", fmt::format("unknown type '{}'; valid types: {}", type,
                                           fmt::join(FunctionRegistry::names(), ", ")));
        c.functions.emplace_back(name, entry);
    }
    return c;
}

} // namespace sluice
