#pragma once
// Prescribed rigid motions of a wall body, in the spirit of OpenFOAM's solidBodyMotionFunctions: each gives the
// body's pose at time t as a displacement of its reference point and a rotation about it, with the velocity and
// acceleration that come from the motion itself (never from differenced positions). Motions are 3-D; a 2-D case
// moves in the xy plane and rotates about z.
//   motion: { type: rotating, origin: [0.5, 0.2], omega: 3.14, rampTime: 0.5 }
// A ramp starts a motion smoothly over `rampTime`: r(t) = (1 - cos(pi t / T)) / 2, which has zero rate at t = 0
// and joins r = 1 with zero slope at T. Motions at a constant rate (linear, rotating) ramp their rate, so that the
// speed rises monotonically to its value; oscillations ramp their amplitude.
#include "case/Dict.hpp"

#include <Eigen/Geometry>

#include <filesystem>
#include <memory>
#include <string>

namespace sluice {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// A body's pose and its rates: a point X of the body in its pose at t = 0 is at
//   x(t) = origin + displacement + rotation (X - origin),
// and moves with v = velocity + omega x (x - c), a = acceleration + alpha x (x - c) + omega x (omega x (x - c)),
// where c = origin + displacement is the reference point now.
struct RigidPose {
    Vec3 origin = Vec3::Zero();          // the reference point at t = 0 (the axis of a rotation passes through it)
    Vec3 displacement = Vec3::Zero();
    Mat3 rotation = Mat3::Identity();
    Vec3 velocity = Vec3::Zero(), acceleration = Vec3::Zero();   // of the reference point
    Vec3 omega = Vec3::Zero(), alpha = Vec3::Zero();             // angular velocity and acceleration

    Vec3 centre() const { return origin + displacement; }
    Vec3 pointVelocity(const Vec3& x) const { return velocity + omega.cross(x - centre()); }
    Vec3 pointAcceleration(const Vec3& x) const {
        const Vec3 r = x - centre();
        return acceleration + alpha.cross(r) + omega.cross(omega.cross(r));
    }
};

// The smooth start: r, dr/dt, d2r/dt2 and the integral of r from 0 to t. Without a ramp, r = 1 and the integral t.
struct Ramp {
    double time = 0;
    double value(double t) const;
    double rate(double t) const;
    double curvature(double t) const;
    double integral(double t) const;
};

class RigidMotion {
public:
    virtual ~RigidMotion() = default;
    virtual RigidPose at(double t) const = 0;
    virtual std::string describe() const = 0;   // for the log
};

// Reads a `motion` dictionary of a wall body: type linear, rotating, oscillatingLinear, oscillatingRotating,
// table (a file relative to `caseDir`), or multiMotion, a list `motions` of these applied in order (the first moves
// the body, the next moves the result). Every error (an unknown type, a zero axis, a period that is not positive,
// times that do not increase) is one file:line line.
std::unique_ptr<RigidMotion> readMotion(const Dict& motion, int dimension, const std::filesystem::path& caseDir = ".");

} // namespace sluice
