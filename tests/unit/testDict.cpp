// Every case-file error, word for word: each is one line naming the file, the line and the key path, and says
// what was expected (the valid keys, types or range). Dictionary-level errors go through Dict::parse; the case
// readers read real files from a temporary case directory.
#include "case/CaseFiles.hpp"
#include "effects/Effect.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <functional>

using namespace sluice;
namespace fs = std::filesystem;

namespace {

// The message of the CaseError that `f` throws; every message must be a single line.
std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const CaseError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
        return what;
    } catch (const std::exception& e) {
        return std::string("not a CaseError: ") + e.what();
    }
    return "no error";
}

Dict parsed(const std::string& text) { return Dict::parse(text, "system/sphSchemes"); }

// A valid fluid block, to which each physicalProperties test adds one mistake.
const std::string water = "fluids:\n"
                          "  water:\n"
                          "    rho0: 1000\n"
                          "    eos: { type: linear, c0: 20 }\n";

// A fresh case directory under the system's temporary directory, removed afterwards.
class CaseDirectory : public ::testing::Test {
protected:
    void SetUp() override {
        static std::atomic<int> counter{0};
        dir_ = fs::temp_directory_path() /
               ("sluiceTestDict-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "system");
        fs::create_directories(dir_ / "constant");
    }
    void TearDown() override { fs::remove_all(dir_); }

    void write(const std::string& file, const std::string& text) const {
        std::ofstream out(dir_ / file);
        out << text;
        ASSERT_TRUE(out.good()) << "cannot write " << (dir_ / file);
    }
    // The effects at home in sphSchemes read their entries with the case: the schemes are checked with it.
    std::string schemesError(const std::string& text) const {
        write("system/sphSchemes", text);
        write("constant/physicalProperties", "dimension: 2\n" + water);
        return errorOf([&] { CaseSetup::read(dir_); });
    }
    // The first line of the effects' log in a 2-D case, or "none".
    std::string effectLine(const std::string& name) const {
        for (const auto& e : buildEffects<2>(CaseSetup::read(dir_)))
            if (e->name() == name) return e->parameters();
        return "none";
    }
    std::string controlError(const std::string& text) const {
        write("system/controlDict", text);
        return errorOf([&] { ControlDict::read(dir_); });
    }
    std::string physicsError(const std::string& text) const {
        write("constant/physicalProperties", text);
        return errorOf([&] { PhysicalProperties::read(dir_); });
    }

    fs::path dir_;
};

} // namespace

// ---- Dictionary level ----
// The texts after "malformed YAML:" are yaml-cpp's own (Debian 12's 0.7); only the file and line are ours.

TEST(DictErrors, MalformedYamlNamesTheLine) {
    EXPECT_EQ(errorOf([] { parsed("a: 1\nb: : 2\n"); }), "system/sphSchemes:2: malformed YAML: illegal map value");
    EXPECT_EQ(errorOf([] { parsed("a: 1\n  b: 2\n"); }), "system/sphSchemes:2: malformed YAML: illegal map value");
    EXPECT_EQ(errorOf([] { parsed("# comment\na: 1\n\tb: 2\n"); }),
              "system/sphSchemes:3: malformed YAML: illegal tab when looking for indentation");
}

TEST(DictErrors, TopLevelListOrScalarIsNotADictionary) {
    EXPECT_EQ(errorOf([] { parsed("# a list\n- 1\n- 2\n"); }),
              "system/sphSchemes:2: expected a dictionary of 'key: value' lines");
    EXPECT_EQ(errorOf([] { parsed("just words\n"); }),
              "system/sphSchemes:1: expected a dictionary of 'key: value' lines");
}

TEST(DictErrors, EmptyFileIsAnEmptyDictionary) {
    EXPECT_EQ(errorOf([] { parsed("").get<double>("endTime"); }), "system/sphSchemes:1: missing key 'endTime'");
    EXPECT_EQ(errorOf([] { parsed("# only a comment\n").get<double>("endTime"); }),
              "system/sphSchemes:1: missing key 'endTime'");
    EXPECT_TRUE(parsed("").keys().empty());
}

