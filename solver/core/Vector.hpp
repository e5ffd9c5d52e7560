#pragma once
#include <Eigen/Core>

namespace sluice {

template <int D> using Vec = Eigen::Matrix<double, D, 1>;

} // namespace sluice
