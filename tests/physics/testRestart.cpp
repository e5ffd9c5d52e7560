// A run split in two by a restart (startFrom latestTime) gives the same particles as one straight run: the
// written state is the whole state, so the two agree bit for bit (the pair sums are per-particle gathers, so
// not even the thread count matters).
#include "TestCase.hpp"

using namespace sluice;

namespace {

void expectSameParticles(const TimeState<2>& a, const TimeState<2>& b) {
    ASSERT_EQ(a.info.time, b.info.time);
    ASSERT_EQ(a.particles.size(), b.particles.size());
    for (std::size_t i = 0; i < a.particles.size(); ++i) {
        ASSERT_EQ(a.particles.id[i], b.particles.id[i]);
        ASSERT_EQ(a.particles.pos[i], b.particles.pos[i]) << "particle " << a.particles.id[i];
        ASSERT_EQ(a.particles.vel[i], b.particles.vel[i]) << "particle " << a.particles.id[i];
        ASSERT_EQ(a.particles.rho[i], b.particles.rho[i]) << "particle " << a.particles.id[i];
    }
}

} // namespace

TEST(Restart, SplitRunEqualsStraightRun) {
    cases::TestCase straight("damBreak2D", "straight"), split("damBreak2D", "split");
    for (auto* c : {&straight, &split}) {
        c->set("system/particleDict", "dx", "0.03");
        c->set("system/controlDict", "writeInterval", "0.05");
        c->set("system/controlDict", "endTime", "0.2");
        c->generate<2>();
    }
    ASSERT_EQ(straight.run(2), 0) << straight.log();
    split.set("system/controlDict", "endTime", "0.1");
    ASSERT_EQ(split.run(2), 0) << split.log();
    split.set("system/controlDict", "endTime", "0.2");
    ASSERT_EQ(split.run(2), 0) << split.log();
    EXPECT_NE(split.log().find("Start time : 0.1"), std::string::npos) << split.log();

    expectSameParticles(straight.latest<2>(), split.latest<2>());
}

TEST(Restart, FromEveryWrittenTimeEqualsStraightRun) {
    cases::TestCase straight("damBreak2D", "straightAll");
    straight.set("system/particleDict", "dx", "0.03");
    straight.set("system/controlDict", "writeInterval", "0.05");
    straight.set("system/controlDict", "endTime", "0.2");
    straight.set("system/sphSchemes", "sortEvery", "7");   // reorderings fall between the written times too
    straight.generate<2>();
    ASSERT_EQ(straight.run(2), 0) << straight.log();
    const auto reference = straight.latest<2>();
    for (const double from : {0.05, 0.1, 0.15}) {
        cases::TestCase restart("damBreak2D", "restartAll");
        restart.copyFrom(straight);
        restart.removeTimesAfter(from);
        ASSERT_EQ(restart.run(1), 0) << restart.log();   // one thread, where the straight run had two
        SCOPED_TRACE("restart from " + std::to_string(from));
        expectSameParticles(reference, restart.latest<2>());
    }
}

// A moving body's state is its particles' positions at the written time: its pose there follows from the time,
// and it moves on by the pose's increments, so a restart goes on as the straight run, walls and water alike.
TEST(Restart, MovingBodyRestartsBitForBit) {
    cases::TestCase straight("damBreak2D", "straightMoving"), split("damBreak2D", "splitMoving");
    for (auto* c : {&straight, &split}) {
        c->write("constant/physicalProperties",
                 "dimension: 2\ngravity: [0, -9.81]\n"
                 "fluids:\n  water: { rho0: 1000, nu: 0, Umax: 3.43, eos: { type: linear } }\n"
                 "walls:\n  tank: { noSlip: false, motion: { type: oscillatingRotating, origin: [1.61, 0], "
                 "amplitude: 2, period: 0.5, rampTime: 0.05 } }\n");
        c->set("system/particleDict", "dx", "0.03");
        c->set("system/controlDict", "writeInterval", "0.05");
        c->set("system/controlDict", "endTime", "0.2");
        c->generate<2>();
    }
    ASSERT_EQ(straight.run(2), 0) << straight.log();
    EXPECT_NE(straight.log().find("tank: oscillatingRotating"), std::string::npos) << straight.log();
    split.set("system/controlDict", "endTime", "0.1");
    ASSERT_EQ(split.run(2), 0) << split.log();
    split.set("system/controlDict", "endTime", "0.2");
    ASSERT_EQ(split.run(1), 0) << split.log();
    const auto a = straight.latest<2>(), b = split.latest<2>();
    expectSameParticles(a, b);
    // The tank did turn: its particles are not where they started.
    const auto start = straight.read<2>("0");
    double moved = 0;
    for (std::size_t w = start.particles.nFluid; w < start.particles.size(); ++w)
        for (std::size_t v = a.particles.nFluid; v < a.particles.size(); ++v)
            if (a.particles.id[v] == start.particles.id[w]) moved = std::max(moved, (a.particles.pos[v] - start.particles.pos[w]).norm());
    EXPECT_GT(moved, 0.01);
}

// A floating body's state (centre, orientation, velocities, accelerations, mass and inertia) is written with every
// time, each number to the bit: a restart goes on as the straight run, body and water alike. The water column
// falls on a floating box that lies on the tank's floor, so that contact, weight and the fluid's force all act.
TEST(Restart, FloatingBodyRestartsBitForBit) {
    cases::TestCase straight("damBreak2D", "straightFloating"), split("damBreak2D", "splitFloating");
    for (auto* c : {&straight, &split}) {
        c->write("constant/physicalProperties",
                 "dimension: 2\ngravity: [0, -9.81]\n"
                 "fluids:\n  water: { rho0: 1000, nu: 1e-6, Umax: 3.43, eos: { type: linear } }\n"
                 "walls:\n  tank: { noSlip: false }\n  box: { floating: { density: 700 } }\n");
        c->append("system/particleDict", "  - { type: box, wall: box, min: [1.5, 0.0], max: [1.8, 0.15] }\n");
        c->set("system/particleDict", "dx", "0.03");
        c->set("system/controlDict", "writeInterval", "0.05");
        c->set("system/controlDict", "endTime", "0.3");
        c->generate<2>();
    }
    ASSERT_EQ(straight.run(2), 0) << straight.log();
    EXPECT_NE(straight.log().find("box: density 700 kg/m3"), std::string::npos) << straight.log();
    split.set("system/controlDict", "endTime", "0.15");
    ASSERT_EQ(split.run(2), 0) << split.log();
    split.set("system/controlDict", "endTime", "0.3");
    ASSERT_EQ(split.run(1), 0) << split.log();
    const auto a = straight.latest<2>(), b = split.latest<2>();
    expectSameParticles(a, b);
    ASSERT_EQ(a.bodies.size(), 1u);
    ASSERT_EQ(b.bodies.size(), 1u);
    EXPECT_EQ(a.bodies[0].centre, b.bodies[0].centre);
    EXPECT_EQ(a.bodies[0].orientation.coeffs(), b.bodies[0].orientation.coeffs());
    EXPECT_EQ(a.bodies[0].velocity, b.bodies[0].velocity);
    EXPECT_EQ(a.bodies[0].angularMomentum, b.bodies[0].angularMomentum);
    // The surge did push the box along the floor.
    EXPECT_GT(a.bodies[0].centre.x() - 1.65, 0.01);
}
