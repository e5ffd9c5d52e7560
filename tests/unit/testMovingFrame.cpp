// The moving frame's fictitious accelerations against the motion of a free particle, which is known in the
// world and so in the frame: seen from a turning frame (gravity turned into the frame, centrifugal and Coriolis
// terms), from a rolling one (the Euler term too) and from an oscillating one (the frame's acceleration); and the
// errors of the entry.
#include "core/Simulation.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

using namespace sluice;

namespace {

// One water particle in an empty box, no walls: only the body forces act on it.
Simulation<2> lonelyParticle(const std::string& physics, const Vec<2>& x, const Vec<2>& v) {
    const Dict schemes = Dict::parse("interaction: { scheme: riemann, limiter: lowDissipation, eta: 3 }\n"
                                     "kernel: { type: wendlandC2, hOverDx: 1.3 }\ntimeStepping: { scheme: dualCriteria }\n",
                                     "system/sphSchemes");
    CaseSetup setup = CaseSetup::parse(Dict::parse(physics, "constant/physicalProperties"), schemes);
    setup.dx = 0.01;
    Particles<2> P;
    P.layOut(1, 0);
    P.pos[0] = x;
    P.vel[0] = v;
    P.rho[0] = 1000;
    P.mass[0] = 1000 * setup.dx * setup.dx;
    Box<2> grid;
    grid.lo = Vec<2>(-1, -1);
    grid.hi = Vec<2>(2, 2);
    return Simulation<2>(setup, P, grid, 0.0, 0);
}

std::string errorOf(const std::string& physics) {
    try {
        lonelyParticle(physics, Vec<2>::Zero(), Vec<2>::Zero());
    } catch (const CaseError& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

// The frame turns at omega = 1 rad/s about o = (0.5, 0.5). A particle that starts at rest in the world at radius
// 0.3 m (frame velocity -omega x r) falls freely there, X(t) = X0 + g t^2 / 2, so in the frame it must be at
// x(t) = o + R(-omega t) (X(t) - o): gravity turned into the frame and the centrifugal and Coriolis terms all
// enter. The Coriolis term is taken with the velocity of each advection step's start, a first-order error: over
// one radian in about a hundred steps the radius grows by about omega t * omega dt ~ 1 %, so the bound is 2 % of
// the radius.
TEST(MovingFrame, FreeFallSeenFromATurningFrame) {
    const double omega = 1, R = 0.3, tEnd = 1;
    const Vec<2> o(0.5, 0.5), x0 = o + Vec<2>(R, 0), g(0, -0.2);
    Simulation<2> sim = lonelyParticle(
        "dimension: 2\ngravity: [0, -0.2]\nfluids: { water: { rho0: 1000, Umax: 0.3, eos: { type: linear, c0: 3 } } }\n"
        "effects: { movingFrame: { motion: { type: rotating, origin: [0.5, 0.5], omega: 1 } } }\n",
        x0, Vec<2>(0, -omega * R));
    bool listed = false;
    for (const auto& e : sim.effects()) listed = listed || e->name() == "movingFrame";
    EXPECT_TRUE(listed);
    long steps = 0;
    while (sim.time() < tEnd - 1e-12) sim.advance(tEnd), ++steps;
    const double t = sim.time();
    const Vec<2> X = x0 + 0.5 * g * t * t;
    const Vec<2> expected = o + Eigen::Rotation2Dd(-omega * t).toRotationMatrix() * (X - o);
    const Vec<2>& x = sim.particles().pos[0];
    EXPECT_GT(steps, 20);
    std::cout << steps << " advection steps; position error " << (x - expected).norm() / R << " of the radius\n";
    EXPECT_LT((x - expected).norm(), 0.02 * R) << "at " << x.transpose() << ", expected " << expected.transpose();
}

// A frame that rolls, theta(t) = 30 deg sin(2 pi t / T) about o, has an angular acceleration, so the Euler term
// enters with the centrifugal and Coriolis ones: a particle at rest in the world (frame velocity
// -theta'(0) z x (x0 - o)) must be at o + R(-theta(t)) (x0 - o). Bound as for the uniform turn, 2 % of the radius.
TEST(MovingFrame, ParticleAtRestInTheWorldSeenFromARollingFrame) {
    const double amplitude = std::numbers::pi / 6, period = 1, w = 2 * std::numbers::pi / period, R = 0.3, tEnd = 0.75;
    const Vec<2> o(0.5, 0.5), x0 = o + Vec<2>(R, 0);
    Simulation<2> sim = lonelyParticle(
        "dimension: 2\ngravity: [0, 0]\nfluids: { water: { rho0: 1000, Umax: 1, eos: { type: linear, c0: 10 } } }\n"
        "effects: { movingFrame: { motion: { type: oscillatingRotating, origin: [0.5, 0.5], amplitude: 30, period: 1 } } }\n",
        x0, Vec<2>(0, -amplitude * w * R));
    while (sim.time() < tEnd - 1e-12) sim.advance(tEnd);
    const double theta = amplitude * std::sin(w * sim.time());
    const Vec<2> expected = o + Eigen::Rotation2Dd(-theta).toRotationMatrix() * (x0 - o);
    const Vec<2>& x = sim.particles().pos[0];
    std::cout << "position error " << (x - expected).norm() / R << " of the radius\n";
    EXPECT_LT((x - expected).norm(), 0.02 * R) << "at " << x.transpose() << ", expected " << expected.transpose();
}

// A frame that oscillates along x, a sin(w t): a particle at rest in the world (frame velocity -a w at t = 0)
// must be at x0 - a sin(w t) in the frame. The frame's acceleration -R^T A is uniform and exact at each advection
// step's midpoint, so the bound is 1 % of a.
TEST(MovingFrame, ParticleAtRestInTheWorldSeenFromAnOscillatingFrame) {
    const double a = 0.05, period = 0.5, w = 2 * std::numbers::pi / period, tEnd = 0.6;
    const Vec<2> x0(0.5, 0.5);
    Simulation<2> sim = lonelyParticle(
        "dimension: 2\ngravity: [0, 0]\nfluids: { water: { rho0: 1000, Umax: 1, eos: { type: linear, c0: 10 } } }\n"
        "effects: { movingFrame: { motion: { type: oscillatingLinear, amplitude: [0.05, 0], period: 0.5 } } }\n",
        x0, Vec<2>(-a * w, 0));
    while (sim.time() < tEnd - 1e-12) sim.advance(tEnd);
    const Vec<2> expected = x0 - Vec<2>(a * std::sin(w * sim.time()), 0);
    std::cout << "position error " << (sim.particles().pos[0] - expected).norm() / a << " of the amplitude\n";
    EXPECT_LT((sim.particles().pos[0] - expected).norm(), 0.01 * a) << sim.particles().pos[0].transpose();
}

TEST(MovingFrame, EntryErrorsNameFileLineAndKey) {
    const std::string head = "dimension: 2\ngravity: [0, -9.81]\nfluids: { water: { rho0: 1000, eos: { type: linear, c0: 10 } } }\n";
    EXPECT_EQ(errorOf(head + "effects: { movingFrame: {} }\n"),
              "constant/physicalProperties:4: missing key 'motion' in 'effects.movingFrame'");
    EXPECT_EQ(errorOf(head + "effects: { movingFrame: { motion: { type: rotating, origin: [0, 0], omega: 1 }, axis: 1 } }\n"),
              "constant/physicalProperties:4: key 'effects.movingFrame.axis': unknown key; valid keys: motion");
    EXPECT_EQ(errorOf(head + "effects: { movingFrame: { motion: { type: spinning } } }\n"),
              "constant/physicalProperties:4: key 'effects.movingFrame.motion.type': unknown type 'spinning'; valid "
              "types: linear, rotating, oscillatingLinear, oscillatingRotating, table, multiMotion");
}
