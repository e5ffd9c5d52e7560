#include "motion/RigidBodyDynamics.hpp"

#include <Eigen/LU>

#include <cmath>

namespace sluice {

void MassSums::add(const Eigen::Vector3d& x, double volume) {
    volume_ += volume;
    selfInertia_ += volume * std::pow(volume, 2.0 / dimension_) / 6.0;
    first_ += volume * x;
    second_ += volume * x * x.transpose();
}

MassProperties MassSums::of(double mass, const Eigen::Vector3d* centre) const {
    MassProperties m;
    m.volume = volume_;
    m.mass = mass;
    m.centre = centre ? *centre : Eigen::Vector3d(first_ / volume_);
    // sum V_k r r^T about the centre c, with r = x - c: second - c first^T - first c^T + V c c^T.
    const Eigen::Vector3d& c = m.centre;
    const Eigen::Matrix3d S = second_ - c * first_.transpose() - first_ * c.transpose() + volume_ * c * c.transpose();
    const double density = mass / volume_;
    const Eigen::Matrix3d I = density * (S.trace() * Eigen::Matrix3d::Identity() - S + selfInertia_ * Eigen::Matrix3d::Identity());
    m.inertia = 0.5 * (I + I.transpose());   // symmetric to the bit, as <time>/bodies writes it (six numbers)
    return m;
}

Eigen::Matrix3d worldInertia(const RigidBodyState& body) {
    const Eigen::Matrix3d R = body.orientation.toRotationMatrix();
    return R * body.inertia * R.transpose();
}

Eigen::Vector3d angularVelocity(const RigidBodyState& body, const BodyConstraints& constraints) {
    // I_ff omega_f = L_f over the free rotations f (the fixed ones have omega = 0).
    int free[3], n = 0;
    for (int k = 0; k < 3; ++k)
        if (constraints.freeRotation[static_cast<std::size_t>(k)]) free[n++] = k;
    Eigen::Vector3d omega = Eigen::Vector3d::Zero();
    if (n == 0) return omega;
    const Eigen::Matrix3d I = worldInertia(body);
    Eigen::MatrixXd A(n, n);
    Eigen::VectorXd L(n);
    for (int a = 0; a < n; ++a) {
        L[a] = body.angularMomentum[free[a]];
        for (int b = 0; b < n; ++b) A(a, b) = I(free[a], free[b]);
    }
    const Eigen::VectorXd w = A.partialPivLu().solve(L);
    for (int a = 0; a < n; ++a) omega[free[a]] = w[a];
    return omega;
}

void drift(RigidBodyState& body, double h) {
    body.centre += h * body.velocity;
    const Eigen::Vector3d& omega = body.angularVelocity;
    const double angle = omega.norm() * h;
    if (angle > 0)
        body.orientation = (Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega.normalized())) * body.orientation).normalized();
}

void kick(RigidBodyState& body, const Eigen::Vector3d& force, const Eigen::Vector3d& moment, double dt,
          const BodyConstraints& constraints) {
    const Eigen::Vector3d before = body.angularVelocity;
    for (std::size_t k = 0; k < 3; ++k) {
        const int a = static_cast<int>(k);
        body.acceleration[a] = constraints.freeTranslation[k] ? force[a] / body.mass : 0.0;
        body.velocity[a] += dt * body.acceleration[a];
        body.angularMomentum[a] = constraints.freeRotation[k] ? body.angularMomentum[a] + dt * moment[a] : 0.0;
    }
    body.angularVelocity = angularVelocity(body, constraints);
    body.angularAcceleration = dt > 0 ? Eigen::Vector3d((body.angularVelocity - before) / dt) : Eigen::Vector3d::Zero();
}

} // namespace sluice
