#include "neighbours/NeighbourSearch.hpp"

#include "core/ParallelLoops.hpp"
#include "core/Storage.hpp"


#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sluice {

template <int D>
NeighbourSearch<D>::NeighbourSearch(const Box<D>& box, double cutoff) : box_(box), cutoff_(cutoff) {
    for (int k = 0; k < D; ++k) {
        const double L = box.hi[k] - box.lo[k];
        cells_[k] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(2.0 * L / cutoff)));
        if (box.periodic[k] && cells_[k] < 5)
            throw std::invalid_argument("a periodic axis must be at least 2.5 kernel supports long");
        cellSize_[k] = L / static_cast<double>(cells_[k]);
    }
    std::int64_t n = 1;
    for (int k = 0; k < D; ++k) n *= cells_[k];
    if (n >= std::numeric_limits<std::uint32_t>::max())
        throw std::invalid_argument("the neighbour grid would need more than 4e9 cells: is the domain right?");
    cellStart_.assign(static_cast<std::size_t>(n) + 1, 0);
}

template <int D> std::int64_t NeighbourSearch<D>::cellOf(const Vec<D>& x) const {
    std::int64_t index = 0;
    for (int k = D - 1; k >= 0; --k) {
        auto c = static_cast<std::int64_t>(std::floor((x[k] - box_.lo[k]) / cellSize_[k]));
        c = box_.periodic[k] ? ((c % cells_[k]) + cells_[k]) % cells_[k] : std::clamp<std::int64_t>(c, 0, cells_[k] - 1);
        index = index * cells_[k] + c;
    }
    return index;
}

