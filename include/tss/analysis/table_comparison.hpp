#pragma once
// Comparing a model's body-axis linearisation with one of Padfield's published tables (Padfield's
// states u, w, q, theta, v, p, phi, r): the primary derivatives and the modes. The modes are
// paired by the assignment of model to published eigenvalues with the least total distance
// and named from the published eigenvector, so a model whose modes moved past each other
// would show up as large errors, not as a silent relabelling.
#include <algorithm>
#include <array>
#include <complex>
#include <numeric>
#include <string>
#include <vector>

#include "tss/model/body_axis_linearization.hpp"
#include "tss/model/padfield_table.hpp"
#include "tss/numerics/eigenvalues.hpp"

namespace tss::analysis {

struct DerivativeCheck {
  std::string name;  // X_u, ..., N_theta0tr
  double model = 0.0, published = 0.0;
  // model / published - 1: positive when the model is the larger in magnitude (same sign).
  double relative_error() const { return model / published - 1.0; }
};

// The derivatives that carry the helicopter's stability and control (issue 13's list).
inline std::vector<DerivativeCheck> primary_derivatives(const model::BodyAxisLinearization& lin,
                                                        const model::padfield::Table& table) {
  using namespace model::padfield;
  struct Entry {
    const char* name;
    int row, column;
    bool control;
  };
  static constexpr Entry kEntries[] = {{"X_u", kTu, kTu, false},
                                       {"Z_w", kTw, kTw, false},
                                       {"M_u", kTq, kTu, false},
                                       {"M_w", kTq, kTw, false},
                                       {"M_q", kTq, kTq, false},
                                       {"Y_v", kTv, kTv, false},
                                       {"L_v", kTp, kTv, false},
                                       {"L_p", kTp, kTp, false},
                                       {"N_v", kTr, kTv, false},
                                       {"N_r", kTr, kTr, false},
                                       {"Z_theta0", kTw, kTtheta0, true},
                                       {"M_theta1s", kTq, kTtheta1s, true},
                                       {"L_theta1c", kTp, kTtheta1c, true},
                                       {"N_theta0tr", kTr, kTtheta0tr, true}};
  std::vector<DerivativeCheck> checks;
  for (const Entry& e : kEntries) {
    const double m = e.control ? lin.B(e.row, e.column) : lin.A(e.row, e.column);
    const double p = e.control ? table.B(e.row, e.column) : table.A(e.row, e.column);
    checks.push_back({e.name, m, p});
  }
  return checks;
}

struct ModeCheck {
  std::string name;  // from the published eigenvector
  std::complex<double> model, published;
  // |s| (rad/s) and zeta = -Re s / |s| of each.
  double frequency_error() const {
    return (std::abs(model) - std::abs(published)) / std::abs(published);
  }
  double damping_model() const { return -model.real() / std::abs(model); }
  double damping_published() const { return -published.real() / std::abs(published); }
  bool oscillatory() const { return std::abs(published.imag()) > 1e-3; }
};

namespace detail {
// The name of a published mode from where its eigenvector lives; velocities are scaled by
// 10 m/s against the angles (rad) and rates (rad/s) so that the dominant entry is physical.
inline std::string mode_name(const std::complex<double>& s,
                             const Eigen::Matrix<std::complex<double>, 8, 1>& v) {
  using namespace model::padfield;
  std::array<double, 8> size{};
  for (int i = 0; i < 8; ++i) {
    const bool velocity = i == kTu || i == kTw || i == kTv;
    size[i] = std::abs(v(i)) / (velocity ? 10.0 : 1.0);
  }
  const double longitudinal = size[kTu] + size[kTw] + size[kTq] + size[kTtheta];
  const double lateral = size[kTv] + size[kTp] + size[kTphi] + size[kTr];
  const bool oscillatory = std::abs(s.imag()) > 1e-3;
  if (longitudinal > lateral) {
    if (oscillatory) return std::abs(s) < 1.0 ? "phugoid" : "pitch short period";
    return size[kTw] > size[kTq] + size[kTtheta] ? "heave subsidence" : "pitch subsidence";
  }
  if (oscillatory) return std::abs(s) < 0.2 ? "lateral phugoid" : "Dutch roll";
  if (size[kTp] > size[kTr] && std::abs(s) > 1.0) return "roll subsidence";
  return std::abs(s) < 0.1 ? "spiral" : "yaw subsidence";
}
}  // namespace detail

// Eigenvalues of both matrices, paired with the least total distance (8! assignments).
inline std::vector<ModeCheck> compare_modes(const model::padfield::TableA& model_A,
                                            const model::padfield::TableA& published_A) {
  const Eigen::VectorXcd mv = numerics::eigenvalues_of(model_A);
  const numerics::EigenDecomposition published_eig = numerics::eigen_decomposition(published_A);
  const Eigen::VectorXcd& pv = published_eig.values;
  std::array<int, 8> order, best;
  std::iota(order.begin(), order.end(), 0);
  double best_cost = 1e300;
  do {
    double cost = 0.0;
    for (int i = 0; i < 8 && cost < best_cost; ++i) cost += std::abs(pv(i) - mv(order[i]));
    if (cost < best_cost) {
      best_cost = cost;
      best = order;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  std::vector<ModeCheck> modes;
  for (int i = 0; i < 8; ++i) {
    if (pv(i).imag() < -1e-3) continue;  // one of each conjugate pair
    modes.push_back({detail::mode_name(pv(i), published_eig.vectors.col(i)), mv(best[i]), pv(i)});
  }
  std::sort(modes.begin(), modes.end(), [](const ModeCheck& a, const ModeCheck& b) {
    return std::abs(a.published) > std::abs(b.published);
  });
  // Two real longitudinal modes: the faster is the pitch subsidence, the slower the heave
  // subsidence (their eigenvectors mix at speed). Any other repeated name is a coupled mode.
  int subsidences = 0;
  for (ModeCheck& m : modes) {
    if (m.name == "pitch subsidence" || m.name == "heave subsidence")
      m.name = subsidences++ == 0 ? "pitch subsidence" : "heave subsidence";
  }
  for (std::size_t i = 0; i < modes.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (modes[j].name == modes[i].name) modes[i].name = "coupled oscillation";
    }
  }
  return modes;
}

}  // namespace tss::analysis