TEST(DictErrors, MissingKeyNamesTheDictionaryItBelongsIn) {
    EXPECT_EQ(errorOf([] { parsed("# header\nb: 1\n").get<double>("a"); }), "system/sphSchemes:2: missing key 'a'");
    // Inside a sub-dictionary: the line of that dictionary, and its path.
    EXPECT_EQ(errorOf([] { parsed("b: 1\nkernel:\n  type: wendlandC2\n").sub("kernel").get<double>("hOverDx"); }),
              "system/sphSchemes:3: missing key 'hOverDx' in 'kernel'");
    EXPECT_EQ(errorOf([] { parsed("b: 1\nt: { a: { x: 1 } }\n").sub("t").sub("a").get<double>("y"); }),
              "system/sphSchemes:2: missing key 'y' in 't.a'");
}

TEST(DictErrors, KeyWithoutAValueIsNotAMissingKey) {
    EXPECT_EQ(errorOf([] { parsed("a: 1\nendTime:\n").get<double>("endTime"); }),
              "system/sphSchemes:2: key 'endTime': no value given");
    EXPECT_EQ(errorOf([] { parsed("a: 1\nkernel:\n").sub("kernel"); }),
              "system/sphSchemes:2: key 'kernel': no value given");
    // ... but an optional key without a value takes its default.
    EXPECT_EQ(parsed("a: 1\nendTime:\n").getOr<double>("endTime", 4.0), 4.0);
}

TEST(DictErrors, UnknownKeyListsTheValidKeys) {
    EXPECT_EQ(errorOf([] { parsed("a: 1\nb: 2\ncee: 3\n").allowOnly({"a", "b", "c"}); }),
              "system/sphSchemes:3: key 'cee': unknown key; valid keys: a, b, c");
    EXPECT_EQ(errorOf([] { parsed("k:\n  a: 1\n  typo: 2\n").sub("k").allowOnly({"a"}); }),
              "system/sphSchemes:3: key 'k.typo': unknown key; valid keys: a");
}

TEST(DictErrors, UnknownTypeListsTheValidTypes) {
    EXPECT_EQ(errorOf([] { parsed("a: 1\nkernel: { type: wendland }\n").sub("kernel").choice("type", {"wendlandC2", "cubicSpline"}); }),
              "system/sphSchemes:2: key 'kernel.type': unknown type 'wendland'; valid types: wendlandC2, cubicSpline");
}

TEST(DictErrors, WrongKindOfValue) {
    EXPECT_EQ(errorOf([] { parsed("a: abc\n").get<double>("a"); }),
              "system/sphSchemes:1: key 'a': expected a number, got 'abc'");
    EXPECT_EQ(errorOf([] { parsed("a: [1, 2]\n").get<double>("a"); }),
              "system/sphSchemes:1: key 'a': expected a number, got 'a list or dictionary'");
    EXPECT_EQ(errorOf([] { parsed("a: 1.5\n").get<int>("a"); }),
              "system/sphSchemes:1: key 'a': expected an integer, got '1.5'");
    EXPECT_EQ(errorOf([] { parsed("a: maybe\n").get<bool>("a"); }),
              "system/sphSchemes:1: key 'a': expected true or false, got 'maybe'");
    EXPECT_EQ(errorOf([] { parsed("a: { x: 1 }\n").get<std::string>("a"); }),
              "system/sphSchemes:1: key 'a': expected a string, got 'a list or dictionary'");
    EXPECT_EQ(errorOf([] { parsed("a: 3\n").sub("a"); }),
              "system/sphSchemes:1: key 'a': expected a dictionary ('{ key: value, ... }')");
    EXPECT_EQ(errorOf([] { parsed("a: [x, [y]]\n").names("a"); }),
              "system/sphSchemes:1: key 'a': expected a list of names, as [a, b]");
}

TEST(DictErrors, PositiveRefusesZeroNegativeAndNaN) {
    EXPECT_EQ(errorOf([] { parsed("dx: -0.01\n").positive("dx"); }),
              "system/sphSchemes:1: key 'dx': must be positive, got -0.01");
    EXPECT_EQ(errorOf([] { parsed("dx: 0\n").positive("dx"); }), "system/sphSchemes:1: key 'dx': must be positive, got 0");
    EXPECT_EQ(errorOf([] { parsed("dx: .nan\n").positive("dx"); }),
              "system/sphSchemes:1: key 'dx': expected a finite number, got '.nan'");
    EXPECT_EQ(errorOf([] { parsed("endTime: .inf\n").get<double>("endTime"); }),
              "system/sphSchemes:1: key 'endTime': expected a finite number, got '.inf'");
    EXPECT_EQ(parsed("dx: 1e-3\n").positive("dx"), 1e-3);
}

