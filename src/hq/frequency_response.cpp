// The state-space frequency response (frequency_response.hpp).
#include "tss/hq/frequency_response.hpp"

#include <algorithm>

#include "tss/numerics/eigenvalues.hpp"

namespace tss::hq {

Complex StateSpaceResponse::operator()(double omega_rad_s) const {
  Eigen::MatrixXcd M = -A_.cast<Complex>();
  M.diagonal().array() += Complex(0.0, omega_rad_s);
  const Eigen::VectorXcd x = M.partialPivLu().solve(b_.cast<Complex>());
  return (c_.cast<Complex>() * x)(0);
}

StateSpaceResponse::Markov StateSpaceResponse::first_markov_parameter() const {
  Eigen::VectorXd v = b_;
  const double scale = c_.norm() * b_.norm();
  const double a_norm = std::max(1.0, A_.norm());
  for (Eigen::Index k = 0; k < A_.rows(); ++k) {
    const double m = c_.dot(v);
    if (std::abs(m) > 1e-9 * scale * std::pow(a_norm, double(k))) return {int(k), m};
    v = A_ * v;
  }
  return {};
}

double StateSpaceResponse::initial_sign() const {
  return first_markov_parameter().value > 0.0 ? 1.0 : -1.0;
}

int StateSpaceResponse::relative_degree() const { return first_markov_parameter().index + 1; }

double StateSpaceResponse::asymptote_frequency_rad_s() const {
  const double fastest = A_.rows() ? numerics::eigenvalues_of(A_).cwiseAbs().maxCoeff() : 0.0;
  return std::max(100.0, 10.0 * fastest);
}

}  // namespace tss::hq
