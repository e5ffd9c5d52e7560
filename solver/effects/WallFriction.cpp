// Wall friction by the law of the wall of a smooth wall (a wall function, as OpenFOAM's
// nutUSpaldingWallFunction): the wall slips, and its shear stress tau_w = rho u_tau^2 acts on the fluid beside
// it. u_tau follows from the speed U of particle i along the wall, relative to the wall, at its height y above
// the wall's surface, by Spalding's law (LawOfTheWall.hpp): in the log layer the stress hardly depends on how far
// from the wall the particle sits. The kernel spreads the stress over the particles:
// s_i = sum_w V_w W'(r) (x_w - x_i) / r over the friction walls' particles is the wall's surface as i sees it,
// smoothed (|s| integrates to 1/2 over the fluid side of a flat wall), so that
//   dv_i/dt = -2 |s_i| u_tau^2 t_i,   t_i the direction of i's velocity along the wall, relative to the wall,
// puts tau_w times the wall's area on the fluid, 93 % of it on the first row at h = 1.3 dx.
// It acts as an impulse once per advection step, not through the prior acceleration: the wall particles' pressure
// is extrapolated with the prior acceleration (p_i + rho r (a_i - a_w).e_iw), and a stress along the wall in it
// would raise the pressure of the wall particles behind i and push i on, cancelling about a fifth of the stress.
#include "core/ParallelLoops.hpp"
#include "core/Simulation.hpp"
#include "effects/LawOfTheWall.hpp"

#include <fmt/format.h>

namespace sluice {

template <int D> class WallFriction : public Effect<D> {
public:
    WallFriction(const CaseSetup& s, const EffectDict&) {
        for (const auto& f : s.physics.fluids) nu_.push_back(f.nu);
        for (const auto& w : s.physics.walls) {
            friction_.push_back(w.logLawFriction);
            if (w.logLawFriction) names_.push_back(w.name);
        }
    }
    std::string name() const override { return "wallFriction"; }
    std::string parameters() const override {
        return fmt::format("law of the wall (Spalding), smooth, nu = {} m2/s, on {}", fmt::join(nu_, ", "),
                           fmt::join(names_, ", "));
    }

    bool applyWallStress(Simulation<D>& sim, const StepContext& step) override {
        auto& P = sim.mutableParticles();
        const auto& ns = sim.neighbours();
        const auto& W = sim.kernel();
        const double dt = step.dt, dx = sim.setup().dx;
        // Each particle's impulse needs only its own velocity and the walls': updated in place.
        parallelFor(P.nFluid, [&](std::size_t i) {
            Vec<D> s = Vec<D>::Zero();
            ns.forEachNeighbour(i, P.pos, Row::walls, [&](const Neighbour<D>& n) {
                if (!friction_[P.material[n.j]]) return;
                const double r = n.d.norm();
                if (r > 0) s -= (P.mass[n.j] / P.rho[n.j] * W.dW(r) / r) * n.d;
            });
            const double surface = s.norm();
            if (surface == 0) return;
            const Vec<D> n = s / surface;
            // The wall's surface lies dx/2 beyond its first row of particles; the nearest one gives y and v_w.
            double y = std::numeric_limits<double>::infinity();
            Vec<D> vw = Vec<D>::Zero();
            ns.forEachNeighbour(i, P.pos, Row::walls, [&](const Neighbour<D>& w) {
                if (!friction_[P.material[w.j]]) return;
                const double height = w.d.dot(n) - 0.5 * dx;
                if (height < y) y = height, vw = P.vel[w.j];
            });
            const Vec<D> relative = P.vel[i] - vw;
            const Vec<D> along = relative - relative.dot(n) * n;
            const double U = along.norm();
            if (U == 0) return;
            // y is exact on a flat wall. In a corner n is the bisector and y comes out short (0.21 dx for the
            // corner particle), and a particle pressed into the wall has y < 0: both are held at dx/4. There,
            // too, |s| exceeds a flat wall's, and the impulse is held to U: it stops i, never reverses it.
            const double uTau = lawOfTheWall::frictionVelocity(U, std::max(y, 0.25 * dx),
                                                           nu_[static_cast<std::size_t>(P.material[i])]);
            const double dv = std::min(2 * surface * uTau * uTau * dt, U);
            P.vel[i] -= (dv / U) * along;
        });
        return true;
    }

private:
    std::vector<double> nu_;   // per fluid
    std::vector<bool> friction_;
    std::vector<std::string> names_;
};

namespace {
const RegisterEffect<WallFriction> registered{{
    .name = "wallFriction",
    .description = "the shear stress of smooth walls by the law of the wall (implied by a wall's 'friction: logLaw')",
    .implied = [](const CaseSetup& s) {
        for (const auto& w : s.physics.walls)
            if (w.logLawFriction) return true;
        return false;
    }}};
}

} // namespace sluice
