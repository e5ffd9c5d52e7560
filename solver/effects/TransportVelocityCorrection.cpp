// Transport-velocity correction (Adami, Hu & Adams 2013, in the position form of Zhang et al.): once per
// advection step every fluid particle is moved by  dr_i = -C h^2 sum_j 2 V_j grad_i W_ij,  away from where its
// neighbours crowd. On a uniform lattice the sum vanishes; where a strain field lines particles up (the saddle
// points of a Taylor-Green vortex) it keeps them spread, so the flow stays resolved. A free surface would be
// pulled apart by it: it is for enclosed flows (sphSchemes transportVelocity: { coefficient: 0.2 }).
#include "core/ParallelLoops.hpp"
#include "core/Simulation.hpp"

#include <fmt/format.h>

namespace sluice {

template <int D> class TransportVelocityCorrection : public Effect<D> {
public:
    TransportVelocityCorrection(const CaseSetup&, const EffectDict& d) : coefficient_(d.positive("coefficient")) {}
    std::string name() const override { return "transportVelocityCorrection"; }
    std::string parameters() const override { return fmt::format("coefficient = {}", coefficient_); }

    bool shiftPositions(Simulation<D>& sim, const StepContext&) override {
        auto& P = sim.mutableParticles();
        const auto& ns = sim.neighbours();
        const auto& W = sim.kernel();
        const double h = W.h();
        shift_.resize(P.nFluid);
        parallelFor(P.nFluid, [&](std::size_t i) {
            Vec<D> sum = Vec<D>::Zero();
            ns.forEachNeighbour(i, P.pos, Row::all, [&](const Neighbour<D>& n) {
                const auto g = pairGeometry(n.d, W);
                sum -= (2.0 * P.mass[n.j] / P.rho[n.j] * g.dW) * g.e;   // grad_i W_ij = -W'(r) e_ij
            });
            shift_[i] = coefficient_ * h * h * sum;
        });
        parallelFor(P.nFluid, [&](std::size_t i) { P.pos[i] -= shift_[i]; });
        return true;
    }

private:
    double coefficient_;
    std::vector<Vec<D>> shift_;
};

namespace {
const RegisterEffect<TransportVelocityCorrection> registered{{
    .name = "transportVelocityCorrection",
    .description = "position shift away from crowded neighbours once per advection step, for enclosed flows",
    .home = EffectHome::sphSchemes,
    .key = "transportVelocity",
    .keys = {{"coefficient", "0.2", "C in dr_i = -C h^2 sum_j 2 V_j grad W_ij"}}}};
}

} // namespace sluice
