#pragma once
// ADS-33's heave criterion fits the vertical rate's response to a collective step over its
// first 5 s with a first-order equivalent system behind a delay,
//   hdot / delta_C = K exp(-tau s) / (T s + 1),   hdot(t) = K (1 - exp(-(t - tau) / T)), t > tau,
// in the least-squares sense; T_hdot_eq = T and tau_hdot_eq = tau are what the boundaries judge.
// K enters linearly (closed form for given T, tau); T and tau by a grid and then Nelder-Mead.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace tss::hq {

struct HeaveFit {
  double gain = 0.0;               // K: steady vertical rate per unit collective
  double time_constant_s = 0.0;    // T_hdot_eq
  double delay_s = 0.0;            // tau_hdot_eq
  double rms_error = 0.0;          // of the fit, in the response's unit
  double rms_response = 0.0;       // of the response itself, for scale
  std::string note;                // what the fit cannot tell (empty when nothing)
};

// A time constant this many times the window is not determined by the window: the response
// is then a ramp over it (K and T grow together), and only "much longer than the window" is
// known.
inline constexpr double kHeaveUndeterminedRatio = 10.0;

namespace detail {

inline double first_order_step(double t, double T, double tau) {
  return t > tau ? 1.0 - std::exp(-(t - tau) / T) : 0.0;
}

// The residual's sum of squares with the best K for (T, tau); K returned through gain.
inline double heave_cost(const std::vector<double>& t, const std::vector<double>& y, double T,
                         double tau, double& gain) {
  if (!(T > 0.0) || tau < 0.0) return std::numeric_limits<double>::infinity();
  double gy = 0.0, gg = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double g = first_order_step(t[i], T, tau);
    gy += g * y[i];
    gg += g * g;
  }
  gain = gg > 0.0 ? gy / gg : 0.0;
  double cost = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double e = y[i] - gain * first_order_step(t[i], T, tau);
    cost += e * e;
  }
  return cost;
}

}  // namespace detail

// t_s, hdot: the response sampled from the step (t = 0) to its end (5 s in ADS-33's fit).
inline HeaveFit fit_heave_response(const std::vector<double>& t_s,
                                   const std::vector<double>& hdot) {
  double gain = 0.0;
  // Grid: delays 0..1 s, time constants 0.05..100 s (log).
  double best = std::numeric_limits<double>::infinity();
  std::array<double, 2> x{1.0, 0.0};  // (log T, tau)
  for (int i = 0; i <= 50; ++i) {
    for (int j = 0; j <= 60; ++j) {
      const double tau = 0.02 * i, logT = std::log(0.05) + j * (std::log(2000.0) / 60.0);
      const double c = detail::heave_cost(t_s, hdot, std::exp(logT), tau, gain);
      if (c < best) best = c, x = {logT, tau};
    }
  }
  // Nelder-Mead on (log T, tau) from the grid's best point.
  auto cost = [&](const std::array<double, 2>& p) {
    return detail::heave_cost(t_s, hdot, std::exp(p[0]), p[1], gain);
  };
  std::array<std::array<double, 2>, 3> simplex{x, x, x};
  simplex[1][0] += 0.05;
  simplex[2][1] += 0.01;
  std::array<double, 3> f{cost(simplex[0]), cost(simplex[1]), cost(simplex[2])};
  for (int iteration = 0; iteration < 2000; ++iteration) {
    std::array<int, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return f[a] < f[b]; });
    const int lo = order[0], mid = order[1], hi = order[2];
    const double size = std::max(std::abs(simplex[hi][0] - simplex[lo][0]),
                                 std::abs(simplex[hi][1] - simplex[lo][1]));
    if (size < 1e-12) break;
    const std::array<double, 2> centre{(simplex[lo][0] + simplex[mid][0]) / 2.0,
                                       (simplex[lo][1] + simplex[mid][1]) / 2.0};
    auto along = [&](double k) {
      return std::array<double, 2>{centre[0] + k * (simplex[hi][0] - centre[0]),
                                   centre[1] + k * (simplex[hi][1] - centre[1])};
    };
    const auto reflected = along(-1.0);
    const double fr = cost(reflected);
    if (fr < f[lo]) {
      const auto expanded = along(-2.0);
      const double fe = cost(expanded);
      if (fe < fr) simplex[hi] = expanded, f[hi] = fe;
      else simplex[hi] = reflected, f[hi] = fr;
    } else if (fr < f[mid]) {
      simplex[hi] = reflected, f[hi] = fr;
    } else {
      const auto contracted = along(0.5);
      const double fc = cost(contracted);
      if (fc < f[hi]) {
        simplex[hi] = contracted, f[hi] = fc;
      } else {  // shrink towards the best point
        for (int k : {mid, hi}) {
          simplex[k] = {(simplex[k][0] + simplex[lo][0]) / 2.0,
                        (simplex[k][1] + simplex[lo][1]) / 2.0};
          f[k] = cost(simplex[k]);
        }
      }
    }
  }
  const int lo = int(std::min_element(f.begin(), f.end()) - f.begin());
  HeaveFit r;
  const double c = detail::heave_cost(t_s, hdot, std::exp(simplex[lo][0]), simplex[lo][1], gain);
  r.gain = gain;
  r.time_constant_s = std::exp(simplex[lo][0]);
  r.delay_s = simplex[lo][1];
  const double n = double(std::max<std::size_t>(1, t_s.size()));
  r.rms_error = std::sqrt(c / n);
  double yy = 0.0;
  for (double v : hdot) yy += v * v;
  r.rms_response = std::sqrt(yy / n);
  const double window = t_s.empty() ? 0.0 : t_s.back() - t_s.front();
  if (r.time_constant_s > kHeaveUndeterminedRatio * window)
    r.note = "the vertical rate grows like a ramp over the fit's window: T_hdot_eq is longer "
             "than " + std::to_string(int(kHeaveUndeterminedRatio * window)) +
             " s and not determined by the window";
  return r;
}

}  // namespace tss::hq
