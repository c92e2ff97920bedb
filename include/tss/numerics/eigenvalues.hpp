#pragma once
// Eigenvalues (and eigenvectors) of a real square matrix, compiled once in
// src/numerics/eigenvalues.cpp: Eigen's EigenSolver is one of the heaviest templates to
// compile, and every fixed size it is instantiated for costs each translation unit that uses
// it (about 20 s at -O3 per size). The matrices here are at most a few dozen rows, so the
// dynamic-size solver costs nothing measurable at run time.
#include <Eigen/Core>

namespace tss::numerics {

Eigen::VectorXcd eigenvalues_of(const Eigen::MatrixXd& A);

struct EigenDecomposition {
  Eigen::VectorXcd values;
  Eigen::MatrixXcd vectors;  // column i belongs to values(i)
};
EigenDecomposition eigen_decomposition(const Eigen::MatrixXd& A);

}  // namespace tss::numerics
