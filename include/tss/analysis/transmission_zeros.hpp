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
#include <Eigen/Core>
#include <complex>
#include <vector>

namespace tss::analysis {

struct ZeroOptions {
  double beta_tolerance = 1e-9;
  double relative_magnitude = 1e3;
};

// Compiled once in src/analysis/transmission_zeros.cpp (the QZ solver is a heavy template).
std::vector<std::complex<double>> transmission_zeros(const Eigen::MatrixXd& A,
                                                     const Eigen::MatrixXd& B,
                                                     const Eigen::MatrixXd& C,
                                                     const Eigen::MatrixXd& D,
                                                     const ZeroOptions& options = {});

}  // namespace tss::analysis
