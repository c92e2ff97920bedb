#pragma once
// Finite transmission zeros of a square system (A, B, C, D): the finite generalized
// eigenvalues of the Rosenbrock pencil
//   [A  B]       [I  0]
//   [C  D] - s * [0  0].
// The QZ algorithm returns pairs (alpha, beta); an eigenvalue alpha/beta is infinite when
// beta vanishes. Rule: discard |beta| <= beta_tolerance * max|beta| (numerically zero), and
// any |alpha/beta| beyond relative_magnitude times the spectral radius of A (at least 1):
// rounding turns infinite eigenvalues into huge finite ones (1e5..1e9 here), while the
// physical zeros of these models lie within a few times the fastest pole.
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>
#include <vector>

namespace tss::analysis {

struct ZeroOptions {
  double beta_tolerance = 1e-9;
  double relative_magnitude = 1e3;
};

inline std::vector<std::complex<double>> transmission_zeros(const Eigen::MatrixXd& A,
                                                            const Eigen::MatrixXd& B,
                                                            const Eigen::MatrixXd& C,
                                                            const Eigen::MatrixXd& D,
                                                            const ZeroOptions& options = {}) {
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
  const double radius = std::max(
      1.0, Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues().cwiseAbs().maxCoeff());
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
