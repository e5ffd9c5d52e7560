// Laminar viscosity (Morris et al. 1997): dv_i/dt += 2 mu / rho_i sum_j V_j v_ij / (r + 0.01 h) W'(r), with
// the mirrored wall velocity 2 v_w - v_i for no-slip walls (v_w midway between the two: WallModel.hpp); with
// sphSchemes `viscousTerm: central`, (d + 2) (v_ij . e) e in place of v_ij (Monaghan 1997, Cleary 1998).
// Computed once per advection step into the prior acceleration, so its time-step limit enters the advection
// step: h^2/nu, a third of it for the central form, whose compressive modes see mu (lap + 2 grad div) = 3 mu k^2.
#include "core/ParallelLoops.hpp"
#include "core/Simulation.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace sluice {

template <int D> class LaminarViscosity : public Effect<D> {
public:
    LaminarViscosity(const CaseSetup& s, const EffectDict&) :
        nu_(s.physics.maxViscosity()), central_(s.schemes.viscousTerm == ViscousTerm::central) {
        for (const auto& f : s.physics.fluids) {
            mu_.push_back(f.rho0 * f.nu);
            names_.push_back(fmt::format("{}: nu = {} m2/s", f.name, f.nu));
        }
        for (const auto& w : s.physics.walls) noSlip_.push_back(w.noSlip);
    }
    std::string name() const override { return "laminarViscosity"; }
    std::string parameters() const override {
        return fmt::format("{}; {} pair term", fmt::join(names_, ", "), central_ ? "central (Monaghan-Cleary)" : "Morris");
    }

    double maxAdvectionStep(const Simulation<D>& sim) const override {
        const double h = sim.kernel().h();
        return sim.setup().schemes.advectionCFL * h * h / (central_ ? 3 * nu_ : nu_);
    }

    void addViscousForce(Simulation<D>& sim, const StepContext&) override {
        const auto& P = sim.particles();
        const auto& ns = sim.neighbours();
        const auto& W = sim.kernel();
        const double eps = 0.01 * W.h();
        const auto& omega = sim.wallAngularVelocity();
        auto& acc = sim.priorAcceleration();
        parallelFor(P.nFluid, [&](std::size_t i) {
            Vec<D> sum = Vec<D>::Zero();
            ns.forEachNeighbour(i, P.pos, Row::all, [&](const Neighbour<D>& n) {
                const std::uint32_t j = n.j;
                if (n.wall && !noSlip_[P.material[j]]) return;
                const double r = n.d.norm();
                if (n.wall) sum += noSlipViscousSummand(P, i, j, r, W.dW(r), eps, omega[P.material[j]], central_);
                else sum += (P.mass[j] / P.rho[j] * W.dW(r) / (r + eps)) *
                            viscousPairVelocity<D>(P.vel[i] - P.vel[j], n.d, r, central_);
            });
            acc[i] += 2.0 * mu_[static_cast<std::size_t>(P.material[i])] / P.rho[i] * sum;
        });
    }

private:
    double nu_;                      // the largest, for the time step
    bool central_;                   // sphSchemes viscousTerm
    std::vector<double> mu_;         // per fluid; i's own (a mean between phases belongs to the multiphase model)
    std::vector<std::string> names_;
    std::vector<bool> noSlip_;
};

namespace {
const RegisterEffect<LaminarViscosity> registered{{
    .name = "laminarViscosity",
    .description = "Morris' laminar viscosity (implied by a fluid's nu > 0)",
    .implied = [](const CaseSetup& s) { return s.physics.maxViscosity() > 0; }}};
}

} // namespace sluice
