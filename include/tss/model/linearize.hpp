#pragma once
// Numerical Jacobians of x_dot = f(x, u) by central differences, and their eigenvalues.
#include <Eigen/Dense>
#include <complex>

#include "tss/core/state.hpp"

namespace tss::model {

using StateMatrix = Eigen::Matrix<double, core::kStateSize, core::kStateSize>;
using InputMatrix = Eigen::Matrix<double, core::kStateSize, core::kControlSize>;

struct Linearization {
  StateMatrix A;
  InputMatrix B;
};

// Step for column j: relative_step * (1 + |z_j|), balancing truncation and round-off.
template <typename Model>
Linearization linearize(const Model& model, const core::State& x, const core::Control& u,
                        double relative_step = 1e-6) {
  Linearization lin;
  for (int j = 0; j < core::kStateSize; ++j) {
    const double h = relative_step * (1.0 + std::abs(x(j)));
    core::State xp = x, xm = x;
    xp(j) += h;
    xm(j) -= h;
    lin.A.col(j) = (model.derivative(xp, u) - model.derivative(xm, u)) / (2.0 * h);
  }
  for (int j = 0; j < core::kControlSize; ++j) {
    const double h = relative_step * (1.0 + std::abs(u(j)));
    core::Control up = u, um = u;
    up(j) += h;
    um(j) -= h;
    lin.B.col(j) = (model.derivative(x, up) - model.derivative(x, um)) / (2.0 * h);
  }
  return lin;
}

template <typename Matrix>
Eigen::Matrix<std::complex<double>, Matrix::RowsAtCompileTime, 1> eigenvalues(const Matrix& A) {
  return Eigen::EigenSolver<Matrix>(A, false).eigenvalues();
}

}  // namespace tss::model
