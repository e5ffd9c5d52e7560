// The prescribed motions of wall bodies against their formulas: each motion's velocity and acceleration are the
// time derivatives of its positions (central differences, whose error is O(h^2): 1e-6 relative at h = 1e-4 s),
// with and without a ramp; closed-form poses (a quarter turn, the amplitude at a quarter period, the angle after
// a ramp); a table's splines through their rows; the moving body in the solver, whose particles follow the motion rigidly; and the errors of a motion
// entry, one file:line: key line each.
#include "core/Simulation.hpp"
#include "functions/FunctionObject.hpp"
#include "motion/RigidMotion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <unistd.h>

using namespace sluice;

namespace {

constexpr double pi = std::numbers::pi;

std::unique_ptr<RigidMotion> motion(const std::string& text, int dimension = 3) {
    return readMotion(Dict::parse(text, "constant/physicalProperties"), dimension);
}

std::string errorOf(const std::string& text, int dimension = 3) {
    try {
        motion(text, dimension);
    } catch (const CaseError& e) {
        return e.what();
    }
    return "no error";
}

// Where the point of the body that is at X at t = 0 is at time t.
Vec3 positionOf(const RigidMotion& m, const Vec3& X, double t) {
    const RigidPose pose = m.at(t);
    return pose.centre() + pose.rotation * (X - pose.origin);
}

// v = dx/dt and a = dv/dt for a few points and times, by central differences.
void expectRatesAreDerivatives(const RigidMotion& m) {
    const double h = 1e-4;
    for (const Vec3& X : {Vec3(0.3, -0.2, 0.5), Vec3(-1.0, 0.4, 0.0), Vec3(0.0, 0.0, 0.0)})
        for (double t : {0.05, 0.21, 0.5, 0.77, 1.3}) {
            const Vec3 x = positionOf(m, X, t);
            const RigidPose pose = m.at(t);
            const Vec3 v = pose.pointVelocity(x), a = pose.pointAcceleration(x);
            const Vec3 dxdt = (positionOf(m, X, t + h) - positionOf(m, X, t - h)) / (2 * h);
            auto velocityAt = [&](double s) { return m.at(s).pointVelocity(positionOf(m, X, s)); };
            const Vec3 dvdt = (velocityAt(t + h) - velocityAt(t - h)) / (2 * h);
            const double scaleV = std::max(1.0, v.norm()), scaleA = std::max(1.0, a.norm());
            EXPECT_LT((v - dxdt).norm(), 1e-6 * scaleV) << m.describe() << " at t = " << t << ", X = " << X.transpose();
            EXPECT_LT((a - dvdt).norm(), 1e-6 * scaleA) << m.describe() << " at t = " << t << ", X = " << X.transpose();
        }
}

} // namespace

TEST(RigidMotion, VelocityAndAccelerationAreTheDerivativesOfThePosition) {
    for (const char* ramp : {"", ", rampTime: 0.6"}) {
        expectRatesAreDerivatives(*motion(std::string("{ type: linear, velocity: [0.5, -0.2, 0.1]") + ramp + " }"));
        expectRatesAreDerivatives(
            *motion(std::string("{ type: rotating, origin: [0.1, 0.2, 0], axis: [1, 1, 2], omega: 2.5") + ramp + " }"));
        expectRatesAreDerivatives(*motion(
            std::string("{ type: oscillatingLinear, amplitude: [0.05, 0.02, 0], period: 0.8, phase: 0.3") + ramp + " }"));
        expectRatesAreDerivatives(*motion(std::string("{ type: oscillatingRotating, origin: [0, 0.1, 0.2], axis: [0, 1, 0], "
                                                      "amplitude: 4, omega: 7.3") + ramp + " }"));
    }
}

