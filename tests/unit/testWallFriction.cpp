// Wall friction by the law of the wall. Spalding's law is checked against its two limits, the viscous sublayer
// (u+ = y+) and the log layer (u+ = ln(y+) / kappa + B); the effect, run through a Simulation as the solver runs
// it, against the momentum balance of a wall: over a flat wall with the fluid flowing along it as the law of the
// wall says it does, the fluid receives the wall's shear stress rho u_tau^2 times the wall's area, against the
// flow, and none of it when the wall moves with the fluid.
#include "core/Simulation.hpp"
#include "effects/LawOfTheWall.hpp"

#include <gtest/gtest.h>

#include <functional>

using namespace sluice;

namespace {

constexpr double rho0 = 1000.0, dx = 1e-3, nu = 1e-6, uTau = 0.05;

// u+ at y+ by Spalding's law (y+(u+) increases), by bisection.
double uPlusAt(double yPlus) {
    double lo = 0, hi = 100;
    for (int k = 0; k < 200; ++k) (lawOfTheWall::yPlus(0.5 * (lo + hi)) < yPlus ? lo : hi) = 0.5 * (lo + hi);
    return 0.5 * (lo + hi);
}

CaseSetup makeSetup(const std::array<double, 3>& wallVelocity) {
    CaseSetup s;
    s.physics.dimension = 2;
    s.physics.fluids = {{.name = "water", .rho0 = rho0, .nu = nu, .eos = EosType::linear, .c0 = 20.0}};
    s.physics.gravity = {0, 0, 0};
    PhysicalProperties::Wall bed{"bed", false, wallVelocity};
    bed.logLawFriction = true;
    s.physics.walls = {bed};
    s.dx = dx;
    s.hasWalls = true;
    return s;
}

// Six rows of water over a bed of three rows of wall particles, 80 dx long, the bed's surface at y = 0, with the
// velocity v(y).
Particles<2> flowOverBed(const std::function<Vec<2>(double)>& v) {
    Particles<2> P;
    auto add = [&](double x, double y) {
        const std::size_t i = P.size();
        P.resize(i + 1);
        P.pos[i] = Vec<2>(x, y);
        P.rho[i] = rho0;
        P.mass[i] = rho0 * dx * dx;
        P.id[i] = static_cast<std::int64_t>(i);
        return i;
    };
    for (int row = 0; row < 6; ++row)
        for (int col = 0; col < 80; ++col) {
            const double y = (row + 0.5) * dx;
            P.vel[add((col + 0.5) * dx, y)] = v(y);
        }
    P.nFluid = P.size();
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 80; ++col) P.kind[add((col + 0.5) * dx, -(row + 0.5) * dx)] = Kind::wall;
    return P;
}

// Along x with the speed that Spalding's law gives at each height for the friction velocity uTau.
Vec<2> lawFlow(double y) { return Vec<2>(uTau * uPlusAt(y * uTau / nu), 0); }

// The force per unit length of bed on the water over its middle half, away from the ends of the bed: the
// momentum the effect's impulse gives there, over the advection step it stands for.
Vec<2> forceOnMiddle(const CaseSetup& setup, const Particles<2>& particles) {
    Box<2> grid;
    grid.lo = Vec<2>(-0.01, -0.01);
    grid.hi = Vec<2>(0.09, 0.02);
    Simulation<2> sim(setup, particles, grid, 0.0, 0);
    sim.refreshNeighbours();
    const auto& P = sim.particles();
    const std::vector<Vec<2>> before(P.vel.begin(), P.vel.end());
    for (const auto& e : sim.effects())
        if (e->name() == "wallFriction") e->applyWallStress(sim, {0.0, sim.advectionStepSize()});
    Vec<2> momentum = Vec<2>::Zero();
    for (std::size_t i = 0; i < P.nFluid; ++i)
        if (P.pos[i].x() > 20 * dx && P.pos[i].x() < 60 * dx) momentum += P.mass[i] * (P.vel[i] - before[i]);
    return momentum / (sim.advectionStepSize() * 40 * dx);
}

} // namespace

