// Zhang's free-surface density reinitialisation, every advection step: with the summation density
// rho_sum_i = sum_j m_j W_ij (walls counted at rho0), rho_i = rho_sum + max(0, rho* - rho_sum) rho0 / rho*.
// Inside the fluid (rho* >= rho_sum) it keeps the continuity density to second order; at a free surface, where
// the kernel is cut, it takes the summation density and so stops the surface from expanding into tension.
#include "core/Simulation.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <fmt/format.h>

namespace sluice {

template <int D> class FreeSurfaceReinitialisation : public Effect<D> {
public:
    explicit FreeSurfaceReinitialisation(const CaseSetup& s) : rho0_(s.physics.rho0) {}
    std::string name() const override { return "freeSurfaceReinitialisation"; }
    std::string parameters() const override { return "every advection step"; }

    void correctDensity(Simulation<D>& sim) override {
        auto& P = sim.mutableParticles();
        const auto& ns = sim.neighbours();
        const auto& W = sim.kernel();
        auto& next = sim.scratch();
        next.resize(P.nFluid);
        const double w0 = W.W(0.0);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, P.nFluid), [&](const auto& range) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                double sum = P.mass[i] * w0;
                for (std::size_t k = ns.rowBegin(i); k < ns.rowEnd(i); ++k) {
                    const std::uint32_t j = ns.neighbours()[k];
                    const double m = k < ns.wallBegin(i) ? P.mass[j] : rho0_ * P.mass[j] / P.rho[j];
                    sum += m * W.W(ns.box().separation(P.pos[i], P.pos[j]).norm());
                }
                const double rhoStar = P.rho[i];
                next[i] = sum + std::max(0.0, rhoStar - sum) * rho0_ / rhoStar;
            }
        });
        std::copy(next.begin(), next.end(), P.rho.begin());
        sim.updatePressure();
    }

private:
    double rho0_;
};

namespace {
const RegisterEffect<FreeSurfaceReinitialisation> registered{
    "freeSurfaceReinitialisation", "Zhang's free-surface density reinitialisation (sphSchemes "
                                   "freeSurfaceReinitialisation: true)",
    [](const CaseSetup& s) { return s.schemes.freeSurfaceReinitialisation; }};
}

} // namespace sluice
