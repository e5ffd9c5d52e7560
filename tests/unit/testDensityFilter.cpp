// The density corrections, run through a Simulation as the solver runs them:
//   instant (0th-order Shepard)  rho_i = sum_j m_j W_ij / sum_j V_j W_ij
//   incremental                  rho_i = sum_j m_j W_ij / min(1, sum_j (m_j / rho*_j) W_ij)
// with j over the fluid neighbours and i itself, walls excluded; and Zhang's free-surface reinitialisation
//   rho_i = rho_sum + max(0, rho* - rho_sum) rho0 / rho*,  rho_sum = sum_j m_j W_ij / S (walls counted at rho0,
//   S the kernel's sum over a full lattice of the case's spacing).
// Each is checked on a perfect lattice (periodic, so every particle has full support) and against the formula
// evaluated independently here, by brute force over all particles.
#include "core/Simulation.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace sluice;

namespace {

constexpr double rho0 = 1000.0;

CaseSetup makeSetup(double dx, KernelType kernel, double hOverDx) {
    CaseSetup s;
    s.physics.dimension = 2;
    s.physics.fluids = {{.name = "water", .rho0 = rho0, .nu = 0, .eos = EosType::linear, .c0 = 20.0}};
    s.physics.gravity = {0, 0, 0};
    s.schemes.kernel = kernel;
    s.schemes.hOverDx = hOverDx;
    s.dx = dx;
    return s;
}

void makePeriodic(CaseSetup& s, Box<2>& grid, std::array<bool, 2> axes) {
    grid.periodic = axes;
    s.physics.periodic = {axes[0], axes[1], false};
    s.physics.domainMin = std::array<double, 3>{grid.lo[0], grid.lo[1], 0};
    s.physics.domainMax = std::array<double, 3>{grid.hi[0], grid.hi[1], 0};
}

Effect<2>& effectNamed(const Simulation<2>& sim, const std::string& name) {
    for (const auto& e : sim.effects())
        if (e->name() == name) return *e;
    throw std::runtime_error("the simulation has no effect '" + name + "'");
}

// Runs the correction the way Simulation::advance does: refresh the lists (this also reorders by cell), then
// filterDensity. Returns rho by particle id.
std::map<std::int64_t, double> corrected(const CaseSetup& setup, const Particles<2>& particles, const Box<2>& grid,
                                         const std::string& effect) {
    Simulation<2> sim(setup, particles, grid, 0.0, 0);
    sim.refreshNeighbours();
    effectNamed(sim, effect).filterDensity(sim, {});
    const auto& P = sim.particles();
    std::map<std::int64_t, double> rho;
    for (std::size_t i = 0; i < P.nFluid; ++i) rho[P.id[i]] = P.rho[i];
    // Pressure follows the corrected density.
    for (std::size_t i = 0; i < P.nFluid; ++i)
        EXPECT_DOUBLE_EQ(P.p[i], sim.eosOf(i).pressure(P.rho[i])) << "particle id " << P.id[i];
    return rho;
}

// A lattice of n x n fluid particles of spacing dx filling the unit square, mass rho0 dx^2, density rho.
Particles<2> lattice(int nx, int ny, double dx, double rho) {
    Particles<2> P;
    P.layOut(static_cast<std::size_t>(nx * ny), 0);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const std::size_t k = static_cast<std::size_t>(j * nx + i);
            P.pos[k] = Vec<2>((i + 0.5) * dx, (j + 0.5) * dx);
            P.rho[k] = rho;
            P.mass[k] = rho0 * dx * dx;
            P.id[k] = static_cast<std::int64_t>(k);
        }
    return P;
}

Box<2> unitBox() {
    Box<2> b;
    b.lo = Vec<2>(0, 0);
    b.hi = Vec<2>(1, 1);
    return b;
}

// sum_j dx^2 W(|x_i - x_j|) over an infinite lattice, i itself included: the lattice's kernel-sum, 1 + eps.
double latticeKernelSum(const Kernel& W, double dx) {
    double s = 0;
    for (int i = -6; i <= 6; ++i)
        for (int j = -6; j <= 6; ++j) s += W.W(dx * std::hypot(i, j));
    return s * dx * dx;
}

