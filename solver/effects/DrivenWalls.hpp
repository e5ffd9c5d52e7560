#pragma once
// The particles of the wall bodies an effect drives (bodyMotion's prescribed motions, floatingBodies' rigid
// bodies) move rigidly with their body and carry its velocity and acceleration, which the wall model reads.
#include "core/ParallelLoops.hpp"
#include "core/Particles.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <vector>

namespace sluice {

// Where a wall particle goes over a sub-step, and its velocity and acceleration there.
struct WallKinematics {
    Eigen::Vector3d x, v, a;
};

// Moves every particle of a driven wall body: driven[body] is the index k of its motion, or -1 for a body the
// effect leaves alone, and kinematics(x, k) gives a particle at x (in 3-D) its WallKinematics. Returns the fastest
// of them, for the time step.
template <int D, class Kinematics>
double moveDrivenWalls(Particles<D>& P, const std::vector<int>& driven, const Kinematics& kinematics) {
    return parallelReduce(
        P.size(), 0.0,
        [&](std::size_t w, double speed) {
            if (P.kind[w] != Kind::wall) return speed;
            const int k = driven[static_cast<std::size_t>(P.material[w])];
            if (k < 0) return speed;
            Eigen::Vector3d x = Eigen::Vector3d::Zero();
            x.template head<D>() = P.pos[w];
            const WallKinematics m = kinematics(x, static_cast<std::size_t>(k));
            P.pos[w] = m.x.template head<D>();
            P.vel[w] = m.v.template head<D>();
            P.acc[w] = m.a.template head<D>();
            return std::max(speed, m.v.norm());
        },
        [](double a, double b) { return std::max(a, b); });
}

} // namespace sluice