TEST(DictErrors, NumbersNeedTheRightCount) {
    EXPECT_EQ(errorOf([] { parsed("a: 1\nmin: [0, 1]\n").numbers("min", 3); }),
              "system/sphSchemes:2: key 'min': expected 3 numbers, got 2");
    EXPECT_EQ(errorOf([] { parsed("min: [0, 1, 2]\n").numbers("min", 2); }),
              "system/sphSchemes:1: key 'min': expected 2 numbers, got 3");
    EXPECT_EQ(errorOf([] { parsed("min: [0, x, 2]\n").numbers("min", 3); }),
              "system/sphSchemes:1: key 'min': expected a list of 3 numbers, as [0, 1, 2]");
    EXPECT_EQ(errorOf([] { parsed("min: 0\n").numbers("min", 2); }),
              "system/sphSchemes:1: key 'min': expected a list of 2 numbers, as [0, 1]");
}

TEST(DictErrors, ListsOfDictionaries) {
    EXPECT_EQ(errorOf([] { parsed("regions: 3\n").list("regions"); }),
              "system/sphSchemes:1: key 'regions': expected a list of dictionaries ('- { key: value }' lines)");
    EXPECT_EQ(errorOf([] { parsed("regions:\n  - { type: box }\n  - 3\n").list("regions"); }),
              "system/sphSchemes:3: key 'regions[1]': expected a dictionary");
    EXPECT_EQ(errorOf([] { parsed("regions:\n  - { type: box }\n  - { type: tank }\n").list("regions")[1].get<double>("dx"); }),
              "system/sphSchemes:3: missing key 'dx' in 'regions[1]'");
}

// ---- Case files ----

TEST_F(CaseDirectory, MissingFilesCannotBeRead) {
    EXPECT_EQ(errorOf([&] { SphSchemes::read(dir_); }), "system/sphSchemes: cannot read the file");
    EXPECT_EQ(errorOf([&] { ControlDict::read(dir_); }), "system/controlDict: cannot read the file");
    EXPECT_EQ(errorOf([&] { PhysicalProperties::read(dir_); }), "constant/physicalProperties: cannot read the file");
}

TEST_F(CaseDirectory, ValidFilesRead) {
    // The harness itself: minimal files read, with the documented defaults.
    write("system/sphSchemes", "interaction: { scheme: riemann }\n");
    const SphSchemes s = SphSchemes::read(dir_);
    EXPECT_EQ(s.kernel, KernelType::wendlandC2);
    EXPECT_EQ(s.hOverDx, 1.3);
    EXPECT_EQ(s.acousticCFL, 0.6);
    write("system/controlDict", "endTime: 1\nwriteInterval: 0.1\ndeltaT: auto\n");
    const ControlDict c = ControlDict::read(dir_);
    EXPECT_EQ(c.endTime, 1.0);
    EXPECT_FALSE(c.deltaT.has_value());
    write("constant/physicalProperties", "dimension: 2\n" + water);
    const PhysicalProperties p = PhysicalProperties::read(dir_);
    ASSERT_EQ(p.fluids.size(), 1u);
    EXPECT_EQ(p.fluids[0].name, "water");
    EXPECT_EQ(p.fluids[0].soundSpeed(), 20.0);
}

TEST_F(CaseDirectory, SeveralFluidsEachWithItsProperties) {
    write("constant/physicalProperties", "dimension: 2\n" + water +
                                         "  oil: { rho0: 900, nu: 1e-4, eos: { type: tait, c0: 30 } }\n");
    const PhysicalProperties p = PhysicalProperties::read(dir_);
    ASSERT_EQ(p.fluids.size(), 2u);
    EXPECT_EQ(p.fluidIndex("oil"), 1);
    EXPECT_EQ(p.fluids[1].rho0, 900.0);
    EXPECT_EQ(p.fluids[1].nu, 1e-4);
    EXPECT_EQ(p.fluids[1].eos, EosType::tait);
    EXPECT_EQ(p.maxSoundSpeed(), 30.0);
    EXPECT_EQ(p.maxViscosity(), 1e-4);
}