// Relative tolerance for comparing the solver's sums with the same sums taken here in another order: a few
// dozen terms of one sign, so rounding is ~1e-15; 1e-12 leaves a wide margin and still catches any wrong term.
constexpr double roundoff = 1e-12;

} // namespace

TEST(DensityFilter, InstantShepardGivesRho0OnAPerfectLattice) {
    const double dx = 0.05;
    CaseSetup s = makeSetup(dx, KernelType::wendlandC2, 1.3);
    s.schemesDict = Dict::parse("densityFilter: { type: instant, every: 1 }", "system/sphSchemes");
    Box<2> grid = unitBox();
    makePeriodic(s, grid, {true, true});
    // The kernel-sum error (1 + eps) appears in both sums and cancels in the ratio: only rounding is left.
    for (const auto& [id, rho] : corrected(s, lattice(20, 20, dx, rho0), grid, "densityFilter"))
        EXPECT_NEAR(rho, rho0, roundoff * rho0) << "particle " << id;
}

TEST(DensityFilter, InstantShepardKeepsAUniformDensity) {
    // A uniform density other than rho0 is left alone: the volumes carry it and the ratio returns it.
    const double dx = 0.05, rho = 1.013 * rho0;
    CaseSetup s = makeSetup(dx, KernelType::wendlandC2, 1.3);
    s.schemesDict = Dict::parse("densityFilter: { type: instant, every: 1 }", "system/sphSchemes");
    Box<2> grid = unitBox();
    makePeriodic(s, grid, {true, true});
    for (const auto& [id, r] : corrected(s, lattice(20, 20, dx, rho), grid, "densityFilter"))
        EXPECT_NEAR(r, rho, roundoff * rho) << "particle " << id;
}

TEST(DensityFilter, IncrementalOnALatticeWithKernelSumAboveOne) {
    // Wendland C2 at h = 1.3 dx: the lattice kernel-sum is 1 + eps with eps ~ +1e-2, so min(1, .) = 1 and the
    // filter returns the summation density rho0 (1 + eps), not rho0. That is the formula's answer; eps is taken
    // from the lattice here, so the check is exact up to rounding.
    const double dx = 0.05;
    CaseSetup s = makeSetup(dx, KernelType::wendlandC2, 1.3);
    s.schemesDict = Dict::parse("densityFilter: { type: incremental, every: 1 }", "system/sphSchemes");
    Box<2> grid = unitBox();
    makePeriodic(s, grid, {true, true});
    const double sum = latticeKernelSum(Kernel(KernelType::wendlandC2, 2, 1.3 * dx), dx);
    ASSERT_GT(sum, 1.0);   // the branch this test is about
    for (const auto& [id, rho] : corrected(s, lattice(20, 20, dx, rho0), grid, "densityFilter"))
        EXPECT_NEAR(rho, rho0 * sum, roundoff * rho0) << "particle " << id << ", eps = " << sum - 1;
}

TEST(DensityFilter, IncrementalGivesRho0OnALatticeWithKernelSumBelowOne) {
    // Cubic spline at h = 1.3 dx: the kernel-sum is 1 - 5e-5 < 1, so the sum is normalised and rho0 comes back.
    const double dx = 0.05;
    CaseSetup s = makeSetup(dx, KernelType::cubicSpline, 1.3);
    s.schemesDict = Dict::parse("densityFilter: { type: incremental, every: 1 }", "system/sphSchemes");
    Box<2> grid = unitBox();
    makePeriodic(s, grid, {true, true});
    ASSERT_LT(latticeKernelSum(Kernel(KernelType::cubicSpline, 2, 1.3 * dx), dx), 1.0);
    for (const auto& [id, rho] : corrected(s, lattice(20, 20, dx, rho0), grid, "densityFilter"))
        EXPECT_NEAR(rho, rho0, roundoff * rho0) << "particle " << id;
}

