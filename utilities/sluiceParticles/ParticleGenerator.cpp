#include "ParticleGenerator.hpp"

#include "Shapes.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace sluice {

namespace fs = std::filesystem;

namespace {

// More particles than this is almost surely a wrong spacing; say so before allocating.
constexpr double maxParticles = 2.0e8;
// A region's particles replace earlier fluid closer than this (in dx) to its shape: that fluid would sit closer
// than half a spacing to the new particles. Just under 1/2, so that fluid on the same lattice, dx/2 from the
// surface, stays even when the surface comes from an STL file in single precision.
constexpr double clearance = 0.499;

template <int D> Vec<D> vec(const std::vector<double>& v) {
    Vec<D> out;
    for (int k = 0; k < D; ++k) out[k] = v[static_cast<std::size_t>(k)];
    return out;
}

template <int D> struct Seed {
    Vec<D> pos, vel;
    double rho;
    int body;        // < 0: fluid
    int fluid;       // the fluid of a fluid particle (an index into physicalProperties fluids)
    double volume;   // of the particle's lattice cell: its mass is rho volume
};

// What a region places: its points, the lattice's spacing along each axis (dx, or a box's extent over its count
// with `fit: extent`) and the volume of each point's cell (dx^D, or the product of the spacings).
template <int D> struct Placed {
    std::vector<Vec<D>> points;
    Vec<D> spacing;
    double cellVolume;
};

template <int D> void checkCount(const Dict& r, const Vec<D>& lo, const Vec<D>& hi, double dx) {
    double count = 1;
    for (int k = 0; k < D; ++k) count *= std::ceil((hi[k] - lo[k]) / dx) + 1;
    if (count > maxParticles)
        r.fail("type", fmt::format("dx = {} would give about {:.3g} lattice points in this region (limit {:.0e}); "
                                   "is the spacing right?", dx, count, maxParticles));
}

// Scans the lattice lo + (k + 1/2) dx, 0 <= k < count, row by row along x: `row(first, n, out)` appends the
// points it keeps of the row of n points starting at `first`. Slabs along the last axis are scanned in parallel
// and joined in order, so the points come in the same order whatever the thread count.
template <int D, class Row>
std::vector<Vec<D>> scanLattice(const Vec<D>& lo, const std::array<long, D>& count, double dx, const Row& row) {
    for (int a = 0; a < D; ++a)
        if (count[a] <= 0) return {};
    std::vector<std::vector<Vec<D>>> slabs(static_cast<std::size_t>(count[D - 1]));
    tbb::parallel_for(tbb::blocked_range<long>(0, count[D - 1]), [&](const tbb::blocked_range<long>& range) {
        for (long s = range.begin(); s != range.end(); ++s) {
            std::array<long, D> k{};
            k[D - 1] = s;
            while (true) {
                Vec<D> first;
                for (int a = 0; a < D; ++a) first[a] = lo[a] + (static_cast<double>(k[a]) + 0.5) * dx;
                row(first, count[0], slabs[static_cast<std::size_t>(s)]);
                int a = 1;
                while (a < D - 1 && ++k[a] >= count[a]) k[a] = 0, ++a;
                if (a >= D - 1) break;
            }
        }
    });
    std::vector<Vec<D>> points;
    for (auto& slab : slabs) points.insert(points.end(), slab.begin(), slab.end());
    return points;
}

// The lattice points that `keep(x)` accepts.
template <int D, class Keep>
std::vector<Vec<D>> latticePoints(const Vec<D>& lo, const std::array<long, D>& count, double dx, const Keep& keep) {
    return scanLattice<D>(lo, count, dx, [&](Vec<D> x, long n, std::vector<Vec<D>>& out) {
        for (long k = 0; k < n; ++k) {
            x[0] = lo[0] + (static_cast<double>(k) + 0.5) * dx;
            if (keep(x)) out.push_back(x);
        }
    });
}

// The lattice points whose signed distance d to a shape `keep(d)` accepts, where keep depends only on the sign of
// d once |d| > reach. A distance to an STL surface costs tens of microseconds, so it is evaluated only near the
// surface: the distance changes by at most dx from one point of a row to the next, so after a point at |d| the
// next (|d| - reach) / dx points lie beyond reach on the same side, and their bound |d| - m dx is passed instead.
template <int D, class Keep>
std::vector<Vec<D>> shapePoints(const Vec<D>& lo, const std::array<long, D>& count, double dx,
                                const std::function<double(const Vec<D>&)>& distance, double reach, const Keep& keep) {
    return scanLattice<D>(lo, count, dx, [&](Vec<D> x, long n, std::vector<Vec<D>>& out) {
        double known = 0;
        long knownAt = 0, boundUntil = -1;
        for (long k = 0; k < n; ++k) {
            x[0] = lo[0] + (static_cast<double>(k) + 0.5) * dx;
            double d;
            if (k <= boundUntil) {
                d = std::copysign(std::abs(known) - static_cast<double>(k - knownAt) * dx, known);
            } else {
                d = known = distance(x);
                knownAt = k;
                boundUntil = k + static_cast<long>(std::max(0.0, (std::abs(d) - reach) / dx));
            }
            if (keep(d)) out.push_back(x);
        }
    });
}

// `fit: extent`: count[a] points along axis a at lo + (k + 1/2) spacing[a], in the order of scanLattice (x
// fastest).
template <int D>
std::vector<Vec<D>> fittedLattice(const Vec<D>& lo, const std::array<long, D>& count, const Vec<D>& spacing) {
    long total = 1;
    for (int a = 0; a < D; ++a) total *= count[a];
    std::vector<Vec<D>> points(static_cast<std::size_t>(total));
    tbb::parallel_for(tbb::blocked_range<long>(0, total), [&](const tbb::blocked_range<long>& range) {
        for (long i = range.begin(); i != range.end(); ++i) {
            long rest = i;
            Vec<D>& x = points[static_cast<std::size_t>(i)];
            for (int a = 0; a < D; ++a) {
                x[a] = lo[a] + (static_cast<double>(rest % count[a]) + 0.5) * spacing[a];
                rest /= count[a];
            }
        }
    });
    return points;
}

// The lattice over [lo, hi]: points from lo + dx/2 up to the last one not beyond hi.
template <int D> std::array<long, D> latticeCount(const Vec<D>& lo, const Vec<D>& hi, double dx) {
    std::array<long, D> count;
    for (int a = 0; a < D; ++a) count[a] = static_cast<long>(std::ceil((hi[a] - lo[a]) / dx - 0.5 - 1e-9)) + 1;
    return count;
}

// Removes the earlier fluid that `claims` takes; returns how many particles it removed.
template <int D, class Claims> std::size_t removeFluid(std::vector<Seed<D>>& seeds, const Claims& claims) {
    std::vector<char> gone(seeds.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, seeds.size()), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i)
            gone[i] = seeds[i].body < 0 && claims(seeds[i].pos);
    });
    std::size_t kept = 0;
    for (std::size_t i = 0; i < seeds.size(); ++i)
        if (!gone[i]) seeds[kept++] = seeds[i];
    const std::size_t removed = seeds.size() - kept;
    seeds.resize(kept);
    return removed;
}

