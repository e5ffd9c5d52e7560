// Still water in a tank (Adami, Hu & Adams 2012 set-up: depth H = 0.9, g = 1, Re = 100): after settling, the
// pressure on the bottom row is the hydrostatic p = rho g (H - y) within 2 %, and the water is at rest.
#include "TestCase.hpp"

#include <cmath>

using namespace sluice;

TEST(HydrostaticTank, BottomPressureIsHydrostaticAfterSettling) {
    cases::TestCase c("hydrostaticTank2D", "hydrostatic");
    c.set("system/controlDict", "endTime", "10");       // 10.5 sqrt(H/g): the start-up waves have decayed
    c.set("system/controlDict", "writeInterval", "5");
    c.generate<2>();
    ASSERT_EQ(c.run(), 0) << c.log();
    const auto state = c.latest<2>();
    ASSERT_NEAR(state.info.time, 10.0, 1e-9);

    const double rho0 = 1000, g = 1, H = 0.9, dx = 0.03;
    const auto& P = state.particles;
    double sumError = 0, sumExact = 0, maxSpeed = 0;
    int bottom = 0;
    for (std::size_t i = 0; i < P.nFluid; ++i) {
        maxSpeed = std::max(maxSpeed, P.vel[i].norm());
        if (P.pos[i].y() > dx) continue;
        const double exact = rho0 * g * (H - P.pos[i].y());
        sumError += P.p[i] - exact;
        sumExact += exact;
        ++bottom;
    }
    ASSERT_GT(bottom, 50);
    EXPECT_LT(std::abs(sumError / sumExact), 0.02) << "mean bottom pressure error " << sumError / sumExact;
    // At rest: the residual speed is small against the gravity-wave speed sqrt(g H) = 0.95.
    EXPECT_LT(maxSpeed, 0.02 * std::sqrt(g * H));
}
