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

// Geometry computed once per advection step (Zhang's frozen pair geometry), stored in single precision: the
// pair loops stream the cache twice per acoustic step, and half the bytes is half the memory traffic. The
// rounding (1e-7 relative) is symmetric in i and j, so momentum stays conserved to round-off.
template <int D> struct CompactGeometry {
    Eigen::Matrix<float, D, 1> e;
    float r, dW;
    static CompactGeometry from(const PairGeometry<D>& g) { return {g.e.template cast<float>(), float(g.r), float(g.dW)}; }
};

template <int D> struct CachedGeometry {
    const CompactGeometry<D>* cache;
    PairGeometry<D> operator()(std::size_t, std::size_t k, std::uint32_t) const {
        const CompactGeometry<D>& g = cache[k];
        return {g.e.template cast<double>(), double(g.r), double(g.dW)};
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
};

// dv_i/dt = a_prior_i + sum_j V_j P_ij / rho_i W'(r) e_ij
template <int D, class Fluids, class Scheme, class Geometry>
inline Vec<D> momentum(const PairInputs<D, Fluids>& in, const Scheme& scheme, const Geometry& geometry, std::size_t i) {
    const auto& P = in.particles;
    const auto& ns = in.neighbours;
    const std::uint32_t* list = ns.neighbours();
    const Vec<D> vi = P.vel[i];
    const PairState L{P.rho[i], P.p[i], in.eos.of(i).soundSpeed(P.rho[i])};
    Vec<D> sum = Vec<D>::Zero();
    for (std::size_t k = ns.rowBegin(i), end = ns.wallBegin(i); k < end; ++k) {
        const std::uint32_t j = list[k];
        const auto& g = geometry(i, k, j);
        const PairState R{P.rho[j], P.p[j], in.eos.of(j).soundSpeed(P.rho[j])};
        const double UL = vi.dot(g.e), UR = P.vel[j].dot(g.e);
        sum += (in.volume[j] * scheme.P(L, R, UL, UR, g.r) * g.dW) * g.e;
    }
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
// hydrostatically, has no other pressure difference: its J carries none.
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
    auto term = [&](const Vec<D>& e, const Vec<D>& vij, double UL, double UR, double J) {
        if constexpr (Corrected) {
            const Vec<D> Be = in.correction[i] * e;
            return vij.dot(Be) + (J - (UL - UR)) * e.dot(Be);
        } else {
            return J;
        }
    };
    double sum = 0;
    for (std::size_t k = ns.rowBegin(i), end = ns.wallBegin(i); k < end; ++k) {
        const std::uint32_t j = list[k];
        const auto& g = geometry(i, k, j);
        const double hydrostatic = eosI.rho0() * g.r * in.gravity.dot(g.e);   // p_j - p_i at rest
        const PairState R{P.rho[j], P.p[j] - hydrostatic, in.eos.of(j).soundSpeed(P.rho[j])};
        const double UL = vi.dot(g.e), UR = P.vel[j].dot(g.e);
        sum += in.volume[j] * term(g.e, vi - P.vel[j], UL, UR, scheme.J(L, R, UL, UR)) * g.dW;
    }
    for (std::size_t k = ns.wallBegin(i), end = ns.rowEnd(i); k < end; ++k) {
        const std::uint32_t w = list[k];
        const auto& g = geometry(i, k, w);
        const Vec<D> mirrored = in.wall.velocity(i, w, vi);
        const double UL = vi.dot(g.e), UR = mirrored.dot(g.e);
        const PairState R{in.wall.state(i, w, L, g.e, g.r).rho, L.p, L.c};
        sum += in.volume[w] * term(g.e, vi - mirrored, UL, UR, scheme.J(L, R, UL, UR)) * g.dW;
    }
    return -L.rho * sum;
}

template <int D, class Fluids, class Scheme, class Geometry>
inline double continuity(const PairInputs<D, Fluids>& in, const Scheme& scheme, const Geometry& geometry, std::size_t i) {
    return in.correction ? continuityPass<true>(in, scheme, geometry, i) : continuityPass<false>(in, scheme, geometry, i);
}

} // namespace sluice
