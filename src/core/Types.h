#pragma once
// Small fixed-size vectors and tensors; the dimension D is a template parameter throughout.

#include <Eigen/Core>
#include <cstdint>

namespace tfsph {

template <int D> using Vec = Eigen::Matrix<double, D, 1>;
/// A second-order tensor in three dimensions (soil stress; plane strain keeps its zz part).
using Tensor3 = Eigen::Matrix3d;
using Index = std::int64_t;

} // namespace tfsph