// The body-force table reads its own dictionary and its CSV file, before any work; every error names the line.
TEST_F(CaseDirectory, BodyForceTableErrors) {
    write("system/sphSchemes", "interaction: { scheme: riemann }\n");
    const auto tableError = [&](const std::string& effects, const std::string& table) {
        write("constant/physicalProperties", "dimension: 2\n" + water + effects);
        write("constant/acceleration.csv", table);
        return errorOf([&] { CaseSetup::read(dir_); });
    };
    const std::string entry = "effects:\n  bodyForceTable: { file: constant/acceleration.csv }\n";
    EXPECT_EQ(tableError(entry, "t, ax, ay\n0, 0, 0\n1, 0.5, 0\n"), "no error");
    EXPECT_EQ(tableError(entry, "t, ax, ay\n0, 0, 0\n1, 0.5\n"),
              "constant/acceleration.csv:3: expected 3 numbers (t, ax, ay), got 2");
    EXPECT_EQ(tableError(entry, "t, ax, ay\n0, 0, 0\n0, 0.5, 0\n"),
              "constant/acceleration.csv:3: the times must increase: t = 0 after t = 0");
    EXPECT_EQ(tableError(entry, "0, 0, 0\n1, fast, 0\n"),
              "constant/acceleration.csv:2: expected 3 numbers (t, ax, ay), got '1, fast, 0'");
    EXPECT_EQ(tableError(entry, "# no rows\n"), "constant/acceleration.csv: the table has no rows (t, ax, ay)");
    EXPECT_EQ(tableError("effects:\n  bodyForceTable: { file: constant/missing.csv }\n", ""),
              "constant/physicalProperties:7: key 'effects.bodyForceTable.file': cannot read the table "
              "'constant/missing.csv'");
    EXPECT_EQ(tableError("effects:\n  bodyForceTable: {}\n", ""),
              "constant/physicalProperties:7: missing key 'file' in 'effects.bodyForceTable'");
    EXPECT_EQ(tableError("effects:\n  bodyForceTable: { file: constant/acceleration.csv, scale: 2 }\n", "0, 0, 0\n"),
              "constant/physicalProperties:7: key 'effects.bodyForceTable.scale': unknown key; valid keys: file");
    EXPECT_EQ(tableError("effects:\n  bodyForce: { file: constant/acceleration.csv }\n", ""),
              "constant/physicalProperties:7: key 'effects.bodyForce': unknown effect 'bodyForce'; effects with a "
              "dictionary here: bodyForceTable, movingFrame (sluice -listEffects lists every effect)");
}

TEST_F(CaseDirectory, FrictionWallsSlip) {
    // A wall with the law of the wall's friction slips, whether or not the case says so; the others keep no-slip.
    write("constant/physicalProperties", "dimension: 2\nfluids:\n  water: { rho0: 1000, nu: 1e-6, eos: { type: linear, c0: 20 } }\n"
                                         "walls:\n  bed: { friction: logLaw }\n  side: { noSlip: false, friction: logLaw }\n"
                                         "  lid: {}\n");
    const PhysicalProperties p = PhysicalProperties::read(dir_);
    ASSERT_EQ(p.walls.size(), 3u);
    for (int k = 0; k < 2; ++k) EXPECT_TRUE(p.walls[k].logLawFriction && !p.walls[k].noSlip) << p.walls[k].name;
    EXPECT_TRUE(!p.walls[2].logLawFriction && p.walls[2].noSlip);
}

