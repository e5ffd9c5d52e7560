#include "ParticleGenerator.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace sluice {

namespace fs = std::filesystem;

namespace {

// More particles than this is almost surely a wrong spacing; say so before allocating.
constexpr double maxParticles = 2.0e8;

template <int D> Vec<D> vec(const std::vector<double>& v) {
    Vec<D> out;
    for (int k = 0; k < D; ++k) out[k] = v[k];
    return out;
}

// A shape: an inside test and a bounding box to lay the lattice over.
template <int D> struct Shape {
    Vec<D> lo, hi;
    std::function<bool(const Vec<D>&)> inside;
};

template <int D> Shape<D> readShape(const Dict& r, const std::string& type) {
    const auto n = static_cast<std::size_t>(D);
    if (type == "box") {
        const Vec<D> lo = vec<D>(r.numbers("min", n)), hi = vec<D>(r.numbers("max", n));
        for (int k = 0; k < D; ++k)
            if (!(hi[k] > lo[k])) r.fail("max", fmt::format("must exceed min on every axis (axis {})", "xyz"[k]));
        return {lo, hi, [lo, hi](const Vec<D>& x) { return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all(); }};
    }
    const Vec<D> c = vec<D>(r.numbers("centre", n));
    const double radius = r.positive("radius");
    if (type == "sphere")
        return {c.array() - radius, c.array() + radius,
                [c, radius](const Vec<D>& x) { return (x - c).squaredNorm() <= radius * radius; }};
    // cylinder: a circle in 2-D; in 3-D an axis (x, y or z) and a length from the centre of its base
    if constexpr (D == 2) {
        return {c.array() - radius, c.array() + radius,
                [c, radius](const Vec<D>& x) { return (x - c).squaredNorm() <= radius * radius; }};
    } else {
        const std::string axis = r.choiceOr("axis", {"x", "y", "z"}, "z");
        const int a = axis[0] - 'x';
        const double length = r.positive("length");
        Vec<D> lo = c.array() - radius, hi = c.array() + radius;
        lo[a] = c[a];
        hi[a] = c[a] + length;
        return {lo, hi, [c, radius, a, length](const Vec<D>& x) {
                    Vec<D> d = x - c;
                    const double along = d[a];
                    d[a] = 0;
                    return along >= 0 && along <= length && d.squaredNorm() <= radius * radius;
                }};
    }
}

template <int D> void checkCount(const Dict& r, const Vec<D>& lo, const Vec<D>& hi, double dx) {
    double count = 1;
    for (int k = 0; k < D; ++k) count *= std::ceil((hi[k] - lo[k]) / dx) + 1;
    if (count > maxParticles)
        r.fail("type", fmt::format("dx = {} would give about {:.3g} lattice points in this region (limit {:.0e}); "
                                   "is the spacing right?", dx, count, maxParticles));
}

// Lattice points lo + (k + 1/2) dx, k = first..last per axis.
template <int D, class F>
void forEachLatticePoint(const Vec<D>& lo, const std::array<long, D>& first, const std::array<long, D>& last,
                         double dx, F&& f) {
    std::array<long, D> k = first;
    while (true) {
        Vec<D> x;
        for (int a = 0; a < D; ++a) x[a] = lo[a] + (static_cast<double>(k[a]) + 0.5) * dx;
        f(x);
        int a = 0;
        while (a < D && ++k[a] > last[a]) k[a] = first[a], ++a;
        if (a == D) return;
    }
}

template <int D> struct Builder {
    double dx;
    std::vector<Vec<D>> fluidPos, fluidVel, wallPos;
    std::vector<double> fluidRho;
    std::vector<int> wallBody;
};

} // namespace

int caseDimension(const fs::path& caseDir) { return PhysicalProperties::read(caseDir).dimension; }

