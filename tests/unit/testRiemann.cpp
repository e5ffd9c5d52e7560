// The Riemann pair interaction: its states, the sign of the low-dissipation limiter, and exact conservation of
// momentum by the pair terms.
#include "interaction/PairPasses.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>

using namespace sluice;

TEST(RiemannSolver, EqualStatesGiveThatState) {
    const RiemannSolver solver{3.0, true};
    EXPECT_DOUBLE_EQ(solver.pStar(5.0, 5.0, 0.3, 0.3, 1000, 30), 5.0);
    EXPECT_DOUBLE_EQ(RiemannSolver::UStar(5.0, 5.0, 0.3, 0.3, 1000, 30), 0.3);
}

TEST(RiemannSolver, LinearisedAcousticStates) {
    // U* = Ubar + (pL - pR) / (2 rhobar cbar); p* = pbar + rhobar beta (UL - UR) / 2, beta = min(eta (UL-UR), c).
    const double rho = 1000, c = 20, UL = 0.5, UR = -0.1, pL = 3000, pR = 1000;
    EXPECT_DOUBLE_EQ(RiemannSolver::UStar(pL, pR, UL, UR, rho, c), 0.2 + 2000.0 / (2 * rho * c));
    const RiemannSolver limited{3.0, true}, plain{3.0, false};
    EXPECT_DOUBLE_EQ(limited.pStar(pL, pR, UL, UR, rho, c), 2000 + 0.5 * rho * (3.0 * 0.6) * 0.6);
    EXPECT_DOUBLE_EQ(plain.pStar(pL, pR, UL, UR, rho, c), 2000 + 0.5 * rho * c * 0.6);
    // A strong compression saturates the limiter at the acoustic value.
    EXPECT_DOUBLE_EQ(limited.pStar(pL, pR, 10.0, -10.0, rho, c), plain.pStar(pL, pR, 10.0, -10.0, rho, c));
}

TEST(RiemannSolver, LimiterRepelsCompressingPairsOnly) {
    const RiemannSolver limited{3.0, true}, plain{3.0, false};
    const double rho = 1000, c = 20, p = 2000;
    // Approaching (UL > UR): extra repulsion above the mean pressure.
    EXPECT_GT(limited.pStar(p, p, 0.2, -0.2, rho, c), p);
    // Separating (UL < UR): the limiter adds nothing; the plain solver would pull the pair together.
    EXPECT_DOUBLE_EQ(limited.pStar(p, p, -0.2, 0.2, rho, c), p);
    EXPECT_LT(plain.pStar(p, p, -0.2, 0.2, rho, c), p);
}

namespace {

// A random cloud of fluid particles in a box without walls: the momentum pass must conserve total momentum.
template <class Scheme> void expectMomentumConserved(const Scheme& scheme) {
    constexpr int D = 2;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double dx = 0.05;
    Particles<D> P;
    P.layOut(400, 0);
    for (std::size_t i = 0; i < P.size(); ++i) {
        P.pos[i] = Vec<D>(u(rng), u(rng));
        P.vel[i] = Vec<D>(u(rng) - 0.5, u(rng) - 0.5);
        P.rho[i] = 1000 * (1 + 0.01 * (u(rng) - 0.5));
        P.mass[i] = 1000 * dx * dx * (1 + 0.1 * u(rng));
    }
    const EquationOfState eos(EosType::tait, 1000, 20);
    for (std::size_t i = 0; i < P.size(); ++i) P.p[i] = eos.pressure(P.rho[i]);
    const Kernel W(KernelType::wendlandC2, D, 1.3 * dx);
    Box<D> box;
    box.lo = Vec<D>(0, 0);
    box.hi = Vec<D>(1, 1);
    NeighbourSearch<D> search(box, W.support());
    search.build(P);
    const std::vector<Vec<D>> accPrior(P.size(), Vec<D>::Zero());
    std::vector<double> volume(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) volume[i] = P.mass[i] / P.rho[i];
    const PairInputs<D> in{P, volume.data(), accPrior.data(), search, {&eos}, {&P, {&eos}, accPrior.data(), nullptr}};
    const LiveGeometry<D, false> geometry{P.pos.data(), &box, &W};
    Vec<D> total = Vec<D>::Zero(), scale = Vec<D>::Zero();
    for (std::size_t i = 0; i < P.size(); ++i) {
        const Vec<D> f = P.mass[i] * momentum(in, scheme, geometry, i);
        total += f;
        scale += f.cwiseAbs();
    }
    EXPECT_LT(total.norm(), 1e-12 * scale.norm()) << "sum of m a = " << total.transpose();
}

} // namespace

