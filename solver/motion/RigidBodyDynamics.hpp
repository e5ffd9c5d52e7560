#pragma once
// The dynamics of a floating rigid body, integrated as the fluid is (position Verlet): each acoustic sub-step the
// body drifts half a step with its velocities, takes the kick of the forces found at that midpoint, and drifts
// the other half with the new velocities. The orientation is a unit quaternion (no Euler-angle singularity); the
// torques integrate the angular momentum L about the centre, and the angular velocity is I^-1 L with the inertia
// I = R I0 R^T of the present orientation, so that a torque-free body keeps L exactly and precesses as it must.
// Constraints fix chosen translations and rotations along the world axes: their rates stay zero.
#include "core/RigidBody.hpp"

#include <array>

namespace sluice {

struct BodyConstraints {
    std::array<bool, 3> freeTranslation{true, true, true}, freeRotation{true, true, true};
};

// A body's mass, centre and inertia about the centre, from its particles (each a lattice cell of volume V_k,
// carrying the share V_k / V of the mass, and its own inertia as a square or cube of side V_k^(1/D)).
struct MassProperties {
    double volume = 0, mass = 0;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

class MassSums {
public:
    explicit MassSums(int dimension) : dimension_(dimension) {}
    void add(const Eigen::Vector3d& x, double volume);
    // The properties of a body of mass `mass`, about `centre` (the particles' centroid when not given).
    MassProperties of(double mass, const Eigen::Vector3d* centre = nullptr) const;
    double volume() const { return volume_; }

private:
    int dimension_;
    double volume_ = 0, selfInertia_ = 0;          // sum V_k, sum V_k a_k^2 / 6
    Eigen::Vector3d first_ = Eigen::Vector3d::Zero();   // sum V_k x_k
    Eigen::Matrix3d second_ = Eigen::Matrix3d::Zero();  // sum V_k x_k x_k^T
};

// The inertia about the centre in the present orientation.
Eigen::Matrix3d worldInertia(const RigidBodyState& body);
// I^-1 L on the free rotations, zero on the fixed ones.
Eigen::Vector3d angularVelocity(const RigidBodyState& body, const BodyConstraints& constraints);
// Moves the centre by v h and turns the orientation by the body's angular velocity times h.
void drift(RigidBodyState& body, double h);
// The kick of force F and moment M (about the centre) over dt, on the free motions: the new velocity, angular
// momentum and angular velocity (I^-1 L in the present orientation), and the accelerations over the kick.
void kick(RigidBodyState& body, const Eigen::Vector3d& force, const Eigen::Vector3d& moment, double dt,
          const BodyConstraints& constraints);

} // namespace sluice
