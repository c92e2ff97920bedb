#pragma once
// Numerical Jacobians of x_dot = f(x, u) by central differences, and their eigenvalues, for
// any model: A is N x N with N the model's state size (internal states included).
#include <Eigen/Dense>
#include <complex>

#include "tss/core/state.hpp"
#include "tss/model/model_concept.hpp"
#include "tss/numerics/eigenvalues.hpp"

namespace tss::model {

template <int N = core::kRigidBodyStateSize>
struct BasicLinearization {
  Eigen::Matrix<double, N, N> A;
  Eigen::Matrix<double, N, core::kControlSize> B;
};
using Linearization = BasicLinearization<core::kRigidBodyStateSize>;

// Step for column j: relative_step * (1 + |z_j|), balancing truncation and round-off.
template <RotorcraftModel Model>
BasicLinearization<Model::kStateSize> linearize(const Model& model, const StateOf<Model>& x,
                                                const core::Control& u,
                                                double relative_step = 1e-6) {
  BasicLinearization<Model::kStateSize> lin;
  for (int j = 0; j < Model::kStateSize; ++j) {
    const double h = relative_step * (1.0 + std::abs(x(j)));
    StateOf<Model> xp = x, xm = x;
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

// The dynamic-size solver compiled once (numerics/eigenvalues.hpp), returned at A's size.
template <typename Matrix>
Eigen::Matrix<std::complex<double>, Matrix::RowsAtCompileTime, 1> eigenvalues(const Matrix& A) {
  return numerics::eigenvalues_of(A);
}

}  // namespace tss::model