TEST_F(CaseDirectory, SphSchemesErrors) {
    EXPECT_EQ(schemesError(""), "system/sphSchemes:1: missing key 'interaction'");
    // The full list of top-level keys: update it with every key added to system/sphSchemes.
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\nkernal: { type: wendlandC2 }\n"),
              "system/sphSchemes:2: key 'kernal': unknown key; valid keys: preset, interaction, kernel, "
              "divergenceCorrection, timeStepping, pairGeometry, wallContinuity, sortEvery, viscousTerm, densityFilter, "
              "densitySummation, freeSurfaceReinitialisation, particleCollisions, transportVelocity");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\nwallContinuity: reflected\n"),
              "system/sphSchemes:2: key 'wallContinuity': unknown type 'reflected'; valid types: kinematic, mirrored");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\nviscousTerm: cleary\n"),
              "system/sphSchemes:2: key 'viscousTerm': unknown type 'cleary'; valid types: morris, central");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\nparticleCollisions: { distance: 1.2 }\n"),
              "system/sphSchemes:2: key 'particleCollisions.distance': must be below 1 dx, got 1.2");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\nparticleCollisions: { restitution: 2 }\n"),
              "system/sphSchemes:2: key 'particleCollisions.restitution': must lie in [0, 1], got 2");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\ntimeStepping: { acousticCfl: 0.5 }\n"),
              "system/sphSchemes:2: key 'timeStepping.acousticCfl': unknown key; valid keys: scheme, advectionCFL, "
              "acousticCFL");
    EXPECT_EQ(schemesError("interaction: { scheme: godunov }\n"),
              "system/sphSchemes:1: key 'interaction.scheme': unknown type 'godunov'; valid types: riemann, weighted");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann, alpha: 0.1 }\n"),
              "system/sphSchemes:1: key 'interaction.alpha': unknown key; valid keys: scheme, limiter, eta");
    EXPECT_EQ(schemesError("interaction: { scheme: weighted, alpha: -0.1 }\n"),
              "system/sphSchemes:1: key 'interaction.alpha': must not be negative, got -0.1");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann, limiter: strong }\n"),
              "system/sphSchemes:1: key 'interaction.limiter': unknown type 'strong'; valid types: lowDissipation, none");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\nkernel: { type: wendland }\n"),
              "system/sphSchemes:2: key 'kernel.type': unknown type 'wendland'; valid types: wendlandC2, cubicSpline");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\nkernel:\n  type: wendlandC2\n  hOverDx: -1\n"),
              "system/sphSchemes:4: key 'kernel.hOverDx': must be positive, got -1");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\ndensityFilter: { type: shepard }\n"),
              "system/sphSchemes:2: key 'densityFilter.type': unknown type 'shepard'; valid types: none, instant, "
              "incremental");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\ndensityFilter: { type: instant, every: 0 }\n"),
              "system/sphSchemes:2: key 'densityFilter.every': must be a positive number of steps, got 0");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\ndensityFilter: { type: instant, every: 2.5 }\n"),
              "system/sphSchemes:2: key 'densityFilter.every': expected an integer, got '2.5'");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\nfreeSurfaceReinitialisation: yes please\n"),
              "system/sphSchemes:2: key 'freeSurfaceReinitialisation': expected true or false, got 'yes please'");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\ntimeStepping: { acousticCFL: 1.5 }\n"),
              "system/sphSchemes:2: key 'timeStepping.acousticCFL': 1.5 is above the stability limit 1");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\ntimeStepping: { acousticCFL: fast }\n"),
              "system/sphSchemes:2: key 'timeStepping.acousticCFL': expected a number, got 'fast'");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\ntimeStepping: { advectionCFL: 0 }\n"),
              "system/sphSchemes:2: key 'timeStepping.advectionCFL': must be positive, got 0");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\npairGeometry: moving\n"),
              "system/sphSchemes:2: key 'pairGeometry': unknown type 'moving'; valid types: frozen, updated");
    EXPECT_EQ(schemesError("interaction: { scheme: riemann }\nsortEvery: 0\n"),
              "system/sphSchemes:2: key 'sortEvery': must be a positive number of steps, got 0");
}

