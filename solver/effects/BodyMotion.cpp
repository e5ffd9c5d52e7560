// Wall bodies that move as their `motion` prescribes (motion/RigidMotion.hpp), for instance
//   walls: { paddle: { motion: { type: rotating, origin: [0.5, 0.3], rpm: 60, rampTime: 0.5 } } }
// Every acoustic sub-step [t, t + dt] each moving body carries its particles rigidly from their pose at t to the
// pose at t + dt, and sets their velocity and acceleration (and the body's angular velocity) to the motion's at
// the midpoint t + dt/2, where the pair passes take the forces. The wall model reads those (the mirrored
// velocity, the pressure extrapolation with a_w, the no-slip viscous mirror), so the pair loops do not change.
// Moving the particles by the increment of the pose, rather than from a stored reference position, keeps a
// restart from a written time bit-exact.
#include "core/Simulation.hpp"
#include "effects/DrivenWalls.hpp"
#include "motion/RigidMotion.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

namespace sluice {

template <int D> class BodyMotion : public Effect<D> {
public:
    BodyMotion(const CaseSetup& s, const EffectDict&) : motionOfBody_(s.physics.walls.size(), -1) {
        const Dict walls = s.physicsDict.subOrEmpty("walls");
        for (std::size_t b = 0; b < s.physics.walls.size(); ++b) {
            const Dict wall = walls.sub(s.physics.walls[b].name);
            if (!wall.has("motion")) continue;
            motionOfBody_[b] = static_cast<int>(motions_.size());
            names_.push_back(s.physics.walls[b].name);
            motions_.push_back(readMotion(wall.sub("motion"), D, s.caseDir));
        }
    }
    std::string name() const override { return "bodyMotion"; }
    std::string parameters() const override {
        std::vector<std::string> items;
        for (std::size_t m = 0; m < motions_.size(); ++m) items.push_back(names_[m] + ": " + motions_[m]->describe());
        return fmt::format("{}", fmt::join(items, "; "));
    }
    double maxWallSpeed() const override { return maxSpeed_; }

    // The bodies' velocity and acceleration at the start time (where a restart finds them posed).
    void initialise(Simulation<D>& sim) override { move(sim, sim.time(), 0.0); }
    void subStep(Simulation<D>& sim, double t, double dt) override { move(sim, t, dt); }

private:
    // Poses every moving body's particles from t to t + dt, and sets their rates at t + dt/2.
    void move(Simulation<D>& sim, double t, double dt) {
        std::vector<RigidPose> from, mid, to;
        for (const auto& motion : motions_) {
            from.push_back(motion->at(t));
            mid.push_back(motion->at(t + 0.5 * dt));
            to.push_back(motion->at(t + dt));
        }
        std::vector<Mat3> toMid(from.size()), toEnd(from.size());
        for (std::size_t m = 0; m < from.size(); ++m) {
            toMid[m] = mid[m].rotation * from[m].rotation.transpose();
            toEnd[m] = to[m].rotation * from[m].rotation.transpose();
        }
        auto& omega = sim.mutableWallAngularVelocity();
        for (std::size_t b = 0; b < motionOfBody_.size(); ++b)
            if (motionOfBody_[b] >= 0) omega[b] = mid[static_cast<std::size_t>(motionOfBody_[b])].omega;
        maxSpeed_ = moveDrivenWalls(sim.mutableParticles(), motionOfBody_, [&](const Vec3& x, std::size_t k) {
            const Vec3 r = x - from[k].centre();
            const Vec3 xMid = mid[k].centre() + toMid[k] * r;
            return WallKinematics{dt > 0 ? Vec3(to[k].centre() + toEnd[k] * r) : x, mid[k].pointVelocity(xMid),
                                  mid[k].pointAcceleration(xMid)};
        });
    }

    std::vector<int> motionOfBody_;   // per wall body: its motion, or -1 for a body that stays (fixedWalls)
    std::vector<std::string> names_;
    std::vector<std::unique_ptr<RigidMotion>> motions_;
    double maxSpeed_ = 0;
};

namespace {
const RegisterEffect<BodyMotion> registered{{
    .name = "bodyMotion",
    .description = "wall bodies moving as their 'motion' prescribes: linear, rotating, oscillatingLinear, "
                   "oscillatingRotating (implied by a wall's motion entry)",
    .implied = [](const CaseSetup& s) {
        return std::any_of(s.physics.walls.begin(), s.physics.walls.end(), [](const auto& w) { return w.moving; });
    }}};
}

} // namespace sluice
