#pragma once
// Smoothing kernels with compact support 2h. The type is chosen at run time; the switch in W/dW is the same
// branch for every pair of a run, so the processor predicts it perfectly.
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

    // dW/dr (<= 0).
    double dW(double r) const {
        const double q = r * invH_;
        if (q >= 2.0) return 0.0;
        if (type_ == KernelType::wendlandC2) {
            const double a = 1.0 - 0.5 * q;
            return -5.0 * alpha_ * invH_ * q * a * a * a;
        }
        if (q < 1.0) return alpha_ * invH_ * (-3.0 * q + 2.25 * q * q);
        const double b = 2.0 - q;
        return -0.75 * alpha_ * invH_ * b * b;
    }

    static const char* name(KernelType t) { return t == KernelType::wendlandC2 ? "wendlandC2" : "cubicSpline"; }

private:
    KernelType type_;
    double h_, invH_, alpha_ = 0;
};

} // namespace sluice
