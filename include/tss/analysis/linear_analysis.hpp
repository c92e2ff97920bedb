#pragma once
// Small-perturbation analysis at trim: poles with damping and period, and the transmission
// zeros for the outputs the inverse methods prescribe, (R_N, R_E, R_D, beta) or
// (R_N, R_E, R_D, psi). Lightly damped zeros are unobservable motions that single-timescale
// inverse methods leave undamped after a maneuver (the paper's Sec. IV).
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

#include "tss/analysis/transmission_zeros.hpp"
#include "tss/inverse/options.hpp"
#include "tss/model/linearize.hpp"
#include "tss/model/rigid_body.hpp"
#include "tss/model/trim.hpp"

namespace tss::analysis {

struct Mode {
  std::complex<double> value;  // 1/s
  double damping = 1.0;        // zeta; -1..1, negative unstable
  double frequency_rad_s = 0.0;
  double period_s = std::numeric_limits<double>::infinity();  // of the oscillation, if any
};

inline Mode describe(std::complex<double> s) {
  Mode m;
  m.value = s;
  m.frequency_rad_s = std::abs(s);
  m.damping = m.frequency_rad_s > 0.0 ? -s.real() / m.frequency_rad_s : 1.0;
  if (std::abs(s.imag()) > 1e-12) m.period_s = 2.0 * M_PI / std::abs(s.imag());
  return m;
}

struct TrimAnalysis {
  model::TrimResult trim;
  model::Linearization linearization;
  Eigen::Matrix<double, 4, core::kStateSize> C;
  std::vector<Mode> poles;
  std::vector<Mode> zeros;
};

// Output matrix of (R_N, R_E, R_D, beta or psi) at x; the sideslip row by central differences.
inline Eigen::Matrix<double, 4, core::kStateSize> output_matrix(const core::State& x,
                                                                inverse::ExtraCondition extra) {
  Eigen::Matrix<double, 4, core::kStateSize> C = Eigen::Matrix<double, 4, core::kStateSize>::Zero();
  C(0, core::kRN) = C(1, core::kRE) = C(2, core::kRD) = 1.0;
  if (extra == inverse::ExtraCondition::kHeading) {
    C(3, core::kPsi) = 1.0;
    return C;
  }
  auto beta = [](const core::State& s) { return model::sideslip_rad(s); };
  for (int j = 0; j < core::kStateSize; ++j) {
    core::State xp = x, xm = x;
    xp(j) += 1e-6;
    xm(j) -= 1e-6;
    C(3, j) = (beta(xp) - beta(xm)) / 2e-6;
  }
  return C;
}

template <typename Model>
TrimAnalysis analyze_trim(const Model& model, const model::TrimRequest& request,
                          inverse::ExtraCondition extra) {
  TrimAnalysis a;
  a.trim = model::trim(model, request);
  a.linearization = model::linearize(model, a.trim.state, a.trim.control);
  for (const auto& p : model::eigenvalues(a.linearization.A)) a.poles.push_back(describe(p));
  std::sort(a.poles.begin(), a.poles.end(), [](const Mode& x, const Mode& y) {
    return x.value.real() != y.value.real() ? x.value.real() < y.value.real()
                                            : x.value.imag() < y.value.imag();
  });
  a.C = output_matrix(a.trim.state, extra);
  const Eigen::MatrixXd D = Eigen::MatrixXd::Zero(4, 4);
  for (const auto& z : transmission_zeros(a.linearization.A, a.linearization.B, a.C, D))
    a.zeros.push_back(describe(z));
  return a;
}

}  // namespace tss::analysis
