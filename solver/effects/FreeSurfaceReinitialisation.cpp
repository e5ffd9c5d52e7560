// Zhang's density reinitialisation, every advection step, from the summation density rho_sum:
//   free surface (sphSchemes freeSurfaceReinitialisation: true)  rho = rho_sum + max(0, rho* - rho_sum) rho0 / rho*
//     where the continuity density rho* has drifted below the summation density it takes rho_sum; where it is
//     above (a compressed region, or a free surface, whose cut kernel makes rho_sum small) it keeps rho* to
//     second order, so a surface particle keeps its density instead of reading the deficient kernel sum.
//     A free surface holds no tension: where the surface cuts the kernel (rho_sum below 0.95 rho0; the surface
//     row of a lattice has 0.79 rho0 for Wendland C2 at h = 1.3 dx, the row below it 0.995 rho0), the density is
//     at least rho0. Without that floor a splash of two particles kept a tension that held it together at
//     0.29 dx and stuck it to the ceiling it had hit (the wall state takes the fluid's pressure);
//   internal flows (sphSchemes densitySummation: true)           rho = rho_sum
//     for flows without a free surface: the density cannot drift as the particle lattice deforms.
#include "core/ParallelLoops.hpp"
#include "effects/SummationDensity.hpp"

#include <optional>

namespace sluice {

// Below this fraction of rho0 the summation density shows a kernel that the free surface cuts.
constexpr double surfaceKernelSum = 0.95;

template <int D, bool FreeSurface> class DensityReinitialisation : public Effect<D> {
public:
    DensityReinitialisation(const CaseSetup& s, const EffectDict& d) {
        if (FreeSurface && s.schemesDict.has("densitySummation") && s.schemesDict.getOr<bool>("densitySummation", true))
            d.fail("freeSurfaceReinitialisation",
                   "choose one of densitySummation (no free surface) and freeSurfaceReinitialisation");
    }
    std::string name() const override { return FreeSurface ? "freeSurfaceReinitialisation" : "densitySummation"; }
    std::string parameters() const override { return "every advection step"; }

    bool filterDensity(Simulation<D>& sim, const StepContext&) override {
        if (!summation_) summation_.emplace(sim.setup());   // needs the spacing, known once the particles are read
        const SummationDensity<D>& summation = *summation_;
        auto& P = sim.mutableParticles();
        auto& next = sim.scratch();
        next.resize(P.nFluid);
        parallelFor(P.nFluid, [&](std::size_t i) {
            const double rhoSum = summation(sim, i), rhoStar = P.rho[i], rho0_ = sim.eosOf(i).rho0();
            if constexpr (FreeSurface) {
                next[i] = rhoSum + std::max(0.0, rhoStar - rhoSum) * rho0_ / rhoStar;
                if (rhoSum < surfaceKernelSum * rho0_) next[i] = std::max(next[i], rho0_);
            } else {
                next[i] = rhoSum;
            }
        });
        std::copy(next.begin(), next.end(), P.rho.begin());
        sim.updateFromDensity();
        return true;
    }

private:
    std::optional<SummationDensity<D>> summation_;
};

template <int D> using FreeSurfaceReinitialisation = DensityReinitialisation<D, true>;
template <int D> using DensitySummation = DensityReinitialisation<D, false>;

namespace {
const RegisterEffect<FreeSurfaceReinitialisation> freeSurface{{
    .name = "freeSurfaceReinitialisation",
    .description = "Zhang's free-surface density reinitialisation every advection step (freeSurfaceReinitialisation: true)",
    .home = EffectHome::sphSchemes}};
const RegisterEffect<DensitySummation> internal{{
    .name = "densitySummation",
    .description = "summation density every advection step, for flows without free surface (densitySummation: true)",
    .home = EffectHome::sphSchemes}};
}

} // namespace sluice
