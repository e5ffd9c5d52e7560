// The case solved in a moving frame: the frame moves as its `motion` prescribes (the types of a wall's motion,
// motion/RigidMotion.hpp), and the walls, fixed in it, stay where they are. This is how a sloshing tank is run
// in its own frame when it turns (a uniform acceleration alone is bodyForceTable). With the frame's pose
// X = c(t) + R(t) (x - origin), its reference point's acceleration A and its angular velocity and acceleration
// omega, alpha (world axes), Newton's law in the frame reads (e.g. Goldstein, Classical Mechanics, section 4.10)
//   dv/dt = f + R^T (g - A) - W' x r - W x (W x r) - 2 W x v,   W = R^T omega, W' = R^T alpha, r = x - origin,
// with f the fluid's own forces and v the velocity in the frame. Gravity adds g; this effect the rest, at the
// advection step's midpoint and with the velocities of its start (Coriolis), into the prior acceleration, so
// that the wall pressure's extrapolation sees it as it sees gravity; the continuity equation's hydrostatic
// correction takes the uniform part R^T (g - A). Positions, velocities, probes and forces are all in the frame.
//   effects: { movingFrame: { motion: { type: oscillatingRotating, origin: [0.45, 0], amplitude: 4, period: 1.6 } } }
#include "core/ParallelLoops.hpp"
#include "core/Simulation.hpp"
#include "motion/RigidMotion.hpp"

#include <Eigen/Geometry>

#include <fmt/format.h>

namespace sluice {

template <int D> class MovingFrame : public Effect<D> {
public:
    MovingFrame(const CaseSetup& s, const EffectDict& d) : motion_(readMotion(d.own().sub("motion"), D, s.caseDir)) {
        for (int k = 0; k < 3; ++k) gravity_[k] = s.physics.gravity[static_cast<std::size_t>(k)];
    }
    std::string name() const override { return "movingFrame"; }
    std::string parameters() const override { return motion_->describe(); }

    void addBodyForce(Simulation<D>& sim, const StepContext& step) override {
        const RigidPose pose = motion_->at(step.time + 0.5 * step.dt);
        const Mat3 Rt = pose.rotation.transpose();
        const Vec3 uniform = Rt * (gravity_ - pose.acceleration) - gravity_, W = Rt * pose.omega, dW = Rt * pose.alpha;
        const Vec3 origin = pose.origin;
        sim.hydrostaticGravity() += uniform.template head<D>();
        const auto& P = sim.particles();
        auto& acc = sim.priorAcceleration();
        parallelFor(P.nFluid, [&](std::size_t i) {
            Vec3 r = -origin, v = Vec3::Zero();
            r.template head<D>() += P.pos[i];
            v.template head<D>() = P.vel[i];
            const Vec3 a = uniform - dW.cross(r) - W.cross(W.cross(r)) - 2.0 * W.cross(v);
            acc[i] += a.template head<D>();
        });
    }

private:
    std::unique_ptr<RigidMotion> motion_;
    Vec3 gravity_ = Vec3::Zero();
};

namespace {
const RegisterEffect<MovingFrame> registered{{
    .name = "movingFrame",
    .description = "the case solved in a frame that moves as its motion prescribes: gravity turned into the frame, "
                   "its acceleration, and the Euler, centrifugal and Coriolis terms (a sloshing tank in its own frame)",
    .home = EffectHome::physicalProperties,
    .keys = {{"motion", "", "the frame's motion, as a wall's motion entry (linear, rotating, oscillatingRotating, ...)"}}}};
}

} // namespace sluice