namespace {

// A hand-made cluster: fluid particles 0-7 of different masses and densities (7 is out of reach of the others),
// and two heavy wall particles next to fluid 0 and 1, which the filters must ignore.
Particles<2> handMadeCluster(double dx) {
    struct Row { double x, y, massFactor, rho; };
    const std::vector<Row> rows = {
        {0.20, 0.20, 1.00, 1000.0}, {0.28, 0.21, 0.90, 1012.0}, {0.19, 0.28, 1.10, 995.0},
        {0.27, 0.29, 1.05, 1003.0}, {0.35, 0.24, 0.80, 990.0},  {0.23, 0.36, 1.20, 1021.0},
        {0.12, 0.22, 0.95, 1007.0}, {0.58, 0.02, 1.00, 1004.0},
        // walls
        {0.20, 0.12, 5.00, 1300.0}, {0.28, 0.12, 5.00, 1300.0},
    };
    Particles<2> P;
    P.layOut(8, rows.size() - 8);
    for (std::size_t k = 0; k < rows.size(); ++k) {
        P.pos[k] = Vec<2>(rows[k].x, rows[k].y);
        P.mass[k] = rows[k].massFactor * rho0 * dx * dx;
        P.rho[k] = rows[k].rho;
        P.id[k] = static_cast<std::int64_t>(k);
        P.material[k] = 0;
    }
    return P;
}

// {sum_j m_j W_ij, sum_j m_j / rho_j W_ij} over every fluid particle j, i included (W is zero beyond 2h).
std::pair<double, double> sums(const Particles<2>& P, const Kernel& W, std::size_t i) {
    double mass = 0, volume = 0;
    for (std::size_t j = 0; j < P.nFluid; ++j) {
        const double w = W.W((P.pos[i] - P.pos[j]).norm());
        mass += P.mass[j] * w;
        volume += P.mass[j] / P.rho[j] * w;
    }
    return {mass, volume};
}

CaseSetup handMadeSetup(double dx, const std::string& filter, int every = 1) {
    CaseSetup s = makeSetup(dx, KernelType::wendlandC2, 1.3);
    s.schemesDict = Dict::parse(fmt::format("densityFilter: {{ type: {}, every: {} }}", filter, every), "system/sphSchemes");
    s.hasWalls = true;
    s.physics.walls = {{"floor", true}};
    return s;
}

Box<2> handMadeBox() {
    Box<2> b;
    b.lo = Vec<2>(0, 0);
    b.hi = Vec<2>(0.6, 0.6);
    return b;
}

} // namespace

TEST(DensityFilter, InstantMatchesTheShepardFormulaByHand) {
    const double dx = 0.1;
    const Particles<2> P = handMadeCluster(dx);
    const Kernel W(KernelType::wendlandC2, 2, 1.3 * dx);
    const auto rho = corrected(handMadeSetup(dx, "instant"), P, handMadeBox(), "densityFilter");
    ASSERT_EQ(rho.size(), P.nFluid);
    for (std::size_t i = 0; i < P.nFluid; ++i) {
        const auto [mass, volume] = sums(P, W, i);
        EXPECT_NEAR(rho.at(P.id[i]), mass / volume, roundoff * mass / volume) << "particle " << i;
    }
    // The isolated particle sees only itself: m W0 / (m / rho W0) returns its own density.
    EXPECT_NEAR(rho.at(7), P.rho[7], roundoff * P.rho[7]);
}

TEST(DensityFilter, IncrementalMatchesTheFormulaByHand) {
    const double dx = 0.1;
    const Particles<2> P = handMadeCluster(dx);
    const Kernel W(KernelType::wendlandC2, 2, 1.3 * dx);
    const auto rho = corrected(handMadeSetup(dx, "incremental"), P, handMadeBox(), "densityFilter");
    ASSERT_EQ(rho.size(), P.nFluid);
    int above = 0, below = 0;
    for (std::size_t i = 0; i < P.nFluid; ++i) {
        const auto [mass, volume] = sums(P, W, i);
        (volume > 1 ? above : below)++;
        const double expected = mass / std::min(1.0, volume);
        EXPECT_NEAR(rho.at(P.id[i]), expected, roundoff * expected) << "particle " << i << ", sum V W = " << volume;
    }
    // The cluster is packed so that both branches of min(1, sum V W) are taken.
    EXPECT_GT(above, 0);
    EXPECT_GT(below, 0);
}

