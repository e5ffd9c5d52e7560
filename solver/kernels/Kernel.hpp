#pragma once
// Smoothing kernels with compact support 2h. The type is chosen at run time; the switch in W/dW is the same
// branch for every pair of a run, so the processor predicts it perfectly.
#include <cmath>
#include <numbers>
#include <string>

namespace sluice {

enum class KernelType { wendlandC2, cubicSpline };

class Kernel {
public:
    Kernel(KernelType type, int dimension, double h) : type_(type), h_(h), invH_(1.0 / h) {
        const double pi = std::numbers::pi;
        if (type == KernelType::wendlandC2)
            alpha_ = dimension == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h);
        else
            alpha_ = dimension == 2 ? 10.0 / (7.0 * pi * h * h) : 1.0 / (pi * h * h * h);
        gradientFactor_ = alpha_ * invH_;
    }

    double h() const { return h_; }
    double support() const { return 2.0 * h_; }
    KernelType type() const { return type_; }

    double W(double r) const {
        const double q = r * invH_;
        if (q >= 2.0) return 0.0;
        if (type_ == KernelType::wendlandC2) {
            const double a = 1.0 - 0.5 * q;
            const double a2 = a * a;
            return alpha_ * a2 * a2 * (2.0 * q + 1.0);
        }
        if (q < 1.0) return alpha_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
        const double b = 2.0 - q;
        return alpha_ * 0.25 * b * b * b;
    }

    // dW/dr (<= 0), times the gradient scale.
    double dW(double r) const {
        const double q = r * invH_;
        if (q >= 2.0) return 0.0;
        if (type_ == KernelType::wendlandC2) {
            const double a = 1.0 - 0.5 * q;
            return -5.0 * gradientFactor_ * q * a * a * a;
        }
        if (q < 1.0) return gradientFactor_ * (-3.0 * q + 2.25 * q * q);
        const double b = 2.0 - q;
        return -0.75 * gradientFactor_ * b * b;
    }

    // The first moment of the gradient over a full lattice of spacing dx, -dx^d sum_j x_j^2 / r_j W'(r_j): the
    // discrete counterpart of the identity sum_j V_j (x_i - x_j) (x) grad_i W_ij = I. At h = 1.3 dx it is 0.974
    // for Wendland C2 (2-D): a pressure gradient 2.6 % short, so still water settles some 3 % above hydrostatic.
    double latticeGradientMoment(int dimension, double dx) const {
        const int n = static_cast<int>(std::ceil(support() / dx));
        double sum = 0;
        for (int i = -n; i <= n; ++i)
            for (int j = -n; j <= n; ++j)
                for (int k = (dimension == 3 ? -n : 0); k <= (dimension == 3 ? n : 0); ++k) {
                    const double r = dx * std::sqrt(double(i * i + j * j + k * k));
                    if (r > 0) sum -= (dx * i) * (dx * i) / r * dW(r);
                }
        return sum * std::pow(dx, dimension);
    }

    // Scales the gradient so that its lattice moment is exactly 1 (exact gradients of linear fields on the
    // initial lattice). A constant factor: symmetric in i and j, so conservation is untouched.
    Kernel& correctGradientOnLattice(int dimension, double dx) {
        gradientFactor_ /= latticeGradientMoment(dimension, dx);
        return *this;
    }

    // dx^d sum_j W(|r_j|) over a full square (cubic) lattice of spacing dx, i itself included: the discrete
    // counterpart of the kernel's unit integral (1.0105 for Wendland C2 at h = 1.3 dx in 2-D).
    double latticeSum(int dimension, double dx) const {
        const int n = static_cast<int>(std::ceil(support() / dx));
        double sum = 0;
        for (int i = -n; i <= n; ++i)
            for (int j = -n; j <= n; ++j)
                for (int k = (dimension == 3 ? -n : 0); k <= (dimension == 3 ? n : 0); ++k)
                    sum += W(dx * std::sqrt(double(i * i + j * j + k * k)));
        return sum * std::pow(dx, dimension);
    }

    static const char* name(KernelType t) { return t == KernelType::wendlandC2 ? "wendlandC2" : "cubicSpline"; }

private:
    KernelType type_;
    double h_, invH_, alpha_ = 0, gradientFactor_ = 0;
};

} // namespace sluice
