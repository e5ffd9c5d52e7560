#pragma once
// Builds the initial particles of a case from system/particleDict: fluid filled on a lattice of spacing dx,
// and walls, filled or in layers. Each region's lattice starts at its own minimum corner (min + dx/2), so that
// a box and a tank with the same inner corner share one lattice.
//
//   dx: 0.01
//   regions:
//     - { type: tank, wall: tank, min: [0, 0], max: [3.22, 1.2], layers: 3, open: [ymax] }
//     - { type: box, fluid: water, min: [0, 0], max: [1.2, 0.6], hydrostatic: true }
//     - { type: sphere, fluid: water, centre: [0.5, 0.5], radius: 0.1 }        # a circle in 2-D
//     - { type: cylinder, wall: post, centre: [1, 0, 0], radius: 0.1, axis: z, length: 0.5 }
//     - { type: stl, file: constant/geometry/obstacle.stl, wall: obstacle, layers: 3, side: inside }
//     - { type: polygon, cut: true, points: [[0, 0], [1, 0], [0, 1]] }          # 2-D
//
// Regions apply in order, and a later region wins: a fluid region replaces the earlier fluid in its shape, a
// wall region removes the earlier fluid within its walls (and within dx/2 of them), a `cut: true` region
// removes the fluid inside it. So "tank, water column, obstacle" is a tank minus an obstacle with water inside.
// Wall particles are never removed; fluid left within dx/2 of a wall (a wall listed before the fluid it
// overlaps) is an error.
#include "case/CaseFiles.hpp"
#include "io/TimeDirectory.hpp"

#include <filesystem>

namespace sluice {

template <int D> struct GeneratedCase {
    double dx = 0;
    Particles<D> particles;
};

// Reads system/particleDict (and constant/physicalProperties for fluid names, walls, rho0 and the EOS), and
// returns the particles, fluid first. Every problem is a CaseError naming the file, line and key.
template <int D> GeneratedCase<D> generateParticles(const std::filesystem::path& caseDir);

// The dimension a case declares (constant/physicalProperties `dimension`).
int caseDimension(const std::filesystem::path& caseDir);

} // namespace sluice
