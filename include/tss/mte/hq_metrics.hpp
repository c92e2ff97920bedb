#pragma once
// Handling-qualities metrics of a flown time history (docs/mte.md defines each):
//  - ADS-33 attitude quickness: for each attitude change without reversal, the peak body
//    rate over the change (p_pk / delta_phi, q_pk / delta_theta, r_pk / delta_psi), 1/s;
//  - control quickness (Bradley and Thomson): for each control displacement without
//    reversal, the peak control rate over the displacement, both in fractions of travel, 1/s;
//  - control margins: the smallest distance to either stop as a fraction of travel, when it
//    happens, and whether the 10 % left that MIL-H-8501A asks for is kept;
//  - control activity: RMS control rate (fraction of travel per s);
// Control rates are changes over the step on which a control changes (ControlSteps).
//  - for models with power data, peak power and torque and their margins (power_metrics.hpp).
// Attitude quickness measures what the task demands (it hardly depends on the vehicle in an
// inverse simulation); control quickness and margins measure the vehicle.
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tss/core/state.hpp"
#include "tss/core/units.hpp"
#include "tss/model/control_limits.hpp"
#include "tss/mte/monotone_changes.hpp"
#include "tss/mte/power_metrics.hpp"
#include "tss/sim/trajectory.hpp"

namespace tss::mte {

struct HqOptions {
  // Attitude changes smaller than this are not reported (rad).
  double min_attitude_change_rad = core::deg_to_rad(1.0);
  // Control displacements smaller than this fraction of travel are not reported.
  double min_control_displacement = 0.01;
  // The margin rule (MIL-H-8501A, as the literature quotes it): at least this fraction of
  // travel left at each stop.
  double margin_rule = 0.10;

  // Names the first field that cannot be used, or "".
  std::string problem() const {
    if (!(min_attitude_change_rad > 0.0)) return "min_attitude_change_rad must be positive";
    if (!(min_control_displacement > 0.0)) return "min_control_displacement must be positive";
    if (!(margin_rule >= 0.0 && margin_rule < 0.5)) return "margin_rule must be in [0, 0.5)";
    return "";
  }
};

struct Quickness {
  double start_s = 0.0, end_s = 0.0;
  double change = 0.0;     // attitude rad, or control fraction of travel (signed)
  double peak_rate = 0.0;  // rad/s, or fraction of travel per s
  double quickness_1_s() const { return peak_rate / std::abs(change); }
};

struct ControlMargin {
  double smallest = 0.5;  // fraction of travel to the nearer stop (0.5: centred throughout)
  double time_s = 0.0;    // when
  bool at_upper = false;  // the nearer stop is the upper one
  bool meets_rule = true;
};

struct HqMetrics {
  std::array<std::vector<Quickness>, 3> attitude;  // roll, pitch, yaw
  std::array<std::vector<Quickness>, core::kControlSize> control;
  std::array<ControlMargin, core::kControlSize> margin;
  std::array<double, core::kControlSize> rms_rate{};  // fraction of travel per s
  std::optional<PowerMetrics> power;                  // models with power data only
};

// The step on which each control changes, s: a piecewise-constant control is held over its
// step (the rate limits are checked on that step, inverse/metrics.hpp), so its rate is its
// change over the step; 0: the control is continuous (the two-timescale collective, a spline)
// and its rate is its change between samples.
using ControlSteps = std::array<double, core::kControlSize>;

namespace detail {
inline double travel_fraction(const model::ControlLimits& lim, int i, double u) {
  return (u - lim.min(i)) / (lim.max(i) - lim.min(i));
}

// One control as the series its rate is measured on: every sample, or, for a control held
// over steps of step_s, the first sample of each step (the value it holds over the step).
struct ControlSeries {
  std::vector<double> time_s, value;
};
inline ControlSeries control_series(const sim::Trajectory& f, const model::ControlLimits& lim,
                                    int i, double step_s) {
  ControlSeries s;
  const double t0 = f.time_s.front();
  double next = t0;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double t = f.time_s[k];
    if (step_s > 0.0 && t < next - 1e-9 * step_s && k + 1 < f.size()) continue;
    s.time_s.push_back(t);
    s.value.push_back(travel_fraction(lim, i, f.control[k](i)));
    if (step_s > 0.0) next = t0 + step_s * (std::floor((t - t0) / step_s + 1e-6) + 1.0);
  }
  return s;
}
}  // namespace detail

inline HqMetrics hq_metrics(const sim::Trajectory& f, const model::ControlLimits& limits,
                            const HqOptions& options = {}, const ControlSteps& steps = {}) {
  HqMetrics m;
  const std::size_t n = f.size();
  if (n < 2) return m;
  std::vector<double> value(n), rate(n);
  // Attitude: Euler angle against its body rate (ADS-33's p_pk / delta_phi_pk).
  const int angle[3] = {core::kPhi, core::kTheta, core::kPsi};
  const int body_rate[3] = {core::kP, core::kQ, core::kR};
  for (int a = 0; a < 3; ++a) {
    for (std::size_t k = 0; k < n; ++k) {
      value[k] = f.state[k](angle[a]);
      rate[k] = f.state[k](body_rate[a]);
    }
    // A reversal counts once the attitude has come back a tenth of the smallest change.
    for (const auto& c : monotone_changes(value, rate, 0.1 * options.min_attitude_change_rad)) {
      if (std::abs(c.change) < options.min_attitude_change_rad) continue;
      m.attitude[a].push_back({f.time_s[c.first], f.time_s[c.last], c.change, c.peak_rate});
    }
  }
  // Controls in fractions of travel; the rate over the step from each point of the series to
  // the next (the control is held over it), the last point's rate zero.
  for (int i = 0; i < core::kControlSize; ++i) {
    const detail::ControlSeries s = detail::control_series(f, limits, i, steps[i]);
    const std::size_t ns = s.value.size();
    std::vector<double> control_rate(ns, 0.0);
    double sum_squares = 0.0;
    for (std::size_t k = 0; k + 1 < ns; ++k) {
      const double dt = s.time_s[k + 1] - s.time_s[k];
      control_rate[k] = dt > 0.0 ? (s.value[k + 1] - s.value[k]) / dt : 0.0;
      sum_squares += control_rate[k] * control_rate[k] * dt;
    }
    const double T = s.time_s.back() - s.time_s.front();
    m.rms_rate[i] = T > 0.0 ? std::sqrt(sum_squares / T) : 0.0;
    // The rate k is a change between points k and k + 1, so a displacement's peak rate sits on
    // its own points.
    for (const auto& c :
         monotone_changes(s.value, control_rate, 0.1 * options.min_control_displacement)) {
      if (std::abs(c.change) < options.min_control_displacement) continue;
      double peak = 0.0;  // rates over the steps inside [first, last)
      for (std::size_t k = c.first; k < c.last; ++k)
        peak = std::max(peak, std::abs(control_rate[k]));
      m.control[i].push_back({s.time_s[c.first], s.time_s[c.last], c.change, peak});
    }
    // Margins on every sample: a position is held over its whole step.
    ControlMargin& g = m.margin[i];
    for (std::size_t k = 0; k < n; ++k) {
      const double v = detail::travel_fraction(limits, i, f.control[k](i));
      const double to_lower = v, to_upper = 1.0 - v;
      const double nearer = std::min(to_lower, to_upper);
      if (nearer < g.smallest) {
        g.smallest = nearer;
        g.time_s = f.time_s[k];
        g.at_upper = to_upper < to_lower;
      }
    }
    g.meets_rule = g.smallest >= options.margin_rule;
  }
  return m;
}

}  // namespace tss::mte
