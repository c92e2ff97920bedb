#pragma once
// Where a variable of a box-constrained problem ends up: free, or on its lower or upper
// bound; read by the solvers that hold controls at their limits (inverse/saturation.hpp).
#include <Eigen/Core>
#include <array>
#include <cmath>

namespace tss::numerics {

enum class Bound : signed char { kLower = -1, kFree = 0, kUpper = 1 };

template <int N>
using BoundSet = std::array<Bound, N>;

// The bounds x sits on (within a relative 1e-12 of the box).
template <int N>
BoundSet<N> bounds_at(const Eigen::Matrix<double, N, 1>& x, const Eigen::Matrix<double, N, 1>& lo,
                      const Eigen::Matrix<double, N, 1>& hi) {
  BoundSet<N> b{};
  for (int i = 0; i < N; ++i) {
    const double slack = 1e-12 * (1.0 + std::abs(lo(i)) + std::abs(hi(i)));
    b[i] = x(i) <= lo(i) + slack   ? Bound::kLower
           : x(i) >= hi(i) - slack ? Bound::kUpper
                                   : Bound::kFree;
  }
  return b;
}

}  // namespace tss::numerics