int wallBody(const Dict& r, const PhysicalProperties& physics) {
    const std::string wall = r.get<std::string>("wall");
    const int body = physics.wallIndex(wall);
    if (body < 0) r.fail("wall", fmt::format("no wall '{}' in constant/physicalProperties 'walls'", wall));
    return body;
}

// A tank: `layers` of wall particles outside the box [min, max], but for its open faces. Its walls lie on the
// lattice of spacing dx: `report` gets the inner extent they enclose against the requested one.
template <int D>
std::vector<Vec<D>> tankWalls(const Dict& r, double dx, std::function<bool(const Vec<D>&)>& shell,
                              RegionReport<D>& report) {
    r.allowOnly({"type", "wall", "min", "max", "layers", "open"});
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
    const Vec<D> outerLo = lo.array() - layers * dx, outerHi = hi.array() + layers * dx;
    checkCount<D>(r, outerLo, outerHi, dx);
    shell = [=](const Vec<D>& x) {
        bool outside = false;
        for (int a = 0; a < D; ++a) {
            if (x[a] < outerLo[a] || x[a] > outerHi[a]) return false;
            if ((x[a] < lo[a] && open[2 * a]) || (x[a] > hi[a] && open[2 * a + 1])) return false;
            outside = outside || x[a] < lo[a] || x[a] > hi[a];
        }
        return outside;
    };
    std::array<long, D> count;
    for (int a = 0; a < D; ++a) count[a] = std::llround((hi[a] - lo[a]) / dx) + 2 * layers;
    report.layers = layers;
    report.requestedExtent = hi - lo;
    for (int a = 0; a < D; ++a) {
        report.counts[static_cast<std::size_t>(a)] = count[a] - 2 * layers;
        report.filledExtent[a] = static_cast<double>(count[a] - 2 * layers) * dx;
    }
    return latticePoints<D>(outerLo, count, dx, shell);
}

