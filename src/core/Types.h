#pragma once
// Small fixed-size vectors; the dimension D is a template parameter throughout.

#include <Eigen/Core>
#include <cstdint>

namespace tfsph {

template <int D> using Vec = Eigen::Matrix<double, D, 1>;
using Index = std::int64_t;

} // namespace tfsph