TEST(LawOfTheWall, ViscousSublayerHasUPlusEqualToYPlus) {
    // Spalding's series departs from u+ = y+ by exp(-kappa B) (kappa u+)^4 / 24 and higher: 0.13 % at y+ = 2.
    for (const double yPlus : {0.1, 1.0, 2.0}) EXPECT_NEAR(uPlusAt(yPlus), yPlus, 2e-3 * yPlus) << "y+ = " << yPlus;
}

TEST(LawOfTheWall, LogLayerHasTheLogLaw) {
    // Spalding's law falls short of the log law's y+ by u+ - exp(-kappa B) (1 + k + k^2/2 + k^3/6), k = kappa u+:
    // 0.21 % in u+ at y+ = 300, less above.
    for (const double yPlus : {300.0, 1000.0, 1e4})
        EXPECT_NEAR(uPlusAt(yPlus), std::log(yPlus) / lawOfTheWall::kappa + lawOfTheWall::B, 3e-3 * uPlusAt(yPlus));
}

TEST(LawOfTheWall, FrictionVelocityInvertsTheLaw) {
    // From the speed at a height the friction velocity comes back, from the sublayer to R = y U / nu = 1e8.
    for (const double yPlus : {0.5, 5.0, 11.0, 30.0, 300.0, 1e5, 3e6}) {
        const double y = yPlus * nu / uTau, U = uTau * uPlusAt(yPlus);
        EXPECT_NEAR(lawOfTheWall::frictionVelocity(U, y, nu), uTau, 1e-6 * uTau) << "y+ = " << yPlus;
    }
    EXPECT_EQ(lawOfTheWall::frictionVelocity(0, dx, nu), 0);
}

TEST(WallFriction, RunsOnlyWhereAWallAsksForIt) {
    CaseSetup without = makeSetup({0, 0, 0});
    without.physics.walls[0].logLawFriction = false;
    Box<2> grid;
    grid.lo = Vec<2>(-0.01, -0.01);
    grid.hi = Vec<2>(0.09, 0.02);
    const Simulation<2> off(without, flowOverBed(lawFlow), grid, 0.0, 0);
    for (const auto& e : off.effects()) EXPECT_NE(e->name(), "wallFriction");
    const Simulation<2> on(makeSetup({0, 0, 0}), flowOverBed(lawFlow), grid, 0.0, 0);
    bool found = false;
    for (const auto& e : on.effects()) found = found || e->name() == "wallFriction";
    EXPECT_TRUE(found);
}

TEST(WallFriction, WaterReceivesTheWallShearStressAgainstTheFlow) {
    // Every row sees the same u_tau, so the force is rho u_tau^2 times sum_i V_i 2 |s_i| per unit length: on the
    // lattice exactly the kernel's lattice gradient moment, which the lattice correction makes 1 (0.974 without).
    const Vec<2> force = forceOnMiddle(makeSetup({0, 0, 0}), flowOverBed(lawFlow));
    EXPECT_NEAR(force.x(), -rho0 * uTau * uTau, 1e-6 * rho0 * uTau * uTau);
    EXPECT_NEAR(force.y(), 0, 1e-9 * rho0 * uTau * uTau);
}

TEST(WallFriction, StressActsAlongTheWallOnly) {
    // Water moving towards the bed as well as along it: the stress takes the speed along the wall only.
    const Vec<2> along = forceOnMiddle(makeSetup({0, 0, 0}), flowOverBed(lawFlow));
    const Vec<2> slanted =
        forceOnMiddle(makeSetup({0, 0, 0}), flowOverBed([](double y) { return Vec<2>(lawFlow(y).x(), -0.3); }));
    EXPECT_NEAR(slanted.x(), along.x(), 1e-9 * rho0 * uTau * uTau);
    EXPECT_NEAR(slanted.y(), 0, 1e-9 * rho0 * uTau * uTau);
}

TEST(WallFriction, WallMovingWithTheWaterHoldsNothing) {
    // Water in plug flow at 1 m/s: over a fixed bed it is held back; over a bed that moves with it, not at all.
    const Particles<2> plug = flowOverBed([](double) { return Vec<2>(1, 0); });
    EXPECT_LT(forceOnMiddle(makeSetup({0, 0, 0}), plug).x(), 0);
    EXPECT_EQ(forceOnMiddle(makeSetup({1, 0, 0}), plug), Vec<2>::Zero());
}
