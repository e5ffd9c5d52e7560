// bodyMotion: the motion of one moving or floating wall body over time: the position of its reference point, its
// orientation relative to the start (the angle about z in 2-D, wrapped to (-180, 180] degrees; a unit quaternion in
// 3-D), the velocity of the reference point and the angular velocity. For a body that follows a `motion` the point
// is its particles' centroid and the rates come from the motion itself; for a floating body, its centre of mass and
// the state the solver integrates (Simulation::bodies, kept in every written time).
//   paddle: { type: bodyMotion, body: paddle, interval: 0.01 }
#include "functions/FunctionObject.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sluice {

template <int D> class BodyMotionReport : public FunctionObject<D> {
public:
    BodyMotionReport(const Dict& entry, const FunctionContext& context) : FunctionObject<D>(entry, context) {
        entry.allowOnly({"type", "body", "interval"});
        body_ = entry.get<std::string>("body");
        auto body = readMovingBody(entry, *context.setup, D);
        index_ = body.index;
        motion_ = std::move(body.motion);
    }

private:
    void sample(const Snapshot<D>& s) override {
        auto& out = this->csv(
            "bodyMotion.csv",
            fmt::format("# bodyMotion '{}': wall body '{}' {}: {} (m), orientation relative to the start ({}), its "
                        "velocity (m/s) and the angular velocity (rad/s){}; {}\n", this->name(), body_,
                        motion_ ? "moving as " + motion_->describe() : "floating",
                        motion_ ? "centroid of its particles" : "centre of mass",
                        D == 2 ? "angle about z in degrees, wrapped to (-180, 180]" : "unit quaternion w, x, y, z",
                        motion_ ? " from the motion" : " of the integrated state", this->sampling()),
            D == 2 ? "time,x,y,angle,vx,vy,omega" : "time,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz");
        Vec3 point, v, omega;
        Eigen::Quaterniond q;
        if (motion_) {
            const auto& P = s.particles();
            point.setZero();
            std::size_t n = 0;
            for (std::size_t w = 0; w < P.size(); ++w)
                if (P.kind[w] == Kind::wall && P.material[w] == index_) point.template head<D>() += P.pos[w], ++n;
            point /= static_cast<double>(std::max<std::size_t>(n, 1));
            const RigidPose pose = motion_->at(s.time());
            v = pose.pointVelocity(point);
            omega = pose.omega;
            q = Eigen::Quaterniond(pose.rotation);
        } else {
            const auto& bodies = s.bodies();
            const auto it = std::find_if(bodies.begin(), bodies.end(), [&](const auto& b) { return b.name == body_; });
            if (it == bodies.end()) return;   // a time written before the body floated
            point = it->centre;
            v = it->velocity;
            q = it->orientation;
            omega = it->angularVelocity;
        }
        std::vector<double> values(point.data(), point.data() + D);
        if constexpr (D == 2) {
            const Mat3 R = q.toRotationMatrix();
            values.push_back(std::atan2(R(1, 0), R(0, 0)) * 180 / std::numbers::pi);
        } else {
            values.insert(values.end(), {q.w(), q.x(), q.y(), q.z()});
        }
        values.insert(values.end(), v.data(), v.data() + D);
        if constexpr (D == 2) values.push_back(omega.z());
        else values.insert(values.end(), omega.data(), omega.data() + 3);
        std::string row = fmt::format("{:.9g}", s.time());
        for (double x : values) row += fmt::format(",{:.9g}", x);
        out.row(row);
    }

    std::string body_;
    int index_ = -1;
    std::unique_ptr<RigidMotion> motion_;   // null for a floating body
};

namespace {
const RegisterFunction<BodyMotionReport> registered{
    "bodyMotion", "position, orientation, velocity and angular velocity of a moving or floating wall body", true};
}

} // namespace sluice
