// Particle collisions, run through a Simulation as the solver runs them (refresh the lists, the collide stage):
// a pair that approaches and would come closer than d_c within the coming advection step collides as two
// bodies do. Checked against the laws of a two-body collision: momentum is kept, the normal relative velocity
// becomes -e times what it was, the tangential velocities are untouched, kinetic energy falls by
// (1 - e^2) m a^2 / 4 (equal masses); and pairs that stay apart, or part, are left alone.
#include "core/Simulation.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <map>

using namespace sluice;

namespace {

constexpr double rho0 = 1000.0, dx = 0.01;

CaseSetup makeSetup(double distance, double restitution) {
    CaseSetup s;
    s.physics.dimension = 2;
    // c0 = 10: the reference speed c0 / 10 = 1 m/s, the speed of the pairs below.
    s.physics.fluids = {{.name = "water", .rho0 = rho0, .nu = 0, .eos = EosType::linear, .c0 = 10.0}};
    s.physics.gravity = {0, 0, 0};
    if (distance > 0)
        s.schemesDict = Dict::parse(fmt::format("particleCollisions: {{ distance: {}, restitution: {} }}", distance,
                                                restitution), "system/sphSchemes");
    s.dx = dx;
    return s;
}

// Two fluid particles at x = 0.5 -+ r/2 (y = 0.5), with the given velocities.
Particles<2> pair(double r, const Vec<2>& v0, const Vec<2>& v1) {
    Particles<2> P;
    P.layOut(2, 0);
    P.pos[0] = Vec<2>(0.5 - 0.5 * r, 0.5);
    P.pos[1] = Vec<2>(0.5 + 0.5 * r, 0.5);
    P.vel[0] = v0;
    P.vel[1] = v1;
    for (std::size_t i = 0; i < 2; ++i) {
        P.rho[i] = rho0;
        P.mass[i] = rho0 * dx * dx;
        P.id[i] = static_cast<std::int64_t>(i);
    }
    return P;
}

// The velocities after one collision pass, by particle id.
std::map<std::int64_t, Vec<2>> collided(const CaseSetup& setup, const Particles<2>& particles) {
    Box<2> grid;
    grid.lo = Vec<2>(0, 0);
    grid.hi = Vec<2>(1, 1);
    Simulation<2> sim(setup, particles, grid, 0.0, 0);
    sim.refreshNeighbours();
    for (const auto& e : sim.effects()) e->collide(sim, {0.0, sim.advectionStepSize()});
    std::map<std::int64_t, Vec<2>> v;
    for (std::size_t i = 0; i < sim.particles().nFluid; ++i) v[sim.particles().id[i]] = sim.particles().vel[i];
    return v;
}

double kinetic(const std::map<std::int64_t, Vec<2>>& v) { return 0.5 * (v.at(0).squaredNorm() + v.at(1).squaredNorm()); }

} // namespace

TEST(ParticleCollisions, RunsOnlyWhenTheSchemesAskForIt) {
    Box<2> grid;
    grid.lo = Vec<2>(0, 0);
    grid.hi = Vec<2>(1, 1);
    const Simulation<2> off(makeSetup(0, 0), pair(0.2 * dx, Vec<2>::Zero(), Vec<2>::Zero()), grid, 0.0, 0);
    for (const auto& e : off.effects()) EXPECT_NE(e->name(), "particleCollisions");
    const Simulation<2> on(makeSetup(0.5, 0), pair(0.2 * dx, Vec<2>::Zero(), Vec<2>::Zero()), grid, 0.0, 0);
    bool found = false;
    for (const auto& e : on.effects()) found = found || e->name() == "particleCollisions";
    EXPECT_TRUE(found);
}

TEST(ParticleCollisions, InelasticPairKeepsMomentumAndStopsApproaching) {
    // 0.3 dx apart, closing at 2 m/s, with a shear of 1 m/s along y that the collision must not touch.
    const Vec<2> v0(1.0, 0.5), v1(-1.0, -0.5);
    const auto v = collided(makeSetup(0.5, 0), pair(0.3 * dx, v0, v1));
    const Vec<2> momentum = v.at(0) + v.at(1);
    EXPECT_NEAR(momentum.norm(), (v0 + v1).norm(), 1e-14);
    EXPECT_NEAR(v.at(0).x() - v.at(1).x(), 0.0, 1e-14);         // no normal relative velocity left
    EXPECT_DOUBLE_EQ(v.at(0).y(), 0.5);
    EXPECT_DOUBLE_EQ(v.at(1).y(), -0.5);
    // Lost: m a^2 / 4 per unit mass of each, a = 2 m/s: 1 (in units of m).
    EXPECT_NEAR(0.5 * (v0.squaredNorm() + v1.squaredNorm()) - kinetic(v), 0.25 * 2.0 * 2.0, 1e-12);
}

TEST(ParticleCollisions, RestitutionReversesTheApproachInPart) {
    const double e = 0.5;
    const auto v = collided(makeSetup(0.5, e), pair(0.3 * dx, Vec<2>(1, 0), Vec<2>(-1, 0)));
    EXPECT_NEAR(v.at(1).x() - v.at(0).x(), e * 2.0, 1e-14);        // parting at e times the approach speed
    EXPECT_NEAR(v.at(0).x() + v.at(1).x(), 0.0, 1e-14);
}

TEST(ParticleCollisions, LeavesPartingAndDistantPairsAlone) {
    // Parting at 0.2 dx: no collision.
    auto v = collided(makeSetup(0.5, 0), pair(0.2 * dx, Vec<2>(-1, 0), Vec<2>(1, 0)));
    EXPECT_EQ(v.at(0), Vec<2>(-1, 0));
    EXPECT_EQ(v.at(1), Vec<2>(1, 0));
    // Approaching at 1.2 dx: the advection step lets each move 0.25 h = 0.325 dx, so they close to 0.55 dx at
    // the least, and stay farther than 0.5 dx apart.
    v = collided(makeSetup(0.5, 0), pair(1.2 * dx, Vec<2>(1, 0), Vec<2>(-1, 0)));
    EXPECT_EQ(v.at(0), Vec<2>(1, 0));
    EXPECT_EQ(v.at(1), Vec<2>(-1, 0));
    // At 1.0 dx they would close to 0.35 dx within the step: they collide now.
    v = collided(makeSetup(0.5, 0), pair(1.0 * dx, Vec<2>(1, 0), Vec<2>(-1, 0)));
    EXPECT_NEAR(v.at(0).x(), 0.0, 1e-14);
}
