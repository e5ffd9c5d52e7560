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
//
// A lattice rarely fits a shape: a 0.55 m column at dx = 0.02 m is 28 points high and fills 0.56 m (+1.8 %). Each
// region's report says what it asked for and what its particles fill. A box may instead take `fit: extent`: a
// whole number of particles along each axis, the nearest to extent / dx, with the spacing along that axis
// adjusted to fill the extent exactly (0.55 / 28 = 0.019643 m), and each particle's mass rho times its own cell
// volume, so that the box holds rho0 V. `fit: lattice` (the default) keeps the points of spacing dx inside the
// shape, whatever its size.
#include "case/CaseFiles.hpp"
#include "io/TimeDirectory.hpp"

#include <array>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace sluice {

// What one region placed, for sluiceParticles' report. Volumes are areas in 2-D; NaN where they do not apply
// (wall layers, tanks, cuts) or are not computed (the section of an STL surface).
template <int D> struct RegionReport {
    std::size_t index = 0, line = 0;          // in `regions`, and the line of its `type`
    std::string type, role;                   // "box"; "fluid water", "wall tank" or "cut"
    int layers = 0;                           // wall layers (a tank's too); 0 when the region fills its shape
    bool fitExtent = false;                   // `fit: extent`
    std::size_t particles = 0;                // placed by this region (a later one may remove some); for a cut, removed
    double requestedVolume = std::numeric_limits<double>::quiet_NaN();   // the shape's
    double filledVolume = std::numeric_limits<double>::quiet_NaN();      // particles x their cell volume
    // A box: its extent max - min, the particles along each axis, their spacing and count x spacing. A tank: the
    // inner extent requested, and the one its walls enclose on the lattice (count x dx).
    bool box = false;
    Vec<D> requestedExtent = Vec<D>::Zero(), filledExtent = Vec<D>::Zero(), spacing = Vec<D>::Zero();
    std::array<long, D> counts{};
};

// The report of one region as sluiceParticles prints it: a line, and for a filled region a second (indented)
// line with the requested and the filled extent and volume, the difference in percent.
template <int D> std::string describe(const RegionReport<D>& region);

template <int D> struct GeneratedCase {
    double dx = 0;
    Particles<D> particles;
    std::vector<RegionReport<D>> regions;   // in particleDict's order
};

// Reads system/particleDict (and constant/physicalProperties for fluid names, walls, rho0 and the EOS), and
// returns the particles, fluid first. Every problem is a CaseError naming the file, line and key.
template <int D> GeneratedCase<D> generateParticles(const std::filesystem::path& caseDir);

// The dimension a case declares (constant/physicalProperties `dimension`).
int caseDimension(const std::filesystem::path& caseDir);

} // namespace sluice
