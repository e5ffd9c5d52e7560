// bodyMotion: the motion of one moving wall body over time, as its `motion` prescribes it: the position of the
// body's centroid (the mean of its particles in the sampled state), its orientation relative to the pose at
// t = 0 (the angle about z in 2-D, wrapped to (-180, 180] degrees; a unit quaternion in 3-D), and the velocity
// of the centroid and the angular velocity, from the motion itself.
//   paddle: { type: bodyMotion, body: paddle, interval: 0.01 }
#include "functions/FunctionObject.hpp"
#include "motion/RigidMotion.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <numbers>

namespace sluice {

template <int D> class BodyMotionReport : public FunctionObject<D> {
public:
    BodyMotionReport(const Dict& entry, const FunctionContext& context) : FunctionObject<D>(entry, context) {
        entry.allowOnly({"type", "body", "interval"});
        body_ = entry.get<std::string>("body");
        const auto& physics = context.setup->physics;
        index_ = physics.wallIndex(body_);
        std::vector<std::string> moving;
        for (const auto& w : physics.walls)
            if (w.moving) moving.push_back(w.name);
        if (index_ < 0 || !physics.walls[static_cast<std::size_t>(index_)].moving)
            entry.fail("body", fmt::format("no moving wall '{}' in constant/physicalProperties; moving walls: {}", body_,
                                           moving.empty() ? "none" : fmt::format("{}", fmt::join(moving, ", "))));
        const Dict motion = context.setup->physicsDict.sub("walls").sub(body_).sub("motion");
        motion_ = readMotion(motion, D, context.setup->caseDir);
    }

private:
    void sample(const Snapshot<D>& s) override {
        auto& out = this->csv(
            "bodyMotion.csv",
            fmt::format("# bodyMotion '{}': wall body '{}' moving as {}: centroid of its particles (m), orientation "
                        "relative to t = 0 ({}), velocity of the centroid (m/s) and angular velocity (rad/s) from the "
                        "motion; {}\n", this->name(), body_, motion_->describe(),
                        D == 2 ? "angle about z in degrees, wrapped to (-180, 180]" : "unit quaternion w, x, y, z",
                        this->sampling()),
            D == 2 ? "time,x,y,angle,vx,vy,omega" : "time,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz");
        const auto& P = s.particles();
        Vec3 centroid = Vec3::Zero();
        std::size_t n = 0;
        for (std::size_t w = 0; w < P.size(); ++w)
            if (P.kind[w] == Kind::wall && P.material[w] == index_) centroid.template head<D>() += P.pos[w], ++n;
        centroid /= static_cast<double>(std::max<std::size_t>(n, 1));
        const RigidPose pose = motion_->at(s.time());
        const Vec3 v = pose.pointVelocity(centroid);
        std::vector<double> values(centroid.data(), centroid.data() + D);
        if constexpr (D == 2) {
            values.push_back(std::atan2(pose.rotation(1, 0), pose.rotation(0, 0)) * 180 / std::numbers::pi);
        } else {
            const Eigen::Quaterniond q(pose.rotation);
            values.insert(values.end(), {q.w(), q.x(), q.y(), q.z()});
        }
        values.insert(values.end(), v.data(), v.data() + D);
        if constexpr (D == 2) values.push_back(pose.omega.z());
        else values.insert(values.end(), pose.omega.data(), pose.omega.data() + 3);
        std::string row = fmt::format("{:.9g}", s.time());
        for (double x : values) row += fmt::format(",{:.9g}", x);
        out.row(row);
    }

    std::string body_;
    int index_ = -1;
    std::unique_ptr<RigidMotion> motion_;
};

namespace {
const RegisterFunction<BodyMotionReport> registered{
    "bodyMotion", "position, orientation, velocity and angular velocity of a moving wall body", true};
}

} // namespace sluice
