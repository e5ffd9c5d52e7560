#pragma once
// The linearised acoustic Riemann solver of Zhang, Hu & Adams (2017) for one particle pair, along e_ij (from i
// to j). The low-dissipation limiter beta = min(eta max(U_L - U_R, 0), c) puts dissipation only on compressing
// pairs; beta = c is the plain acoustic solver.

#include <algorithm>
#include <cmath>
#include <limits>

namespace sluice {

class RiemannSolver {
public:
    RiemannSolver(double eta = 3.0, bool limited = true) :
        halfEta_(0.5 * eta), floor_(limited ? 0.0 : std::numeric_limits<double>::infinity()) {}

    // beta = min(eta max(jump, 0), c) limited, c plain, as one expression: the plain solver's floor lies above any
    // c, and eta max(x, 0) = eta/2 (x + |x|) exactly. The pair loops then test no flag and blend nothing.
    double beta(double jump, double cBar) const { return std::min(halfEta_ * (jump + std::fabs(jump)) + floor_, cBar); }

    // The pair terms take these two sums, 2 p* and 2 (U_L - U*), in the forms with the fewest operations:
    // the pair loops' cost is their arithmetic. jump = U_L - U_R > 0: the particles approach each other.
    double twicePStar(double pL, double pR, double UL, double UR, double rhoBar, double cBar) const {
        const double jump = UL - UR;
        return pL + pR + rhoBar * beta(jump, cBar) * jump;
    }
    static double twiceUJump(double pL, double pR, double UL, double UR, double rhoBarCBar) {
        return (UL - UR) - (pL - pR) / rhoBarCBar;
    }

    double pStar(double pL, double pR, double UL, double UR, double rhoBar, double cBar) const {
        return 0.5 * twicePStar(pL, pR, UL, UR, rhoBar, cBar);
    }
    // U*, the interface velocity along e_ij; it is never limited.
    static double UStar(double pL, double pR, double UL, double UR, double rhoBar, double cBar) {
        return UL - 0.5 * twiceUJump(pL, pR, UL, UR, rhoBar * cBar);
    }

private:
    double halfEta_, floor_;
};

} // namespace sluice
