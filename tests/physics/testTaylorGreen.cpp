// Taylor-Green vortex at Re = 100 in the periodic unit box: max|u| decays as exp(b t), b = -8 pi^2 / Re. The
// decay rate fitted over 0.5 <= t <= 2 at 50 x 50 particles must be within 5 % of b. The fit starts after the
// start-up transient (acoustic waves of the weakly compressible start, about four sound crossings L / c0, and
// the transport-velocity correction spreading the initial lattice), which decays faster than the vortex.
#include "TestCase.hpp"

#include <cmath>
#include <numbers>

using namespace sluice;

TEST(TaylorGreen, VelocityDecayRateMatchesViscousDecay) {
    cases::TestCase c("taylorGreen2D", "taylorGreen");
    c.set("system/controlDict", "endTime", "2");
    c.generate<2>();
    ASSERT_EQ(c.run(), 0) << c.log();

    const auto [slope, n] = c.decayRate(0.5);
    ASSERT_GE(n, 15);
    const double exact = -8 * std::numbers::pi * std::numbers::pi / 100;
    EXPECT_NEAR(slope / exact, 1.0, 0.05) << "fitted decay rate " << slope << ", exact " << exact;
}