TEST(RigidMotion, ComposedMotionsAreRigidWithTheirDerivatives) {
    // A paddle turning about its own axis while its carrier oscillates and rolls: the rates of the composite.
    expectRatesAreDerivatives(*motion(
        "{ type: multiMotion, motions: [ { type: rotating, origin: [0.2, 0.1, 0], axis: [0, 0, 1], omega: 3, rampTime: 0.3 },"
        " { type: oscillatingRotating, origin: [0, 0, -0.5], axis: [1, 0, 0], amplitude: 10, period: 0.9 },"
        " { type: oscillatingLinear, amplitude: [0.1, 0.05, 0], period: 1.1, phase: 0.4 } ] }"));
    // A gear on a carrier: the gear's point is first turned about the gear's axis, then carried.
    const auto gear = motion("{ type: multiMotion, motions: [ { type: rotating, origin: [1, 0], omega: 1.5707963267948966 },"
                             " { type: linear, velocity: [0, 2] } ] }", 2);
    const Vec3 x = positionOf(*gear, Vec3(2, 0, 0), 1.0);   // a quarter turn about (1, 0), then 2 m up
    EXPECT_NEAR(x.x(), 1.0, 1e-15);
    EXPECT_NEAR(x.y(), 3.0, 1e-15);
}

namespace {

// A case directory holding constant/motion.csv.
std::filesystem::path tableCase(const std::string& rows) {
    const auto dir = std::filesystem::temp_directory_path() / ("sluiceMotionTable." + std::to_string(::getpid()));
    std::filesystem::create_directories(dir / "constant");
    std::ofstream(dir / "constant/motion.csv") << rows;
    return dir;
}

} // namespace

TEST(RigidMotion, TableIsASmoothInterpolationThroughItsRows) {
    const std::string rows = "t, x, y, z, angle\n0, 0, 0, 0, 0\n0.3, 0.02, 0.01, 0, 3\n0.7, 0.05, -0.01, 0.01, 8\n"
                             "1.0, 0.04, 0, 0.02, 10\n1.6, -0.01, 0.02, 0, 4\n2.0, 0, 0, 0, 0\n";
    const auto dir = tableCase(rows);
    const auto m = readMotion(Dict::parse("{ type: table, file: constant/motion.csv, origin: [0.1, 0, 0], axis: [0, 1, 1] }",
                                          "constant/physicalProperties"), 3, dir);
    expectRatesAreDerivatives(*m);   // velocity and acceleration continuous: C2 splines inside the table
    // Through every row: the displacement and the angle of the rows.
    const RigidPose row = m->at(0.7);
    EXPECT_NEAR((row.displacement - Vec3(0.05, -0.01, 0.01)).norm(), 0.0, 1e-15);
    EXPECT_NEAR(Eigen::AngleAxisd(row.rotation).angle(), 8 * pi / 180, 1e-14);
    // Held after the last row (and before the first), joined with zero rate.
    for (double t : {2.0, 3.5, -1.0}) {
        EXPECT_NEAR(m->at(t).displacement.norm(), 0.0, 1e-15) << t;
        EXPECT_NEAR(m->at(t).velocity.norm() + m->at(t).omega.norm(), 0.0, 1e-15) << t;
    }
    EXPECT_NEAR(m->at(2.0 - 1e-7).velocity.norm(), 0.0, 1e-6);
    std::filesystem::remove_all(dir);
}

