#pragma once
// Frequency responses for the small-amplitude handling-qualities criteria: a response is any
// callable omega (rad/s) -> H(j omega), complex. From a linearisation (A, b, c): the attitude
// (or rate) output c x for the input b u, the other controls fixed; a pure delay of the rotor
// and actuators, exp(-j omega tau), multiplies any response (an explicit input, never hidden:
// the shipped models' rotors are quasi-steady and have none of their own).
#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <optional>
#include <vector>

namespace tss::hq {

using Complex = std::complex<double>;
using Response = std::function<Complex(double omega_rad_s)>;

inline double gain_dB(Complex h) { return 20.0 * std::log10(std::abs(h)); }
inline double phase_deg(Complex h) { return std::arg(h) * 180.0 / std::numbers::pi; }

// c (j omega I - A)^-1 b: the output's response to the input at omega. Compiled once
// (src/hq/frequency_response.cpp): its complex LU and eigenvalues are the heavy part.
class StateSpaceResponse {
 public:
  StateSpaceResponse(Eigen::MatrixXd A, Eigen::VectorXd b, Eigen::RowVectorXd c)
      : A_(std::move(A)), b_(std::move(b)), c_(std::move(c)) {}

  Complex operator()(double omega_rad_s) const;

  // The sign of the first nonzero Markov parameter c A^k b (k < n): the direction the output
  // starts to move in after a step of the input. A control whose positive sense moves the
  // attitude negatively is read with its sign reversed, as the pilot's inceptor would be.
  double initial_sign() const;

  // k + 1 for that first nonzero c A^k b: at high frequency H ~ (c A^k b) / (j omega)^(k+1), so
  // the phase tends to -90 (k + 1) deg (sign-corrected). 0 for an output the input cannot move.
  int relative_degree() const;

  // Where the phase is anchored (PhaseAnchor): ten times the fastest pole, at least 100 rad/s,
  // where each pole and zero is within about 6 deg of its asymptote.
  double asymptote_frequency_rad_s() const;

 private:
  struct Markov {
    int index = -1;
    double value = 0.0;
  };
  Markov first_markov_parameter() const;

  Eigen::MatrixXd A_;
  Eigen::VectorXd b_;
  Eigen::RowVectorXd c_;
};

// H(j omega) exp(-j omega tau) scaled by `sign`.
inline Response delayed(Response h, double delay_s, double sign = 1.0) {
  return [h = std::move(h), delay_s, sign](double omega) {
    return sign * h(omega) * std::polar(1.0, -omega * delay_s);
  };
}

// Where the unwrapped phase is pinned: at omega_rad_s it is the value of arg H nearest
// phase_deg (the rest follows by continuity). Without one, a response is pinned at its lowest
// frequency within 180 deg of an attitude's integrator, -90 deg; a linearisation is pinned at
// its high-frequency asymptote, -90 (relative degree) deg less the delay's omega tau, which
// the low-frequency modes (unstable ones included) cannot disturb.
struct PhaseAnchor {
  double omega_rad_s = 0.0;
  double phase_deg = -90.0;
};

inline double phase_nearest_deg(Complex h, double near_deg) {
  double p = phase_deg(h);
  return p + 360.0 * std::round((near_deg - p) / 360.0);
}

// A response sampled on a logarithmic grid, phase unwrapped (continuous in omega).
struct BodeData {
  std::vector<double> omega_rad_s;
  std::vector<double> gain_dB;
  std::vector<double> phase_deg;
};

// The phase of h at omega_to, continued from phase_from (deg, unwrapped) at omega_from: the
// principal value brought within 180 deg of the previous one, in steps small enough (per_decade
// points) that the phase cannot move 180 deg between two of them.
inline double continued_phase_deg(const Response& h, double omega_from, double phase_from,
                                  double omega_to, int per_decade = 400) {
  const int steps = std::max(
      1, int(std::ceil(std::abs(std::log10(omega_to / omega_from)) * double(per_decade))));
  double phase = phase_from;
  for (int i = 1; i <= steps; ++i) {
    const double w = omega_from * std::pow(omega_to / omega_from, double(i) / steps);
    phase = phase_nearest_deg(h(w), phase);
  }
  return phase;
}

// The response on n points log-spaced over [omega_min, omega_max], its phase unwrapped and
// pinned by `anchor` (or, without one, at omega_min within 180 deg of -90 deg).
inline BodeData sample_bode(const Response& h, double omega_min_rad_s, double omega_max_rad_s,
                            int per_decade = 100, std::optional<PhaseAnchor> anchor = {}) {
  BodeData d;
  const int n = std::max(
      2, int(std::ceil(std::log10(omega_max_rad_s / omega_min_rad_s) * per_decade)) + 1);
  for (int i = 0; i < n; ++i)
    d.omega_rad_s.push_back(omega_min_rad_s * std::pow(omega_max_rad_s / omega_min_rad_s,
                                                       double(i) / double(n - 1)));
  const PhaseAnchor a = anchor.value_or(PhaseAnchor{omega_min_rad_s, -90.0});
  // Continued from the anchor to the nearest end of the grid, then along it.
  const bool from_top = a.omega_rad_s >= std::sqrt(omega_min_rad_s * omega_max_rad_s);
  const int first = from_top ? n - 1 : 0, step = from_top ? -1 : 1;
  d.gain_dB.resize(std::size_t(n));
  d.phase_deg.resize(std::size_t(n));
  double w_prev = a.omega_rad_s;
  double phase = phase_nearest_deg(h(a.omega_rad_s), a.phase_deg);
  for (int i = first; i >= 0 && i < n; i += step) {
    const double w = d.omega_rad_s[std::size_t(i)];
    phase = continued_phase_deg(h, w_prev, phase, w, 4 * per_decade);
    d.phase_deg[std::size_t(i)] = phase;
    d.gain_dB[std::size_t(i)] = gain_dB(h(w));
    w_prev = w;
  }
  return d;
}

}  // namespace tss::hq
