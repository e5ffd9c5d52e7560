#include "neighbours/NeighbourSearch.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_scan.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sluice {

template <int D>
NeighbourSearch<D>::NeighbourSearch(const Box<D>& box, double cutoff) : box_(box), cutoff_(cutoff) {
    for (int k = 0; k < D; ++k) {
        const double L = box.hi[k] - box.lo[k];
        cells_[k] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(L / cutoff)));
        if (box.periodic[k] && cells_[k] < 3)
            throw std::invalid_argument("a periodic axis must be at least three kernel supports long");
        cellSize_[k] = L / static_cast<double>(cells_[k]);
    }
    std::int64_t n = 1;
    for (int k = 0; k < D; ++k) n *= cells_[k];
    cellStart_.assign(static_cast<std::size_t>(n) + 1, 0);
}

template <int D> std::int64_t NeighbourSearch<D>::cellOf(const Vec<D>& x) const {
    std::int64_t index = 0;
    for (int k = D - 1; k >= 0; --k) {
        auto c = static_cast<std::int64_t>(std::floor((x[k] - box_.lo[k]) / cellSize_[k]));
        c = std::clamp<std::int64_t>(c, 0, cells_[k] - 1);
        index = index * cells_[k] + c;
    }
    return index;
}

// Counting sort of particle indices by cell: order_ lists particles cell by cell, in index order within a cell.
template <int D> void NeighbourSearch<D>::binParticles(const std::vector<Vec<D>>& pos) {
    const std::size_t n = pos.size();
    cellOfParticle_.resize(n);
    order_.resize(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) cellOfParticle_[i] = cellOf(pos[i]);
    });
    std::fill(cellStart_.begin(), cellStart_.end(), 0);
    for (std::size_t i = 0; i < n; ++i) ++cellStart_[cellOfParticle_[i] + 1];
    for (std::size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
    std::vector<std::uint32_t>& cursor = permutation_;   // reused scratch
    cursor.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order_[cursor[cellOfParticle_[i]]++] = static_cast<std::uint32_t>(i);
}

template <int D>
template <class Visit>
void NeighbourSearch<D>::forEachCandidate(const Vec<D>& x, const std::vector<Vec<D>>& pos, Visit&& visit) const {
    std::array<std::int64_t, D> home;
    for (int k = 0; k < D; ++k)
        home[k] = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((x[k] - box_.lo[k]) / cellSize_[k])),
                                           0, cells_[k] - 1);
    const double cut2 = cutoff_ * cutoff_;
    constexpr int stencil = D == 2 ? 9 : 27;
    for (int s = 0; s < stencil; ++s) {
        std::int64_t index = 0;
        bool inside = true;
        int code = s;
        std::array<std::int64_t, D> c;
        for (int k = 0; k < D; ++k) {
            c[k] = home[k] + (code % 3) - 1;
            code /= 3;
            if (c[k] < 0 || c[k] >= cells_[k]) {
                if (!box_.periodic[k]) { inside = false; break; }
                c[k] = (c[k] + cells_[k]) % cells_[k];
            }
        }
        if (!inside) continue;
        for (int k = D - 1; k >= 0; --k) index = index * cells_[k] + c[k];
        for (std::uint32_t m = cellStart_[index]; m < cellStart_[index + 1]; ++m) {
            const std::uint32_t j = order_[m];
            const Vec<D> d = box_.separation(x, pos[j]);
            if (d.squaredNorm() < cut2) visit(j);
        }
    }
}

template <int D> void NeighbourSearch<D>::build(const std::vector<Vec<D>>& pos, std::size_t nFluid) {
    binParticles(pos);
    fluidCount_.resize(nFluid);
    wallCount_.resize(nFluid);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nFluid), [&](const auto& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            std::uint32_t nf = 0, nw = 0;
            forEachCandidate(pos[i], pos, [&](std::uint32_t j) {
                if (j == i) return;
                (j < nFluid ? nf : nw)++;
            });
            fluidCount_[i] = nf;
            wallCount_[i] = nw;
        }
    });
    rowStart_.resize(nFluid + 1);
    wallStart_.resize(nFluid);
    rowStart_[0] = 0;
    for (std::size_t i = 0; i < nFluid; ++i) {
        wallStart_[i] = rowStart_[i] + fluidCount_[i];
        rowStart_[i + 1] = wallStart_[i] + wallCount_[i];
    }
    list_.resize(rowStart_[nFluid]);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nFluid), [&](const auto& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            std::size_t f = rowStart_[i], w = wallStart_[i];
            forEachCandidate(pos[i], pos, [&](std::uint32_t j) {
                if (j == i) return;
                list_[j < nFluid ? f++ : w++] = j;
            });
        }
    });
}

template <int D> void NeighbourSearch<D>::sortByCell(Particles<D>& particles) {
    binParticles(particles.pos);
    // Stable partition of the cell order into fluid first, then walls: the fluid/wall ranges stay intact.
    const std::size_t n = particles.size(), nFluid = particles.nFluid;
    std::vector<std::uint32_t>& perm = permutation_;
    perm.resize(n);
    std::size_t f = 0, w = nFluid;
    for (std::uint32_t j : order_) perm[j < nFluid ? f++ : w++] = j;
    particles.forEachArray([&](auto& array) {
        auto sorted = array;   // sorting happens every few hundred steps; a copy per array is cheap enough
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& r) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) sorted[i] = array[perm[i]];
        });
        array.swap(sorted);
    });
}

template <int D> std::size_t NeighbourSearch<D>::memoryBytes() const {
    return list_.capacity() * sizeof(std::uint32_t) + cellStart_.capacity() * sizeof(std::uint32_t) +
           (order_.capacity() + permutation_.capacity() + fluidCount_.capacity() + wallCount_.capacity()) * 4 +
           (rowStart_.capacity() + wallStart_.capacity() + cellOfParticle_.capacity()) * 8;
}

template class NeighbourSearch<2>;
template class NeighbourSearch<3>;

} // namespace sluice
