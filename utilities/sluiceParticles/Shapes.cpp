#include "Shapes.hpp"

#include "SurfaceGeometry.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

namespace sluice {

namespace fs = std::filesystem;

namespace {

template <int D> Vec<D> vec(const std::vector<double>& v) {
    Vec<D> out;
    for (int k = 0; k < D; ++k) out[k] = v[static_cast<std::size_t>(k)];
    return out;
}

// Distance to an axis-aligned box from the per-axis excess q = |x - c| - half (the box SDF).
template <int N> double boxDistance(const Eigen::Matrix<double, N, 1>& q) {
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

Placement readPlacement(const Dict& r) {
    Placement p;
    if (r.has("scale")) {
        const double s = r.positive("scale");
        p.scale = {s, s, s};
    }
    if (r.has("rotate")) {
        const Dict rot = r.sub("rotate");
        rot.allowOnly({"axis", "angle"});
        const auto axis = rot.numbers("axis", 3);
        if (axis[0] == 0 && axis[1] == 0 && axis[2] == 0) rot.fail("axis", "must not be the zero vector");
        std::copy(axis.begin(), axis.end(), p.axis.begin());
        p.angle = rot.get<double>("angle");
    }
    if (r.has("translate")) {
        const auto t = r.numbers("translate", 3);
        std::copy(t.begin(), t.end(), p.translate.begin());
    }
    return p;
}

Shape<3> stlShape3(const Dict& r, const fs::path& caseDir) {
    const Placement placement = readPlacement(r);
    const std::string file = r.get<std::string>("file");
    auto surface = std::make_shared<StlSurface>([&] {
        try {
            return StlSurface(caseDir / file, placement);
        } catch (const std::runtime_error& e) {
            r.fail("file", fmt::format("{}: {}", file, e.what()));
        }
    }());
    return {surface->lo(), surface->hi(), [surface](const Vec<3>& x) { return surface->signedDistance(x); },
            surface->volume()};
}

Shape<2> polygonShape(const Dict& r, const std::string& key, std::vector<std::vector<Vec<2>>> loops) {
    try {
        // The area of one loop by the shoelace formula; a set of loops (holes by the odd-even rule) is not
        // summed here, as particleDict gives a polygon as one loop.
        double area = std::numeric_limits<double>::quiet_NaN();
        if (loops.size() == 1) {
            double twice = 0;
            const auto& loop = loops[0];
            for (std::size_t k = 0; k < loop.size(); ++k)
                twice += loop[k][0] * loop[(k + 1) % loop.size()][1] - loop[k][1] * loop[(k + 1) % loop.size()][0];
            area = std::abs(0.5 * twice);
        }
        auto polygon = std::make_shared<PolygonSet>(std::move(loops));
        return {polygon->lo(), polygon->hi(), [polygon](const Vec<2>& x) { return polygon->signedDistance(x); }, area};
    } catch (const std::invalid_argument& e) {
        r.fail(key, e.what());
    }
}

Shape<2> stlShape2(const Dict& r, const fs::path& caseDir) {
    if (!r.has("section"))
        r.failHere("a 2-D case takes the section of an STL surface: give 'section: { axis: z, at: 0 }'");
    const Dict plane = r.sub("section");
    plane.allowOnly({"axis", "at"});
    const int axis = plane.choice("axis", {"x", "y", "z"})[0] - 'x';
    const double at = plane.get<double>("at");
    const Placement placement = readPlacement(r);
    const std::string file = r.get<std::string>("file");
    std::shared_ptr<StlSurface> surface;
    try {
        surface = std::make_shared<StlSurface>(caseDir / file, placement);
    } catch (const std::runtime_error& e) {
        r.fail("file", fmt::format("{}: {}", file, e.what()));
    }
    try {
        auto section = std::make_shared<StlSection>(surface, axis, at);
        return {section->lo(), section->hi(), [section](const Vec<2>& x) { return section->signedDistance(x); }};
    } catch (const std::invalid_argument& e) {
        plane.fail("at", e.what());
    }
}

} // namespace

std::vector<std::string> shapeKeys(const std::string& type) {
    std::vector<std::string> keys = {"type", "fluid", "wall", "cut", "layers", "side",
                                     "hydrostatic", "velocity", "initialFlow", "fit"};
    auto add = [&](std::initializer_list<const char*> more) { keys.insert(keys.end(), more.begin(), more.end()); };
    if (type == "box") add({"min", "max"});
    if (type == "sphere") add({"centre", "radius"});
    if (type == "cylinder") add({"centre", "radius", "axis", "length"});
    if (type == "polygon") add({"points"});
    if (type == "stl") add({"file", "scale", "rotate", "translate", "section"});
    return keys;
}

template <int D> Shape<D> readShape(const Dict& r, const std::string& type, const fs::path& caseDir) {
    const auto n = static_cast<std::size_t>(D);
    if (type == "box") {
        const Vec<D> lo = vec<D>(r.numbers("min", n)), hi = vec<D>(r.numbers("max", n));
        for (int k = 0; k < D; ++k)
            if (!(hi[k] > lo[k])) r.fail("max", fmt::format("must exceed min on every axis (axis {})", "xyz"[k]));
        const Vec<D> c = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
        return {lo, hi, [c, half](const Vec<D>& x) { return boxDistance<D>(Vec<D>((x - c).cwiseAbs() - half)); },
                (hi - lo).prod()};
    }
    if (type == "polygon" || type == "stl") {
        if constexpr (D == 2) {
            if (type == "stl") return stlShape2(r, caseDir);
            std::vector<Vec<2>> loop;
            for (const auto& p : r.pointList("points", 2)) loop.push_back(Vec<2>(p[0], p[1]));
            return polygonShape(r, "points", {loop});
        } else {
            if (type == "polygon") r.fail("type", "a polygon is a 2-D shape; in 3-D use an STL surface");
            if (r.has("section")) r.fail("section", "a 3-D case uses the whole surface, not a section");
            return stlShape3(r, caseDir);
        }
    }
    const Vec<D> c = vec<D>(r.numbers("centre", n));
    const double radius = r.positive("radius");
    if (type == "sphere" || D == 2)   // a cylinder in 2-D is its circular section
        return {c.array() - radius, c.array() + radius, [c, radius](const Vec<D>& x) { return (x - c).norm() - radius; },
                D == 2 ? std::numbers::pi * radius * radius : 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3)};
    const int a = r.choiceOr("axis", {"x", "y", "z"}, "z")[0] - 'x';
    const double length = r.positive("length");
    Vec<D> lo = c.array() - radius, hi = c.array() + radius;
    lo[a] = c[a];
    hi[a] = c[a] + length;
    return {lo, hi, [c, radius, a, length](const Vec<D>& x) {
                Vec<D> d = x - c;
                const double along = d[a];
                d[a] = 0;
                // excess beyond the curved face and beyond the end faces
                const Eigen::Vector2d q(d.norm() - radius, std::abs(along - 0.5 * length) - 0.5 * length);
                return boxDistance<2>(q);
            },
            std::numbers::pi * radius * radius * length};
}

template Shape<2> readShape<2>(const Dict&, const std::string&, const fs::path&);
template Shape<3> readShape<3>(const Dict&, const std::string&, const fs::path&);

} // namespace sluice
