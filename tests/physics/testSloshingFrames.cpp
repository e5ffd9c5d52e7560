// SPHERIC 10's roll solved twice: with the tank moving (sloshingTank2D, an oscillatingRotating wall) and in the
// tank's own frame (sloshingTankFrame2D, movingFrame). It is one flow seen from two frames, so the water must
// agree. Compared: the height of the surface next to each side wall, in the tank's axes, every 0.1 s over the
// ramp and most of the period after it, at h/dx = 15.5, until the water runs up the right wall (about 3.05 s):
// the tip of that jet, one or two particles, is where two runs part first (3 to 7 dx at 3.1-3.2 s).
#include "TestCase.hpp"
#include "motion/RigidMotion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

using namespace sluice;

namespace {

constexpr double dx = 0.006, tankLength = 0.9, end = 3.0;

// Per written time, the surface height (the highest particle plus dx/2) within 3 dx of the left and of the right
// wall, in the tank's axes: a moving tank's particles are turned back by its pose at that time.
std::map<long, std::pair<double, double>> wallHeights(cases::TestCase& c, const RigidMotion* tankMotion) {
    c.set("system/particleDict", "dx", fmt::format("{}", dx));
    c.set("system/controlDict", "endTime", fmt::format("{}", end));
    c.set("system/controlDict", "writeInterval", "0.1");
    c.generate<2>();
    EXPECT_EQ(c.run(), 0) << c.log();
    std::map<long, std::pair<double, double>> out;
    for (const auto& [t, name] : c.times()) {
        const auto s = c.read<2>(name);
        Mat3 back = Mat3::Identity();
        Vec3 origin = Vec3::Zero();
        if (tankMotion) {
            const RigidPose pose = tankMotion->at(t);
            back = pose.rotation.transpose();
            origin = pose.centre();
        }
        double left = 0, right = 0;
        for (std::size_t i = 0; i < s.particles.nFluid; ++i) {
            Vec3 x = Vec3::Zero();
            x.head<2>() = s.particles.pos[i];
            const Vec3 local = origin + back * (x - origin);
            if (local.x() < 3 * dx) left = std::max(left, local.y() + dx / 2);
            if (local.x() > tankLength - 3 * dx) right = std::max(right, local.y() + dx / 2);
        }
        out[std::lround(t * 10)] = {left, right};
    }
    return out;
}

} // namespace

// The surface is known to a particle spacing; the bound is half of it, on the mean of five runs of each frame whose
// gravity differs by k 1e-9 relative (k = 0-4: the same case to nine digits, every rounding different). The highest
// particle by a wall is one particle, whose place parts at round-off: one run's largest difference ranged over
// 0.24-0.56 dx in the five (one run gave 0.65 dx while the frame's continuity equation took the world's g in its
// hydrostatic correction). The roll moves the surface by 17 dx at the walls.
TEST(SloshingFrames, MovingTankAndTankFrameGiveTheSameSurface) {
    const auto motion = readMotion(Dict::parse("{ type: oscillatingRotating, origin: [0.45, 0], amplitude: 4, "
                                               "period: 1.6295, rampTime: 1.6295 }", "constant/physicalProperties"), 2);
    constexpr int runs = 5;
    double meanWorst = 0, range = 0;
    for (int k = 0; k < runs; ++k) {
        const std::string gravity = fmt::format("[0, {:.12g}]", -9.81 * (1 + 1e-9 * k));
        cases::TestCase moving("sloshingTank2D", fmt::format("sloshingMoving{}", k)),
            frame("sloshingTankFrame2D", fmt::format("sloshingFrame{}", k));
        for (auto* c : {&moving, &frame}) c->set("constant/physicalProperties", "gravity", gravity);
        const auto a = wallHeights(moving, motion.get()), b = wallHeights(frame, nullptr);
        ASSERT_EQ(a.size(), b.size());
        double worst = 0;
        for (const auto& [t, h] : a) {
            const auto& g = b.at(t);
            worst = std::max({worst, std::abs(h.first - g.first), std::abs(h.second - g.second)});
            range = std::max({range, std::abs(h.first - 0.093), std::abs(h.second - 0.093)});
            if (k == 0)
                std::cout << fmt::format("t = {:.1f}: left {:.4f} / {:.4f}, right {:.4f} / {:.4f} m (moving / frame)\n",
                                         0.1 * static_cast<double>(t), h.first, g.first, h.second, g.second);
        }
        std::cout << fmt::format("run {} (gravity {}): largest difference {:.4f} m = {:.2f} dx\n", k, gravity, worst,
                                 worst / dx);
        meanWorst += worst / runs;
    }
    std::cout << fmt::format("mean of the {} runs' largest differences {:.2f} dx; the surface moves by up to {:.4f} m "
                             "at the walls\n", runs, meanWorst / dx, range);
    EXPECT_GT(range, 3 * dx) << "the roll must move the surface at the walls by several spacings";
    EXPECT_LT(meanWorst, 0.5 * dx);
}
