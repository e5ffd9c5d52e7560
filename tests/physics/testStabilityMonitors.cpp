// The solver's stability monitors: a run whose density error passes controlDict's maxDensityError, or whose
// particles leave the domain, stops with the check and the particle named, after writing the last good time
// (a state kept at most lastGoodEvery steps before the failing one, which passes the checks); a NaN is found
// and its particle named.
#include "TestCase.hpp"
#include "core/Simulation.hpp"

#include <cmath>
#include <limits>
#include <regex>

using namespace sluice;

TEST(StabilityMonitors, DensityErrorPastTheLimitStopsOnTheLastGoodTime) {
    // The dam break's hydrostatic start has |rho/rho0 - 1| = g H / c0^2 = 0.005; the impact on the far wall
    // (t sqrt(g/H) = 2.5, t = 0.6 s) raises it past 0.01.
    cases::TestCase c("damBreak2D", "densityMonitor");
    c.set("system/particleDict", "dx", "0.04");
    c.set("system/controlDict", "endTime", "2");
    c.set("system/controlDict", "writeInterval", "1");
    c.append("system/controlDict", "maxDensityError: 0.01\n");
    c.generate<2>();
    EXPECT_EQ(c.run(), 1) << c.log();
    EXPECT_NE(c.log().find("exceeds maxDensityError 0.01 of system/controlDict"), std::string::npos) << c.log();
    EXPECT_NE(c.log().find("wrote the last good time"), std::string::npos) << c.log();
    const auto [time, name] = c.times().back();
    EXPECT_GT(time, 0.3);
    EXPECT_LT(time, 1.0);
    const auto last = c.read<2>(name);
    double error = 0;
    for (std::size_t i = 0; i < last.particles.nFluid; ++i) error = std::max(error, std::abs(last.particles.rho[i] / 1000 - 1));
    EXPECT_LE(error, 0.01);
    // It is the state kept last, at most lastGoodEvery advection steps before the failing one.
    std::smatch failed;
    const std::string log = c.log();
    ASSERT_TRUE(std::regex_search(log, failed, std::regex("\\(step ([0-9]+)\\) the density error")));
    const long failedStep = std::stol(failed[1]);
    EXPECT_LT(last.info.step, failedStep);
    EXPECT_GE(last.info.step, failedStep - lastGoodEvery);
}

TEST(StabilityMonitors, ParticlesLeavingTheDomainStopTheRun) {
    // A block of water thrown up at 3 m/s out of an open tank (g = 1 m/s2) rises 4.5 m, far above the grid.
    cases::TestCase c("hydrostaticTank2D", "escapeMonitor");
    c.write("system/particleDict", "dx: 0.05\nregions:\n"
                                   "  - { type: tank, wall: tank, min: [0, 0], max: [1, 1], layers: 3, open: [ymax] }\n"
                                   "  - { type: box, fluid: water, min: [0.2, 0.3], max: [0.8, 0.6], velocity: [0, 3] }\n");
    c.set("system/controlDict", "endTime", "2");
    c.generate<2>();
    EXPECT_EQ(c.run(), 1) << c.log();
    EXPECT_NE(c.log().find("fluid particle(s) left the domain"), std::string::npos) << c.log();
    const auto last = c.latest<2>();
    for (std::size_t i = 0; i < last.particles.nFluid; ++i) {
        ASSERT_TRUE(last.grid);
        EXPECT_LE(last.particles.pos[i].y(), last.grid->hi.y());
    }
}

TEST(StabilityMonitors, ANonFiniteVelocityIsFoundAndNamed) {
    cases::TestCase c("hydrostaticTank2D", "nanMonitor");
    c.generate<2>();
    auto start = c.read<2>("0");
    start.particles.vel[17].x() = std::numeric_limits<double>::quiet_NaN();
    CaseSetup setup = CaseSetup::read(c.dir());
    setup.dx = start.info.spacing;
    setup.hasWalls = true;
    const Box<2> grid = caseGrid(setup.physics, start.particles, 2 * setup.schemes.hOverDx * setup.dx);
    Simulation<2> sim(setup, start.particles, grid, 0.0, 0);
    EXPECT_FALSE(sim.statistics().finite);
    EXPECT_EQ(sim.statistics().firstNonFinite, 17u);
}
