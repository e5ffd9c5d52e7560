// The body force from a table (effects: { bodyForceTable }), as nanoFluidX drives a sloshing tank in its own frame:
// still water under gravity g and a constant lateral body force a settles with its free surface tilted, at the
// slope a / g of the surface normal to the effective gravity (a, -g) (hydrostatics: p = rho (a x - g y) + C).
// The force is ramped on over four sloshing periods (cosine ramp, linearly interpolated between the table's
// rows) so that the first mode is hardly excited, then held; the slope is averaged over one more period.
#include "TestCase.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <map>

using namespace sluice;

namespace {

// The least-squares slope of the highest fluid particle of each lattice column against x, over x in [lo, hi].
double surfaceSlope(const Particles<2>& P, double dx, double lo, double hi) {
    std::map<long, Vec<2>> top;
    for (std::size_t i = 0; i < P.nFluid; ++i) {
        const long column = std::lround(std::floor(P.pos[i].x() / dx));
        auto [it, added] = top.emplace(column, P.pos[i]);
        if (!added && P.pos[i].y() > it->second.y()) it->second = P.pos[i];
    }
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& [column, x] : top) {
        if (x.x() < lo || x.x() > hi) continue;
        n += 1, sx += x.x(), sy += x.y(), sxx += x.x() * x.x(), sxy += x.x() * x.y();
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

} // namespace

TEST(BodyForceTable, ConstantLateralForceTiltsTheSurfaceToSlopeAOverG) {
    // The hydrostatic tank: 2 x 1.2, water H = 0.9, g = 1, Re = 100, dx = 0.03.
    const double g = 1, a = 0.1 * g, L = 2, H = 0.9, dx = 0.03;
    const double k = M_PI / L, period = 2 * M_PI / std::sqrt(g * k * std::tanh(k * H));   // first mode: 5.3
    const double ramp = 4 * period, hold = ramp + 1.5 * period;
    std::string table = "t, ax, ay\n";
    for (int r = 0; r <= 40; ++r) {
        const double t = ramp * r / 40.0;
        table += fmt::format("{:.9g}, {:.9g}, 0\n", t, 0.5 * a * (1 - std::cos(M_PI * t / ramp)));
    }
    cases::TestCase c("hydrostaticTank2D", "bodyForceTable");
    c.write("constant/acceleration.csv", table);
    c.append("constant/physicalProperties", "effects:\n  bodyForceTable: { file: constant/acceleration.csv }\n");
    c.set("system/controlDict", "endTime", fmt::format("{:.6g}", hold + period));
    c.set("system/controlDict", "writeInterval", fmt::format("{:.6g}", period / 10));
    c.generate<2>();
    ASSERT_EQ(c.run(), 0) << c.log();
    ASSERT_NE(c.log().find("bodyForceTable"), std::string::npos) << "the effect does not run";

    // Away from the side walls, where the no-slip walls hold the contact line back.
    double sum = 0;
    int n = 0;
    for (const auto& [t, name] : c.times()) {
        if (t < hold - 1e-9) continue;
        sum += surfaceSlope(c.read<2>(name).particles, dx, 0.2, L - 0.2);
        ++n;
    }
    ASSERT_GE(n, 10);
    const double slope = sum / n;
    std::cout << "mean surface slope " << slope << " against a / g = " << a / g << " (" << n << " times)\n";
    EXPECT_NEAR(slope, a / g, 0.02 * a / g) << "mean surface slope over " << n << " times";
}
