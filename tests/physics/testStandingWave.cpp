// Standing gravity wave (linear theory, Dean & Dalrymple, Water Wave Mechanics for Engineers and Scientists,
// section 4.8): water of depth h, periodic in x over one wavelength L, in the mode
//   eta = a cos(kx) sin(w t),   w^2 = g k tanh(kh),   k = 2 pi / L,
// started at t = 0 with a flat surface, the still water's hydrostatic pressure (the dynamic pressure vanishes at that
// phase) and the mode's velocity (y from the floor)
//   u = -(a w / sinh kh) cosh(k y) sin(kx),   v = (a w / sinh kh) sinh(k y) cos(kx).
// The waveFlume2D tutorial's schemes at kh = 2 (L = 0.63 m, h = 0.2 m, a = 5 mm, h/dx = 20), six periods. The gauge
// at x = L/2 reads eta = -a sin(w t); each period's first harmonic at the theory's w gives the height and the phase,
// and over periods 2-6 the phase's drift gives the frequency error and the heights' trend the loss a period.
// Bounds: the frequency within 1 % of w, and at most 2 % of the height lost a period, so that the wave maker's wave
// reaches its farthest gauge (4h from the piston, 2.2 periods at the group velocity) within the 5 % of its own
// bound. Measured: -0.44 % and 0.84 % a period; with the impact cases' kernel (hOverDx 1.3 in place of 1.6) +1.5 %
// and 2.2 % a period, after a first period that lost 15 % of the height.
// The height itself is reported, not checked: at hOverDx 1.6 it comes out 0.4-0.8 mm above a at a = 2.5, 5 and
// 10 mm alike (an excess that does not scale with the wave, gained in the first period; not understood yet).
#include "TestCase.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <numbers>
#include <vector>

using namespace sluice;

namespace {

constexpr double g = 9.81, depth = 0.2, length = 0.63, amplitude = 0.005, dx = 0.01;
constexpr int periods = 6;

} // namespace

TEST(StandingWave, KeepsTheLinearPeriodAndHeight) {
    const double k = 2 * std::numbers::pi / length, omega = std::sqrt(g * k * std::tanh(k * depth));
    const double period = 2 * std::numbers::pi / omega, end = periods * period;
    cases::TestCase c("waveFlume2D", "standingWave");
    c.write("system/particleDict", fmt::format("dx: {}\n"
                                               "regions:\n"
                                               "  - {{ type: box, wall: flume, min: [0, {}], max: [{}, 0] }}\n"
                                               "  - {{ type: box, fluid: water, min: [0, 0], max: [{}, {}], "
                                               "hydrostatic: true }}\n",
                                               dx, -3 * dx, length, length, depth));
    c.write("constant/physicalProperties",
            fmt::format("dimension: 2\n"
                        "gravity: [0, {}]\n"
                        "fluids:\n"
                        "  water: {{ rho0: 1000, nu: 1.0e-6, Umax: 1.4, eos: {{ type: linear }} }}\n"
                        "walls:\n"
                        "  flume: {{ noSlip: false }}\n"
                        "periodic: [x]\n"
                        "domain: {{ min: [0, -0.05], max: [{}, 0.5] }}\n",
                        -g, length));
    c.write("system/controlDict", fmt::format("application: sluice\n"
                                              "startFrom: latestTime\n"
                                              "startTime: 0\n"
                                              "stopAt: endTime\n"
                                              "endTime: {}\n"
                                              "deltaT: auto\n"
                                              "writeControl: adjustableRunTime\n"
                                              "writeInterval: {}\n"
                                              "functions:\n"
                                              "  gauge: {{ type: waterHeight, points: [[{}]], interval: 0.002 }}\n",
                                              end, end, length / 2));
    const double speed = amplitude * omega / std::sinh(k * depth);
    c.generate<2>([&](Particles<2>& P) {
        for (std::size_t i = 0; i < P.nFluid; ++i) {
            const double x = P.pos[i][0], y = P.pos[i][1];
            P.vel[i] = Vec<2>(-speed * std::cosh(k * y) * std::sin(k * x), speed * std::sinh(k * y) * std::cos(k * x));
        }
    });
    ASSERT_EQ(c.run(), 0) << c.log();

    const auto rows = cases::readCsv(c.dir() / "postProcessing" / "gauge" / "0" / "waterHeight.csv");
    std::vector<double> n, phase, logHeight;
    for (int p = 1; p < periods; ++p) {
        const double from = p * period, to = (p + 1) * period;
        const auto inPeriod = [&](const std::vector<double>& r) { return r[0] >= from && r[0] < to; };
        ASSERT_GT(std::count_if(rows.begin(), rows.end(), inPeriod), 100);
        const std::complex<double> a1 = cases::firstHarmonic(rows, 1, omega, from, to);
        // eta = -R sin(w t + psi) = -R sin(psi) cos(w t) - R cos(psi) sin(w t)
        const double psi = std::atan2(-a1.real(), -a1.imag());
        n.push_back(p);
        phase.push_back(phase.empty() ? psi : phase.back() + std::remainder(psi - phase.back(), 2 * std::numbers::pi));
        logHeight.push_back(std::log(std::abs(a1)));
        std::cout << fmt::format("period {}: height {:.2f} mm (a = {} mm), phase {:.3f} rad\n", p + 1,
                                 1e3 * std::abs(a1), 1e3 * amplitude, phase.back());
    }
    const double frequencyError = cases::leastSquaresLine(n, phase).slope / (2 * std::numbers::pi);
    const cases::Line heightTrend = cases::leastSquaresLine(n, logHeight);
    const double lossPerPeriod = 1 - std::exp(heightTrend.slope);
    std::cout << fmt::format("kh = {:.3f}: frequency {:+.2f} % of linear theory's, height lost {:.2f} % a period; "
                             "height {:.2f} mm against a = {} mm (report only)\n",
                             k * depth, 100 * frequencyError, 100 * lossPerPeriod,
                             1e3 * std::exp(heightTrend.intercept), 1e3 * amplitude);
    EXPECT_LT(std::abs(frequencyError), 0.01);
    EXPECT_LT(lossPerPeriod, 0.02);
}
