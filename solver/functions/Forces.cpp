// forces: the force and moment that the fluid exerts on one wall body (physicalProperties `walls`), as
// OpenFOAM's forces. The force is the reaction to the pressure term of the momentum equation between the fluid
// and that body's wall particles, exactly as the solver applies it:
//   F = - sum_{i fluid} m_i sum_{w in body} (V_w / rho_i) P_iw W'(r_iw) e_iw,     M = sum (x_w - CofR) x f_iw,
// with P_iw the pair pressure of the case's scheme (Riemann: 2 p* of the one-sided problem; weighted: p_i + p_w
// and artificial viscosity) from the solver's own wall model (interaction/WallModel.hpp, Snapshot::walls), e_iw
// from i to w and W' < 0, so that a positive pressure pushes the body away from the fluid. Fluid-fluid pairs
// cancel in pairs, so the sum over all bodies balances the fluid's weight and inertia: for water at rest, sum
// over bodies of F = -M g. The wall state's extrapolation takes gravity as the acceleration without pressure
// (the solver adds the viscous part, zero at rest), the same during the run and from the written times.
// The viscous part is the reaction to the no-slip wall term of the laminar viscosity, as LaminarViscosity applies
// it (WallModel's noSlipViscousSummand): F_v = - sum_i m_i 2 mu_i / rho_i sum_w V_w 2 (v_i - v_w) W' / (r + eps).
// The CSV gives the total, then the pressure part, then the viscous part.
//   tank: { type: forces, body: tank, CofR: [0, 0], interval: 0.01 }
#include "functions/FunctionObject.hpp"
#include "interaction/PairPasses.hpp"

#include <Eigen/Geometry>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

namespace sluice {

template <int D> class Forces : public FunctionObject<D> {
    static constexpr int nMoment = D == 2 ? 1 : 3, nPart = D + nMoment;
    using Sums = Eigen::Matrix<double, 2 * nPart, 1>;   // pressure force and moment, then viscous

public:
    Forces(const Dict& entry, const FunctionContext& context) : FunctionObject<D>(entry, context) {
        entry.allowOnly({"type", "body", "CofR", "interval"});
        body_ = entry.get<std::string>("body");
        for (const auto& f : context.setup->physics.fluids) mu_.push_back(f.rho0 * f.nu);
        const auto& walls = context.setup->physics.walls;
        index_ = context.setup->physics.wallIndex(body_);
        if (index_ < 0) {
            std::vector<std::string> names;
            for (const auto& w : walls) names.push_back(w.name);
            entry.fail("body", fmt::format("no wall '{}' in constant/physicalProperties; valid walls: {}", body_,
                                           names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "))));
        }
        CofR_.setZero();
        if (entry.has("CofR")) {
            const auto c = entry.numbers("CofR", D);
            for (int k = 0; k < D; ++k) CofR_[k] = c[static_cast<std::size_t>(k)];
        }
    }

private:
    void sample(const Snapshot<D>& s) override {
        auto& out = this->csv(
            "forces.csv",
            fmt::format("# forces '{}': force (N{}) and moment about CofR = {} (N m{}) that the fluid exerts on wall "
                        "'{}': F = -sum_i m_i sum_w (V_w / rho_i) P_iw W'(r_iw) e_iw over fluid i and the body's wall "
                        "particles w within 2h, P_iw the scheme's pair pressure with the solver's mirrored wall state "
                        "(hydrostatic extrapolation with gravity), moment arm x_w - CofR; the viscous part (suffix v) "
                        "the reaction to the no-slip wall term of the laminar viscosity; total, then pressure (p), "
                        "then viscous (v); {}\n",
                        this->name(), D == 2 ? " per m of depth" : "", pointText<D>(CofR_), D == 2 ? " per m" : "",
                        body_, this->sampling()),
            D == 2 ? "time,Fx,Fy,Mz,Fpx,Fpy,Mpz,Fvx,Fvy,Mvz"
                   : "time,Fx,Fy,Fz,Mx,My,Mz,Fpx,Fpy,Fpz,Mpx,Mpy,Mpz,Fvx,Fvy,Fvz,Mvx,Mvy,Mvz");
        const Sums F = s.setup().schemes.scheme == SchemeType::riemann
                           ? total(s, RiemannScheme{{s.setup().schemes.eta, s.setup().schemes.limiter}})
                           : total(s, WeightedScheme{s.setup().schemes.alpha, s.kernel().h()});
        std::string row = fmt::format("{:.9g}", s.time());
        for (int k = 0; k < nPart; ++k) row += fmt::format(",{:.9g}", F[k] + F[nPart + k]);
        for (int k = 0; k < 2 * nPart; ++k) row += fmt::format(",{:.9g}", F[k]);
        out.row(row);
    }

    template <class Scheme> Sums total(const Snapshot<D>& s, const Scheme& scheme) const {
        const auto& P = s.particles();
        const auto& ns = s.neighbours();
        const WallModel<D>& walls = s.walls();
        const bool noSlip = s.setup().physics.walls[static_cast<std::size_t>(index_)].noSlip;
        const double eps = 0.01 * s.kernel().h();
        // The moment of force f at wall particle w about CofR.
        auto moment = [&](std::uint32_t w, const Vec<D>& f) {
            const Vec<D> arm = P.pos[w] - CofR_;
            if constexpr (D == 2) return Eigen::Matrix<double, 1, 1>(arm.x() * f.y() - arm.y() * f.x());
            else return Vec<3>(arm.cross(f));
        };
        // Deterministic: the same sums, to the last digit, whatever the number of threads.
        return tbb::parallel_deterministic_reduce(
            tbb::blocked_range<std::size_t>(0, P.nFluid), Sums(Sums::Zero()),
            [&](const auto& r, Sums acc) {
                for (std::size_t i = r.begin(); i != r.end(); ++i) {
                    const PairState L{P.rho[i], P.p[i], s.eosOf(i).soundSpeed(P.rho[i])};
                    ns.forEachNeighbour(i, P.pos, Row::walls, [&](const Neighbour<D>& n) {
                        const std::uint32_t w = n.j;
                        if (P.material[w] != index_ || n.d.squaredNorm() == 0) return;
                        const auto g = pairGeometry(n.d, s.kernel());
                        const double Vw = P.mass[w] / P.rho[w];
                        const Vec<D> f = (-P.mass[i] * (Vw * walls.pairPressure(scheme, i, w, L, P.vel[i], g) * g.dW) / L.rho) * g.e;
                        acc.template segment<D>(0) += f;
                        acc.template segment<nMoment>(D) += moment(w, f);
                        const double mu = mu_[static_cast<std::size_t>(P.material[i])];
                        if (!noSlip || mu == 0) return;
                        const Vec<D> fv = (-P.mass[i] * 2.0 * mu / P.rho[i]) * noSlipViscousSummand(P, i, w, g.r, g.dW, eps);
                        acc.template segment<D>(nPart) += fv;
                        acc.template segment<nMoment>(nPart + D) += moment(w, fv);
                    });
                }
                return acc;
            },
            [](const Sums& a, const Sums& b) { return Sums(a + b); });
    }

    std::string body_;
    int index_ = -1;
    std::vector<double> mu_;   // per fluid
    Vec<D> CofR_;
};

namespace {
const RegisterFunction<Forces> registered{
    "forces", "force and moment of the fluid on a wall body: the pressure and no-slip viscous terms between fluid and its walls", true};
}

} // namespace sluice
