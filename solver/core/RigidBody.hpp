#pragma once
// The state of a floating rigid body: what a written time keeps of it (<time>/bodies), so that a restart goes on
// bit-for-bit, as OpenFOAM's sixDoFRigidBodyMotionState. Vectors are 3-D; a 2-D body moves in the xy plane and
// turns about z. The orientation rotates the body from its pose at the start of the run.
#include <Eigen/Geometry>

#include <string>

namespace sluice {

struct RigidBodyState {
    std::string name;                  // its wall body in constant/physicalProperties
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();    // of mass
    Eigen::Vector3d startCentre = Eigen::Vector3d::Zero();   // the centre in the starting pose: a body point X
                                                            // is at centre + R (X - startCentre)
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    Eigen::Vector3d angularMomentum = Eigen::Vector3d::Zero();   // about the centre: the torques integrate it
    Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();   // I^-1 L of the last kick: the drifts turn by it
    // Of the last sub-step's forces: the wall particles' acceleration, which the wall model's pressure reads.
    Eigen::Vector3d acceleration = Eigen::Vector3d::Zero(), angularAcceleration = Eigen::Vector3d::Zero();
    double mass = 0;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();   // about the centre, in the body's starting pose
};

} // namespace sluice
