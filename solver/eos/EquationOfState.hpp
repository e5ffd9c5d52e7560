#pragma once
// Weakly-compressible equations of state: linear p = pb + c0^2 (rho - rho0), or Tait
// p = pb + rho0 c0^2 / gamma ((rho/rho0)^gamma - 1) with gamma = 7. The background pressure pb (0 by default)
// keeps the pressure of an enclosed flow positive, where negative pressure would let particles clump (tensile
// instability); a free surface needs pb = 0. Inverses give the density of a wall state.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sluice {

enum class EosType { linear, tait };

class EquationOfState {
public:
    EquationOfState(EosType type, double rho0, double c0, double background = 0) :
        type_(type), rho0_(rho0), c0_(c0), background_(background) {}

    double pressure(double rho) const {
        if (type_ == EosType::linear) return background_ + c0_ * c0_ * (rho - rho0_);
        return background_ + rho0_ * c0_ * c0_ / gamma * (pow7(rho / rho0_) - 1.0);
    }
    double density(double p) const {
        const double gauge = p - background_;
        if (type_ == EosType::linear) return rho0_ + gauge / (c0_ * c0_);
        return rho0_ * std::pow(1.0 + gamma * gauge / (rho0_ * c0_ * c0_), 1.0 / gamma);
    }
    // The internal energy per unit mass that compression stores, e(rho) = int_{rho0}^{rho} p(r) / r^2 dr (the work
    // p dV per unit mass from rho0 to rho; e(rho0) = 0), in closed form, written in terms of x = rho/rho0 - 1 with
    // log1p/expm1 so that the small values of weak compressibility keep their digits:
    //   linear: pb (1/rho0 - 1/rho) + c0^2 (ln(rho/rho0) + rho0/rho - 1)
    //   Tait:   pb (1/rho0 - 1/rho) + B/rho0 (((rho/rho0)^6 - 1)/6 + rho0/rho - 1),   B = rho0 c0^2 / gamma
    double internalEnergy(double rho) const {
        const double x = rho / rho0_ - 1.0;
        const double background = background_ * x / rho;          // pb (1/rho0 - 1/rho)
        if (type_ == EosType::linear) return background + c0_ * c0_ * (std::log1p(x) - x / (1.0 + x));
        return background + c0_ * c0_ / gamma * (std::expm1(6.0 * std::log1p(x)) / 6.0 - x / (1.0 + x));
    }
    double soundSpeed(double rho) const {
        if (type_ == EosType::linear) return c0_;
        return c0_ * std::sqrt(pow6(rho / rho0_));   // c^2 = dp/drho = c0^2 (rho/rho0)^(gamma-1)
    }
    double rho0() const { return rho0_; }
    double c0() const { return c0_; }
    double backgroundPressure() const { return background_; }
    EosType type() const { return type_; }

    static constexpr double gamma = 7.0;

private:
    static double pow6(double x) { const double x3 = x * x * x; return x3 * x3; }
    static double pow7(double x) { return pow6(x) * x; }
    EosType type_;
    double rho0_, c0_, background_;
};

// The equations of state of a case's fluids, as the pair loops look them up: particle i's is that of its material.
// With one fluid `material` is null and every particle has the first.
struct FluidStates {
    const EquationOfState* eos = nullptr;       // one per fluid
    const std::int32_t* material = nullptr;     // per particle; null with one fluid
    double sharedSoundSpeed = 0;                // c0 where every fluid is linear with the same c0, else 0

    // The states of `fluids`, for particles of the materials given.
    static FluidStates make(const std::vector<EquationOfState>& fluids, const std::int32_t* material) {
        double c0 = fluids.empty() ? 0.0 : fluids.front().c0();
        for (const auto& f : fluids)
            if (f.type() != EosType::linear || f.c0() != c0) c0 = 0;
        return {fluids.data(), fluids.size() > 1 ? material : nullptr, c0};
    }
    const EquationOfState& of(std::size_t i) const { return material ? eos[material[i]] : *eos; }
    // The sound speed where it is one constant, whatever the particle, else 0: the pair loops then read no EOS,
    // and several equal fluids sum as one does, to the bit.
    double constantSoundSpeed() const { return sharedSoundSpeed; }
};

// One fluid, as the pair loops are compiled for it apart: no test and no lookup per pair (a tenth of the pair
// loops' instructions in 2-D).
struct OneFluid {
    const EquationOfState* eos = nullptr;

    const EquationOfState& of(std::size_t) const { return *eos; }
    double constantSoundSpeed() const { return eos->type() == EosType::linear ? eos->c0() : 0.0; }
};

} // namespace sluice
