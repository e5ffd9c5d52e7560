#pragma once
// The wall model: what a fluid particle i sees of a wall particle w, in one place for the pair passes, the
// viscous term and the forces function object. Walls answer with the mirrored state of a one-sided Riemann
// problem: the velocity reflected at the wall (only the motion towards or away from the wall meets it; sliding
// along it meets nothing, a free-slip wall; the viscous term makes a no-slip wall), and the pressure extrapolated
// from p_i hydrostatically along e_iw with the acceleration without pressure relative to the wall's.
// Each wall particle carries its body's velocity and acceleration (Particles vel, acc), set by the body.
#include "core/ParallelLoops.hpp"
#include "core/Particles.hpp"
#include "eos/EquationOfState.hpp"
#include "interaction/Schemes.hpp"
#include "kernels/Kernel.hpp"
#include "neighbours/NeighbourSearch.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <vector>

namespace sluice {

// The geometry of pair (i, j): unit vector e_ij (from i to j), distance r and W'(r).
template <int D> struct PairGeometry {
    Vec<D> e;
    double r;
    double dW;
};

template <int D> inline PairGeometry<D> pairGeometry(const Vec<D>& separation, const Kernel& kernel) {
    const double r = separation.norm();
    return {separation * (-1.0 / r), r, kernel.dW(r)};
}

// `Fluids` looks up the fluid particle's EOS (FluidStates, or OneFluid in the pair loops of a one-fluid case).
template <int D, class Fluids = FluidStates> struct WallModel {
    const Particles<D>* particles = nullptr;
    Fluids eos;                         // the wall state takes the EOS of the fluid particle it answers
    const Vec<D>* accPrior = nullptr;   // per fluid particle: the acceleration without pressure
    const Vec<D>* normal = nullptr;     // per fluid particle, into the fluid; null: reflect along e_iw
    bool kinematicContinuity = true;    // sphSchemes wallContinuity (case/CaseFiles.hpp, WallContinuity)

    // The mirrored velocity, v_i - 2 ((v_i - v_w) . n_i) n_i; without normals, 2 v_w - v_i.
    Vec<D> velocity(std::size_t i, std::size_t w, const Vec<D>& vi) const {
        const Vec<D>& vw = particles->vel[w];
        if (!normal) return 2.0 * vw - vi;
        const Vec<D>& n = normal[i];
        return vi - 2.0 * (vi - vw).dot(n) * n;
    }
    // The mirrored state: p_w = p_i + rho_i r max(0, (a_i - a_w) . e_iw), its density from the EOS.
    PairState state(std::size_t i, std::size_t w, const PairState& L, const Vec<D>& e, double r) const {
        const double pw = L.p + L.rho * r * std::max(0.0, (accPrior[i] - particles->acc[w]).dot(e));
        const EquationOfState& fluid = eos.of(i);
        const double rhow = fluid.density(pw);
        return {rhow, pw, fluid.soundSpeed(rhow)};
    }
    // The pair pressure P_iw of the momentum equation, dv_i/dt += V_w P_iw / rho_i W'(r) e_iw.
    template <class Scheme>
    double pairPressure(const Scheme& scheme, std::size_t i, std::size_t w, const PairState& L, const Vec<D>& vi,
                        const PairGeometry<D>& g) const {
        const double UL = vi.dot(g.e), UR = velocity(i, w, vi).dot(g.e);
        return scheme.P(L, state(i, w, L, g.e, g.r), UL, UR, g.r);
    }
};

// The velocity difference a viscous pair term acts on (case/CaseFiles.hpp, ViscousTerm): Morris' v_ij, or the
// central form's (d + 2) (v_ij . e) e, whose pair force lies along the pair and so has no moment.
template <int D> inline Vec<D> viscousPairVelocity(const Vec<D>& vij, const Vec<D>& d, double r, bool central) {
    if (!central) return vij;
    if (r == 0) return Vec<D>::Zero();   // coincident particles: no direction, and W'(0) = 0 in either form
    const Vec<D> e = d / r;
    return (D + 2) * vij.dot(e) * e;
}

// No-slip wall particle w's part of fluid particle i's viscous sum (Morris et al. 1997,
// dv_i/dt += 2 mu_i / rho_i sum_j V_j v_ij W'(r) / (r + eps), or its central form): the mirrored velocity
// 2 v_w - v_i makes v_iw twice v_i - v_w. v_w is the wall's velocity midway between i and w, where the mirror
// lies: a body turning at omega moves there at v_w + omega x (x_i - x_w) / 2, faster than at the wall particle,
// which sits deeper in it (for a body that does not turn the two are the same). LaminarViscosity applies it, and forces reports its reaction.
template <int D>
inline Vec<D> noSlipViscousSummand(const Particles<D>& P, std::size_t i, std::size_t w, double r, double dW, double eps,
                                   const Eigen::Vector3d& omega, bool central) {
    const Vec<D> d = P.pos[i] - P.pos[w];
    Vec<D> vw = P.vel[w];
    if (!omega.isZero()) {
        Eigen::Vector3d half = Eigen::Vector3d::Zero();
        half.head<D>() = 0.5 * d;
        vw += omega.cross(half).head<D>();
    }
    const Vec<D> viw = 2.0 * (P.vel[i] - vw);
    return (P.mass[w] / P.rho[w] * dW / (r + eps)) * viscousPairVelocity<D>(viw, d, r, central);
}

// n_i = -sum_w grad_i W_iw / |sum_w grad_i W_iw| over the wall neighbours: the wall's normal into the fluid as
// particle i sees it (along a flat wall the normal exactly, in a corner the bisector). Zero without walls near.
template <int D>
void wallNormals(const Particles<D>& P, const NeighbourSearch<D>& ns, const Kernel& kernel, std::vector<Vec<D>>& out) {
    out.resize(P.nFluid);
    parallelFor(P.nFluid, [&](std::size_t i) {
        Vec<D> sum = Vec<D>::Zero();
        ns.forEachNeighbour(i, P.pos, Row::walls, [&](const Neighbour<D>& w) {
            const auto g = pairGeometry(w.d, kernel);
            sum += g.dW * g.e;   // -grad_i W_iw = W'(r) e_iw, e_iw towards the wall and W' < 0
        });
        const double norm = sum.norm();
        out[i] = norm > 0 ? Vec<D>(sum / norm) : Vec<D>::Zero();
    });
}

} // namespace sluice