TEST(DensityFilter, FilterRunsOnlyEveryNthStep) {
    // filterEvery = 2 and step 1: the filter must leave the density alone.
    const double dx = 0.1;
    CaseSetup s = handMadeSetup(dx, "instant", 2);
    const Particles<2> P = handMadeCluster(dx);
    Simulation<2> sim(s, P, handMadeBox(), 0.0, 1);
    sim.refreshNeighbours();
    effectNamed(sim, "densityFilter").filterDensity(sim, {});
    for (std::size_t i = 0; i < sim.particles().nFluid; ++i) {
        const auto id = static_cast<std::size_t>(sim.particles().id[i]);
        EXPECT_EQ(sim.particles().rho[i], P.rho[id]) << "particle " << id;
    }
}

// ---- Free-surface reinitialisation ----
// rho_sum is normalised by the kernel's sum S over a full lattice of the case's spacing (Zhang's
// rho0 sigma_i / sigma_0), so that a perfect lattice sums to rho0 exactly; S is taken here independently.

namespace {

// With the floor at rho0 where the free surface cuts the kernel (rho_sum < 0.95 rho0).
double reinitialised(double rhoSum, double rhoStar) {
    const double rho = rhoSum + std::max(0.0, rhoStar - rhoSum) * rho0 / rhoStar;
    return rhoSum < 0.95 * rho0 ? std::max(rho, rho0) : rho;
}

CaseSetup reinitialisationSetup(double dx) {
    CaseSetup s = makeSetup(dx, KernelType::wendlandC2, 1.3);
    s.schemesDict = Dict::parse("freeSurfaceReinitialisation: true", "system/sphSchemes");
    return s;
}

} // namespace

TEST(FreeSurfaceReinitialisation, PerfectLatticeSumsToRho0) {
    // rho* = rho0 on a full periodic lattice: rho_sum = rho0 (the normalisation removes the lattice's 1 % kernel-sum
    // error), and rho0 comes back.
    const double dx = 0.05;
    CaseSetup s = reinitialisationSetup(dx);
    Box<2> grid = unitBox();
    makePeriodic(s, grid, {true, true});
    for (const auto& [id, rho] : corrected(s, lattice(20, 20, dx, rho0), grid, "freeSurfaceReinitialisation"))
        EXPECT_NEAR(rho, rho0, roundoff * rho0) << "particle " << id;
}

TEST(FreeSurfaceReinitialisation, AboveTheSummationDensityKeepsTheContinuityDensityToSecondOrder) {
    // Full lattice, rho_sum = rho0, rho* = 1.002 rho0: rho_sum + (rho* - rho_sum) rho0 / rho*, which is rho*
    // less (rho* - rho_sum)(rho* - rho0) / rho* = 4e-6 rho0 (well above the 1e-12 rounding tolerance).
    const double dx = 0.05, rhoStar = 1.002 * rho0;
    CaseSetup s = reinitialisationSetup(dx);
    Box<2> grid = unitBox();
    makePeriodic(s, grid, {true, true});
    const double expected = reinitialised(rho0, rhoStar);
    ASSERT_LT(expected, rhoStar - 1e-6 * rho0);   // not simply rho*: the rho0 / rho* factor is checked too
    for (const auto& [id, rho] : corrected(s, lattice(20, 20, dx, rhoStar), grid, "freeSurfaceReinitialisation"))
        EXPECT_NEAR(rho, expected, roundoff * rho0) << "particle " << id;
}

