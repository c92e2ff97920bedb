#include "tss/numerics/eigenvalues.hpp"

#include <Eigen/Eigenvalues>

namespace tss::numerics {

Eigen::VectorXcd eigenvalues_of(const Eigen::MatrixXd& A) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
}

EigenDecomposition eigen_decomposition(const Eigen::MatrixXd& A) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(A, true);
  return {solver.eigenvalues(), solver.eigenvectors()};
}

}  // namespace tss::numerics