// `spacing` is the lattice's along each axis: a hydrostatic region's free surface lies half of it above its top
// particles.
template <int D>
void setFluidState(const Dict& r, const PhysicalProperties::Fluid& fluid, const Vec<D>& g, double dx, bool fitExtent,
                   const Vec<D>& spacing, std::vector<Seed<D>>& seeds, std::size_t first) {
    const EquationOfState eos = fluid.equationOfState();
    if (r.has("velocity")) {
        const Vec<D> u = vec<D>(r.numbers("velocity", static_cast<std::size_t>(D)));
        for (std::size_t i = first; i < seeds.size(); ++i) seeds[i].vel = u;
    }
    if (r.has("initialFlow")) {
        const Dict flow = r.sub("initialFlow");
        flow.allowOnly({"type", "U", "L"});
        flow.choice("type", {"taylorGreen"});
        if constexpr (D != 2) flow.fail("type", "taylorGreen is a 2-D flow");
        const double U = flow.positive("U"), L = flow.positiveOr("L", 1.0), k = 2 * std::numbers::pi / L;
        for (std::size_t i = first; i < seeds.size(); ++i) {
            const double x = seeds[i].pos[0], y = seeds[i].pos[1];
            seeds[i].vel[0] = -U * std::cos(k * x) * std::sin(k * y);
            seeds[i].vel[1] = U * std::sin(k * x) * std::cos(k * y);
            const double p = -0.25 * fluid.rho0 * U * U * (std::cos(2 * k * x) + std::cos(2 * k * y));
            seeds[i].rho = eos.density(eos.backgroundPressure() + p);
        }
    }
    if (r.getOr<bool>("hydrostatic", false)) {
        const double gn = g.norm();
        if (gn == 0) r.fail("hydrostatic", "needs a non-zero gravity in constant/physicalProperties");
        const Vec<D> up = -g / gn;
        double surface = -1e300;
        for (std::size_t i = first; i < seeds.size(); ++i) surface = std::max(surface, up.dot(seeds[i].pos));
        // With `fit: extent` the spacing differs per axis: the one along gravity (weighted by the direction's
        // cosines squared when gravity is not along an axis).
        surface += fitExtent ? 0.5 * up.cwiseAbs2().dot(spacing) : 0.5 * dx;
        for (std::size_t i = first; i < seeds.size(); ++i)
            seeds[i].rho = eos.density(eos.backgroundPressure() + fluid.rho0 * gn * (surface - up.dot(seeds[i].pos)));
    }
}