TEST(PairTerms, RiemannConservesMomentumExactly) { expectMomentumConserved(RiemannScheme{{3.0, true}}); }
TEST(PairTerms, PlainRiemannConservesMomentumExactly) { expectMomentumConserved(RiemannScheme{{3.0, false}}); }
TEST(PairTerms, WeightedConservesMomentumExactly) { expectMomentumConserved(WeightedScheme{0.1, 0.065}); }

// A column of water at rest with the hydrostatic pressure p = rho0 g (H - y), no walls: the continuity equation
// must give drho/dt = 0 everywhere, in the rows whose kernel the surface cuts too. Without the hydrostatic part
// taken out of the Riemann pressure difference, the top row would gain density at
// sum_j V_j (p_j - p_i) / (rho c) W' ~ g dx / c per unit time, and the water would swell.
TEST(PairTerms, ContinuityKeepsHydrostaticWaterAtRest) {
    constexpr int D = 2;
    const double dx = 0.02, H = 0.4, rho0 = 1000, g = 9.81;
    const EquationOfState eos(EosType::linear, rho0, 20);
    Particles<D> P;
    const int nx = 20, ny = 20;
    P.layOut(nx * ny, 0);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const std::size_t k = static_cast<std::size_t>(j * nx + i);
            P.pos[k] = Vec<D>((i + 0.5) * dx, (j + 0.5) * dx);
            P.p[k] = rho0 * g * (H - P.pos[k].y());
            P.rho[k] = eos.density(P.p[k]);
            P.mass[k] = rho0 * dx * dx;
        }
    const Kernel W(KernelType::wendlandC2, D, 1.3 * dx);
    Box<D> box;
    box.lo = Vec<D>(0, 0);
    box.hi = Vec<D>(nx * dx, 1);
    box.periodic = {true, false};
    NeighbourSearch<D> search(box, W.support());
    search.build(P);
    const std::vector<Vec<D>> accPrior(P.size(), Vec<D>(0, -g));
    std::vector<double> volume(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) volume[i] = P.mass[i] / P.rho[i];
    PairInputs<D> in{P, volume.data(), accPrior.data(), search, {&eos}, {&P, {&eos}, accPrior.data(), nullptr}};
    in.gravity = Vec<D>(0, -g);
    const LiveGeometry<D, true> geometry{P.pos.data(), &box, &W};
    const RiemannScheme scheme{{3.0, true}};
    double worst = 0;
    for (std::size_t i = 0; i < P.size(); ++i) worst = std::max(worst, std::abs(continuity(in, scheme, geometry, i)));
    EXPECT_LT(worst, 1e-9 * rho0) << "max |drho/dt| over the column";
    in.gravity = Vec<D>::Zero();
    double uncorrected = 0;
    for (std::size_t i = 0; i < P.size(); ++i) uncorrected = std::max(uncorrected, std::abs(continuity(in, scheme, geometry, i)));
    EXPECT_GT(uncorrected, 1e-3 * rho0) << "the test must see the hydrostatic pressure difference";
}

namespace {

// One fluid particle of water over a flat free-slip wall, three layers of wall particles along y < 0 (the wall
// normal +y): what the wall tests below build on.
struct ParticleOverAWall {
    static constexpr int D = 2;
    static constexpr double dx = 0.02, rho0 = 1000;
    static constexpr int nx = 21, layers = 3;
    EquationOfState eos{EosType::linear, rho0, 20};
    Kernel W{KernelType::wendlandC2, D, 1.3 * dx};
    Particles<D> P;
    Box<D> box;
    std::unique_ptr<NeighbourSearch<D>> search;
    std::vector<Vec<D>> accPrior, normal{Vec<D>(0, 1)};
    std::vector<double> volume;

