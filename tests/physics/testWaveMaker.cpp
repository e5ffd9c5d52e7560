// Piston wave maker (Biesel & Suquet 1951; Dean & Dalrymple, Water Wave Mechanics for Engineers and Scientists,
// section 6.2): a piston moving as x = S/2 sin(w t) in water of depth h makes, once its evanescent modes have died
// out (within about 2h), a progressive wave of height
//   H = S 2 (cosh 2kh - 1) / (sinh 2kh + 2kh),   k from w^2 = g k tanh kh.
// Two kh, with the waveFlume2D tutorial's schemes and its gauges at 2h, 3h and 4h:
// - kh = 1: the tutorial as it is (S/h = 0.1, h/dx = 20), over three periods from t = 2.1 s (the ramp and the wave
//   front have passed the gauges) to 5.18 s (the wave reflected at the far end arrives after 5.2 s);
// - kh = 2 (T = 0.646 s, S/h = 0.05, h/dx = 40, a 2.5 m flume), over four periods from t = 3.1 s; the reflected
//   wave, at the group velocity 0.56 m/s, is back at the gauges after 8 s. Six times the cost of kh = 1: long.
// The height is the first harmonic at the piston's frequency, 2 |a1| by least squares: the surface's particle
// noise (1-2 mm, a tenth of H) and the second harmonic bias max - min, not a1. The gauges' mean must lie within 5 %
// of Biesel (the bound), each gauge within 8 % (their spread between runs that differ only in the
// particles' order in memory is 4 %).
#include "TestCase.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

using namespace sluice;

namespace {

constexpr double g = 9.81, depth = 0.2;

// k h from the dispersion relation w^2 = g k tanh(k h), by Newton's method from the deep-water k.
double waveNumberTimesDepth(double omega) {
    double k = omega * omega / g;
    for (int n = 0; n < 50; ++n) {
        const double t = std::tanh(k * depth), f = g * k * t - omega * omega;
        k -= f / (g * t + g * k * depth * (1 - t * t));
    }
    return k * depth;
}

double bieselHeightOverStroke(double kh) {
    return 2 * (std::cosh(2 * kh) - 1) / (std::sinh(2 * kh) + 2 * kh);
}

// The first harmonic's height 2 |a1| of each gauge's column over [from, from + periods T).
std::vector<double> firstHarmonicHeights(const std::filesystem::path& csv, double period, double from, double periods) {
    const auto rows = cases::readCsv(csv);
    const double omega = 2 * std::numbers::pi / period, to = from + periods * period;
    std::vector<double> heights;
    for (std::size_t c = 1; !rows.empty() && c < rows.front().size(); ++c)
        heights.push_back(2 * std::abs(cases::firstHarmonic(rows, c, omega, from, to)));
    return heights;
}

// Runs the case in c and checks its gauges against Biesel's height for a piston of the given stroke and period.
void expectBieselHeights(cases::TestCase& c, double stroke, double period, double from, double periods) {
    c.generate<2>();
    ASSERT_EQ(c.run(), 0) << c.log();
    const double kh = waveNumberTimesDepth(2 * std::numbers::pi / period), H = bieselHeightOverStroke(kh) * stroke;
    const auto heights = firstHarmonicHeights(c.dir() / "postProcessing" / "gauges" / "0" / "waterHeight.csv",
                                              period, from, periods);
    ASSERT_EQ(heights.size(), 3u);
    double mean = 0;
    for (std::size_t k = 0; k < heights.size(); ++k) {
        std::cout << fmt::format("kh = {:.3f}: gauge {} H = {:.5f} m, Biesel {:.5f} m ({:.3f})\n", kh, k, heights[k], H,
                                 heights[k] / H);
        EXPECT_NEAR(heights[k] / H, 1, 0.08);
        mean += heights[k] / static_cast<double>(heights.size());
    }
    EXPECT_NEAR(mean / H, 1, 0.05);
}

} // namespace

TEST(WaveMaker, PistonWaveHeightIsBieselsAtKh1) {
    cases::TestCase c("waveFlume2D", "waveMakerKh1");
    c.set("system/controlDict", "endTime", "5.2");
    c.set("system/controlDict", "writeInterval", "5.2");
    expectBieselHeights(c, 0.02, 1.028013, 2.1, 3);   // the tutorial's stroke and period
}

TEST(WaveMakerLong, PistonWaveHeightIsBieselsAtKh2) {
    cases::TestCase c("waveFlume2D", "waveMakerKh2");
    c.set("system/controlDict", "endTime", "5.7");
    c.set("system/controlDict", "writeInterval", "5.7");
    c.write("system/particleDict",
            "dx: 0.005\n"
            "regions:\n"
            "  - { type: tank, wall: flume, min: [-0.1, 0], max: [2.5, 0.4], layers: 3, open: [xmin, ymax] }\n"
            "  - { type: box, fluid: water, min: [0, 0], max: [2.5, 0.2], hydrostatic: true }\n"
            "  - { type: box, wall: paddle, min: [-0.03, 0], max: [0, 0.4] }\n");
    c.write("constant/physicalProperties",
            "dimension: 2\n"
            "gravity: [0, -9.81]\n"
            "fluids:\n"
            "  water: { rho0: 1000, nu: 1.0e-6, Umax: 1.4, eos: { type: linear } }\n"
            "walls:\n"
            "  flume: { noSlip: false }\n"
            "  paddle: { noSlip: false, motion: { type: oscillatingLinear, amplitude: [0.005, 0], period: 0.646104, "
            "rampTime: 0.646104 } }\n");
    expectBieselHeights(c, 0.01, 0.646104, 3.1, 4);   // omega^2 = g k tanh(kh) with kh = 2
}
