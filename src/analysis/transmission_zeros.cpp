#include "tss/analysis/transmission_zeros.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>

#include "tss/numerics/eigenvalues.hpp"

namespace tss::analysis {

std::vector<std::complex<double>> transmission_zeros(const Eigen::MatrixXd& A,
                                                     const Eigen::MatrixXd& B,
                                                     const Eigen::MatrixXd& C,
                                                     const Eigen::MatrixXd& D,
                                                     const ZeroOptions& options) {
  const Eigen::Index n = A.rows(), m = B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m), N = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A;
  M.topRightCorner(n, m) = B;
  M.bottomLeftCorner(m, n) = C;
  M.bottomRightCorner(m, m) = D;
  N.topLeftCorner(n, n).setIdentity();
  // Balance the pencil's scale so that the beta threshold is meaningful.
  const double scale = std::max(1.0, M.cwiseAbs().maxCoeff());
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> qz(M / scale, N / scale);
  const auto alphas = qz.alphas();
  const auto betas = qz.betas();
  double beta_max = 0.0;
  for (Eigen::Index i = 0; i < betas.size(); ++i) beta_max = std::max(beta_max, std::abs(betas(i)));
  const double radius = std::max(1.0, numerics::eigenvalues_of(A).cwiseAbs().maxCoeff());
  std::vector<std::complex<double>> zeros;
  for (Eigen::Index i = 0; i < betas.size(); ++i) {
    if (std::abs(betas(i)) <= options.beta_tolerance * beta_max) continue;
    const std::complex<double> z = alphas(i) / betas(i);
    if (std::abs(z) > options.relative_magnitude * radius) continue;
    zeros.push_back(z);
  }
  std::sort(zeros.begin(), zeros.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return zeros;
}

}  // namespace tss::analysis
