// Particle collisions (Kruisbrink et al. 2018): a pair that approaches and would come closer than a collision
// distance d_c within the coming advection step dt (r - a_ij dt < d_c) collides now, as two bodies do:
//   dv_i = (1 + e) m_j / (m_i + m_j) a_ij n_ij,   a_ij = -(v_i - v_j).n_ij > 0,   n_ij = (x_i - x_j) / r_ij,
// and a wall particle as a body of infinite mass (m_j / (m_i + m_j) = 1). The pressure force cannot keep such a
// pair apart: the kernel gradient, and with it the repulsion, vanishes as r -> 0, so where the pressure is near
// zero (a thin sheet, a surge front, a splash) two particles that drift together stay together (the pairing
// instability). The collision conserves momentum, removes kinetic energy (1 - e^2) m_i m_j a^2 / (2 (m_i + m_j))
// and never adds any, and leaves every pair that stays farther apart than d_c alone: with d_c below the
// spacing of the strongest compression (0.77 dx at a water hammer of 0.3 c0), the acoustic response is the
// pressure's. Once per advection step, from the positions the neighbour lists were built with.
#include "core/ParallelLoops.hpp"
#include "core/Simulation.hpp"

#include <fmt/format.h>

#include <cmath>

namespace sluice {

template <int D> class ParticleCollisions : public Effect<D> {
public:
    ParticleCollisions(const CaseSetup&, const EffectDict& d) :
        distance_(d.positive("distance")), restitution_(d.get<double>("restitution")) {
        if (distance_ >= 1) d.fail("distance", fmt::format("must be below 1 dx, got {}", distance_));
        if (restitution_ < 0 || restitution_ > 1) d.fail("restitution", fmt::format("must lie in [0, 1], got {}", restitution_));
    }
    std::string name() const override { return "particleCollisions"; }
    std::string parameters() const override {
        return fmt::format("pairs closer than {} dx, restitution {}", distance_, restitution_);
    }

    bool collide(Simulation<D>& sim, const StepContext& step) override {
        auto& P = sim.mutableParticles();
        const auto& ns = sim.neighbours();
        const double reach = distance_ * sim.setup().dx, dt = step.dt;
        impulse_.resize(P.nFluid);
        // Every pair's impulse from the velocities before any collision, so that i and j see the same one.
        parallelFor(P.nFluid, [&](std::size_t i) {
            Vec<D> dv = Vec<D>::Zero();
            ns.forEachNeighbour(i, P.pos, Row::all, [&](const Neighbour<D>& nb) {
                const std::uint32_t j = nb.j;
                // Most pairs are too far apart to meet within dt: r >= reach + |v_ij| dt rules a collision out,
                // and r^2 >= 2.5 (reach^2 + |v_ij|^2 dt^2) implies it (with 25 % to spare over rounding, as
                // (a + b)^2 <= 2 (a^2 + b^2)), without a square root.
                const double r2 = nb.d.squaredNorm();
                if (r2 >= 2.5 * (reach * reach + (P.vel[i] - P.vel[j]).squaredNorm() * dt * dt)) return;
                const double r = std::sqrt(r2);
                if (r == 0) return;
                const Vec<D> n = nb.d / r;
                const double approach = -(P.vel[i] - P.vel[j]).dot(n);
                if (approach <= 0 || r - approach * dt >= reach) return;
                const double share = nb.wall ? 1.0 : P.mass[j] / (P.mass[i] + P.mass[j]);
                dv += ((1 + restitution_) * share * approach) * n;
            });
            impulse_[i] = dv;
        });
        parallelFor(P.nFluid, [&](std::size_t i) { P.vel[i] += impulse_[i]; });
        return true;
    }

private:
    double distance_, restitution_;
    std::vector<Vec<D>> impulse_;
};

namespace {
const RegisterEffect<ParticleCollisions> registered{{
    .name = "particleCollisions",
    .description = "pairs that would come closer than a fraction of dx collide instead of clumping (Kruisbrink 2018)",
    .home = EffectHome::sphSchemes,
    .keys = {{"distance", "0.5", "collision distance, in dx (below 1)"},
             {"restitution", "0", "fraction of the approach speed the pair parts with, in [0, 1]"}}}};
}

} // namespace sluice
