#pragma once
// Newton's method for the square systems of the inverse methods (fast problem, LO and
// integration steps): forward-difference Jacobian, Broyden-updated after each step and
// optionally carried over from the previous solve. One implementation, so every method shares
// the finite-difference scheme and the convergence test. Fixed-size: no heap allocation.
#include <Eigen/Dense>
#include <cmath>
#include <utility>

#include "tss/core/solver_status.hpp"

namespace tss::inverse {

struct NewtonSettings {
  int max_iterations = 10;
  double tolerance = 1e-9;               // infinity norm of the residual
  double finite_difference_step = 1e-6;  // on the unknowns
};

template <int N>
struct NewtonOutcome {
  core::SolverStatus status = core::SolverStatus::kMaxIterations;
  Eigen::Matrix<double, N, 1> x;
  Eigen::Matrix<double, N, 1> residual;
  int iterations = 0;
};

// The inverse Jacobian, kept between solves when the caller wants it reused. N <= 4 here, so
// the explicit inverse is cheap and makes the secant update a rank-one product.
template <int N>
struct NewtonJacobian {
  Eigen::Matrix<double, N, N> inverse = Eigen::Matrix<double, N, N>::Identity();
  bool valid = false;
};

// residual(x, probe) -> Eigen::Matrix<double, N, 1>. probe is true for the finite-difference
// evaluations; the last call with probe == false is at the returned x, so a caller can keep
// by-products (an end state) from the non-probe calls.
//
// With a valid `jacobian` from an earlier solve (a neighbouring sub-interval), the iterations
// start with it. After every step Broyden's update corrects it along the step; it is
// recomputed by forward differences at the current iterate when a step fails to halve the
// residual, so a stale Jacobian costs at most one wasted evaluation.
template <int N, typename Residual>
NewtonOutcome<N> solve_newton(Residual&& residual, Eigen::Matrix<double, N, 1> x,
                              const NewtonSettings& settings, NewtonJacobian<N>& jacobian) {
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;
  NewtonOutcome<N> out;
  Vector r = residual(x, false);
  bool fresh = false;  // the Jacobian was computed in this solve
  double previous_norm = INFINITY;
  for (out.iterations = 0; out.iterations < settings.max_iterations; ++out.iterations) {
    if (!r.allFinite()) {
      out.status = core::SolverStatus::kNonFinite;
      break;
    }
    const double norm = r.template lpNorm<Eigen::Infinity>();
    if (norm < settings.tolerance) {
      out.status = core::SolverStatus::kConverged;
      break;
    }
    if (!jacobian.valid || (!fresh && norm > 0.5 * previous_norm)) {
      Matrix J;
      for (int j = 0; j < N; ++j) {
        Vector xp = x;
        xp(j) += settings.finite_difference_step;
        J.col(j) = (residual(xp, true) - r) / settings.finite_difference_step;
      }
      jacobian.inverse = J.fullPivLu().inverse();
      jacobian.valid = true;
      fresh = true;
    }
    previous_norm = norm;
    const Vector step = -(jacobian.inverse * r);
    x += step;
    const Vector r_new = residual(x, false);
    // Good Broyden on the inverse (Sherman-Morrison): H += (dx - H dr) dx^T H / (dx^T H dr).
    const Vector dr = r_new - r;
    const Vector h_dr = jacobian.inverse * dr;
    const double denominator = step.dot(h_dr);
    if (std::abs(denominator) > 1e-14 * step.squaredNorm() && std::isfinite(denominator)) {
      jacobian.inverse += (step - h_dr) * (step.transpose() * jacobian.inverse) / denominator;
    }
    r = r_new;
  }
  out.x = x;
  out.residual = r;
  return out;
}

// The same with a Jacobian computed at the first iterate and used for this solve only.
template <int N, typename Residual>
NewtonOutcome<N> solve_newton(Residual&& residual, Eigen::Matrix<double, N, 1> x,
                              const NewtonSettings& settings) {
  NewtonJacobian<N> jacobian;
  return solve_newton<N>(std::forward<Residual>(residual), std::move(x), settings, jacobian);
}

}  // namespace tss::inverse
