// Density filtering every N advection steps, as nanoFluidX's RM_freq_rho_reinit, over the fluid neighbours:
//   instant     (0th-order Shepard)  rho_i = sum_j m_j W_ij / sum_j V_j W_ij
//   incremental                      rho_i = sum_j m_j W_ij / min(1, sum_j (m_j / rho*_j) W_ij)
// with rho* the continuity density before the filter and j running over i itself too. Walls are left out: they
// carry no evolved density, and the normalisation makes a wall-side deficit harmless.
#include "core/ParallelLoops.hpp"
#include "core/Simulation.hpp"

#include <fmt/format.h>

namespace sluice {

// The two sums of the filters for fluid particle i: {sum m_j W_ij, sum V_j W_ij}.
template <int D> std::pair<double, double> shepardSums(const Simulation<D>& sim, std::size_t i) {
    const auto& P = sim.particles();
    const auto& ns = sim.neighbours();
    const auto& W = sim.kernel();
    const double w0 = W.W(0.0);
    double mass = P.mass[i] * w0, volume = P.mass[i] / P.rho[i] * w0;
    ns.forEachNeighbour(i, P.pos, Row::fluid, [&](const Neighbour<D>& n) {
        const double w = W.W(n.d.norm());
        mass += P.mass[n.j] * w;
        volume += P.mass[n.j] / P.rho[n.j] * w;
    });
    return {mass, volume};
}

template <int D> class DensityFilter : public Effect<D> {
public:
    DensityFilter(const CaseSetup&, const EffectDict& d) :
        type_(d.choice("type", {"none", "instant", "incremental"})), every_(d.get<int>("every")) {
        if (every_ < 1) d.fail("every", fmt::format("must be a positive number of steps, got {}", every_));
    }
    std::string name() const override { return "densityFilter"; }
    std::string parameters() const override {
        return fmt::format("{} every {} steps", type_ == "instant" ? "instant (Shepard)" : "incremental", every_);
    }
    bool active() const override { return type_ != "none"; }

    bool filterDensity(Simulation<D>& sim, const StepContext&) override {
        if (sim.step() % every_ != 0) return false;   // the step, the same on every process
        auto& P = sim.mutableParticles();
        auto& filtered = sim.scratch();
        filtered.resize(P.nFluid);
        const bool instant = type_ == "instant";
        parallelFor(P.nFluid, [&](std::size_t i) {
            const auto [mass, volume] = shepardSums(sim, i);
            filtered[i] = mass / (instant ? volume : std::min(1.0, volume));
        });
        std::copy(filtered.begin(), filtered.end(), P.rho.begin());
        sim.updateFromDensity();
        return true;
    }

private:
    std::string type_;
    int every_;
};

template std::pair<double, double> shepardSums<2>(const Simulation<2>&, std::size_t);
template std::pair<double, double> shepardSums<3>(const Simulation<3>&, std::size_t);

namespace {
const RegisterEffect<DensityFilter> registered{{
    .name = "densityFilter",
    .description = "instant (Shepard) or incremental density filter every N advection steps, as nanoFluidX's",
    .home = EffectHome::sphSchemes,
    .keys = {{"type", "none", "none | instant | incremental"},
             {"every", "20", "advection steps between filterings (nanoFluidX's RM_freq_rho_reinit)"}}}};
}

} // namespace sluice