    ParticleOverAWall(const Vec<D>& at, double rho) {
        P.layOut(1, nx * layers);
        P.pos[0] = at;
        P.rho[0] = rho;
        P.p[0] = eos.pressure(rho);
        P.mass[0] = rho0 * dx * dx;
        for (int l = 0; l < layers; ++l)
            for (int i = 0; i < nx; ++i) {
                const std::size_t k = 1 + static_cast<std::size_t>(l * nx + i);
                P.pos[k] = Vec<D>((i + 0.5) * dx, -(l + 0.5) * dx);
                P.rho[k] = rho0;
                P.mass[k] = rho0 * dx * dx;
                P.material[k] = 0;
            }
        box.lo = Vec<D>(0, -layers * dx);
        box.hi = Vec<D>(nx * dx, 1);
        search = std::make_unique<NeighbourSearch<D>>(box, W.support());
        search->build(P);
        accPrior.assign(P.size(), Vec<D>::Zero());
        for (std::size_t i = 0; i < P.size(); ++i) volume.push_back(P.mass[i] / P.rho[i]);
    }
    PairInputs<D> inputs() const {
        return {P, volume.data(), accPrior.data(), *search, {&eos}, {&P, {&eos}, accPrior.data(), normal.data()}};
    }
    LiveGeometry<D, false> geometry() const { return {P.pos.data(), &box, &W}; }
};

} // namespace

// A particle sliding along a flat free-slip wall, at one dx above three layers of wall particles: the wall state
// reflects only the velocity's normal component, so the sliding changes neither the wall's push nor the density
// (the wall sees a particle at rest). Mirrored along e_iw instead, the wall particles ahead would "approach" and
// the limiter's dissipation would brake the particle: a friction no free-slip wall has.
TEST(PairTerms, SlidingAlongAFreeSlipWallMeetsNoFriction) {
    using Case = ParticleOverAWall;
    Case c(Vec<2>(10.5 * Case::dx, 0.5 * Case::dx), 1.001 * Case::rho0);
    PairInputs<2> in = c.inputs();
    const auto geometry = c.geometry();
    const RiemannScheme scheme{{3.0, true}};
    const Vec<2> atRest = momentum(in, scheme, geometry, 0);
    c.P.vel[0] = Vec<2>(2.0, 0);   // sliding at 0.1 c0
    const Vec<2> sliding = momentum(in, scheme, geometry, 0);
    EXPECT_GT(atRest.y(), 0) << "the wall pushes the compressed particle up";
    EXPECT_NEAR((sliding - atRest).norm(), 0, 1e-12 * atRest.norm());
    EXPECT_NEAR(continuity(in, scheme, geometry, 0), 0, 1e-12 * c.rho0);
    in.wall.normal = nullptr;   // the reflection along e_iw: the sliding particle is braked
    EXPECT_LT(momentum(in, scheme, geometry, 0).x(), -0.01 * atRest.y());
}

// sphSchemes wallContinuity: kinematic. The wall's part of the continuity is then the rate at which the wall
// particles' part of the kernel sum changes as the fluid particle moves, rho_i d/dt sum_w V_w W(|x_i - x_w|), the
// sum that the free-surface reinitialisation resets the density to each advection step; mirrored, a particle that
// approaches the wall compresses twice as fast as that sum says, which the reinitialisation turns into a rise of the
// density near walls (issue 14, DESIGN.md). Reference: the sum's central difference along the particle's path.
TEST(PairTerms, KinematicWallContinuityIsTheRateOfTheWallKernelSum) {
    // Off the lattice, closer to the wall than its first row, at rest density (p = 0).
    using Case = ParticleOverAWall;
    Case c(Vec<2>(10.3 * Case::dx, 0.41 * Case::dx), Case::rho0);
    PairInputs<2> in = c.inputs();
    const auto geometry = c.geometry();
    const RiemannScheme scheme{{3.0, true}};
    auto wallSum = [&](const Vec<2>& x) {
        double sum = 0;
        for (std::size_t w = 1; w < c.P.size(); ++w) sum += c.volume[w] * c.W.W((x - c.P.pos[w]).norm());
        return sum;
    };
    for (const Vec<2>& v : {Vec<2>(0, -0.5), Vec<2>(0.3, 0.2)}) {
        c.P.vel[0] = v;
        const double step = 1e-4 * c.dx / v.norm();
        const double rate = c.rho0 * (wallSum(c.P.pos[0] + step * v) - wallSum(c.P.pos[0] - step * v)) / (2 * step);
        in.wall.kinematicContinuity = true;
        const double kinematic = continuity(in, scheme, geometry, 0);
        EXPECT_NEAR(kinematic, rate, 1e-6 * std::abs(rate)) << "v = " << v.transpose();
        in.wall.kinematicContinuity = false;
        const double mirrored = continuity(in, scheme, geometry, 0);
        if (v.x() == 0) {
            EXPECT_NEAR(mirrored, 2 * rate, 1e-6 * std::abs(rate)) << "approaching along the normal";
        }
    }
}
