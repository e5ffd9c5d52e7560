#pragma once
// The fused pair loops of one acoustic sub-step: the momentum pass (pair pressure, with the prior acceleration)
// and the continuity pass. Templated on the scheme and on where the pair geometry comes from, so that the loop
// body holds no virtual call; the settings it still tests (EOS type, limiter) are the same for every pair of a
// run, so their branches are predicted. Each fluid particle gathers from its neighbours (no write to j): the
// passes are parallel without atomics and give the same sums whatever the thread count.
#include "core/Particles.hpp"
#include "eos/EquationOfState.hpp"
#include "interaction/Schemes.hpp"
#include "interaction/WallModel.hpp"
#include "kernels/Kernel.hpp"
#include "neighbours/NeighbourSearch.hpp"

#include <cmath>
#include <vector>

namespace sluice {

// `Fluids` looks up each particle's EOS: FluidStates, or OneFluid, for which the loops are compiled apart.
template <int D, class Fluids = FluidStates> struct PairInputs {
    const Particles<D>& particles;
    const double* volume;                   // m / rho of every particle, kept current by the integrator
    const Vec<D>* accPrior;                 // per fluid particle: the acceleration without pressure
    const NeighbourSearch<D>& neighbours;
    Fluids eos;
    WallModel<D, Fluids> wall;
    const Eigen::Matrix<double, D, D>* correction = nullptr;   // divergence correction B_i, when enabled
    Vec<D> gravity = Vec<D>::Zero();        // for the hydrostatic part of the continuity's pressure difference
};

// A pair's geometry as plain numbers, the form the fluid-neighbour loops read: a loop over these compiles to
// plain loads and arithmetic (GCC can vectorise it), one that copies an Eigen vector per pair does not.
template <int D> struct PairNumbers {
    double e[D];
    double r, dW;
};

// Geometry computed once per advection step (Zhang's frozen pair geometry), stored in single precision: the
// pair loops stream the cache twice per acoustic step, and half the bytes is half the memory traffic. The
// rounding (1e-7 relative) is symmetric in i and j, so momentum stays conserved to round-off.
template <int D> struct CompactGeometry {
    float e[D];
    float r, dW;
    static CompactGeometry from(const PairGeometry<D>& g) {
        CompactGeometry c{{}, float(g.r), float(g.dW)};
        for (int d = 0; d < D; ++d) c.e[d] = float(g.e[d]);
        return c;
    }
};

// The frozen geometry of every row, stored without the list's headroom between blocks of rows: the pair at
// list position k of row i is pairs[k - offset[i]].
template <int D> struct PairCache {
    std::vector<CompactGeometry<D>> pairs;
    std::vector<std::size_t> offset;
};

template <int D> struct CachedGeometry {
    const CompactGeometry<D>* cache;
    const std::size_t* offset;
    explicit CachedGeometry(const PairCache<D>& c) : cache(c.pairs.data()), offset(c.offset.data()) {}
    PairNumbers<D> numbers(std::size_t i, std::size_t k, std::uint32_t) const {
        const CompactGeometry<D>& c = cache[k - offset[i]];
        PairNumbers<D> g;   // member by member: an aggregate initialiser would copy e as a block
        for (int d = 0; d < D; ++d) g.e[d] = c.e[d];
        g.r = c.r, g.dW = c.dW;
        return g;
    }
    PairGeometry<D> operator()(std::size_t i, std::size_t k, std::uint32_t j) const {
        const PairNumbers<D> g = numbers(i, k, j);
        return {Eigen::Map<const Vec<D>>(g.e), g.r, g.dW};
    }
};

// Geometry recomputed from the current positions at every pass.
template <int D, bool Periodic> struct LiveGeometry {
    const Vec<D>* pos;
    const Box<D>* box;
    const Kernel* kernel;
    PairGeometry<D> operator()(std::size_t i, std::size_t, std::uint32_t j) const {
        return pairGeometry(Periodic ? box->separation(pos[i], pos[j]) : Vec<D>(pos[i] - pos[j]), *kernel);
    }
    PairNumbers<D> numbers(std::size_t i, std::size_t k, std::uint32_t j) const {
        const PairGeometry<D> g = (*this)(i, k, j);
        PairNumbers<D> n;
        for (int d = 0; d < D; ++d) n.e[d] = g.e[d];
        n.r = g.r, n.dW = g.dW;
        return n;
    }
};

// a . b in plain numbers, from its first term: a sum started from 0 costs the pair loops an addition each, since
// 0 + x is not x when x is -0.
template <int D> inline double dot(const double* a, const double* b) {
    double s = a[0] * b[0];
    for (int d = 1; d < D; ++d) s += a[d] * b[d];
    return s;
}

// Calls `loop(soundSpeed)` with the fluid neighbours' sound speed, soundSpeed(j, rho_j): the constant c0 where
// every particle has one linear EOS, read once, so that the loop holds no branch; else each particle's own.
template <class Fluids, class Loop> inline auto withSoundSpeed(const Fluids& fluids, Loop&& loop) {
    if (const double c0 = fluids.constantSoundSpeed(); c0 > 0)
        return loop([c0](std::uint32_t, double) { return c0; });
    return loop([&fluids](std::uint32_t j, double rho) { return fluids.of(j).soundSpeed(rho); });
}

// dv_i/dt = a_prior_i + sum_j V_j P_ij / rho_i W'(r) e_ij
template <int D, class Fluids, class Scheme, class Geometry>
inline Vec<D> momentum(const PairInputs<D, Fluids>& in, const Scheme& scheme, const Geometry& geometry, std::size_t i) {
    const auto& P = in.particles;
    const auto& ns = in.neighbours;
    const std::uint32_t* list = ns.neighbours();
    const Vec<D> vi = P.vel[i];
    const PairState L{P.rho[i], P.p[i], in.eos.of(i).soundSpeed(P.rho[i])};
    // The fluid neighbours, in plain numbers with a sum per component: the order of the sum is fixed per particle
    // whatever the thread count. GCC keeps the loop scalar (the vector forms measured slower, DESIGN.md section 9);
    // the omp simd reduction stays, as its scalar code is a tenth shorter (callgrind).
    const double *vel = P.vel.data()->data(), *rho = P.rho.data(), *p = P.p.data(), *volume = in.volume;
    const std::size_t fluidEnd = ns.wallBegin(i);
    // Local copies: their members are then known not to change in the loop, so they stay in registers.
    const Geometry geo = geometry;
    const Scheme sch = scheme;
    Vec<D> sum = withSoundSpeed(in.eos, [&](const auto& soundSpeed) {
        double s0 = 0, s1 = 0, s2 = 0;
#pragma omp simd reduction(+ : s0, s1, s2)
        for (std::size_t k = ns.rowBegin(i); k < fluidEnd; ++k) {
            const std::uint32_t j = list[k];
            const double* vj = vel + D * std::size_t(j);   // a 32-bit D j would not fold into the address
            const PairNumbers<D> g = geo.numbers(i, k, j);
            const PairState R{rho[j], p[j], soundSpeed(j, rho[j])};
            const double UL = dot<D>(vi.data(), g.e), UR = dot<D>(vj, g.e);
            const double f = volume[j] * sch.P(L, R, UL, UR, g.r) * g.dW;
            s0 += f * g.e[0];
            s1 += f * g.e[1];
            if constexpr (D == 3) s2 += f * g.e[2];
        }
        Vec<D> v;
        v[0] = s0, v[1] = s1;
        if constexpr (D == 3) v[2] = s2;
        return v;
    });
    for (std::size_t k = ns.wallBegin(i), end = ns.rowEnd(i); k < end; ++k) {
        const std::uint32_t w = list[k];
        const auto& g = geometry(i, k, w);
        sum += (in.volume[w] * in.wall.pairPressure(scheme, i, w, L, vi, g) * g.dW) * g.e;
    }
    return in.accPrior[i] + sum / L.rho;
}

// drho_i/dt = -rho_i sum_j V_j J_ij W'(r). The pressure difference in J (Riemann: (p_L - p_R) / (rho c)) is
// taken less its hydrostatic part rho0 g.(x_j - x_i): in still water that part is no flow, yet where the surface
// cuts the kernel it would pump density into the surface particles and the water would swell without end (the
// hydrostatic correction of density diffusion, Fourtakis et al. 2019). A wall state, extrapolated from p_i
// hydrostatically, has no other pressure difference: its J carries none, and is U_L - U_R with the wall
// particle's own velocity (sphSchemes wallContinuity: kinematic) or the mirrored one.
// With the divergence correction B_i = -(sum_j V_j r_ij (x) grad W)^-1 the gradient becomes B_i grad W, which
// makes the divergence of any linear velocity field exact on any particle distribution:
//   drho_i/dt = -rho_i sum_j V_j W' [v_ij . B_i e + (J - (U_L - U_R)) e . B_i e].
template <bool Corrected, int D, class Fluids, class Scheme, class Geometry>
inline double continuityPass(const PairInputs<D, Fluids>& in, const Scheme& scheme, const Geometry& geometry, std::size_t i) {
    const auto& P = in.particles;
    const auto& ns = in.neighbours;
    const std::uint32_t* list = ns.neighbours();
    const Vec<D> vi = P.vel[i];
    const EquationOfState& eosI = in.eos.of(i);
    const PairState L{P.rho[i], P.p[i], eosI.soundSpeed(P.rho[i])};
    double B[D][D] = {};   // B_i, in plain numbers for the loop over the row
    if constexpr (Corrected)
        for (int a = 0; a < D; ++a)
            for (int b = 0; b < D; ++b) B[a][b] = in.correction[i](a, b);
    // The pair's term: J, or with B_i, v_ij . B e + (J - (U_L - U_R)) e . B e. Arguments by value: an array
    // passed by reference would keep the pair's numbers in memory rather than in registers.
    auto term = [&](const PairNumbers<D> g, const auto& vj, double UL, double UR, double J) {
        if constexpr (Corrected) {
            double vBe = 0, eBe = 0;
            for (int a = 0; a < D; ++a) {
                double Be = 0;
                for (int b = 0; b < D; ++b) Be += B[a][b] * g.e[b];
                vBe += (vi[a] - vj[a]) * Be, eBe += g.e[a] * Be;
            }
            return vBe + (J - (UL - UR)) * eBe;
        } else {
            return J;
        }
    };
    // The fluid neighbours, as in the momentum pass.
    const double *vel = P.vel.data()->data(), *rho = P.rho.data(), *p = P.p.data(), *volume = in.volume;
    const std::size_t fluidEnd = ns.wallBegin(i);
    const Geometry geo = geometry;
    const Scheme sch = scheme;
    double rho0g[D];   // rho0 g: p_j - p_i at rest is rho0 g . (x_j - x_i) = rho0 r g . e
    for (int d = 0; d < D; ++d) rho0g[d] = eosI.rho0() * in.gravity[d];
    double sum = withSoundSpeed(in.eos, [&](const auto& soundSpeed) {
        double s = 0;
#pragma omp simd reduction(+ : s)
        for (std::size_t k = ns.rowBegin(i); k < fluidEnd; ++k) {
            const std::uint32_t j = list[k];
            const double* vj = vel + D * std::size_t(j);
            const PairNumbers<D> g = geo.numbers(i, k, j);
            const double UL = dot<D>(vi.data(), g.e), UR = dot<D>(vj, g.e), hydrostatic = dot<D>(rho0g, g.e);
            const PairState R{rho[j], p[j] - hydrostatic * g.r, soundSpeed(j, rho[j])};
            s += volume[j] * term(g, vj, UL, UR, sch.J(L, R, UL, UR)) * g.dW;
        }
        return s;
    });
    for (std::size_t k = ns.wallBegin(i), end = ns.rowEnd(i); k < end; ++k) {
        const std::uint32_t w = list[k];
        const PairNumbers<D> g = geometry.numbers(i, k, w);
        const Vec<D> e = Eigen::Map<const Vec<D>>(g.e);
        const Vec<D> vw = in.wall.kinematicContinuity ? Vec<D>(P.vel[w]) : in.wall.velocity(i, w, vi);
        const double UL = vi.dot(e), UR = vw.dot(e);
        const PairState R{in.wall.state(i, w, L, e, g.r).rho, L.p, L.c};
        sum += in.volume[w] * term(g, vw, UL, UR, scheme.J(L, R, UL, UR)) * g.dW;
    }
    return -L.rho * sum;
}

template <int D, class Fluids, class Scheme, class Geometry>
inline double continuity(const PairInputs<D, Fluids>& in, const Scheme& scheme, const Geometry& geometry, std::size_t i) {
    return in.correction ? continuityPass<true>(in, scheme, geometry, i) : continuityPass<false>(in, scheme, geometry, i);
}

} // namespace sluice
