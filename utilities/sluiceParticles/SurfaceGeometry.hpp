#pragma once
// Closed surfaces given as geometry files, for particle generation: an STL surface in 3-D, and a set of closed
// loops in 2-D (a polygon from particleDict, or the section of an STL at a plane). Both answer the signed
// distance of a point (negative inside), which is what filling and wall layers need.
#include "core/Vector.hpp"

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sluice {

// How a surface is placed: scaled about the origin, then rotated `angle` degrees about `axis`, then translated.
struct Placement {
    std::array<double, 3> scale{1, 1, 1};
    std::array<double, 3> axis{0, 0, 1};
    double angle = 0;
    std::array<double, 3> translate{0, 0, 0};
};

// A closed, outward-oriented triangulated surface read from an ASCII or binary STL file. Its signed distance is
// safe to call from several TBB threads at once (each thread uses its own distance evaluator).
class StlSurface {
public:
    // Reads and places the surface; throws std::runtime_error saying why when it cannot be read, holds no
    // triangle, or is not closed (with the number of open edges and where one is).
    StlSurface(const std::filesystem::path& file, const Placement& placement);
    ~StlSurface();
    StlSurface(StlSurface&&) noexcept;

    double signedDistance(const Vec<3>& x) const;
    const Vec<3>& lo() const { return lo_; }
    const Vec<3>& hi() const { return hi_; }
    std::size_t triangles() const { return triangles_; }
    double volume() const { return volume_; }   // enclosed volume (divergence theorem)

    // The segments where the plane x[axis] = at cuts the surface, as 3-D points.
    std::vector<std::array<Vec<3>, 2>> section(int axis, double at) const;

private:
    struct Evaluators;
    std::unique_ptr<Evaluators> evaluators_;
    Vec<3> lo_, hi_;
    std::size_t triangles_ = 0;
    double volume_ = 0;
};

// The section of a closed surface at the plane x[axis] = at, in the two remaining coordinates (in order). The
// distance is the in-plane distance to the cut segments, and its sign the surface's own inside test: this stays
// right when the plane runs through mesh edges, where joining the segments into loops would not.
class StlSection {
public:
    // Throws std::invalid_argument when the plane does not cut the surface.
    StlSection(std::shared_ptr<const StlSurface> surface, int axis, double at);
    double signedDistance(const Vec<2>& x) const;
    const Vec<2>& lo() const { return lo_; }
    const Vec<2>& hi() const { return hi_; }

private:
    Vec<3> embed(const Vec<2>& x) const;
    std::shared_ptr<const StlSurface> surface_;
    int axis_;
    double at_;
    std::vector<std::array<Vec<3>, 2>> segments_;
    Vec<2> lo_, hi_;
};

// Closed loops in the plane; a point is inside when it is inside an odd number of loops (so a loop within a
// loop is a hole).
class PolygonSet {
public:
    // Throws std::invalid_argument when a loop has fewer than 3 points or no area.
    explicit PolygonSet(std::vector<std::vector<Vec<2>>> loops);
    double signedDistance(const Vec<2>& x) const;
    const Vec<2>& lo() const { return lo_; }
    const Vec<2>& hi() const { return hi_; }

private:
    std::vector<std::vector<std::array<double, 3>>> loops_;   // as 3-D points z = 0, as VTK's polygon tests take them
    std::vector<std::array<double, 6>> bounds_;
    Vec<2> lo_, hi_;
};

} // namespace sluice
