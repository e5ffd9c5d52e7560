#pragma once
// The particles within a cutoff of arbitrary points (grid nodes, probes, stations), for the post-processing
// functions. NeighbourSearch lists neighbours of particles only; this bins a range of particles into cells at least
// one cutoff wide once, and a query visits the 3^D cells around the point. Particles outside the box are binned
// into its border cells, as NeighbourSearch does; periodic axes use the minimum image. Visiting order is fixed
// (cell by cell, index order within a cell), so sums over the visited particles do not depend on threads.
#include "neighbours/NeighbourSearch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sluice {

template <int D> class PointSearch {
public:
    // Bins particles [0, count) of `pos` (kept by reference: it must outlive the search); with `within`, only
    // those in one of its regions, which a function that names the regions it reads never queries beyond.
    PointSearch(const Box<D>& box, double cutoff, const std::vector<Vec<D>>& pos, std::size_t count,
                const std::vector<Region<D>>* within = nullptr) :
        box_(box), cutoff_(cutoff), pos_(pos) {
        std::size_t total = 1;
        for (int k = 0; k < D; ++k) {
            const double L = box.hi[k] - box.lo[k];
            cells_[k] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(L / cutoff)));
            cellSize_[k] = L / static_cast<double>(cells_[k]);
            total *= static_cast<std::size_t>(cells_[k]);
        }
        std::vector<std::uint32_t> member;
        for (std::size_t j = 0; j < count; ++j)
            if (!within || std::any_of(within->begin(), within->end(), [&](const Region<D>& r) { return r.holds(box, pos[j]); }))
                member.push_back(static_cast<std::uint32_t>(j));
        std::vector<std::uint32_t> cell(member.size());
        start_.assign(total + 1, 0);
        for (std::size_t m = 0; m < member.size(); ++m) {
            std::int64_t c = 0;
            for (int k = D - 1; k >= 0; --k) c = c * cells_[k] + index(k, pos[member[m]][k]);
            cell[m] = static_cast<std::uint32_t>(c);
            ++start_[cell[m] + 1];
        }
        for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        order_.resize(member.size());
        std::vector<std::uint32_t> cursor(start_.begin(), start_.end() - 1);
        for (std::size_t m = 0; m < member.size(); ++m) order_[cursor[cell[m]]++] = member[m];
    }

    double cutoff() const { return cutoff_; }

    // visit(j, d) for every binned particle j with |d| < cutoff, d = x - x_j (minimum image).
    template <class Visit> void forEach(const Vec<D>& x, Visit&& visit) const {
        std::array<std::int64_t, D> home, first, last;
        for (int k = 0; k < D; ++k) {
            home[k] = index(k, x[k]);
            // A periodic axis of fewer than 3 cells is scanned whole, once; otherwise the 3 cells around.
            const bool whole = box_.periodic[k] && cells_[k] < 3;
            first[k] = whole ? 0 : box_.periodic[k] ? home[k] - 1 : std::max<std::int64_t>(home[k] - 1, 0);
            last[k] = whole ? cells_[k] - 1 : box_.periodic[k] ? home[k] + 1 : std::min(home[k] + 1, cells_[k] - 1);
        }
        const double cut2 = cutoff_ * cutoff_;
        std::array<std::int64_t, D> c = first;
        while (true) {
            std::int64_t cell = 0;
            for (int k = D - 1; k >= 0; --k) cell = cell * cells_[k] + (c[k] % cells_[k] + cells_[k]) % cells_[k];
            for (std::uint32_t m = start_[cell], end = start_[cell + 1]; m < end; ++m) {
                const std::uint32_t j = order_[m];
                const Vec<D> d = box_.separation(x, pos_[j]);
                if (d.squaredNorm() < cut2) visit(j, d);
            }
            int k = 0;
            while (k < D && ++c[k] > last[k]) c[k] = first[k], ++k;
            if (k == D) break;
        }
    }

private:
    std::int64_t index(int k, double x) const {
        const auto c = static_cast<std::int64_t>(std::floor((x - box_.lo[k]) / cellSize_[k]));
        return box_.periodic[k] ? (c % cells_[k] + cells_[k]) % cells_[k] : std::clamp<std::int64_t>(c, 0, cells_[k] - 1);
    }

    Box<D> box_;
    double cutoff_;
    const std::vector<Vec<D>>& pos_;
    std::array<std::int64_t, D> cells_{};
    Vec<D> cellSize_;
    std::vector<std::uint32_t> start_;   // particles of cell c: order_[start_[c] .. start_[c + 1])
    std::vector<std::uint32_t> order_;
};

} // namespace sluice
