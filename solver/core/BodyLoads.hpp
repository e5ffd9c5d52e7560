#pragma once
// The loads on floating bodies, summed in the order of the particles that exert them (by id), not in the order
// they are stored: the same sums, to the last bit, whatever the storage order and however many processes hold
// the particles. Each process adds the terms of the particles it owns; the sum gathers every process's terms.
#include "parallel/Communicator.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace sluice {

// A force on a body and its moment about the body's centre.
struct BodyLoad {
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
};

class OrderedBodyLoads {
public:
    explicit OrderedBodyLoads(std::size_t bodies) : bodies_(bodies) {}
    // The load on `body` that particle `id` exerts (`other`: the other particle of a pair's term, else -1).
    void add(std::int64_t id, std::int64_t other, int body, const BodyLoad& load) {
        terms_.push_back({id, other, body, load});
    }
    // Each body's load, the terms of every process in the order of their ids (world: null in a serial run).
    std::vector<BodyLoad> total(const Communicator* world) const;

private:
    struct Term {
        std::int64_t id, other;
        int body;
        BodyLoad load;
    };
    std::size_t bodies_;
    std::vector<Term> terms_;
};

} // namespace sluice
