#pragma once
// The linearised acoustic Riemann solver of Zhang, Hu & Adams (2017) for one particle pair, along e_ij (from i
// to j). The low-dissipation limiter beta = min(eta max(U_L - U_R, 0), c) puts dissipation only on compressing
// pairs; beta = c is the plain acoustic solver.

#include <algorithm>

namespace sluice {

struct RiemannSolver {
    double eta = 3.0;
    bool limited = true;

    double pStar(double pL, double pR, double UL, double UR, double rhoBar, double cBar) const {
        const double jump = UL - UR;    // > 0: the particles approach each other
        const double beta = limited ? std::min(eta * std::max(jump, 0.0), cBar) : cBar;
        return 0.5 * (pL + pR) + 0.5 * rhoBar * beta * jump;
    }

    // U*, the interface velocity along e_ij; it is never limited.
    static double UStar(double pL, double pR, double UL, double UR, double rhoBar, double cBar) {
        return 0.5 * (UL + UR) + 0.5 * (pL - pR) / (rhoBar * cBar);
    }
};

} // namespace sluice
