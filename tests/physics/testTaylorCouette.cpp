// Taylor-Couette flow: water between an inner cylinder of radius R1 turning at omega (a wall body with a rotating
// motion) and a fixed outer one of radius R2 settles to u_theta(r) = A r + B / r, A = -omega R1^2 / (R2^2 - R1^2),
// B = omega R1^2 R2^2 / (R2^2 - R1^2) (laminar, Re = omega R1 (R2 - R1) / nu = 10; e.g. Landau & Lifshitz, Fluid
// Mechanics, section 18). The walls are the particle lattice near each circle, so a wall's surface is known to
// about dx/2; the profile is compared in rings one dx wide between the cylinders, once the start is past: a ramp
// of 0.5 s, several viscous times (R2 - R1)^2 / (pi^2 nu) = 1 s, and a slower swing of up to 2 % of omega R1 over
// t = 5-8 (likely the sheared lattice rearranging).
// The annulus is closed, so the density is the summation density (densitySummation, the scheme for flows without
// a free surface). The water expands into the gaps that the lattice leaves along the curved walls: the mean density
// settles 1.6-2.1 % under rho0 at 32-48 across (3 % at 16), which costs 1600-2100 Pa at c0 = 10 m/s. The
// background pressure of 3000 Pa keeps the pressure at the inner cylinder positive over that and the centrifugal
// rise across the gap (220 Pa). With 1000 Pa it fell to zero there and the water left the cylinder (at 32 across
// the error grew to 2.8 % by t = 14). The continuity density (no summation) lost contact there even with 3000 Pa
// at 16 and 24 across (the error grew to 15 % and 1.7 % by t = 12).
#include "TestCase.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <vector>

using namespace sluice;

namespace {

struct Profile {
    double worst = 0, worstR = 0;   // the largest |u_theta - exact| / (omega R1), and where
    int rings = 0;
    double innerTorque = 0, outerTorque = 0;   // Mz of the fluid on each cylinder, mean over the last second
};

// The mean of column `column` of postProcessing/<name>/0/forces.csv over the rows with t >= from.
double meanOf(const cases::TestCase& c, const std::string& name, std::size_t column, double from) {
    double sum = 0;
    int n = 0;
    for (const auto& row : cases::readCsv(c.dir() / "postProcessing" / name / "0" / "forces.csv"))
        if (row.size() > column && row[0] >= from - 1e-9) sum += row[column], ++n;
    return n ? sum / n : std::nan("");
}

// viscousTerm: the sphSchemes choice of the laminar pair term, morris or central.
Profile taylorCouette(int cellsAcrossGap, const std::string& viscousTerm = "morris") {
    const double R1 = 1, R2 = 2, omega = 1, nu = 0.1, dx = (R2 - R1) / cellsAcrossGap, end = 12;
    cases::TestCase c("hydrostaticTank2D", fmt::format("taylorCouette{}{}", viscousTerm, cellsAcrossGap));
    c.write("constant/physicalProperties",
            fmt::format("dimension: 2\ngravity: [0, 0]\nfluids:\n  water: {{ rho0: 1000, nu: {}, Umax: {}, eos: {{ type: linear, pBackground: 3000 }} }}\n"
                        "walls:\n  inner: {{ motion: {{ type: rotating, origin: [0, 0], omega: {}, rampTime: 0.5 }} }}\n"
                        "  outer: {{}}\n", nu, omega * R1, omega));
    c.write("system/particleDict",
            fmt::format("dx: {}\nregions:\n  - {{ type: sphere, fluid: water, centre: [0, 0], radius: {} }}\n"
                        "  - {{ type: sphere, wall: inner, centre: [0, 0], radius: {}, layers: 4, side: inside }}\n"
                        "  - {{ type: sphere, wall: outer, centre: [0, 0], radius: {}, layers: 4, side: outside }}\n",
                        dx, R2, R1, R2));
    c.write("system/sphSchemes", "interaction: { scheme: riemann, limiter: lowDissipation, eta: 3 }\n"
                                 "kernel: { type: wendlandC2, hOverDx: 1.3 }\ndensityFilter: { type: none }\n"
                                 "timeStepping: { scheme: dualCriteria }\ndensitySummation: true\nviscousTerm: " +
                                     viscousTerm + "\n");
    c.set("system/controlDict", "endTime", fmt::format("{}", end));
    c.set("system/controlDict", "writeInterval", "0.25");
    c.append("system/controlDict", "functions:\n  inner: { type: forces, body: inner, CofR: [0, 0], interval: 0.05 }\n"
                                   "  outer: { type: forces, body: outer, CofR: [0, 0], interval: 0.05 }\n");
    c.generate<2>();
    EXPECT_EQ(c.run(), 0) << c.log();

    // u_theta averaged over rings and over the last second.
    std::map<long, std::pair<double, int>> rings;
    for (const auto& [t, name] : c.times()) {
        if (t < end - 1 - 1e-9) continue;
        const auto s = c.read<2>(name);
        for (std::size_t i = 0; i < s.particles.nFluid; ++i) {
            const Vec<2>& x = s.particles.pos[i];
            const double r = x.norm(), utheta = (x.x() * s.particles.vel[i].y() - x.y() * s.particles.vel[i].x()) / r;
            auto& ring = rings[std::lround(std::floor((r - R1) / dx))];
            ring.first += utheta;
            ++ring.second;
        }
    }
    const double A = -omega * R1 * R1 / (R2 * R2 - R1 * R1), B = omega * R1 * R1 * R2 * R2 / (R2 * R2 - R1 * R1);
    Profile p;
    p.innerTorque = meanOf(c, "inner", 3, end - 1);
    p.outerTorque = meanOf(c, "outer", 3, end - 1);
    for (const auto& [k, sum] : rings) {
        if (k < 0 || k >= cellsAcrossGap) continue;
        const double r = R1 + (static_cast<double>(k) + 0.5) * dx, exact = A * r + B / r;
        const double error = std::abs(sum.first / sum.second - exact) / (omega * R1);
        if (error > p.worst) p.worst = error, p.worstR = r;
        ++p.rings;
    }
    return p;
}

// The torque per metre of depth, 4 pi mu omega R1^2 R2^2 / (R2^2 - R1^2), against the forces function's moment on
// each cylinder: report only, as Morris' viscous term does not conserve angular momentum (DESIGN.md, walls).
void reportProfile(int across, const Profile& p) {
    const double torque = 4 * std::numbers::pi * 1000 * 0.1 * 1 * 1 * 4 / 3.0;
    std::cout << fmt::format("(R2 - R1) / dx = {}: largest |u_theta - exact| / (omega R1) = {:.4f} at r = {:.3f}; "
                             "torque on the inner cylinder {:.1f}, on the outer {:.1f} N m/m, exact -+{:.1f} "
                             "(report only)\n", across, p.worst, p.worstR, p.innerTorque, p.outerTorque, torque);
}

} // namespace

