#pragma once
// Particle storage as a structure of arrays. Every particle carries its kind (fluid or wall) and its material:
// for a fluid particle its fluid (an index into physicalProperties `fluids`), for a wall particle its body (an
// index into `walls`). What a particle is comes from `kind`, never from its index: the neighbour search and the
// wall model read it. The fluid that the solver advances is stored first, [0, nFluid), so that the loops over
// it are dense; a particle past it is a wall, or a fluid neighbour the solver does not advance (a ghost from
// another process, a particle waiting at an inlet). Arrays are reordered together (by cell, for memory
// locality, which also moves a particle whose kind changed into its range); `id` keeps each particle's identity
// across reorderings, for output and restart. In a decomposed run the last nGhost particles are ghosts: copies of
// other processes' particles near this one's region, which the neighbour search finds and nothing advances.
#include "core/Vector.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace sluice {

enum class Kind : std::uint8_t { fluid = 0, wall = 1 };

template <int D> struct Particles {
    std::vector<Vec<D>> pos;
    std::vector<Vec<D>> vel;
    std::vector<double> rho;
    std::vector<double> p;
    std::vector<double> mass;
    std::vector<double> drho;   // drho/dt of the last continuity pass (part of the state: Verlet uses it)
    std::vector<Vec<D>> acc;    // dv/dt of the last momentum pass
    std::vector<std::int64_t> id;
    std::vector<std::int32_t> material;   // fluid: its fluid; wall: its body
    std::vector<Kind> kind;
    std::size_t nFluid = 0;                // the advanced fluid, stored first
    std::size_t nGhost = 0;                // the ghosts, stored last

    std::size_t size() const { return pos.size(); }
    std::size_t nOwned() const { return size() - nGhost; }
    std::size_t nWall() const { return size() - nFluid; }

    void resize(std::size_t n) {
        pos.resize(n, Vec<D>::Zero());
        vel.resize(n, Vec<D>::Zero());
        rho.resize(n, 0.0);
        p.resize(n, 0.0);
        mass.resize(n, 0.0);
        drho.resize(n, 0.0);
        acc.resize(n, Vec<D>::Zero());
        id.resize(n, 0);
        material.resize(n, 0);
        kind.resize(n, Kind::fluid);
    }
    // nFluid fluid particles followed by nWall wall particles, all other fields zero: how builders lay them out.
    void layOut(std::size_t fluid, std::size_t walls) {
        resize(fluid + walls);
        std::fill(kind.begin(), kind.begin() + static_cast<long>(fluid), Kind::fluid);
        std::fill(kind.begin() + static_cast<long>(fluid), kind.end(), Kind::wall);
        nFluid = fluid;
    }

    // Applies `f(array)` to every per-particle array, so that reordering cannot forget one.
    template <class F> void forEachArray(F&& f) {
        f(pos); f(vel); f(rho); f(p); f(mass); f(drho); f(acc); f(id); f(material); f(kind);
    }
    template <class F> void forEachArray(F&& f) const {
        f(pos); f(vel); f(rho); f(p); f(mass); f(drho); f(acc); f(id); f(material); f(kind);
    }
};

} // namespace sluice
