// Stokes' second problem: the water above a plate oscillating along itself at U0 cos(w t + phi) carries the damped
// shear wave u = U0 exp(-k y) cos(w t + phi - k y), k = sqrt(w / 2 nu) (Stokes 1851; Landau & Lifshitz, Fluid
// Mechanics, section 24). The plate is a wall body with an oscillatingLinear motion, so this checks that a moving
// body's velocity reaches the fluid through the no-slip viscous term, with its phase. The layer is H = 6 / k deep
// under a slip lid and starts at rest, so the reference is the layer's exact solution from rest: the periodic
// part Re[U0 e^{i(w t + phi)} cosh(q (H - y)) / cosh(q H)], q = (1 + i) k, plus the start-up transient
// sum_n b_n sin(l_n y) exp(-nu l_n^2 t), l_n = (n + 1/2) pi / H, that cancels it at t = 0. The transient's slowest
// mode (nu l_0^2 = 0.22 / s) is a drift of a few per cent of U0 that the plain formula would miss. The plate starts
// at rest (phi = pi/2); the profile is compared over the fourth period, within 3 % of U0 (the bound).
// Periodic along x, no gravity.
#include "TestCase.hpp"

#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <map>
#include <numbers>
#include <vector>

using namespace sluice;

namespace {

// The exact u(y, t) of a layer 0 < y < H at rest at t = 0, its wall at y = 0 moving at U0 cos(w t + phi) from
// then on, and a slip lid at y = H.
class OscillatingLayer {
public:
    OscillatingLayer(double U0, double omega, double phase, double nu, double H) :
        U0_(U0), omega_(omega), phase_(phase), nu_(nu), H_(H), q_(std::sqrt(omega / (2 * nu)) * std::complex<double>(1, 1)) {
        // b_n = -(2 / H) int_0^H u_periodic(y, 0) sin(l_n y) dy, by Simpson's rule on 4000 intervals.
        const int m = 4000;
        for (int n = 0; n < 60; ++n) {
            const double l = (n + 0.5) * std::numbers::pi / H;
            double sum = 0;
            for (int j = 0; j <= m; ++j) {
                const double y = H * j / m, w = j == 0 || j == m ? 1 : j % 2 ? 4 : 2;
                sum += w * periodic(y, 0) * std::sin(l * y);
            }
            modes_.push_back({l, -2 / H * sum * H / (3.0 * m)});
        }
    }
    double periodic(double y, double t) const {
        const std::complex<double> i(0, 1);
        return U0_ * std::real(std::exp(i * (omega_ * t + phase_)) * std::cosh(q_ * (H_ - y)) / std::cosh(q_ * H_));
    }
    double operator()(double y, double t) const {
        double u = periodic(y, t);
        for (const auto& [l, b] : modes_) u += b * std::sin(l * y) * std::exp(-nu_ * l * l * t);
        return u;
    }

private:
    double U0_, omega_, phase_, nu_, H_;
    std::complex<double> q_;
    std::vector<std::pair<double, double>> modes_;
};

} // namespace

TEST(StokesSecondProblem, OscillatingPlateGivesTheDampedShearWave) {
    constexpr double pi = std::numbers::pi;
    const double period = 1, omega = 2 * pi / period, nu = 1e-4, U0 = 1e-3, phase = pi / 2;
    const double k = std::sqrt(omega / (2 * nu)), depth = 1 / k;   // 5.6 mm
    const double dx = depth / 8, length = 8 * dx, H = 6 * depth;
    cases::TestCase c("hydrostaticTank2D", "stokesSecondProblem");
    c.write("constant/physicalProperties",
            fmt::format("dimension: 2\ngravity: [0, 0]\nfluids:\n  water: {{ rho0: 1000, nu: {}, Umax: {}, eos: {{ type: linear }} }}\n"
                        "walls:\n  plate: {{ noSlip: true, motion: {{ type: oscillatingLinear, amplitude: [{}, 0], "
                        "period: {}, phase: {} }} }}\n  lid: {{ noSlip: false }}\n"
                        "periodic: [x]\ndomain: {{ min: [0, {}], max: [{}, {}] }}\n",
                        nu, U0, U0 / omega, period, phase, -4 * dx, length, H + 4 * dx));
    c.write("system/particleDict",
            fmt::format("dx: {}\nregions:\n  - {{ type: box, wall: plate, min: [0, {}], max: [{}, 0] }}\n"
                        "  - {{ type: box, wall: lid, min: [0, {}], max: [{}, {}] }}\n"
                        "  - {{ type: box, fluid: water, min: [0, 0], max: [{}, {}] }}\n",
                        dx, -3 * dx, length, H, length, H + 3 * dx, length, H));
    c.write("system/sphSchemes", "interaction: { scheme: riemann, limiter: lowDissipation, eta: 3 }\n"
                                 "kernel: { type: wendlandC2, hOverDx: 1.3 }\ndensityFilter: { type: none }\n"
                                 "timeStepping: { scheme: dualCriteria }\n");
    c.set("system/controlDict", "endTime", fmt::format("{}", 4 * period));
    c.set("system/controlDict", "writeInterval", fmt::format("{}", period / 10));
    c.generate<2>();
    ASSERT_EQ(c.run(), 0) << c.log();
    ASSERT_NE(c.log().find("plate: oscillatingLinear"), std::string::npos) << "the log names the plate's motion";

    const OscillatingLayer layer(U0, omega, phase, nu, H);
    for (double y = 0; y <= H; y += H / 50)   // the reference starts from rest
        ASSERT_LT(std::abs(layer(y, 0)), 1e-3 * U0) << "y = " << y;
    double worst = 0, worstY = 0, worstT = 0;
    int times = 0;
    for (const auto& [t, name] : c.times()) {
        if (t < 3 * period + 1e-9) continue;
        const auto s = c.read<2>(name);
        std::map<long, std::pair<double, int>> rows;   // u summed over each lattice row
        for (std::size_t i = 0; i < s.particles.nFluid; ++i) {
            auto& row = rows[std::lround(std::floor(s.particles.pos[i].y() / dx))];
            row.first += s.particles.vel[i].x();
            ++row.second;
        }
        for (const auto& [r, sum] : rows) {
            const double y = (static_cast<double>(r) + 0.5) * dx;
            const double exact = layer(y, t);
            const double error = std::abs(sum.first / sum.second - exact) / U0;
            if (error > worst) worst = error, worstY = y, worstT = t;
        }
        ++times;
    }
    ASSERT_GE(times, 10);
    std::cout << "largest |u - u_exact| / U0 over the fourth period: " << worst << " at y = " << worstY / depth
              << " / k, t = " << worstT << " s\n";
    EXPECT_LT(worst, 0.03);
}