TEST(RigidMotion, ClosedFormPoses) {
    // A quarter turn about z in one second: (1, 0) goes to (0, 1), at speed omega r, accelerated towards the axis.
    const auto turn = motion("{ type: rotating, origin: [0, 0], omega: 1.5707963267948966 }", 2);
    const Vec3 x = positionOf(*turn, Vec3(1, 0, 0), 1.0);
    EXPECT_NEAR(x.x(), 0.0, 1e-15);
    EXPECT_NEAR(x.y(), 1.0, 1e-15);
    EXPECT_NEAR(turn->at(1.0).pointVelocity(x).x(), -pi / 2, 1e-15);
    EXPECT_NEAR(turn->at(1.0).pointAcceleration(x).y(), -pi * pi / 4, 1e-14);
    // 60 rpm is one turn a second; after a ramp of T the angle lags the unramped one by omega T / 2.
    const auto ramped = motion("{ type: rotating, origin: [0, 0], rpm: 60, rampTime: 0.5 }", 2);
    const Vec3 y = positionOf(*ramped, Vec3(1, 0, 0), 1.0);   // angle 2 pi (1 - 0.25): three quarters of a turn
    EXPECT_NEAR(y.x(), 0.0, 1e-14);
    EXPECT_NEAR(y.y(), -1.0, 1e-14);
    EXPECT_DOUBLE_EQ(ramped->at(0.0).omega.norm(), 0.0);
    // An oscillation is at its amplitude a quarter period in (phase 0), at rest there.
    const auto shake = motion("{ type: oscillatingLinear, amplitude: [0.1, 0], period: 2 }", 2);
    EXPECT_NEAR(shake->at(0.5).displacement.x(), 0.1, 1e-15);
    EXPECT_NEAR(shake->at(0.5).velocity.norm(), 0.0, 1e-15);
    // A roll of 4 degrees about the bottom centre, as SPHERIC benchmark 10 drives its tank.
    const auto roll = motion("{ type: oscillatingRotating, origin: [0, 0], amplitude: 4, period: 1.2 }", 2);
    const Vec3 top = positionOf(*roll, Vec3(0, 1, 0), 0.3);
    EXPECT_NEAR(std::atan2(-top.x(), top.y()), 4 * pi / 180, 1e-14);
}