// A region of a shape type: removes the earlier fluid it claims from `seeds` and returns its lattice points
// (none for a cut); `body` is the wall body, or -1 for fluid. `report` gets what it asked for and what it filled.
template <int D>
Placed<D> shapeRegion(const Dict& r, const std::string& type, const PhysicalProperties& physics, double dx,
                      const fs::path& caseDir, std::vector<Seed<D>>& seeds, int& body, RegionReport<D>& report) {
    r.allowOnly(shapeKeys(type));
    const bool isFluid = r.has("fluid"), isWall = r.has("wall"), isCut = r.getOr<bool>("cut", false);
    if (int(isFluid) + int(isWall) + int(r.has("cut")) != 1)
        r.failHere("a region gives exactly one of 'fluid: NAME', 'wall: NAME' or 'cut: true'");
    if (r.has("cut") && !isCut) r.fail("cut", "a cut region says 'cut: true'");
    if (isFluid && physics.fluidIndex(r.get<std::string>("fluid")) < 0)
        r.fail("fluid", fmt::format("no fluid '{}' in constant/physicalProperties; valid fluids: {}",
                                    r.get<std::string>("fluid"), physics.fluidNames()));
    if (isWall) body = wallBody(r, physics);
    if (!isFluid)
        for (const char* key : {"hydrostatic", "velocity", "initialFlow"})
            if (r.has(key)) r.fail(key, "only a fluid region has an initial state");
    if (!isWall)
        for (const char* key : {"layers", "side"})
            if (r.has(key)) r.fail(key, "only a wall region has layers");
    int layers = 0;
    bool outside = false;
    if (r.has("layers")) {
        layers = r.get<int>("layers");
        if (layers < 1) r.fail("layers", fmt::format("must be at least 1, got {}", layers));
        if (!r.has("side"))
            r.failHere("wall layers lie on one side of the surface: give 'side: inside' or 'side: outside'");
        outside = r.choice("side", {"inside", "outside"}) == "outside";
    } else if (r.has("side")) {
        r.fail("side", "needs 'layers: N' (without layers the wall fills the shape)");
    }
    const bool fitExtent = r.choiceOr("fit", {"lattice", "extent"}, "lattice") == "extent";
    if (fitExtent) {
        if (type != "box")
            r.fail("fit", fmt::format("'fit: extent' fills a box; a {} keeps the lattice of spacing dx (sluiceParticles "
                                      "reports the volume it fills)", type));
        if (isCut) r.fail("fit", "a cut region places no particle to fit");
        if (layers > 0) r.fail("fit", "wall layers lie at the spacing dx from the surface; 'fit: extent' fills a box");
    }
    report.role = isFluid ? "fluid " + r.get<std::string>("fluid") : isWall ? "wall " + r.get<std::string>("wall") : "cut";
    report.layers = layers;
    report.fitExtent = fitExtent;

    const Shape<D> shape = readShape<D>(r, type, caseDir);
    const double thickness = layers * dx, band = clearance * dx;
    const Vec<D> lo = shape.lo.array() - (outside ? thickness : 0.0);
    const Vec<D> hi = shape.hi.array() + (outside ? thickness : 0.0);
    checkCount<D>(r, lo, hi, dx);
    const auto& d = shape.distance;
    // Earlier fluid can only be claimed within the region's reach of its bounding box.
    const double reach = thickness + band + 0.01 * dx;
    auto near = [&](const Vec<D>& x) {
        return ((x.array() >= shape.lo.array() - reach) && (x.array() <= shape.hi.array() + reach)).all();
    };
    const double latticeCell = std::pow(dx, D);
    if (isCut) {
        report.particles = removeFluid(seeds, [&](const Vec<D>& x) { return near(x) && d(x) <= 0; });
        if (report.particles == 0) r.fail("cut", "this cut region removes no fluid particle");
        return {{}, Vec<D>::Constant(dx), latticeCell};
    }
    const auto count = latticeCount<D>(lo, hi, dx);
    if (outside) {
        removeFluid(seeds, [&](const Vec<D>& x) {
            if (!near(x)) return false;
            const double s = d(x);
            return s > -band && s <= thickness + band;
        });
        return {shapePoints<D>(lo, count, dx, d, reach, [&](double s) { return s > 0 && s <= thickness; }),
                Vec<D>::Constant(dx), latticeCell};
    }
    removeFluid(seeds, [&](const Vec<D>& x) { return near(x) && d(x) < band; });
    Placed<D> placed;
    if (fitExtent) {
        // The count nearest to extent / dx (at least one), and the spacing that makes it fill the extent.
        const Vec<D> extent = shape.hi - shape.lo;
        std::array<long, D> n;
        for (int a = 0; a < D; ++a) {
            n[a] = std::max(1L, std::lround(extent[a] / dx));
            placed.spacing[a] = extent[a] / static_cast<double>(n[a]);
        }
        placed.points = fittedLattice<D>(shape.lo, n, placed.spacing);
        placed.cellVolume = placed.spacing.prod();
    } else {
        placed = {shapePoints<D>(lo, count, dx, d, reach,
                                 [&](double s) { return s <= 0 && (layers == 0 || s >= -thickness); }),
                  Vec<D>::Constant(dx), latticeCell};
    }
    if (layers == 0) {
        report.requestedVolume = shape.volume;
        report.filledVolume = static_cast<double>(placed.points.size()) * placed.cellVolume;
    }
    if (type == "box" && layers == 0 && !placed.points.empty()) {
        // The count along each axis from the points' span: a box's points form a full lattice.
        Vec<D> first = placed.points.front(), last = placed.points.front();
        for (const auto& x : placed.points) first = first.cwiseMin(x), last = last.cwiseMax(x);
        report.box = true;
        report.requestedExtent = shape.hi - shape.lo;
        report.spacing = placed.spacing;
        for (int a = 0; a < D; ++a) {
            report.counts[static_cast<std::size_t>(a)] = std::lround((last[a] - first[a]) / placed.spacing[a]) + 1;
            report.filledExtent[a] = static_cast<double>(report.counts[static_cast<std::size_t>(a)]) * placed.spacing[a];
        }
    }
    return placed;
}

} // namespace

