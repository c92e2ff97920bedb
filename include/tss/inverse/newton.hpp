#pragma once
// Newton's method for the square systems of the inverse methods (fast problem, LO and
// integration steps): forward-difference Jacobian, computed at the first iterate and reused
// (chord iterations). One implementation, so every method shares the finite-difference
// scheme and the convergence test. Fixed-size: no heap allocation.
#include <Eigen/Dense>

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

// residual(x, probe) -> Eigen::Matrix<double, N, 1>. probe is true for the finite-difference
// evaluations; the last call with probe == false is at the returned x, so a caller can keep
// by-products (an end state) from the non-probe calls.
template <int N, typename Residual>
NewtonOutcome<N> solve_newton(Residual&& residual, Eigen::Matrix<double, N, 1> x,
                              const NewtonSettings& settings) {
  using Vector = Eigen::Matrix<double, N, 1>;
  NewtonOutcome<N> out;
  Vector r = residual(x, false);
  Eigen::PartialPivLU<Eigen::Matrix<double, N, N>> lu;
  for (out.iterations = 0; out.iterations < settings.max_iterations; ++out.iterations) {
    if (!r.allFinite()) {
      out.status = core::SolverStatus::kNonFinite;
      break;
    }
    if (r.template lpNorm<Eigen::Infinity>() < settings.tolerance) {
      out.status = core::SolverStatus::kConverged;
      break;
    }
    if (out.iterations == 0) {
      Eigen::Matrix<double, N, N> J;
      for (int j = 0; j < N; ++j) {
        Vector xp = x;
        xp(j) += settings.finite_difference_step;
        J.col(j) = (residual(xp, true) - r) / settings.finite_difference_step;
      }
      lu.compute(J);
    }
    x -= lu.solve(r);
    r = residual(x, false);
  }
  out.x = x;
  out.residual = r;
  return out;
}

}  // namespace tss::inverse