TEST(RigidMotion, EntryErrorsNameFileLineAndKey) {
    EXPECT_EQ(errorOf("{ type: spinning }"),
              "constant/physicalProperties:1: key 'type': unknown type 'spinning'; valid types: linear, rotating, "
              "oscillatingLinear, oscillatingRotating, table, multiMotion");
    const auto dir = tableCase("0, 0, 0, 0\n0.5, 0.1, 0, 0\n0.5, 0.2, 0, 0\n");
    auto tableError = [&](const std::string& entry) {
        try {
            readMotion(Dict::parse(entry, "constant/physicalProperties"), 3, dir);
        } catch (const CaseError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(tableError("{ type: table, file: constant/motion.csv }"),
              "constant/motion.csv:3: the times must increase: t = 0.5 after t = 0.5");
    EXPECT_EQ(tableError("{ type: table, file: constant/motion.csv, origin: [0, 0, 0], axis: [0, 0, 1] }"),
              "constant/motion.csv:1: expected 5 numbers (t, x, y, z, angle), got 4");
    EXPECT_EQ(tableError("{ type: table, file: constant/none.csv }"),
              "constant/physicalProperties:1: key 'file': cannot read the table 'constant/none.csv'");
    EXPECT_EQ(tableError("{ type: table, file: constant/motion.csv, axis: [0, 0, 1] }"),
              "constant/physicalProperties:1: key 'axis': a table turns about an axis through 'origin': give 'origin' too");
    std::filesystem::remove_all(dir);
    EXPECT_EQ(errorOf("{ type: multiMotion, motions: [ { type: multiMotion, motions: [] } ] }"),
              "constant/physicalProperties:1: key 'motions[0].type': a multiMotion cannot hold another");
    EXPECT_EQ(errorOf("{ type: rotating, origin: [0, 0, 0], axis: [0, 0, 0], omega: 1 }"),
              "constant/physicalProperties:1: key 'axis': must not be zero");
    EXPECT_EQ(errorOf("{ type: rotating, origin: [0, 0, 0], axis: [0, 0, 1], omega: 1, rpm: 60 }"),
              "constant/physicalProperties:1: give one of 'omega' (rad/s) or 'rpm'");
    EXPECT_EQ(errorOf("{ type: rotating, origin: [0, 0], axis: [1, 0, 0], omega: 1 }", 2),
              "constant/physicalProperties:1: key 'axis': a 2-D case rotates about z: [0, 0, 1]");
    EXPECT_EQ(errorOf("{ type: oscillatingLinear, amplitude: [0.1, 0, 0], period: 0 }"),
              "constant/physicalProperties:1: key 'period': must be positive, got 0");
    EXPECT_EQ(errorOf("{ type: linear, velocity: [1, 0, 0], rampTime: -1 }"),
              "constant/physicalProperties:1: key 'rampTime': must not be negative, got -1");
    EXPECT_EQ(errorOf("{ type: linear, velocity: [1, 0, 0], omega: 1 }"),
              "constant/physicalProperties:1: key 'omega': unknown key; valid keys: type, velocity, rampTime");
}

namespace {

// Water at rest around a plate of wall particles that turns about the centre (no gravity, no other wall): the
// case as constant/physicalProperties and system/sphSchemes give it.
CaseSetup rotatingPlateCase(double dx) {
    const Dict physics = Dict::parse(
        "dimension: 2\ngravity: [0, 0]\nfluids: { water: { rho0: 1000, nu: 1e-3, eos: { type: linear, c0: 10 } } }\n"
        "walls: { box: {}, plate: { motion: { type: rotating, origin: [0.5, 0.5], omega: 10, rampTime: 0.02 } } }\n",
        "constant/physicalProperties");
    const Dict schemes = Dict::parse("interaction: { scheme: riemann, limiter: lowDissipation, eta: 3 }\n"
                                     "kernel: { type: wendlandC2, hOverDx: 1.3 }\ntimeStepping: { scheme: dualCriteria }\n",
                                     "system/sphSchemes");
    CaseSetup s = CaseSetup::parse(physics, schemes);
    s.dx = dx;
    s.hasWalls = true;
    return s;
}

} // namespace

TEST(BodyMotion, WallParticlesFollowTheirBodysMotionRigidly) {
    const double dx = 0.02;
    const CaseSetup setup = rotatingPlateCase(dx);
    Particles<2> P;
    std::vector<Vec<2>> plate0;
    auto add = [&](const Vec<2>& x, Kind kind, int material) {
        const std::size_t i = P.size();
        P.resize(i + 1);
        P.pos[i] = x;
        P.rho[i] = 1000;
        P.mass[i] = 1000 * dx * dx;
        P.kind[i] = kind;
        P.material[i] = material;
        P.id[i] = static_cast<std::int64_t>(i);
    };
    for (double y = 0.1; y < 0.9; y += dx)
        for (double x = 0.1; x < 0.9; x += dx)
            if (std::abs(y - 0.5) > 2 * dx || std::abs(x - 0.5) > 0.2) add({x, y}, Kind::fluid, 0);
    P.nFluid = P.size();
    for (double x = 0.3 + dx / 2; x < 0.7; x += dx)
        for (int row = -1; row <= 1; ++row) {
            plate0.push_back({x, 0.5 + row * dx});
            add(plate0.back(), Kind::wall, 1);
        }
    Box<2> grid;
    grid.lo = Vec<2>(0, 0);
    grid.hi = Vec<2>(1, 1);
    Simulation<2> sim(setup, P, grid, 0.0, 0);
    bool listed = false;
    for (const auto& e : sim.effects()) listed = listed || e->name() == "bodyMotion";
    EXPECT_TRUE(listed);
    for (int step = 0; step < 20; ++step) sim.advance(1.0);

    const auto m = motion("{ type: rotating, origin: [0.5, 0.5], omega: 10, rampTime: 0.02 }", 2);
    const double t = sim.time();
    std::size_t checked = 0;
    const auto& Q = sim.particles();
    for (std::size_t w = Q.nFluid; w < Q.size(); ++w) {
        const Vec<2>& X = plate0[static_cast<std::size_t>(Q.id[w]) - P.nFluid];
        const Vec3 expected = positionOf(*m, Vec3(X.x(), X.y(), 0), t);
        EXPECT_NEAR((Q.pos[w] - expected.head<2>()).norm(), 0.0, 1e-13) << "plate particle " << Q.id[w];
        ++checked;
    }
    EXPECT_EQ(checked, plate0.size());
    EXPECT_GT(t, 0.02) << "the plate must have turned past its ramp";
    // The time step sees the plate's tips, at omega r = 10 x 0.19 m/s, above the reference speed c0 / 10 = 1 m/s
    // (to rounding: the solver takes the tips' speed from their turned positions).
    double reach = 0;
    for (const auto& X : plate0) reach = std::max(reach, (X - Vec<2>(0.5, 0.5)).norm());
    const double tip = 10 * reach;
    EXPECT_LE(sim.advectionStepSize(), setup.schemes.advectionCFL * sim.kernel().h() / tip * (1 + 1e-12));
}

TEST(BodyMotion, AWallMovesByItsMotionOrSlidesByItsVelocityNotBoth) {
    const Dict physics = Dict::parse("dimension: 2\nfluids: { water: { rho0: 1000, eos: { type: linear, c0: 10 } } }\n"
                                     "walls: { lid: { velocity: [1, 0], motion: { type: linear, velocity: [1, 0] } } }\n",
                                     "constant/physicalProperties");
    try {
        PhysicalProperties::parse(physics);
        ADD_FAILURE() << "no error";
    } catch (const CaseError& e) {
        EXPECT_STREQ(e.what(), "constant/physicalProperties:3: key 'walls.lid.velocity': a moving wall's velocity comes "
                               "from its motion: drop 'velocity'");
    }
}

// The bodyMotion function reports the plate's centroid from its particles and its turn and rates from the motion.
TEST(BodyMotion, ReportGivesTheBodysPoseAndRates) {
    const double dx = 0.02;
    const CaseSetup setup = rotatingPlateCase(dx);
    Particles<2> P;
    P.layOut(1, 3);
    P.pos = {Vec<2>(0.1, 0.1), Vec<2>(0.5, 0.5), Vec<2>(0.5, 0.52), Vec<2>(0.5, 0.54)};
    P.material = {0, 1, 1, 1};
    for (std::size_t i = 0; i < P.size(); ++i) P.rho[i] = 1000, P.mass[i] = 1000 * dx * dx;
    const auto dir = std::filesystem::temp_directory_path() / ("sluiceBodyMotionReport." + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const Dict entry = Dict::parse("{ type: bodyMotion, body: plate, interval: 0.1 }", "system/controlDict");
    auto f = makeFunction<2>(entry, {"plate", dir, "0", &setup});
    const Kernel kernel = caseKernel(setup, 2);
    Box<2> grid;
    grid.lo = Vec<2>(0, 0);
    grid.hi = Vec<2>(1, 1);
    const double t = 0.3;   // past the ramp (0.02 s): turned by omega (t - T/2) = 10 x 0.29 rad
    f->execute(Snapshot<2>(t, P, kernel, grid, setup, {}));
    std::ifstream in(dir / "postProcessing/plate/0/bodyMotion.csv");
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty() && line[0] != '#' && line[0] != 't') last = line;
    std::vector<double> row;
    std::stringstream cells(last);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    ASSERT_EQ(row.size(), 7u) << last;
    EXPECT_NEAR(row[1], 0.5, 1e-12);
    EXPECT_NEAR(row[2], 0.52, 1e-12);
    EXPECT_NEAR(row[3], std::remainder(10 * (t - 0.01), 2 * pi) * 180 / pi, 1e-6);
    EXPECT_NEAR(row[4], -10 * 0.02, 1e-9);   // omega x (centroid - origin): (0, 0.02) turning at 10 rad/s
    EXPECT_NEAR(row[5], 0.0, 1e-9);
    EXPECT_NEAR(row[6], 10.0, 1e-9);
    std::filesystem::remove_all(dir);
    EXPECT_THROW(makeFunction<2>(Dict::parse("{ type: bodyMotion, body: box, interval: 0.1 }", "system/controlDict"),
                                 {"box", dir, "0", &setup}),
                 CaseError);
}