// A preset gives the interaction, kernel, density filter and time stepping; a key the case names overrides it.
TEST_F(CaseDirectory, SphSchemesPresets) {
    for (const std::string name : {"fast", "balanced", "accurate"}) {
        const SphSchemes preset = SphSchemes::fromPreset(name);
        write("system/sphSchemes", "preset: " + name + "\n");
        const SphSchemes s = SphSchemes::read(dir_);
        EXPECT_EQ(s.preset, name);
        EXPECT_EQ(s.scheme, preset.scheme);
        EXPECT_EQ(s.limiter, preset.limiter);
        EXPECT_EQ(s.alpha, preset.alpha);
        EXPECT_EQ(s.kernel, preset.kernel);
        EXPECT_EQ(s.presetEffects, preset.presetEffects);
        EXPECT_EQ(s.dualCriteria, preset.dualCriteria);
        write("constant/physicalProperties", "dimension: 2\n" + water);
        EXPECT_EQ(effectLine("densityFilter"), "instant (Shepard) every 20 steps");
        write("system/sphSchemes", "preset: " + name + "\nkernel: { hOverDx: 1.5 }\ntimeStepping: { scheme: singleCriterion }\n");
        const SphSchemes overridden = SphSchemes::read(dir_);
        EXPECT_EQ(overridden.hOverDx, 1.5);
        EXPECT_EQ(overridden.kernel, preset.kernel);
        EXPECT_FALSE(overridden.dualCriteria);
        EXPECT_EQ(effectLine("densityFilter"), "instant (Shepard) every 20 steps");
        // An effect's entry overrides the preset's key by key.
        write("system/sphSchemes", "preset: " + name + "\ndensityFilter: { every: 5 }\n");
        EXPECT_EQ(effectLine("densityFilter"), "instant (Shepard) every 5 steps");
        write("system/sphSchemes", "preset: " + name + "\ndensityFilter: { type: none }\n");
        EXPECT_EQ(effectLine("densityFilter"), "none");
    }
    const SphSchemes fast = SphSchemes::fromPreset("fast"), accurate = SphSchemes::fromPreset("accurate");
    EXPECT_FALSE(fast.scheme == accurate.scheme && fast.alpha == accurate.alpha && fast.limiter == accurate.limiter &&
                 fast.kernel == accurate.kernel && fast.dualCriteria == accurate.dualCriteria)
        << "fast and accurate are the same numerics";
    EXPECT_EQ(schemesError("preset: quick\n"),
              "system/sphSchemes:1: key 'preset': unknown type 'quick'; valid types: fast, balanced, accurate");
}

TEST_F(CaseDirectory, ControlDictErrors) {
    EXPECT_EQ(controlError("writeInterval: 0.1\n"), "system/controlDict:1: missing key 'endTime'");
    EXPECT_EQ(controlError("endTime: 1\nwriteInterval: 0\n"),
              "system/controlDict:2: key 'writeInterval': must be positive, got 0");
    EXPECT_EQ(controlError("endTime: 1\nwriteControl: timeStep\nwriteInterval: 2.5\n"),
              "system/controlDict:3: key 'writeInterval': writeControl timeStep needs a whole number of steps, got 2.5");
    EXPECT_EQ(controlError("endTime: soon\nwriteInterval: 0.1\n"),
              "system/controlDict:1: key 'endTime': expected a number, got 'soon'");
    EXPECT_EQ(controlError("startTime: 2\nendTime: 1\nwriteInterval: 0.1\n"),
              "system/controlDict:2: key 'endTime': endTime 1 must be after startTime 2");
    EXPECT_EQ(controlError("startTime: 1\nendTime: 1\nwriteInterval: 0.1\n"),
              "system/controlDict:2: key 'endTime': endTime 1 must be after startTime 1");
    EXPECT_EQ(controlError("endTime: 1\n"), "system/controlDict:1: missing key 'writeInterval'");
    EXPECT_EQ(controlError("endTime: 1\nwriteInterval: 0\n"),
              "system/controlDict:2: key 'writeInterval': must be positive, got 0");
    EXPECT_EQ(controlError("endTime: 1\nwriteInterval: 0.1\nwritePrecision: 18\n"),
              "system/controlDict:3: key 'writePrecision': must be between 1 and 17, got 18");
    EXPECT_EQ(controlError("endTime: 1\nwriteInterval: 0.1\nwritePrecision: 0\n"),
              "system/controlDict:3: key 'writePrecision': must be between 1 and 17, got 0");
    EXPECT_EQ(controlError("endTime: 1\nwriteInterval: 0.1\ndeltaT: -1\n"),
              "system/controlDict:3: key 'deltaT': must be positive, got -1");
    EXPECT_EQ(controlError("endTime: 1\nwriteInterval: 0.1\ndeltaT: fast\n"),
              "system/controlDict:3: key 'deltaT': expected a number, got 'fast'");
    EXPECT_EQ(controlError("endTime: 1\nwriteInterval: 0.1\ndeltaT: [0.1]\n"),
              "system/controlDict:3: key 'deltaT': expected a number, got 'a list or dictionary'");
    EXPECT_EQ(controlError("endTime: 1\nwriteInterval: 0.1\nwriteFormat: ascii\n"),
              "system/controlDict:3: key 'writeFormat': unknown type 'ascii'; valid types: binary");
    EXPECT_EQ(controlError("endTime: 1\nwriteInterval: 0.1\npurgeWrite: -1\n"),
              "system/controlDict:3: key 'purgeWrite': must not be negative, got -1");
    EXPECT_EQ(controlError("endTime: 1\nwriteInterval: 0.1\nstopAt: never\n"),
              "system/controlDict:3: key 'stopAt': unknown type 'never'; valid types: endTime, writeNow, noWriteNow");
    EXPECT_EQ(controlError("endTime: 1\nwriteInterval: 0.1\nendtime: 3\n"),
              "system/controlDict:3: key 'endtime': unknown key; valid keys: application, startFrom, startTime, "
              "stopAt, endTime, deltaT, writeControl, writeInterval, purgeWrite, writeFormat, writePrecision, "
              "runTimeModifiable, logInterval, maxDensityError, functions");
    EXPECT_EQ(controlError("endTime: 1\nwriteInterval: 0.1\nfunctions:\n  P1: { type: probe }\n"),
              "system/controlDict:4: key 'functions.P1.type': unknown type 'probe'; valid types: bodyMotion, energy, forces, probes, "
              "sampleGrid, surgeFront, wallPressure, waterHeight");
}

