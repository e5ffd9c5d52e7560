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
        ns.forEachNeighbour(i, P.pos, Row::all, [&](const Neighbour<D>& n) {
            const double m = n.wall ? rho0 * P.mass[n.j] / P.rho[n.j] : P.mass[n.j];
            sum += m * W.W(n.d.norm());
        });
        return sum * inverseLatticeSum_;
    }

private:
    double inverseLatticeSum_;
};

} // namespace sluice
