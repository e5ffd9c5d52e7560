#pragma once
// The two pair interactions. Each turns the states of a pair, projected on e_ij (from i to j), into
//   P: the pair pressure of the momentum equation   dv_i/dt += V_j P / rho_i  W'(r) e_ij
//   J: the velocity jump of the continuity equation drho_i/dt -= rho_i V_j J  W'(r)
// Riemann (Zhang, Hu & Adams 2017): P = 2 p*, J = 2 (U_L - U*). Weighted (classic WCSPH): P = p_i + p_j plus
// Monaghan's artificial viscosity, J = U_L - U_R.
#include "riemann/RiemannSolver.hpp"

namespace sluice {

struct PairState {
    double rho, p, c;
};

struct RiemannScheme {
    RiemannSolver solver;

    double P(const PairState& L, const PairState& R, double UL, double UR, double /*r*/) const {
        return solver.twicePStar(L.p, R.p, UL, UR, 0.5 * (L.rho + R.rho), 0.5 * (L.c + R.c));
    }
    double J(const PairState& L, const PairState& R, double UL, double UR) const {
        // rhoBar cBar = (rho_L + rho_R)(c_L + c_R) / 4, the second factor the same for every pair of one fluid
        return RiemannSolver::twiceUJump(L.p, R.p, UL, UR, (L.rho + R.rho) * (0.25 * (L.c + R.c)));
    }
};

struct WeightedScheme {
    double alpha = 0.02;
    double h = 1.0;

    double P(const PairState& L, const PairState& R, double UL, double UR, double r) const {
        double P = L.p + R.p;
        const double approach = UL - UR;      // v_ij . r_ij = -approach r
        if (approach > 0.0) {
            const double mu = -h * approach * r / (r * r + 0.01 * h * h);
            const double rhoBar = 0.5 * (L.rho + R.rho), cBar = 0.5 * (L.c + R.c);
            P += L.rho * R.rho * (-alpha * cBar * mu / rhoBar);
        }
        return P;
    }
    double J(const PairState&, const PairState&, double UL, double UR) const { return UL - UR; }
};

} // namespace sluice