// The profile within the 2 % of omega R1 at 32 across (measured 1.2 % over t 11-12).
TEST(TaylorCouette, RotatingInnerCylinderProfileIsTheCouetteSolution) {
    const Profile p = taylorCouette(32);
    reportProfile(32, p);
    EXPECT_GE(p.rings, 31);
    EXPECT_LT(p.worst, 0.02) << "the profile within 2 % of omega R1 at 32 across (measured 1.2 %)";
}

// Long (4 times the run above): within 2 % at two resolutions, and the error falls at least as dx (measured 1.2 %
// at (R2 - R1) / dx = 32, 0.3 % at 48; 2.0 % at 16 and 1.3 % at 24).
TEST(TaylorCouetteLong, RotatingInnerCylinderProfileConvergesToTheCouetteSolution) {
    const Profile coarse = taylorCouette(32), fine = taylorCouette(48);
    reportProfile(32, coarse);
    reportProfile(48, fine);
    EXPECT_GE(coarse.rings, 31);
    EXPECT_GE(fine.rings, 47);
    EXPECT_LT(coarse.worst, 0.02) << "the profile within 2 % of omega R1 at 32 across (measured 1.2 %)";
    EXPECT_LT(fine.worst, 0.02) << "the profile within 2 % of omega R1 at 48 across (measured 0.3 %)";
    EXPECT_LT(fine.worst, 32.0 / 48.0 * coarse.worst) << "the error must fall at least as dx";
}

// The torque per metre of depth on each cylinder, 4 pi mu omega R1^2 R2^2 / (R2^2 - R1^2) (the inner one driving,
// the outer one held), from the forces function, with the central viscous term, whose pair force has no moment
// (Morris' gives 1294-1300 N m/m on the inner and 1882-1923 on the outer at 32 and 48 across: 23 % under, 12-15 %
// over). Measured 1714 and 1755 at 24
// across, 1761 and 1744 at 32 (2-5 % over). The bound, 10 %: a wall's surface is known to dx/2, and moving R1 by
// dx/2 moves the exact torque by (2 / R1 + 2 R1 / (R2^2 - R1^2)) dx/2 = 5.6 % at 24 across. In steady flow the two
// torques balance, as the fluid's angular momentum does not change (measured within 3 %; bound 5 %). The profile's
// bound is 3 % here (measured 1.8 % at 24, 0.7 % at 32).
TEST(TaylorCouette, CentralViscousTermGivesTheCouetteTorque) {
    const double torque = 4 * std::numbers::pi * 1000 * 0.1 * 1 * 1 * 4 / 3.0;
    for (const int n : {24, 32}) {
        const Profile p = taylorCouette(n, "central");
        std::cout << fmt::format("(R2 - R1) / dx = {}, central viscous term: largest |u_theta - exact| / (omega R1) = "
                                 "{:.4f}; torque on the inner cylinder {:.1f}, on the outer {:.1f} N m/m, exact -+{:.1f}\n",
                                 n, p.worst, p.innerTorque, p.outerTorque, torque);
        EXPECT_NEAR(-p.innerTorque / torque, 1, 0.10) << n << " across";
        EXPECT_NEAR(p.outerTorque / torque, 1, 0.10) << n << " across";
        EXPECT_LT(std::abs(p.innerTorque + p.outerTorque) / torque, 0.05) << n << " across";
        EXPECT_LT(p.worst, 0.03) << n << " across";
    }
}
