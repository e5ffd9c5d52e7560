#pragma once
// The fused pair loops of one acoustic sub-step: the momentum pass (pair pressure, with the prior acceleration)
// and the continuity pass. Templated on the scheme and on periodicity, so that the loop body holds no virtual
// call and no test of a setting. Each fluid particle gathers from its neighbours (no write to j): the passes are
// parallel without atomics and give the same sums whatever the thread count.
#include "core/Particles.hpp"
#include "eos/EquationOfState.hpp"
#include "interaction/Schemes.hpp"
#include "kernels/Kernel.hpp"
#include "neighbours/NeighbourSearch.hpp"

#include <cmath>

namespace sluice {

template <int D> struct PairInputs {
    const Particles<D>& particles;
    const Vec<D>* geometry;                 // positions the pair geometry is taken from
    const std::vector<Vec<D>>& accPrior;
    const NeighbourSearch<D>& neighbours;
    const Kernel& kernel;
    const EquationOfState& eos;
};

namespace detail {

template <int D, bool Periodic>
inline Vec<D> separation(const Box<D>& box, const Vec<D>& a, const Vec<D>& b) {
    if constexpr (Periodic) return box.separation(a, b);
    else return a - b;
}

// The mirrored state of wall particle w seen from fluid particle i (one-sided Riemann problem): the pressure is
// extrapolated hydrostatically along e_iw with the fluid's acceleration without pressure.
template <int D>
inline PairState wallState(const PairInputs<D>& in, std::size_t i, std::size_t w, const PairState& L,
                           const Vec<D>& e, double r) {
    const double pw = L.p + L.rho * r * std::max(0.0, (in.accPrior[i] - in.particles.acc[w]).dot(e));
    const double rhow = in.eos.density(pw);
    return {rhow, pw, in.eos.soundSpeed(rhow)};
}

} // namespace detail

// dv_i/dt = a_prior_i + sum_j V_j P_ij / rho_i W'(r) e_ij
template <int D, class Scheme, bool Periodic>
inline Vec<D> momentum(const PairInputs<D>& in, const Scheme& scheme, std::size_t i) {
    const auto& P = in.particles;
    const auto& ns = in.neighbours;
    const std::uint32_t* list = ns.neighbours();
    const Vec<D> xi = in.geometry[i];
    const Vec<D> vi = P.vel[i];
    const PairState L{P.rho[i], P.p[i], in.eos.soundSpeed(P.rho[i])};
    Vec<D> sum = Vec<D>::Zero();
    for (std::size_t k = ns.rowBegin(i), end = ns.wallBegin(i); k < end; ++k) {
        const std::uint32_t j = list[k];
        const Vec<D> d = detail::separation<D, Periodic>(ns.box(), xi, in.geometry[j]);
        const double r = d.norm();
        const Vec<D> e = d * (-1.0 / r);
        const PairState R{P.rho[j], P.p[j], in.eos.soundSpeed(P.rho[j])};
        const double UL = vi.dot(e), UR = P.vel[j].dot(e);
        sum += (P.mass[j] / R.rho * scheme.P(L, R, UL, UR, r) * in.kernel.dW(r)) * e;
    }
    for (std::size_t k = ns.wallBegin(i), end = ns.rowEnd(i); k < end; ++k) {
        const std::uint32_t w = list[k];
        const Vec<D> d = detail::separation<D, Periodic>(ns.box(), xi, in.geometry[w]);
        const double r = d.norm();
        const Vec<D> e = d * (-1.0 / r);
        const double UL = vi.dot(e), UR = -UL + 2.0 * P.vel[w].dot(e);
        const PairState R = detail::wallState(in, i, w, L, e, r);
        sum += (P.mass[w] / P.rho[w] * scheme.P(L, R, UL, UR, r) * in.kernel.dW(r)) * e;
    }
    return in.accPrior[i] + sum / L.rho;
}

// drho_i/dt = -rho_i sum_j V_j J_ij W'(r)
template <int D, class Scheme, bool Periodic>
inline double continuity(const PairInputs<D>& in, const Scheme& scheme, std::size_t i) {
    const auto& P = in.particles;
    const auto& ns = in.neighbours;
    const std::uint32_t* list = ns.neighbours();
    const Vec<D> xi = in.geometry[i];
    const Vec<D> vi = P.vel[i];
    const PairState L{P.rho[i], P.p[i], in.eos.soundSpeed(P.rho[i])};
    double sum = 0;
    for (std::size_t k = ns.rowBegin(i), end = ns.wallBegin(i); k < end; ++k) {
        const std::uint32_t j = list[k];
        const Vec<D> d = detail::separation<D, Periodic>(ns.box(), xi, in.geometry[j]);
        const double r = d.norm();
        const Vec<D> e = d * (-1.0 / r);
        const PairState R{P.rho[j], P.p[j], in.eos.soundSpeed(P.rho[j])};
        const double UL = vi.dot(e), UR = P.vel[j].dot(e);
        sum += P.mass[j] / R.rho * scheme.J(L, R, UL, UR) * in.kernel.dW(r);
    }
    for (std::size_t k = ns.wallBegin(i), end = ns.rowEnd(i); k < end; ++k) {
        const std::uint32_t w = list[k];
        const Vec<D> d = detail::separation<D, Periodic>(ns.box(), xi, in.geometry[w]);
        const double r = d.norm();
        const Vec<D> e = d * (-1.0 / r);
        const double UL = vi.dot(e), UR = -UL + 2.0 * P.vel[w].dot(e);
        const PairState R = detail::wallState(in, i, w, L, e, r);
        sum += P.mass[w] / P.rho[w] * scheme.J(L, R, UL, UR) * in.kernel.dW(r);
    }
    return -L.rho * sum;
}

} // namespace sluice
