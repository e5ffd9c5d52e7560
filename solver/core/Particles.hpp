#pragma once
// Particle storage as a structure of arrays. Every particle carries its material: for a fluid particle its
// fluid (an index into physicalProperties `fluids`), for a wall particle its body (an index into `walls`). The
// kind is still the storage range: fluid first, [0, nFluid), walls after it, so that the loops over the fluid
// are dense (the VTK files write it as the `kind` array). Arrays are reordered together (by cell, for
// memory locality); `id` keeps each particle's identity across reorderings, for output and restart.
#include "core/Vector.hpp"

#include <cstdint>
#include <vector>

namespace sluice {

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
    std::size_t nFluid = 0;

    std::size_t size() const { return pos.size(); }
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
    }

    // Applies `f(array)` to every per-particle array, so that reordering cannot forget one.
    template <class F> void forEachArray(F&& f) {
        f(pos); f(vel); f(rho); f(p); f(mass); f(drho); f(acc); f(id); f(material);
    }
};

} // namespace sluice
