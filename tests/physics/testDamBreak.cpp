// A short dam break (2H x H column, H = 0.6 m, H/dx = 30) to t = 0.3 s: the surge front moves downstream, no
// faster than Ritter's shallow-water front speed 2 sqrt(g H), and every particle stays inside the tank.
#include "TestCase.hpp"

#include <cmath>

using namespace sluice;

TEST(DamBreak, FrontMovesAndParticlesStayInTheTank) {
    cases::TestCase c("damBreak2D", "damBreak");
    c.set("system/particleDict", "dx", "0.02");
    c.set("system/controlDict", "endTime", "0.3");
    c.set("system/controlDict", "writeInterval", "0.1");
    c.generate<2>();
    ASSERT_EQ(c.run(), 0) << c.log();

    const double g = 9.81, H = 0.6, L = 3.22, top = 1.8;
    double previous = 0;
    for (const auto& [t, name] : c.times()) {
        const auto state = c.read<2>(name);
        const auto& P = state.particles;
        double front = 0;
        for (std::size_t i = 0; i < P.nFluid; ++i) {
            front = std::max(front, P.pos[i].x());
            ASSERT_TRUE(P.pos[i].x() > 0 && P.pos[i].x() < L && P.pos[i].y() > 0 && P.pos[i].y() < top)
                << "particle " << P.id[i] << " at " << P.pos[i].transpose() << " left the tank at t = " << t;
        }
        EXPECT_GE(front, previous - 1e-12) << "front receded at t = " << t;
        EXPECT_LE(front - 2 * H, 2 * std::sqrt(g * H) * t + 0.02) << "front faster than Ritter's at t = " << t;
        previous = front;
    }
    EXPECT_GT(previous - 2 * H, 0.3) << "the front hardly moved";
    EXPECT_GE(c.times().size(), 4u);
}
