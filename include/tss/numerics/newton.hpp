#pragma once
// Newton's method for the square systems of every layer: trim, the slow problem's
// quasi-steady moment balance and polish, the fast problem, LO and integration steps. One
// implementation, so every solver shares the finite-difference scheme, the Jacobian policy
// and the convergence test. Fixed-size: no heap allocation.
#include <Eigen/Dense>
#include <cmath>
#include <utility>

#include "tss/core/solver_status.hpp"
#include "tss/numerics/finite_difference.hpp"

namespace tss::numerics {

// How the Jacobian evolves during and between solves.
enum class JacobianUpdate {
  kCarried,  // reused from the previous solve, Broyden-updated after each step, recomputed by
             // finite differences when a step fails to halve the residual (the default)
  kFresh,    // recomputed by finite differences at every iterate (textbook Newton)
  kFixed,    // the caller's Jacobian throughout (chord method); computed once if it has none
};
struct NewtonSettings {
  int max_iterations = 10;
  double tolerance = 1e-9;               // infinity norm of the residual
  double finite_difference_step = 1e-6;  // on the unknowns, absolute (finite_difference.hpp)
  FiniteDifference difference = FiniteDifference::kForward;
  JacobianUpdate update = JacobianUpdate::kCarried;
  // Halve a step up to this many times until the residual's 2-norm decreases (0: full steps).
  int max_backtracks = 0;
};

template <int N>
struct NewtonOutcome {
  core::SolverStatus status = core::SolverStatus::kMaxIterations;
  Eigen::Matrix<double, N, 1> x;
  Eigen::Matrix<double, N, 1> residual;
  int iterations = 0;
};

// The inverse Jacobian, kept between solves when the caller wants it reused. N is small (at
// most 7 plus a model's internal states), so the explicit inverse is cheap and makes the
// secant update a rank-one product.
template <int N>
struct NewtonJacobian {
  Eigen::Matrix<double, N, N> inverse = Eigen::Matrix<double, N, N>::Identity();
  bool valid = false;
};

// The Jacobian of residual at x (r0 = residual(x), for forward differences), by the library's
// one difference rule with the settings' absolute step.
template <int N, typename Residual>
Eigen::Matrix<double, N, N> finite_difference_jacobian(Residual& residual,
                                                       const Eigen::Matrix<double, N, 1>& x,
                                                       const Eigen::Matrix<double, N, 1>& r0,
                                                       const NewtonSettings& settings) {
  const DifferenceStep step{settings.finite_difference_step, DifferenceStep::kAbsolute,
                            settings.difference};
  return difference_jacobian<N, N>(
      [&](const Eigen::Matrix<double, N, 1>& xp) { return residual(xp, true); }, x, r0, step);
}

// residual(x, probe) -> Eigen::Matrix<double, N, 1>. probe is true for the finite-difference
// evaluations; the last call with probe == false is at the returned x, so a caller can keep
// by-products (an end state) from the non-probe calls.
//
// With kCarried and a valid `jacobian` from an earlier solve (a neighbouring sub-interval),
// the iterations start with it. After every step Broyden's update corrects it along the step;
// it is recomputed at the current iterate when a step fails to halve the residual, so a stale
// Jacobian costs at most one wasted evaluation.
template <int N, typename Residual>
NewtonOutcome<N> solve_newton(Residual&& residual, Eigen::Matrix<double, N, 1> x,
                              const NewtonSettings& settings, NewtonJacobian<N>& jacobian) {
  using Vector = Eigen::Matrix<double, N, 1>;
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
    const bool recompute =
        !jacobian.valid || settings.update == JacobianUpdate::kFresh ||
        (settings.update == JacobianUpdate::kCarried && !fresh && norm > 0.5 * previous_norm);
    if (recompute) {
      const Eigen::FullPivLU<Eigen::Matrix<double, N, N>> lu(
          finite_difference_jacobian<N>(residual, x, r, settings));
      if (!lu.isInvertible()) {
        out.status = core::SolverStatus::kSingular;
        break;
      }
      jacobian.inverse = lu.inverse();
      jacobian.valid = true;
      fresh = true;
    }
    previous_norm = norm;
    Vector step = -(jacobian.inverse * r);
    Vector x_new = x + step;
    Vector r_new = residual(x_new, false);
    for (int k = 0; k < settings.max_backtracks && !(r_new.norm() < r.norm()); ++k) {
      step *= 0.5;
      x_new = x + step;
      r_new = residual(x_new, false);
    }
    x = x_new;
    if (settings.update == JacobianUpdate::kCarried) {
      // Good Broyden on the inverse (Sherman-Morrison): H += (dx - H dr) dx^T H / (dx^T H dr).
      const Vector dr = r_new - r;
      const Vector h_dr = jacobian.inverse * dr;
      const double denominator = step.dot(h_dr);
      if (std::abs(denominator) > 1e-14 * step.squaredNorm() && std::isfinite(denominator)) {
        jacobian.inverse += (step - h_dr) * (step.transpose() * jacobian.inverse) / denominator;
      }
    }
    r = r_new;
  }
  out.x = x;
  out.residual = r;
  return out;
}

// The same with a Jacobian used for this solve only.
template <int N, typename Residual>
NewtonOutcome<N> solve_newton(Residual&& residual, Eigen::Matrix<double, N, 1> x,
                              const NewtonSettings& settings) {
  NewtonJacobian<N> jacobian;
  return solve_newton<N>(std::forward<Residual>(residual), std::move(x), settings, jacobian);
}

}  // namespace tss::numerics
