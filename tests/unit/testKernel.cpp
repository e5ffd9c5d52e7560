// Kernel normalisation and gradient: the integral of W over the plane/space is 1, checked as a lattice sum
// (spacing h/8, so the sum is a converged quadrature), and dW/dr matches a central difference of W.
#include "kernels/Kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>

using sluice::Kernel;
using sluice::KernelType;

namespace {

double latticeIntegral(const Kernel& W, int dimension, double spacing) {
    const int n = static_cast<int>(std::ceil(W.support() / spacing)) + 1;
    double sum = 0;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
            for (int k = (dimension == 3 ? -n : 0); k <= (dimension == 3 ? n : 0); ++k)
                sum += W.W(spacing * std::sqrt(double(i * i + j * j + k * k)));
    return sum * std::pow(spacing, dimension);
}

class KernelTest : public ::testing::TestWithParam<std::tuple<KernelType, int>> {};

TEST_P(KernelTest, IntegratesToOneOnALattice) {
    const auto [type, dimension] = GetParam();
    const double h = 0.013;
    const Kernel W(type, dimension, h);
    EXPECT_NEAR(latticeIntegral(W, dimension, h / 8), 1.0, 1e-3);
}

TEST_P(KernelTest, GradientIsTheDerivativeOfW) {
    const auto [type, dimension] = GetParam();
    const double h = 0.7;
    const Kernel W(type, dimension, h);
    for (double r = 0.05 * h; r < 2 * h; r += 0.1 * h) {
        const double e = 1e-6 * h;
        const double numeric = (W.W(r + e) - W.W(r - e)) / (2 * e);
        EXPECT_NEAR(W.dW(r), numeric, 1e-6 * std::abs(W.W(0)) / h) << "r/h = " << r / h;
        EXPECT_LE(W.dW(r), 0.0);
    }
    EXPECT_EQ(W.W(2 * h), 0.0);
    EXPECT_EQ(W.dW(2 * h), 0.0);
}

INSTANTIATE_TEST_SUITE_P(AllKernels, KernelTest,
                         ::testing::Combine(::testing::Values(KernelType::wendlandC2, KernelType::cubicSpline),
                                            ::testing::Values(2, 3)));

} // namespace
