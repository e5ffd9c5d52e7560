// waterHeight: the free-surface height at stations, as wave gauges measure it. The vertical is the axis of
// gravity (pointing against it); a station gives the horizontal coordinates, [x] in 2-D, [x, y] in 3-D. Along the
// vertical line through a station the fluid fraction is the kernel-interpolated volume of the fluid,
//   phi(x) = sum_j V_j W(|x - x_j|),
// 1 in the bulk (its mean over a lattice cell is the kernel's integral) and 1/2 on a flat free surface, half a
// spacing above the top particles.
// Two readings (`measure`):
//   surface (the default): the highest level where phi falls to 1/2, scanned down from 2h above the highest fluid
//     particle within 2h of the line in steps of dx/4, then bisected to dx/1000; NaN on a line through no fluid
//     (phi < 1/2 everywhere). Spray above the water reads as the surface.
//   depth: the integral of phi along the line, the fluid's thickness on it, as a wire wave probe (resistance or
//     capacitance) reads its wetted length and OpenFOAM's interfaceHeight integrates alpha; spray counts by its
//     volume, not its height, and a dry line reads 0. On water standing on a floor at the level 0 it is the surface.
//   gauges: { type: waterHeight, points: [[0.5], [1.0]], interval: 0.01, measure: depth }
#include "core/ParallelLoops.hpp"
#include "functions/FunctionObject.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <limits>

namespace sluice {

template <int D> class WaterHeight : public FunctionObject<D> {
public:
    WaterHeight(const Dict& entry, const FunctionContext& context) : FunctionObject<D>(entry, context) {
        entry.allowOnly({"type", "points", "interval", "measure"});
        depth_ = entry.choiceOr("measure", {"surface", "depth"}, "surface") == "depth";
        const auto& g = context.setup->physics.gravity;
        int axes = 0;
        for (int k = 0; k < D; ++k)
            if (g[k] != 0) vertical_ = k, ++axes;
        if (axes != 1)
            entry.fail("type", fmt::format("waterHeight needs gravity along one coordinate axis; constant/"
                                           "physicalProperties has gravity [{}]",
                                           fmt::join(g.begin(), g.begin() + D, ", ")));
        up_ = g[vertical_] < 0 ? 1.0 : -1.0;
        for (const auto& p : entry.pointList("points", D - 1)) {
            Vec<D> x = Vec<D>::Zero();
            for (int k = 0, m = 0; k < D; ++k)
                if (k != vertical_) x[k] = p[static_cast<std::size_t>(m++)];
            stations_.push_back(x);
        }
    }

    // The column of half-width 2h about each station's line: the fluid phi sums there.
    std::optional<std::vector<Region<D>>> reads(const Snapshot<D>& s) const override {
        std::vector<Region<D>> out;
        for (const auto& x : stations_) {
            Region<D> column = around(x, s.kernel().support());
            column.halfWidth[vertical_] = std::numeric_limits<double>::infinity();
            out.push_back(column);
        }
        return out;
    }

private:
    void sample(const Snapshot<D>& s) override {
        const char v = "xyz"[vertical_];
        std::string header =
            depth_
                ? fmt::format("# waterHeight '{}': fluid depth (m) on the vertical line at each station, the "
                              "integral along it of the fluid fraction phi = sum_j V_j W over the fluid (Simpson's "
                              "rule in steps of dx/8, dx = {} m), as a wire wave probe reads its wetted length; 0 "
                              "where dry; {}\n",
                              this->name(), s.setup().dx, this->sampling())
                : fmt::format("# waterHeight '{}': free-surface {} (m) at each station: the highest level on the "
                              "vertical line where the fluid fraction phi = sum_j V_j W over the fluid falls to 0.5, "
                              "scanned down from 2h above the fluid within 2h of the line in steps of dx/4 (dx = {} "
                              "m) and bisected; NaN where phi < 0.5 on the whole line; {}\n",
                              this->name(), v, s.setup().dx, this->sampling());
        std::string columns = "time";
        for (std::size_t k = 0; k < stations_.size(); ++k) {
            Vec<D> x = stations_[k];
            std::string at;
            for (int a = 0, m = 0; a < D; ++a)
                if (a != vertical_) at += fmt::format("{}{} = {}", m++ ? ", " : "", "xyz"[a], x[a]);
            header += fmt::format("# station {}: {}\n", k, at);
            columns += fmt::format(",{}{}", v, k);
        }
        auto& out = this->csv("waterHeight.csv", header, columns);

        const auto& P = s.particles();
        std::string row = fmt::format("{:.9g}", s.time());
        if (P.nFluid == 0) {
            for (std::size_t k = 0; k < stations_.size(); ++k) row += ",nan";
            out.row(row);
            return;
        }
        const double reach = s.kernel().support(), step = 0.25 * s.setup().dx;
        std::vector<double> heights(stations_.size());
        parallelFor(stations_.size(), [&](std::size_t k) {
            Vec<D> x = stations_[k];
            // The scan's range: the fluid within 2h of the line, the only fluid phi sees on it.
            double top = -std::numeric_limits<double>::infinity(), bottom = -top;
            for (std::size_t i = 0; i < P.nFluid; ++i) {
                Vec<D> d = s.grid().separation(P.pos[i], x);
                d[vertical_] = 0;
                if (d.cwiseAbs().maxCoeff() > reach) continue;
                top = std::max(top, up_ * P.pos[i][vertical_]);
                bottom = std::min(bottom, up_ * P.pos[i][vertical_]);
            }
            // phi at the level u, counted upwards
            auto phi = [&](double u) {
                x[vertical_] = up_ * u;
                return kernelVolume(s, x);
            };
            if (depth_) {
                heights[k] = 0;
                if (top < bottom) return;   // no fluid within 2h of the line
                const double from = bottom - reach, length = top - bottom + 2 * reach;
                // an even count of intervals of at most dx/8
                const int n = 2 * static_cast<int>(std::ceil(length / step));
                const double du = length / n;
                double sum = phi(from) + phi(from + length);
                for (int m = 1; m < n; ++m) sum += (m % 2 ? 4 : 2) * phi(from + m * du);
                heights[k] = sum * du / 3;
                return;
            }
            heights[k] = std::numeric_limits<double>::quiet_NaN();
            for (double above = top + reach, u = above - step; u >= bottom - reach; above = u, u -= step) {
                if (phi(u) < 0.5) continue;
                double lo = u, hi = above;   // phi(lo) >= 0.5 > phi(hi)
                while (hi - lo > 1e-3 * s.setup().dx) {
                    const double mid = 0.5 * (lo + hi);
                    (phi(mid) >= 0.5 ? lo : hi) = mid;
                }
                heights[k] = up_ * 0.5 * (lo + hi);
                break;
            }
        });
        for (double h : heights) row += fmt::format(",{:.9g}", h);
        out.row(row);
    }

    bool depth_ = false;   // measure: depth; else the surface
    int vertical_ = D - 1;
    double up_ = 1;
    std::vector<Vec<D>> stations_;
};

namespace {
const RegisterFunction<WaterHeight> registered{
    "waterHeight",
    "free-surface height at stations (the highest level where the fluid fraction is 0.5), or the depth on the line",
    true};
}

} // namespace sluice