template <int D> GeneratedCase<D> generateParticles(const fs::path& caseDir) {
    const PhysicalProperties physics = PhysicalProperties::read(caseDir);
    const Dict dict = Dict::read(caseDir / "system/particleDict", "system/particleDict");
    dict.allowOnly({"dx", "regions"});
    const double dx = dict.positive("dx");
    const EquationOfState eos = physics.equationOfState();
    Vec<D> g;
    for (int k = 0; k < D; ++k) g[k] = physics.gravity[k];

    if (!dict.has("regions")) dict.failHere("missing key 'regions' (a list of regions)");
    const Dict::List regions = dict.list("regions");
    Builder<D> b{dx, {}, {}, {}, {}, {}};
    for (const Dict& r : regions) {
        const std::string type = r.choice("type", {"box", "sphere", "cylinder", "tank"});
        const std::size_t before = b.fluidPos.size() + b.wallPos.size();
        if (type == "tank") {
            r.allowOnly({"type", "wall", "min", "max", "layers", "open"});
            const std::string wall = r.get<std::string>("wall");
            const int body = physics.wallIndex(wall);
            if (body < 0) r.fail("wall", fmt::format("no wall '{}' in constant/physicalProperties 'walls'", wall));
            const Vec<D> lo = vec<D>(r.numbers("min", static_cast<std::size_t>(D))), hi = vec<D>(r.numbers("max", static_cast<std::size_t>(D)));
            const int layers = r.getOr<int>("layers", 3);
            if (layers < 1) r.fail("layers", fmt::format("must be at least 1, got {}", layers));
            std::array<bool, 2 * D> open{};
            if (r.has("open"))
                for (const auto& face : r.names("open")) {
                    int f = -1;
                    for (int a = 0; a < D; ++a) {
                        if (face == fmt::format("{}min", "xyz"[a])) f = 2 * a;
                        if (face == fmt::format("{}max", "xyz"[a])) f = 2 * a + 1;
                    }
                    if (f < 0) r.fail("open", fmt::format("unknown face '{}'; valid faces: {}", face,
                                                          D == 2 ? "xmin, xmax, ymin, ymax" : "xmin, xmax, ymin, ymax, zmin, zmax"));
                    open[f] = true;
                }
            checkCount<D>(r, lo.array() - layers * dx, hi.array() + layers * dx, dx);
            std::array<long, D> first, last;
            for (int a = 0; a < D; ++a) {
                first[a] = -layers;
                last[a] = static_cast<long>(std::llround((hi[a] - lo[a]) / dx)) - 1 + layers;
            }
            forEachLatticePoint<D>(lo, first, last, dx, [&](const Vec<D>& x) {
                bool outside = false;
                for (int a = 0; a < D; ++a) {
                    if ((x[a] < lo[a] && open[2 * a]) || (x[a] > hi[a] && open[2 * a + 1])) return;
                    outside = outside || x[a] < lo[a] || x[a] > hi[a];
                }
                if (!outside) return;
                b.wallPos.push_back(x);
                b.wallBody.push_back(body);
            });
        } else {
            r.allowOnly({"type", "fluid", "wall", "min", "max", "centre", "radius", "axis", "length", "hydrostatic",
                         "velocity", "initialFlow"});
            const bool isFluid = r.has("fluid");
            if (isFluid == r.has("wall")) r.failHere("a region gives exactly one of 'fluid: NAME' or 'wall: NAME'");
            int body = -1;
            if (isFluid) {
                const std::string fluid = r.get<std::string>("fluid");
                if (fluid != physics.fluidName)
                    r.fail("fluid", fmt::format("no fluid '{}' in constant/physicalProperties; valid fluids: {}", fluid,
                                                physics.fluidName));
            } else {
                body = physics.wallIndex(r.get<std::string>("wall"));
                if (body < 0) r.fail("wall", fmt::format("no wall '{}' in constant/physicalProperties 'walls'",
                                                         r.get<std::string>("wall")));
            }
            const Shape<D> shape = readShape<D>(r, type);
            checkCount<D>(r, shape.lo, shape.hi, dx);
            std::array<long, D> first{}, last;
            for (int a = 0; a < D; ++a) last[a] = static_cast<long>(std::ceil((shape.hi[a] - shape.lo[a]) / dx - 0.5 - 1e-9));
            const std::size_t firstFluid = b.fluidPos.size();
            forEachLatticePoint<D>(shape.lo, first, last, dx, [&](const Vec<D>& x) {
                if (!shape.inside(x)) return;
                if (isFluid) b.fluidPos.push_back(x);
                else b.wallPos.push_back(x), b.wallBody.push_back(body);
            });
            if (isFluid) {
                Vec<D> u = Vec<D>::Zero();
                if (r.has("velocity")) u = vec<D>(r.numbers("velocity", static_cast<std::size_t>(D)));
                b.fluidVel.resize(b.fluidPos.size(), u);
                b.fluidRho.resize(b.fluidPos.size(), physics.rho0);
                if (r.has("initialFlow")) {
                    const Dict flow = r.sub("initialFlow");
                    flow.allowOnly({"type", "U", "L"});
                    flow.choice("type", {"taylorGreen"});
                    if constexpr (D != 2) flow.fail("type", "taylorGreen is a 2-D flow");
                    const double U = flow.positive("U"), L = flow.positiveOr("L", 1.0), k = 2 * std::numbers::pi / L;
                    for (std::size_t i = firstFluid; i < b.fluidPos.size(); ++i) {
                        const double x = b.fluidPos[i][0], y = b.fluidPos[i][1];
                        b.fluidVel[i][0] = -U * std::cos(k * x) * std::sin(k * y);
                        b.fluidVel[i][1] = U * std::sin(k * x) * std::cos(k * y);
                        const double p = -0.25 * physics.rho0 * U * U * (std::cos(2 * k * x) + std::cos(2 * k * y));
                        b.fluidRho[i] = eos.density(eos.backgroundPressure() + p);
                    }
                }
                if (r.getOr<bool>("hydrostatic", false)) {
                    const double gn = g.norm();
                    if (gn == 0) r.fail("hydrostatic", "needs a non-zero gravity in constant/physicalProperties");
                    const Vec<D> up = -g / gn;
                    double surface = -1e300;
                    for (std::size_t i = firstFluid; i < b.fluidPos.size(); ++i) surface = std::max(surface, up.dot(b.fluidPos[i]));
                    surface += 0.5 * dx;
                    for (std::size_t i = firstFluid; i < b.fluidPos.size(); ++i)
                        b.fluidRho[i] = eos.density(eos.backgroundPressure() + physics.rho0 * gn * (surface - up.dot(b.fluidPos[i])));
                }
            }
        }
        if (b.fluidPos.size() + b.wallPos.size() == before)
            r.fail("type", fmt::format("this {} region holds no lattice point at dx = {}", type, dx));
    }
    if (b.fluidPos.empty()) dict.fail("regions", "no region gives fluid particles");

    GeneratedCase<D> out;
    out.dx = dx;
    auto& P = out.particles;
    P.nFluid = b.fluidPos.size();
    P.resize(b.fluidPos.size() + b.wallPos.size());
    const double volume = std::pow(dx, D);
    for (std::size_t i = 0; i < P.nFluid; ++i) {
        P.pos[i] = b.fluidPos[i];
        P.vel[i] = b.fluidVel[i];
        P.rho[i] = b.fluidRho[i];
        P.mass[i] = b.fluidRho[i] * volume;
        P.p[i] = eos.pressure(P.rho[i]);
    }
    for (std::size_t w = 0; w < b.wallPos.size(); ++w) {
        const std::size_t i = P.nFluid + w;
        P.pos[i] = b.wallPos[w];
        P.rho[i] = physics.rho0;
        P.mass[i] = physics.rho0 * volume;
        P.body[i] = b.wallBody[w];
    }
    for (std::size_t i = 0; i < P.size(); ++i) P.id[i] = static_cast<std::int64_t>(i);

    // Particles closer than half a spacing (overlapping regions) would start with an enormous pressure, or at
    // one point, where the pair direction is undefined.
    {
        Box<D> box;
        box.lo = P.pos[0];
        box.hi = P.pos[0];
        for (const auto& x : P.pos) box.lo = box.lo.cwiseMin(x), box.hi = box.hi.cwiseMax(x);
        box.lo.array() -= dx;
        box.hi.array() += dx;
        // Cells of a quarter spacing would cost memory for nothing: search at 2 dx, test the distance.
        NeighbourSearch<D> search(box, 2.0 * dx);
        search.build(P.pos, P.nFluid);
        for (std::size_t i = 0; i < P.nFluid; ++i)
            for (std::size_t k = search.rowBegin(i); k < search.rowEnd(i); ++k)
                if ((P.pos[i] - P.pos[search.neighbours()[k]]).norm() < 0.5 * dx)
                    dict.fail("regions", fmt::format("fluid particle at [{}] lies within dx/2 of a {} particle: "
                                                     "{} regions overlap", fmt::join(P.pos[i], ", "),
                                                     k < search.wallBegin(i) ? "fluid" : "wall",
                                                     k < search.wallBegin(i) ? "fluid" : "fluid and wall"));
    }
    return out;
}

template GeneratedCase<2> generateParticles<2>(const fs::path&);
template GeneratedCase<3> generateParticles<3>(const fs::path&);

} // namespace sluice
