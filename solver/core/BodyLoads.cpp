#include "core/BodyLoads.hpp"

#include <algorithm>
#include <numeric>

namespace sluice {

std::vector<double> gatherInKeyOrder(const Communicator* world, std::vector<double> rows, std::size_t width,
                                     std::size_t key) {
    if (world && world->size() > 1) rows = world->gatherAll(rows);
    const auto keyOf = [&](std::size_t row, std::size_t k) { return std::bit_cast<std::int64_t>(rows[row * width + k]); };
    std::vector<std::size_t> order(rows.size() / width);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        for (std::size_t k = 0; k < key; ++k)
            if (keyOf(a, k) != keyOf(b, k)) return keyOf(a, k) < keyOf(b, k);
        return false;
    });
    std::vector<double> sorted;
    sorted.reserve(rows.size());
    for (const std::size_t row : order) sorted.insert(sorted.end(), &rows[row * width], &rows[row * width] + width);
    return sorted;
}

std::vector<BodyLoad> OrderedBodyLoads::total(const Communicator* world) const {
    const std::vector<double> terms = gatherInKeyOrder(world, terms_, termSize, 3);
    std::vector<BodyLoad> loads(bodies_);
    for (std::size_t t = 0; t < terms.size(); t += termSize) {
        BodyLoad& load = loads[static_cast<std::size_t>(std::bit_cast<std::int64_t>(terms[t + 2]))];
        load.force += Eigen::Vector3d(&terms[t + 3]);
        load.moment += Eigen::Vector3d(&terms[t + 6]);
    }
    return loads;
}

} // namespace sluice
