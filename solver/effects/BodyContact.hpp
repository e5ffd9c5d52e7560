#pragma once
// Contact of floating bodies with the other walls and with each other: a particle of a floating body and a wall
// particle of another body closer than the spacing dx (their surfaces, dx/2 outside each particle, overlap) repel
// by a linear spring-dashpot along their line of centres,
//   f = max(0, k (dx - r) - c v_n) e,   k = m (c0 / h)^2,   c = 2 sqrt(k m),
// m the particle's mass (the reduced mass of two floating particles). The spring's period, 2 pi h / c0, spans
// about 25 acoustic steps, and the dashpot damps it critically: bodies meet without bouncing and rest on a wall
// a small fraction of dx deep (under a load of f per particle, f / k). A fixed or moving wall takes no reaction.
#include "core/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace sluice {

template <int D> class BodyContact {
public:
    BodyContact(double dx, double h, double soundSpeed) : dx_(dx), skin_(0.5 * h), rate_(soundSpeed / h) {}

    // Adds the contact forces and moments on every floating body to `loads`, from the particles' positions and
    // velocities now: the pairs of the floating particles this process owns. `bodyOfWall`: per wall body its
    // floating body, or -1.
    void add(const Particles<D>& P, const std::vector<int>& bodyOfWall, const std::vector<RigidBodyState>& bodies,
             long step, OrderedBodyLoads& loads) {
        if (step != builtAt_ || moved(P) > 0.5 * skin_) findCandidates(P, bodyOfWall, step);
        for (const auto& [a, b] : candidates_) {
            const Vec<D> d = P.pos[a] - P.pos[b];
            const double r = d.norm();
            if (r >= dx_ || r == 0) continue;
            const int ba = bodyOfWall[static_cast<std::size_t>(P.material[a])];
            const int bb = bodyOfWall[static_cast<std::size_t>(P.material[b])];
            const double m = bb < 0 ? P.mass[a] : P.mass[a] * P.mass[b] / (P.mass[a] + P.mass[b]);
            const Vec<D> e = d / r;
            const double k = m * rate_ * rate_, c = 2 * std::sqrt(k * m);
            const double fn = std::max(0.0, k * (dx_ - r) - c * (P.vel[a] - P.vel[b]).dot(e));
            Eigen::Vector3d f = Eigen::Vector3d::Zero(), xa = Eigen::Vector3d::Zero(), xb = Eigen::Vector3d::Zero();
            f.template head<D>() = fn * e;
            xa.template head<D>() = P.pos[a];
            xb.template head<D>() = P.pos[b];
            const auto centre = [&](int body) { return bodies[static_cast<std::size_t>(body)].centre; };
            loads.add(P.id[a], P.id[b], ba, {f, (xa - centre(ba)).cross(f)});
            if (bb >= 0) loads.add(P.id[a], P.id[b], bb, {-f, (xb - centre(bb)).cross(-f)});
        }
    }

private:
    double moved(const Particles<D>& P) const {
        double most = 0;
        for (std::size_t k = 0; k < tracked_.size(); ++k) most = std::max(most, (P.pos[tracked_[k]] - trackedAt_[k]).norm());
        return most;
    }

    // The pairs within dx plus the skin: a floating particle that this process owns and a wall particle of another
    // body, a ghost or not (each pair of two floating bodies once). Rebuilt every advection step (the particles may
    // have been reordered) and when a floating particle has moved half the skin.
    void findCandidates(const Particles<D>& P, const std::vector<int>& bodyOfWall, long step) {
        builtAt_ = step;
        candidates_.clear();
        tracked_.clear();
        trackedAt_.clear();
        const double cell = dx_ + skin_;
        auto floating = [&](std::size_t w) { return bodyOfWall[static_cast<std::size_t>(P.material[w])] >= 0; };
        Vec<D> lo = Vec<D>::Constant(1e300), hi = Vec<D>::Constant(-1e300);
        for (std::size_t w = P.nFluid; w < P.nOwned(); ++w)
            if (P.kind[w] == Kind::wall && floating(w)) {
                lo = lo.cwiseMin(P.pos[w]), hi = hi.cwiseMax(P.pos[w]);
                tracked_.push_back(w);
                trackedAt_.push_back(P.pos[w]);
            }
        if (tracked_.empty()) return;
        lo.array() -= cell, hi.array() += cell;
        // Every wall particle near the floating ones, sorted by cell.
        using Key = std::array<long, D>;
        auto keyOf = [&](const Vec<D>& x) {
            Key k;
            for (int a = 0; a < D; ++a) k[static_cast<std::size_t>(a)] = static_cast<long>(std::floor((x[a] - lo[a]) / cell));
            return k;
        };
        std::vector<std::pair<Key, std::size_t>> walls;
        for (std::size_t w = 0; w < P.size(); ++w)
            if (P.kind[w] == Kind::wall && (P.pos[w].array() >= lo.array()).all() && (P.pos[w].array() <= hi.array()).all())
                walls.emplace_back(keyOf(P.pos[w]), w);
        std::sort(walls.begin(), walls.end());
        for (const std::size_t a : tracked_) {
            const int ba = bodyOfWall[static_cast<std::size_t>(P.material[a])];
            const Key home = keyOf(P.pos[a]);
            for (int n = 0; n < (D == 2 ? 9 : 27); ++n) {
                Key k = home;
                for (int c = 0, code = n; c < D; ++c, code /= 3) k[static_cast<std::size_t>(c)] += code % 3 - 1;
                auto it = std::lower_bound(walls.begin(), walls.end(), std::pair<Key, std::size_t>{k, 0});
                for (; it != walls.end() && it->first == k; ++it) {
                    const std::size_t b = it->second;
                    if (P.material[b] == P.material[a]) continue;
                    const int bb = bodyOfWall[static_cast<std::size_t>(P.material[b])];
                    if (bb >= 0 && bb < ba) continue;   // that body lists the pair
                    if ((P.pos[a] - P.pos[b]).norm() < cell) candidates_.emplace_back(a, b);
                }
            }
        }
    }

    double dx_, skin_, rate_;
    long builtAt_ = -1;
    std::vector<std::pair<std::size_t, std::size_t>> candidates_;
    std::vector<std::size_t> tracked_;
    std::vector<Vec<D>> trackedAt_;
};

} // namespace sluice
