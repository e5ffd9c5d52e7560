#pragma once
// The summation density rho_sum_i = sum_j m_j W_ij / S over i itself, its fluid neighbours and its wall
// neighbours (walls counted at i's rho0), where S is the kernel's sum over a full lattice of the case's spacing
// (Zhang's rho0 sigma_i / sigma_0). Without S the lattice's 1 % quadrature error (Wendland C2, h = 1.3 dx)
// would become a pressure error of 0.01 rho0 c0^2, larger than rho g H.
#include "core/Simulation.hpp"

namespace sluice {

template <int D> class SummationDensity {
public:
    explicit SummationDensity(const CaseSetup& s) :
        inverseLatticeSum_(1.0 / caseKernel(s, D).latticeSum(D, s.dx)) {}

    double operator()(const Simulation<D>& sim, std::size_t i) const {
        const auto& P = sim.particles();
        const auto& ns = sim.neighbours();
        const auto& W = sim.kernel();
        const double rho0 = sim.eosOf(i).rho0();
        double sum = P.mass[i] * W.W(0.0);
        for (std::size_t k = ns.rowBegin(i); k < ns.rowEnd(i); ++k) {
            const std::uint32_t j = ns.neighbours()[k];
            const double m = k < ns.wallBegin(i) ? P.mass[j] : rho0 * P.mass[j] / P.rho[j];
            sum += m * W.W(ns.box().separation(P.pos[i], P.pos[j]).norm());
        }
        return sum * inverseLatticeSum_;
    }

private:
    double inverseLatticeSum_;
};

} // namespace sluice