TEST_F(CaseDirectory, PhysicalPropertiesErrors) {
    EXPECT_EQ(physicsError("dimension: 4\n" + water), "constant/physicalProperties:1: key 'dimension': must be 2 or 3, got 4");
    EXPECT_EQ(physicsError("dimension: 2.5\n" + water),
              "constant/physicalProperties:1: key 'dimension': expected an integer, got '2.5'");
    EXPECT_EQ(physicsError("dimension: 2\n"), "constant/physicalProperties:1: missing key 'fluids'");
    EXPECT_EQ(physicsError("dimension: 2\nfluids:\n"), "constant/physicalProperties:2: key 'fluids': no value given");
    EXPECT_EQ(physicsError("dimension: 2\n" + water + "  oil:\n    rho0: -900\n    eos: { type: linear, c0: 20 }\n"),
              "constant/physicalProperties:7: key 'fluids.oil.rho0': must be positive, got -900");
    EXPECT_EQ(physicsError("dimension: 2\nfluids: {}\n"),
              "constant/physicalProperties:2: give at least one fluid, as 'water: { rho0: 1000, eos: { ... } }' in "
              "'fluids'");
    EXPECT_EQ(physicsError("dimension: 2\nfluids:\n  water: 1000\n"),
              "constant/physicalProperties:3: key 'fluids.water': expected a dictionary ('{ key: value, ... }')");
    EXPECT_EQ(physicsError("dimension: 2\nfluids:\n  water: { eos: { type: linear, c0: 20 } }\n"),
              "constant/physicalProperties:3: missing key 'rho0' in 'fluids.water'");
    EXPECT_EQ(physicsError("dimension: 2\nfluids:\n  water:\n    rho0: -1000\n    eos: { type: linear, c0: 20 }\n"),
              "constant/physicalProperties:4: key 'fluids.water.rho0': must be positive, got -1000");
    EXPECT_EQ(physicsError("dimension: 2\nfluids:\n  water:\n    rho0: 1000\n    mu: 1e-3\n    eos: { type: linear, c0: 20 }\n"),
              "constant/physicalProperties:5: key 'fluids.water.mu': unknown key; valid keys: rho0, nu, eos, Umax");
    EXPECT_EQ(physicsError("dimension: 2\nfluids:\n  water:\n    rho0: 1000\n    nu: -1e-6\n    eos: { type: linear, c0: 20 }\n"),
              "constant/physicalProperties:5: key 'fluids.water.nu': must not be negative, got -1e-06");
    EXPECT_EQ(physicsError("dimension: 2\nfluids:\n  water:\n    rho0: 1000\n    eos: { type: stiffened, c0: 20 }\n"),
              "constant/physicalProperties:5: key 'fluids.water.eos.type': unknown type 'stiffened'; valid types: "
              "linear, tait");
    EXPECT_EQ(physicsError("dimension: 2\nfluids:\n  water:\n    rho0: 1000\n    eos: { type: linear }\n"),
              "constant/physicalProperties:5: give 'c0', or 'Umax' in the fluid so that c0 = 10 Umax in "
              "'fluids.water.eos'");
    EXPECT_EQ(physicsError("dimension: 2\n" + water + "gravity: [0, -9.81, 0]\n"),
              "constant/physicalProperties:6: key 'gravity': expected 2 numbers, got 3");
    EXPECT_EQ(physicsError("dimension: 2\n" + water + "viscosity: 1\n"),
              "constant/physicalProperties:6: key 'viscosity': unknown key; valid keys: dimension, gravity, fluids, "
              "walls, periodic, domain, effects");
}

