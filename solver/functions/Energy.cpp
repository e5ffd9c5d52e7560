// energy: the fluid's energy budget, over time. For a weakly-compressible fluid the mechanical energy is
//   kinetic       K = sum_i m_i |v_i|^2 / 2
//   potential     G = - sum_i m_i g . x_i                     (zero at the origin)
//   compressible  E = sum_i m_i e(rho_i),   e(rho) = int_{rho0}^{rho} p(r) / r^2 dr   (EquationOfState::internalEnergy)
// and K + G + E is what the pressure and gravity terms conserve; viscosity, the Riemann dissipation and the
// walls' work take it away. Fluid particles only; per m of depth in 2-D.
//   energy: { type: energy, interval: 0.01 }
#include "functions/FunctionObject.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

namespace sluice {

template <int D> class Energy : public FunctionObject<D> {
public:
    Energy(const Dict& entry, const FunctionContext& context) : FunctionObject<D>(entry, context) {
        entry.allowOnly({"type", "interval"});
    }

private:
    void sample(const Snapshot<D>& s) override {
        auto& out = this->csv(
            "energy.csv",
            fmt::format("# energy '{}': energy of the fluid (J{}): kinetic sum m |v|^2/2, potential -sum m g.x (g = {}), "
                        "compressible sum m e(rho) with e(rho) = int_rho0^rho p/r^2 dr of each particle's fluid's EOS, and "
                        "their total; {}\n", this->name(), D == 2 ? " per m of depth" : "", pointText<D>(s.gravity()),
                        this->sampling()),
            "time,kinetic,potential,compressible,total");
        const auto& P = s.particles();
        using Sums = Eigen::Vector3d;
        const Sums e = tbb::parallel_deterministic_reduce(
            tbb::blocked_range<std::size_t>(0, P.nFluid), Sums(Sums::Zero()),
            [&](const auto& r, Sums acc) {
                for (std::size_t i = r.begin(); i != r.end(); ++i) {
                    acc[0] += 0.5 * P.mass[i] * P.vel[i].squaredNorm();
                    acc[1] -= P.mass[i] * s.gravity().dot(P.pos[i]);
                    acc[2] += P.mass[i] * s.eosOf(i).internalEnergy(P.rho[i]);
                }
                return acc;
            },
            [](const Sums& a, const Sums& b) { return Sums(a + b); });
        out.row(fmt::format("{:.9g},{:.12g},{:.12g},{:.12g},{:.12g}", s.time(), e[0], e[1], e[2], e.sum()));
    }
};

namespace {
const RegisterFunction<Energy> registered{"energy", "kinetic, potential and compressible energy of the fluid", false};
}

} // namespace sluice