int caseDimension(const fs::path& caseDir) { return PhysicalProperties::read(caseDir).dimension; }

template <int D> std::string describe(const RegionReport<D>& r) {
    std::string out = fmt::format("Region {} (line {}): {}, {}", r.index, r.line, r.type, r.role);
    if (r.fitExtent) out += ", fit: extent";
    if (r.role == "cut") return out + fmt::format(": removes {} fluid particles", r.particles);
    out += fmt::format(": {} particles", r.particles);
    if (r.layers > 0 && r.type == "tank")
        return out + fmt::format(" in {} layers around the inner extent [{:.6g}] (count x dx), requested [{:.6g}]",
                                 r.layers, fmt::join(r.filledExtent, ", "), fmt::join(r.requestedExtent, ", "));
    if (r.layers > 0) return out + fmt::format(" in {} layers", r.layers);
    if (r.box) {
        out += fmt::format(" ({})", fmt::join(r.counts, " x "));
        if (r.fitExtent) out += fmt::format(", spacing [{:.6g}]", fmt::join(r.spacing, ", "));
    }
    const char* what = D == 2 ? "area" : "volume";
    const char* unit = D == 2 ? "m^2" : "m^3";
    out += "\n    ";
    if (r.box)
        out += fmt::format("extent [{:.6g}] requested, [{:.6g}] filled (count x spacing); ",
                           fmt::join(r.requestedExtent, ", "), fmt::join(r.filledExtent, ", "));
    if (std::isnan(r.requestedVolume))
        return out + fmt::format("{} filled {:.6g} {} (particles x dx^{}); the requested {} is not computed for an STL "
                                 "section", what, r.filledVolume, unit, D, what);
    const double change = 100 * (r.filledVolume / r.requestedVolume - 1);
    out += fmt::format("{} {:.6g} {} requested, {:.6g} {} filled ({:+.2f} %)", what, r.requestedVolume, unit,
                       r.filledVolume, unit, change);
    // The lattice keeps the spacing and misses a box's extent; say how to keep its volume instead.
    if (r.box && !r.fitExtent && ((r.filledExtent - r.requestedExtent).cwiseAbs().array() >
                                  1e-9 * r.requestedExtent.cwiseAbs().array()).any())
        out += "; 'fit: extent' fills the box exactly";
    return out;
}

template std::string describe<2>(const RegionReport<2>&);
template std::string describe<3>(const RegionReport<3>&);

