#pragma once
// The exact box-constrained linear least squares of numerics/box_least_squares.hpp, for any
// fixed size. The solvers' sizes (3x3 fast problem, 4x4 LO steps) are compiled once in
// src/numerics/box_least_squares.cpp (the decomposition is heavy to instantiate in every
// translation unit that includes a solver); other sizes instantiate this template.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace tss::numerics {

// Exact minimiser of |J d + r|^2 subject to lo <= d <= hi (lo <= hi componentwise).
template <int M, int N>
Eigen::Matrix<double, N, 1> box_linear_least_squares_any(const Eigen::Matrix<double, M, N>& J,
                                                         const Eigen::Matrix<double, M, 1>& r,
                                                         const Eigen::Matrix<double, N, 1>& lo,
                                                         const Eigen::Matrix<double, N, 1>& hi) {
  using VectorN = Eigen::Matrix<double, N, 1>;
  int combinations = 1;
  for (int i = 0; i < N; ++i) combinations *= 3;
  constexpr double kFeasibility = 1e-12;
  VectorN best = lo.cwiseMax(VectorN::Zero()).cwiseMin(hi);  // feasible fallback
  double best_value = (J * best + r).squaredNorm();
  for (int code = 0; code < combinations; ++code) {
    VectorN d = VectorN::Zero();
    Eigen::Matrix<double, M, N> J_free = J;
    int c = code;
    for (int i = 0; i < N; ++i, c /= 3) {
      const int state = c % 3;  // 0 free, 1 lower, 2 upper
      if (state == 0) continue;
      d(i) = state == 1 ? lo(i) : hi(i);
      J_free.col(i).setZero();
    }
    // Minimum-norm least squares on the free columns: zero columns get zero components.
    const Eigen::Matrix<double, M, 1> rhs = -(r + J * d);
    const Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix<double, M, N>> cod(J_free);
    const VectorN d_free = cod.solve(rhs);
    bool feasible = true;
    c = code;
    for (int i = 0; i < N; ++i, c /= 3) {
      if (c % 3 != 0) continue;
      d(i) = d_free(i);
      const double scale = kFeasibility * (1.0 + std::abs(lo(i)) + std::abs(hi(i)));
      if (!(d(i) >= lo(i) - scale && d(i) <= hi(i) + scale)) feasible = false;
      d(i) = std::clamp(d(i), lo(i), hi(i));
    }
    if (!feasible) continue;
    const double value = (J * d + r).squaredNorm();
    if (value < best_value) {
      best_value = value;
      best = d;
    }
  }
  return best;
}

}  // namespace tss::numerics
