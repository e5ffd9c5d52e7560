#pragma once
// The shapes of system/particleDict regions, each as a bounding box and a signed distance (negative inside):
// filling takes the lattice points with d <= 0, wall layers those with d in [-N dx, 0) or (0, N dx].
// Every shape takes `fit: lattice` (the default); a box also `fit: extent` (see ParticleGenerator.hpp).
//
//   box       min, max
//   sphere    centre, radius                      (a circle in 2-D)
//   cylinder  centre, radius, axis, length        (3-D; the centre of its base)
//   polygon   points: [[x, y], ...]               (2-D, a closed loop)
//   stl       file, scale (a factor: 0.001 for a surface in mm), rotate {axis, angle in degrees}, translate;
//             in 2-D also section {axis, at}: the section of the surface at the plane x[axis] = at
#include "case/Dict.hpp"
#include "core/Vector.hpp"

#include <filesystem>
#include <functional>
#include <limits>

namespace sluice {

template <int D> struct Shape {
    Vec<D> lo, hi;                                   // bounding box
    std::function<double(const Vec<D>&)> distance;   // signed; safe to call from several threads
    // The volume (area in 2-D) the shape encloses, exact for the primitives and the divergence theorem's for an
    // STL surface; NaN where it is not computed (the section of an STL surface), for sluiceParticles' report.
    double volume = std::numeric_limits<double>::quiet_NaN();
};

// The keys each shape type reads, for the region's allowOnly.
std::vector<std::string> shapeKeys(const std::string& type);

// Reads the shape of region `r`; geometry files are relative to the case directory.
template <int D> Shape<D> readShape(const Dict& r, const std::string& type, const std::filesystem::path& caseDir);

} // namespace sluice