TEST(FreeSurfaceReinitialisation, BelowTheSummationDensityTakesTheSummationDensity) {
    // rho* below the summation density (an expanded continuity density inside the fluid): max(0, .) = 0 and the
    // summation density rho0 replaces rho*.
    const double dx = 0.05;
    CaseSetup s = reinitialisationSetup(dx);
    Box<2> grid = unitBox();
    makePeriodic(s, grid, {true, true});
    for (const auto& [id, rho] : corrected(s, lattice(20, 20, dx, 0.998 * rho0), grid, "freeSurfaceReinitialisation"))
        EXPECT_NEAR(rho, rho0, roundoff * rho0) << "particle " << id;
}

TEST(FreeSurfaceReinitialisation, FreeSurfaceHoldsNoTension) {
    // A half-filled box, periodic in x, on three layers of wall particles, rho* = 0.999 rho0. In the bulk the
    // summation density rho0 is above rho* and is taken. At the top row the kernel is cut, rho_sum ~ 0.8 rho0 is
    // below rho*: taking rho_sum there would be a tension of 0.2 rho0 c0^2, keeping rho* one of 1e-3 rho0 c0^2;
    // the surface takes rho0, no tension. The walls have a density other than rho0 to check that they are
    // counted at rho0: m_j rho0 / rho_j.
    const double dx = 0.05, rhoStar = 0.999 * rho0, rhoWall = 1.03 * rho0;
    const int nx = 20, ny = 10, layers = 3;
    Particles<2> P;
    P.layOut(static_cast<std::size_t>(nx * ny), static_cast<std::size_t>(nx * layers));
    std::size_t k = 0;
    for (int pass = 0; pass < 2; ++pass)
        for (int j = (pass == 0 ? 0 : -layers); j < (pass == 0 ? ny : 0); ++j)
            for (int i = 0; i < nx; ++i, ++k) {   // pass 0: the fluid rows, pass 1: the wall layers
                P.pos[k] = Vec<2>((i + 0.5) * dx, (j + 0.5) * dx);
                P.mass[k] = rho0 * dx * dx;
                P.rho[k] = pass == 0 ? rhoStar : rhoWall;
                P.material[k] = 0;
                P.id[k] = static_cast<std::int64_t>(k);
            }
    ASSERT_EQ(k, P.size());
    CaseSetup s = reinitialisationSetup(dx);
    s.hasWalls = true;
    s.physics.walls = {{"floor", true}};
    Box<2> grid;
    grid.lo = Vec<2>(0, -layers * dx);
    grid.hi = Vec<2>(1, 1);
    makePeriodic(s, grid, {true, false});

    const Kernel W(KernelType::wendlandC2, 2, 1.3 * dx);
    const double S = latticeKernelSum(W, dx);
    const auto rho = corrected(s, P, grid, "freeSurfaceReinitialisation");
    int surface = 0, bulk = 0;
    for (std::size_t i = 0; i < P.nFluid; ++i) {
        double rhoSum = 0;
        for (std::size_t j = 0; j < P.size(); ++j) {
            const double m = j < P.nFluid ? P.mass[j] : rho0 * P.mass[j] / P.rho[j];
            rhoSum += m * W.W(grid.separation(P.pos[i], P.pos[j]).norm());
        }
        rhoSum /= S;
        const double expected = reinitialised(rhoSum, P.rho[i]);
        const double got = rho.at(P.id[i]);
        EXPECT_NEAR(got, expected, roundoff * rho0) << "particle " << i;
        if (P.pos[i][1] > (ny - 1) * dx) {   // the top row
            ++surface;
            EXPECT_LT(rhoSum, 0.9 * rho0);   // the kernel is cut (rho_sum ~ 0.79 rho0 here)
            EXPECT_NEAR(got, rho0, roundoff * rho0);
        } else if (P.pos[i][1] > 3 * dx && P.pos[i][1] < (ny - 3) * dx) {   // full support, away from both
            ++bulk;
            EXPECT_NEAR(rhoSum, rho0, roundoff * rho0);
            EXPECT_NEAR(got, rho0, roundoff * rho0);
        }
    }
    EXPECT_EQ(surface, nx);
    EXPECT_GT(bulk, 0);
}
