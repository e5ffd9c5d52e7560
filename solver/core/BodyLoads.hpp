#pragma once
// The loads on floating bodies, summed in the order of the particles that exert them (by id), not in the order
// they are stored: the same sums, to the last bit, whatever the storage order and however many processes hold
// the particles. Each process adds the terms of the particles it owns; the sum gathers every process's terms.
#include "parallel/Communicator.hpp"

#include <Eigen/Core>

#include <bit>
#include <cstdint>
#include <vector>

namespace sluice {

// Every process's rows of `width` numbers, gathered on every process and sorted by their first `key` numbers,
// which are integers stored bit for bit (std::bit_cast): the same rows in the same order, whatever the order
// each process held them in and however many processes there are (world: null in a serial run).
std::vector<double> gatherInKeyOrder(const Communicator* world, std::vector<double> rows, std::size_t width,
                                     std::size_t key);

// A force on a body and its moment about the body's centre.
struct BodyLoad {
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
};

class OrderedBodyLoads {
public:
    explicit OrderedBodyLoads(std::size_t bodies) : bodies_(bodies) {}
    // The load on `body` that particle `id` exerts (`other`: the other particle of a pair's term, else -1). A zero
    // load adds nothing to the sum, and is left out.
    void add(std::int64_t id, std::int64_t other, int body, const BodyLoad& load) {
        if (load.force == Eigen::Vector3d::Zero() && load.moment == Eigen::Vector3d::Zero()) return;
        terms_.insert(terms_.end(), {std::bit_cast<double>(id), std::bit_cast<double>(other),
                                     std::bit_cast<double>(static_cast<std::int64_t>(body))});
        terms_.insert(terms_.end(), load.force.data(), load.force.data() + 3);
        terms_.insert(terms_.end(), load.moment.data(), load.moment.data() + 3);
    }
    // Each body's load, the terms of every process in the order of their ids (world: null in a serial run).
    std::vector<BodyLoad> total(const Communicator* world) const;

private:
    static constexpr std::size_t termSize = 9;   // id, other, body (the key), force, moment
    std::size_t bodies_;
    std::vector<double> terms_;
};

} // namespace sluice