namespace {

// Particles closer than half a spacing (overlapping regions) would start with an enormous pressure, or at one
// point, where the pair direction is undefined.
template <int D> void checkOverlaps(const Particles<D>& P, double dx, const Dict& dict) {
    Box<D> box;
    box.lo = P.pos[0];
    box.hi = P.pos[0];
    for (const auto& x : P.pos) box.lo = box.lo.cwiseMin(x), box.hi = box.hi.cwiseMax(x);
    box.lo.array() -= dx;
    box.hi.array() += dx;
    // Cells of a quarter spacing would cost memory for nothing: search at 2 dx, test the distance.
    NeighbourSearch<D> search(box, 2.0 * dx);
    search.build(P);
    for (std::size_t i = 0; i < P.nFluid; ++i)
        search.forEachNeighbour(i, P.pos, Row::all, [&](const Neighbour<D>& n) {
            if (n.d.norm() < 0.5 * dx)
                dict.fail("regions", fmt::format("fluid particle at [{}] lies within dx/2 of a {} particle: {} regions "
                                                 "overlap{}", fmt::join(P.pos[i], ", "), n.wall ? "wall" : "fluid",
                                                 n.wall ? "fluid and wall" : "fluid",
                                                 n.wall ? " (a wall region listed after the fluid cuts the fluid out)" : ""));
        });
}

// The particles of the seeds, fluid first, each part in region order.
template <int D> Particles<D> particlesOf(std::vector<Seed<D>>& seeds, const PhysicalProperties& physics, const Dict& dict) {
    std::stable_partition(seeds.begin(), seeds.end(), [](const Seed<D>& s) { return s.body < 0; });
    const auto nFluid = static_cast<std::size_t>(
        std::count_if(seeds.begin(), seeds.end(), [](const Seed<D>& s) { return s.body < 0; }));
    if (nFluid == 0) dict.fail("regions", "no region gives fluid particles");
    Particles<D> P;
    P.layOut(nFluid, seeds.size() - nFluid);
    const auto eos = physics.equationsOfState();
    for (std::size_t i = 0; i < seeds.size(); ++i) {
        P.pos[i] = seeds[i].pos;
        P.vel[i] = seeds[i].vel;
        P.rho[i] = seeds[i].rho;
        P.mass[i] = seeds[i].rho * seeds[i].volume;
        P.material[i] = seeds[i].body < 0 ? seeds[i].fluid : seeds[i].body;
        P.p[i] = eos[static_cast<std::size_t>(seeds[i].fluid)].pressure(seeds[i].rho);
        P.id[i] = static_cast<std::int64_t>(i);
    }
    return P;
}

} // namespace

template <int D> GeneratedCase<D> generateParticles(const fs::path& caseDir) {
    const PhysicalProperties physics = PhysicalProperties::read(caseDir);
    const Dict dict = Dict::read(caseDir / "system/particleDict", "system/particleDict");
    dict.allowOnly({"dx", "regions"});
    const double dx = dict.positive("dx");
    Vec<D> g;
    for (int k = 0; k < D; ++k) g[k] = physics.gravity[k];

    if (!dict.has("regions")) dict.failHere("missing key 'regions' (a list of regions)");
    std::vector<Seed<D>> seeds;
    std::vector<RegionReport<D>> reports;
    for (const Dict& r : dict.list("regions")) {
        const std::string type = r.choice("type", {"box", "sphere", "cylinder", "polygon", "stl", "tank"});
        RegionReport<D> report;
        report.index = reports.size();
        report.line = r.lineOf("type");
        report.type = type;
        Placed<D> placed{{}, Vec<D>::Constant(dx), std::pow(dx, D)};
        int body = -1;
        if (type == "tank") {
            body = wallBody(r, physics);
            std::function<bool(const Vec<D>&)> shell;
            placed.points = tankWalls<D>(r, dx, shell, report);
            removeFluid(seeds, shell);
            report.role = "wall " + r.get<std::string>("wall");
        } else {
            placed = shapeRegion<D>(r, type, physics, dx, caseDir, seeds, body, report);
            if (placed.points.empty() && r.getOr<bool>("cut", false)) {
                reports.push_back(report);
                continue;
            }
        }
        const auto& points = placed.points;
        if (points.empty()) r.fail("type", fmt::format("this {} region holds no lattice point at dx = {}", type, dx));
        report.particles = points.size();
        const std::size_t first = seeds.size();
        const int fluid = body < 0 ? physics.fluidIndex(r.get<std::string>("fluid")) : 0;
        const auto& properties = physics.fluids[static_cast<std::size_t>(fluid)];
        for (const auto& x : points) seeds.push_back({x, Vec<D>::Zero(), properties.rho0, body, fluid, placed.cellVolume});
        if (body < 0) setFluidState<D>(r, properties, g, dx, report.fitExtent, placed.spacing, seeds, first);
        reports.push_back(report);
    }
    GeneratedCase<D> out{dx, particlesOf(seeds, physics, dict), std::move(reports)};
    seeds = {};
    checkOverlaps(out.particles, dx, dict);
    return out;
}

template GeneratedCase<2> generateParticles<2>(const fs::path&);
template GeneratedCase<3> generateParticles<3>(const fs::path&);

} // namespace sluice
