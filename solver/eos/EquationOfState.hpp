#pragma once
// Weakly-compressible equations of state: linear p = c0^2 (rho - rho0), or Tait
// p = rho0 c0^2 / gamma ((rho/rho0)^gamma - 1) with gamma = 7. Inverses give the density of a wall state.
#include <cmath>

namespace sluice {

enum class EosType { linear, tait };

class EquationOfState {
public:
    EquationOfState(EosType type, double rho0, double c0) : type_(type), rho0_(rho0), c0_(c0) {}

    double pressure(double rho) const {
        if (type_ == EosType::linear) return c0_ * c0_ * (rho - rho0_);
        return rho0_ * c0_ * c0_ / gamma * (pow7(rho / rho0_) - 1.0);
    }
    double density(double p) const {
        if (type_ == EosType::linear) return rho0_ + p / (c0_ * c0_);
        return rho0_ * std::pow(1.0 + gamma * p / (rho0_ * c0_ * c0_), 1.0 / gamma);
    }
    double soundSpeed(double rho) const {
        if (type_ == EosType::linear) return c0_;
        return c0_ * std::sqrt(pow6(rho / rho0_));   // c^2 = dp/drho = c0^2 (rho/rho0)^(gamma-1)
    }
    double rho0() const { return rho0_; }
    double c0() const { return c0_; }
    EosType type() const { return type_; }

    static constexpr double gamma = 7.0;

private:
    static double pow6(double x) { const double x3 = x * x * x; return x3 * x3; }
    static double pow7(double x) { return pow6(x) * x; }
    EosType type_;
    double rho0_, c0_;
};

} // namespace sluice
