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

    // Least-squares slope of ln max|u| against t over the written times t >= 0.5.
    double st = 0, sl = 0, stt = 0, stl = 0;
    int n = 0;
    for (const auto& [t, name] : c.times()) {
        if (t < 0.5 - 1e-9) continue;
        const auto state = c.read<2>(name);
        double umax = 0;
        for (std::size_t i = 0; i < state.particles.nFluid; ++i) umax = std::max(umax, state.particles.vel[i].norm());
        const double l = std::log(umax);
        st += t, sl += l, stt += t * t, stl += t * l;
        ++n;
    }
    ASSERT_GE(n, 15);
    const double slope = (n * stl - st * sl) / (n * stt - st * st);
    const double exact = -8 * std::numbers::pi * std::numbers::pi / 100;
    EXPECT_NEAR(slope / exact, 1.0, 0.05) << "fitted decay rate " << slope << ", exact " << exact;
}
