#pragma once
// Least squares inside a box, for the controls held at their limits (solver.saturation:
// hold): the fast problem (3 unknowns), LO and integration steps (4).
//  - box_linear_least_squares: the exact minimiser of |J d + r|^2 over lo <= d <= hi, by
//    trying every active set (3^N of them: 27 for N = 3, 81 for N = 4). The problem is
//    convex, so the best feasible candidate is the global minimiser; no tolerances to tune.
//  - solve_box_gauss_newton: Gauss-Newton on a nonlinear residual, each step that box
//    problem on a forward-difference Jacobian, with a backtracking line search; it stops
//    when the residual meets the tolerance or at a stationary (KKT) point of 1/2 |r|^2.
// Fixed-size types only: no heap allocation.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include "tss/numerics/bound.hpp"
#include "tss/numerics/box_linear_least_squares.hpp"
#include "tss/numerics/finite_difference.hpp"

namespace tss::numerics {

// Exact minimiser of |J d + r|^2 subject to lo <= d <= hi (lo <= hi componentwise), by
// trying every active set; compiled for the solvers' sizes (src/numerics/box_least_squares.cpp).
Eigen::Vector3d box_linear_least_squares(const Eigen::Matrix3d& J, const Eigen::Vector3d& r,
                                         const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
Eigen::Vector4d box_linear_least_squares(const Eigen::Matrix4d& J, const Eigen::Vector4d& r,
                                         const Eigen::Vector4d& lo, const Eigen::Vector4d& hi);

// Any other size (tests): the template.
template <int M, int N>
Eigen::Matrix<double, N, 1> box_linear_least_squares(const Eigen::Matrix<double, M, N>& J,
                                                     const Eigen::Matrix<double, M, 1>& r,
                                                     const Eigen::Matrix<double, N, 1>& lo,
                                                     const Eigen::Matrix<double, N, 1>& hi) {
  if constexpr ((M == 3 && N == 3) || (M == 4 && N == 4)) {
    return box_linear_least_squares(J, r, lo, hi);  // the compiled overload
  } else {
    return box_linear_least_squares_any<M, N>(J, r, lo, hi);
  }
}

struct BoxGaussNewtonSettings {
  int max_iterations = 30;
  double tolerance = 1e-9;               // infinity norm of the residual: met, stop
  double finite_difference_step = 1e-6;  // on the unknowns, pointed into the box
  // Stationary when a full step moves no unknown by more than this (relative to 1 + |x|).
  double step_tolerance = 1e-10;
  int max_backtracks = 12;
};

template <int M, int N>
struct BoxGaussNewtonOutcome {
  Eigen::Matrix<double, N, 1> x;
  Eigen::Matrix<double, M, 1> residual;
  BoundSet<N> bounds{};       // which unknowns sit on a bound at x
  bool residual_met = false;  // |residual|_inf < tolerance
  bool stationary = false;    // a KKT point of 1/2 |r|^2 in the box (to the step tolerance)
  bool finite = true;
  int iterations = 0;
};

// residual(x, probe) -> Eigen::Matrix<double, M, 1>, as for solve_newton: probe is true for
// the finite-difference evaluations, and the last call with probe == false is at the returned x.
template <int M, int N, typename Residual>
BoxGaussNewtonOutcome<M, N> solve_box_gauss_newton(Residual&& residual,
                                                   const Eigen::Matrix<double, N, 1>& start,
                                                   const Eigen::Matrix<double, N, 1>& lo,
                                                   const Eigen::Matrix<double, N, 1>& hi,
                                                   const BoxGaussNewtonSettings& settings) {
  using VectorN = Eigen::Matrix<double, N, 1>;
  using VectorM = Eigen::Matrix<double, M, 1>;
  BoxGaussNewtonOutcome<M, N> out;
  VectorN x = start.cwiseMax(lo).cwiseMin(hi);
  VectorM r = residual(x, false);
  VectorN last_recorded = x;  // where the last non-probe evaluation was
  for (out.iterations = 0; out.iterations < settings.max_iterations; ++out.iterations) {
    if (!r.allFinite()) {
      out.finite = false;
      break;
    }
    if (r.template lpNorm<Eigen::Infinity>() < settings.tolerance) {
      out.residual_met = true;
      break;
    }
    // Forward differences pointed into the box (backwards at the upper bound).
    const Eigen::Matrix<double, M, N> J =
        difference_jacobian<M, N>([&](const VectorN& xp) { return residual(xp, true); }, x, r,
                                  DifferenceStep{settings.finite_difference_step}, &hi);
    const VectorN step = box_linear_least_squares<M, N>(J, r, lo - x, hi - x);
    if ((step.array().abs() <= settings.step_tolerance * (1.0 + x.array().abs())).all()) {
      out.stationary = true;
      break;
    }
    // Backtrack until 1/2 |r|^2 decreases; the box is convex, so every trial stays inside.
    double alpha = 1.0;
    bool decreased = false;
    VectorN x_new;
    VectorM r_new;
    for (int k = 0; k <= settings.max_backtracks; ++k, alpha *= 0.5) {
      x_new = (x + alpha * step).cwiseMax(lo).cwiseMin(hi);
      r_new = residual(x_new, false);
      last_recorded = x_new;
      if (r_new.allFinite() && r_new.squaredNorm() < r.squaredNorm()) {
        decreased = true;
        break;
      }
    }
    if (!decreased) {  // no descent along a Gauss-Newton direction: stationary to precision
      out.stationary = true;
      break;
    }
    x = x_new;
    r = r_new;
  }
  if (last_recorded != x) r = residual(x, false);
  out.x = x;
  out.residual = r;
  out.bounds = bounds_at<N>(x, lo, hi);
  return out;
}

}  // namespace tss::numerics
