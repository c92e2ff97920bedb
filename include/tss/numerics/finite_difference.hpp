#pragma once
// The one finite-difference Jacobian of the library: Newton's method, the box-constrained
// Gauss-Newton, the slow problem's conditions (square and held), LO's SLSQP gradient and the
// model linearization all difference through difference_jacobian, with one step rule:
//
//   h_j = size                  (DifferenceStep::kAbsolute)
//   h_j = size * (1 + |x_j|)    (DifferenceStep::kRelative: unknowns far from 1 in size)
//
// forward, (f(x + h_j e_j) - f(x)) / h_j, or central, (f(x + h_j e_j) - f(x - h_j e_j)) / 2h_j.
// Each caller states its size and scaling with the reason where it sets them. Fixed-size: no
// heap allocation.
#include <Eigen/Core>
#include <cmath>

namespace tss::numerics {

enum class FiniteDifference { kForward, kCentral };

struct DifferenceStep {
  enum Scaling { kAbsolute, kRelative };
  double size = 1e-6;
  Scaling scaling = kAbsolute;
  FiniteDifference scheme = FiniteDifference::kForward;

  double at(double x_j) const { return scaling == kAbsolute ? size : size * (1.0 + std::abs(x_j)); }
};

// The M x N Jacobian of f at x: f(x) -> Eigen::Matrix<double, M, 1>; f0 = f(x) (its values
// are read by the forward scheme only, its size by both; M or N may be Eigen::Dynamic). With
// `upper`, a forward step that would cross upper_j is taken backwards instead, so that every probe
// stays inside a box.
template <int M, int N, typename Function>
Eigen::Matrix<double, M, N> difference_jacobian(
    Function&& f, const Eigen::Matrix<double, N, 1>& x, const Eigen::Matrix<double, M, 1>& f0,
    const DifferenceStep& step, const Eigen::Matrix<double, N, 1>* upper = nullptr) {
  using Vector = Eigen::Matrix<double, N, 1>;
  Eigen::Matrix<double, M, N> J;
  J.resize(f0.rows(), x.rows());  // a no-op at fixed sizes
  for (int j = 0; j < x.rows(); ++j) {
    double h = step.at(x(j));
    if (upper && x(j) + h > (*upper)(j)) h = -h;
    Vector xp = x;
    xp(j) += h;
    if (step.scheme == FiniteDifference::kForward) {
      J.col(j) = (f(xp) - f0) / h;
    } else {
      Vector xm = x;
      xm(j) -= h;
      J.col(j) = (f(xp) - f(xm)) / (2.0 * h);
    }
  }
  return J;
}

}  // namespace tss::numerics