// Counting sort of particle indices by cell: order_ lists particles cell by cell, by id within a cell. A row then
// lists its neighbours in an order that the particles decide, not their storage: the sums of a particle come out
// the same whatever the storage order, the reordering steps or the share of the particles a process holds.
template <int D>
void NeighbourSearch<D>::binParticles(const std::vector<Vec<D>>& pos, const std::vector<std::int64_t>& id) {
    const std::size_t n = pos.size();
    cellOfParticle_.resize(n);
    order_.resize(n);
    parallelFor(n, [&](std::size_t i) { cellOfParticle_[i] = static_cast<std::uint32_t>(cellOf(pos[i])); });
    std::fill(cellStart_.begin(), cellStart_.end(), 0);
    for (std::size_t i = 0; i < n; ++i) ++cellStart_[cellOfParticle_[i] + 1];
    for (std::size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
    std::vector<std::uint32_t>& cursor = permutation_;   // reused scratch
    cursor.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order_[cursor[cellOfParticle_[i]]++] = static_cast<std::uint32_t>(i);
    // Insertion sort: a cell holds a few particles, and since sortByCell orders them by id, they are nearly in order.
    parallelForBlocks(cellStart_.size() - 1, 4096, [&](std::size_t firstCell, std::size_t endCell) {
        for (std::size_t c = firstCell; c != endCell; ++c)
            for (std::uint32_t m = cellStart_[c] + 1; m < cellStart_[c + 1]; ++m) {
                const std::uint32_t j = order_[m];
                std::uint32_t q = m;
                for (; q > cellStart_[c] && id[order_[q - 1]] > id[j]; --q) order_[q] = order_[q - 1];
                order_[q] = j;
            }
    });
}

// Cells are half a cutoff wide, so the stencil is [-2, 2] cells per axis (about 30 % fewer candidates than
// cutoff-wide cells). Cells are numbered with x fastest, so the five cells of a stencil row are one contiguous
// range of the cell order (two ranges where a periodic x axis wraps).
template <int D>
template <class Scan>
void NeighbourSearch<D>::forEachStencilRange(const Vec<D>& x, Scan&& scan) const {
    std::array<std::int64_t, D> home;
    for (int k = 0; k < D; ++k) {
        const auto c = static_cast<std::int64_t>(std::floor((x[k] - box_.lo[k]) / cellSize_[k]));
        // Outside the box: wrapped on a periodic axis, binned into the border cell otherwise.
        home[k] = box_.periodic[k] ? ((c % cells_[k]) + cells_[k]) % cells_[k] : std::clamp<std::int64_t>(c, 0, cells_[k] - 1);
    }
    auto cells = [&](std::int64_t firstCell, std::int64_t lastCell) { scan(cellStart_[firstCell], cellStart_[lastCell + 1]); };
    constexpr int rows = D == 2 ? 5 : 25;
    for (int s = 0; s < rows; ++s) {
        std::int64_t rowIndex = 0;   // cell index of the row at x = 0
        bool inside = true;
        int code = s;
        for (int k = D - 1; k >= 1; --k) {
            const int offset = (k == 1 ? code % 5 : code / 5) - 2;
            std::int64_t c = home[k] + offset;
            if (c < 0 || c >= cells_[k]) {
                if (!box_.periodic[k]) { inside = false; break; }
                c = (c + cells_[k]) % cells_[k];
            }
            rowIndex = rowIndex * cells_[k] + c;
        }
        if (!inside) continue;
        rowIndex *= cells_[0];
        const std::int64_t lo = home[0] - 2, hi = home[0] + 2, n = cells_[0];
        if (!box_.periodic[0]) {
            cells(rowIndex + std::max<std::int64_t>(lo, 0), rowIndex + std::min(hi, n - 1));
        } else if (lo < 0) {
            cells(rowIndex, rowIndex + hi);
            cells(rowIndex + lo + n, rowIndex + n - 1);
        } else if (hi >= n) {
            cells(rowIndex + lo, rowIndex + n - 1);
            cells(rowIndex, rowIndex + hi - n);
        } else {
            cells(rowIndex + lo, rowIndex + hi);
        }
    }
}

// Rows are written in one pass straight into the list: each block of particles owns a slot of the list, sized
// from the previous build with some headroom. A block that outgrows its slot is counted to the end; the slots are
// then laid out again from the exact counts and the pass repeated (after a reordering, or a strong compression).
template <int D>
void NeighbourSearch<D>::build(const std::vector<Vec<D>>& pos, const std::vector<Kind>& kind,
                               const std::vector<std::int64_t>& id, std::size_t rows) {
    binParticles(pos, id);
    const std::size_t blocks = (rows + blockSize - 1) / blockSize;
    rowStart_.resize(rows);
    fluidCount_.resize(rows);
    wallCount_.resize(rows);
    if (slotStart_.size() != blocks + 1) {
        // The first build counts (its slots are empty); where the fluid count changed since (particles that moved
        // to or from another process), the blocks that stay keep their slots and a new one gets the mean's.
        const std::size_t kept = std::min(blocks, slotStart_.empty() ? 0 : slotStart_.size() - 1);
        const std::size_t mean = kept > 0 ? slotStart_[kept] / kept : 0;
        slotStart_.resize(blocks + 1);
        for (std::size_t b = kept; b < blocks; ++b) slotStart_[b + 1] = slotStart_[b] + mean;
        resizeToOverwrite(list_, slotStart_[blocks], 0);   // the slots hold the headroom
    }
    const double cut2 = cutoff_ * cutoff_;
    const bool periodic = box_.anyPeriodic();
    for (int attempt = 0; attempt < 2; ++attempt) {
        std::atomic<bool> overflow{false};
        parallelForBlocks(blocks, 1, [&](std::size_t firstBlock, std::size_t endBlock) {
            auto& [near, walls] = rowScratch_.local();
            for (std::size_t b = firstBlock; b != endBlock; ++b) {
                std::size_t at = slotStart_[b];
                const std::size_t slotEnd = slotStart_[b + 1];
                for (std::size_t i = b * blockSize, end = std::min(rows, i + blockSize); i < end; ++i) {
                    // The candidates within the cutoff, written without a branch: about half the candidates
                    // are in, and a branch on each would be mispredicted as often as not.
                    const Vec<D> x = pos[i];
                    std::size_t count = 0;
                    forEachStencilRange(x, [&](std::uint32_t first, std::uint32_t last) {
                        if (near.size() < count + (last - first)) near.resize(2 * (count + last - first));
                        // Locals, not the captured references, so that the loop keeps them in registers.
                        std::uint32_t* out = near.data();
                        const std::uint32_t* order = order_.data();
                        const Vec<D>* positions = pos.data();
                        const Vec<D> xi = x;
                        const double c2 = cut2;
                        const auto self = static_cast<std::uint32_t>(i);
                        std::size_t n = count;
                        if (periodic)
                            for (std::uint32_t m = first; m < last; ++m) {
                                const std::uint32_t j = order[m];
                                out[n] = j;
                                n += (box_.separation(xi, positions[j]).squaredNorm() < c2) & (j != self);
                            }
                        else
                            for (std::uint32_t m = first; m < last; ++m) {
                                const std::uint32_t j = order[m];
                                out[n] = j;
                                n += ((xi - positions[j]).squaredNorm() < c2) & (j != self);
                            }
                        count = n;
                    });
                    // Fluid neighbours first, in place, then the walls; both in the order found.
                    if (walls.size() < count) walls.resize(count);
                    std::uint32_t nf = 0, nw = 0;
                    for (std::size_t c = 0; c < count; ++c) {
                        const std::uint32_t j = near[c];
                        const bool wall = kind[j] == Kind::wall;
                        near[nf] = j, walls[nw] = j;
                        nf += !wall, nw += wall;
                    }
                    rowStart_[i] = at;
                    fluidCount_[i] = nf;
                    wallCount_[i] = nw;
                    if (at + nf + nw <= slotEnd) {
                        std::copy_n(near.begin(), nf, list_.begin() + static_cast<std::ptrdiff_t>(at));
                        std::copy_n(walls.begin(), nw, list_.begin() + static_cast<std::ptrdiff_t>(at + nf));
                    }
                    at += nf + nw;
                }
                if (at > slotEnd) overflow = true;
            }
        });
        if (!overflow) return;
        // Lay the slots out from the exact counts, with 20 % headroom for the builds to come.
        for (std::size_t b = 0; b < blocks; ++b) {
            std::size_t pairs = 0;
            for (std::size_t i = b * blockSize, end = std::min(rows, i + blockSize); i < end; ++i)
                pairs += fluidCount_[i] + wallCount_[i];
            slotStart_[b + 1] = slotStart_[b] + pairs + pairs / 5 + 16;
        }
        resizeToOverwrite(list_, slotStart_[blocks], 0);   // the slots hold the headroom
    }
}

template <int D> void NeighbourSearch<D>::sortByCell(Particles<D>& particles) {
    binParticles(particles.pos, particles.id);
    // Stable partition of the cell order into fluid first, then walls, by kind.
    const std::size_t n = particles.size();
    const auto& kind = particles.kind;
    const auto nFluid = static_cast<std::size_t>(std::count(kind.begin(), kind.end(), Kind::fluid));
    std::vector<std::uint32_t>& perm = permutation_;
    perm.resize(n);
    std::size_t f = 0, w = nFluid;
    for (std::uint32_t j : order_) perm[kind[j] == Kind::fluid ? f++ : w++] = j;
    particles.nFluid = nFluid;
    particles.forEachArray([&](auto& array) {
        // One scratch array per element type, passed along by swapping: no allocation once warm.
        auto& sorted = std::get<std::decay_t<decltype(array)>>(reorderScratch_);
        sorted.resize(n);
        parallelFor(n, [&](std::size_t i) { sorted[i] = array[perm[i]]; });
        array.swap(sorted);
    });
}

template <int D> std::size_t NeighbourSearch<D>::pairCount() const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < rowStart_.size(); ++i) n += fluidCount_[i] + wallCount_[i];
    return n;
}

template <int D> std::size_t NeighbourSearch<D>::memoryBytes() const {
    return list_.capacity() * sizeof(std::uint32_t) + cellStart_.capacity() * sizeof(std::uint32_t) +
           (order_.capacity() + permutation_.capacity() + fluidCount_.capacity() + wallCount_.capacity()) * 4 +
           (rowStart_.capacity() + slotStart_.capacity()) * 8 + cellOfParticle_.capacity() * 4 +
           std::get<0>(reorderScratch_).capacity() * sizeof(Vec<D>) + std::get<1>(reorderScratch_).capacity() * 8 +
           std::get<2>(reorderScratch_).capacity() * 8 + std::get<3>(reorderScratch_).capacity() * 4 +
           std::get<4>(reorderScratch_).capacity();
}

template class NeighbourSearch<2>;
template class NeighbourSearch<3>;

} // namespace sluice