TEST_F(CaseDirectory, PhysicalPropertiesDomainAndPeriodicErrors) {
    const std::string square = "domain: { min: [0, 0], max: [1, 1] }\n";
    EXPECT_EQ(physicsError("dimension: 2\n" + water + "periodic: [x, z]\n" + square),
              "constant/physicalProperties:6: key 'periodic': unknown axis 'z'; valid axes: x, y");
    EXPECT_EQ(physicsError("dimension: 3\n" + water + "periodic: [x, w]\ndomain: { min: [0, 0, 0], max: [1, 1, 1] }\n"),
              "constant/physicalProperties:6: key 'periodic': unknown axis 'w'; valid axes: x, y, z");
    EXPECT_EQ(physicsError("dimension: 2\n" + water + "periodic: [x]\n"),
              "constant/physicalProperties:6: key 'periodic': periodic axes need 'domain: { min: [...], max: [...] }'");
    EXPECT_EQ(physicsError("dimension: 2\n" + water + "domain: { min: [0, 0], max: [1, 0] }\n"),
              "constant/physicalProperties:6: key 'domain.max': must exceed min on every axis (axis y)");
    EXPECT_EQ(physicsError("dimension: 2\n" + water + "domain: { min: [0, 0, 0], max: [1, 1] }\n"),
              "constant/physicalProperties:6: key 'domain.min': expected 2 numbers, got 3");
}

TEST_F(CaseDirectory, PhysicalPropertiesWallErrors) {
    EXPECT_EQ(physicsError("dimension: 2\n" + water + "walls:\n  tank: { noSlip: maybe }\n"),
              "constant/physicalProperties:7: key 'walls.tank.noSlip': expected true or false, got 'maybe'");
    EXPECT_EQ(physicsError("dimension: 2\n" + water + "walls:\n  tank: { slip: true }\n"),
              "constant/physicalProperties:7: key 'walls.tank.slip': unknown key; valid keys: noSlip, velocity, "
              "friction, motion, floating");
    EXPECT_EQ(physicsError("dimension: 2\n" + water + "walls:\n  tank: { velocity: [1] }\n"),
              "constant/physicalProperties:7: key 'walls.tank.velocity': expected 2 numbers, got 1");
    EXPECT_EQ(physicsError("dimension: 2\n" + water + "walls:\n  tank:\n"),
              "constant/physicalProperties:7: key 'walls.tank': no value given");
    EXPECT_EQ(physicsError("dimension: 2\n" + water + "walls:\n  tank: { friction: rough }\n"),
              "constant/physicalProperties:7: key 'walls.tank.friction': unknown type 'rough'; valid types: none, "
              "logLaw");
    EXPECT_EQ(physicsError("dimension: 2\n" + water + "walls:\n  tank: { friction: logLaw }\n"),
              "constant/physicalProperties:7: key 'walls.tank.friction': logLaw needs the fluids' viscosity 'nu' > 0 ('water')");
    EXPECT_EQ(physicsError("dimension: 2\n" + water + "walls:\n  tank: { noSlip: true, friction: logLaw }\n"),
              "constant/physicalProperties:7: key 'walls.tank.noSlip': a wall with 'friction: logLaw' slips: the log "
              "law gives its shear stress");
}

// Values echoed from a file are escaped, so that a quoted key or name with a newline or a control character
// still gives a one-line error.
TEST(CaseError, EchoedNewlinesAndControlCharactersAreEscaped) {
    try {
        sluice::Dict::parse("\"bad\\nkey\\u0001\": 1\n", "system/sphSchemes").allowOnly({"kernel"});
        FAIL() << "an unknown key was accepted";
    } catch (const sluice::CaseError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "system/sphSchemes:1: key 'bad\\nkey\\x01': unknown key; valid keys: kernel");
    }
    EXPECT_EQ(sluice::CaseError(std::string(700, 'x')).what(), std::string(600, 'x') + "...");
}
