#pragma once
// Figures of merit of an inverse-simulation run, computed from its verifying simulation:
// tracking error, peak and post-maneuver body rates, limits, and a control-smoothness measure.
#include <algorithm>
#include <array>
#include <cmath>

#include "tss/core/units.hpp"
#include "tss/inverse/result.hpp"
#include "tss/model/control_limits.hpp"
#include "tss/trajectory/desired_trajectory.hpp"

namespace tss::inverse {

// The position error below which a run has come back to its path after a saturation (m).
inline constexpr double kRecoveredErrorM = 1.0;

// The control change from flown sample k to k + 1 within the rate limits: the collective of
// the two-timescale method is a C1 spline, sampled at every integration step; every other
// control is constant over a control step delta_t and changes at most once between samples.
inline bool within_rate_limits(const InverseResult& run, const model::ControlLimits& limits,
                               const sim::Trajectory& f, std::size_t k, double fast_step_s) {
  for (int i = 0; i < core::kControlSize; ++i) {
    if (!limits.has_rate_limit(i)) continue;
    const bool spline = i == core::kDeltaC && !run.controls_piecewise_constant;
    const double step = spline ? f.time_s[k + 1] - f.time_s[k] : fast_step_s;
    const double change = std::abs(f.control[k + 1](i) - f.control[k](i));
    if (change > limits.rate_per_s(i) * step + model::kLimitTolerance) return false;
  }
  return true;
}

// Tracking error during and after each saturation interval, and the recovery time.
inline void saturation_errors(InverseResult& run, const trajectory::DesiredTrajectory& desired,
                              RunMetrics& m) {
  const auto& f = run.flown;
  if (run.saturations.empty() || f.time_s.empty()) return;
  double last_end = 0.0;
  for (const auto& s : run.saturations) last_end = std::max(last_end, s.end_s);
  double last_above = -1.0;  // last sample time after last_end with the error above the bound
  for (std::size_t k = 0; k < f.time_s.size(); ++k) {
    const double t = f.time_s[k];
    const double e = (core::position_I(f.state[k]) - desired.at(t).position).norm();
    for (auto& s : run.saturations) {
      if (t >= s.start_s && t <= s.end_s) s.max_error_during_m = std::max(s.max_error_during_m, e);
      if (t > s.end_s) s.max_error_after_m = std::max(s.max_error_after_m, e);
    }
    if (t >= last_end && e >= kRecoveredErrorM) last_above = t;
  }
  const double t_end = f.time_s.back();
  if (last_above < 0.0) {
    m.recovery_time_s = 0.0;
  } else if (last_above < t_end) {
    // The first sample after the last one above the bound.
    for (std::size_t k = 0; k < f.time_s.size(); ++k) {
      if (f.time_s[k] > last_above) {
        m.recovery_time_s = f.time_s[k] - last_end;
        break;
      }
    }
  }
}

// RunMetrics is declared in result.hpp (every result carries its own).
inline RunMetrics compute_metrics(InverseResult& run, const trajectory::DesiredTrajectory& desired,
                                  const model::ControlLimits& limits, double fast_step_s) {
  RunMetrics m;
  const auto& f = run.flown;
  if (f.time_s.empty()) return m;
  const double t_end = f.time_s.back();
  for (std::size_t k = 0; k < f.time_s.size(); ++k) {
    const double e = (core::position_I(f.state[k]) - desired.at(f.time_s[k]).position).norm();
    m.max_position_error_m = std::max(m.max_position_error_m, e);
    const core::Vector3<double> rates = core::rates_B(f.state[k]).cwiseAbs() * core::kRadToDeg;
    m.peak_rates_deg_s = m.peak_rates_deg_s.cwiseMax(rates);
    if (f.time_s[k] >= t_end - 2.0) m.final_rates_deg_s = m.final_rates_deg_s.cwiseMax(rates);
    if (k + 1 < f.time_s.size() && !limits.contains(f.control[k], 1e-9)) m.within_limits = false;
    if (k + 2 < f.time_s.size() && !within_rate_limits(run, limits, f, k, fast_step_s))
      m.within_limits = false;
  }
  saturation_errors(run, desired, m);
  m.final_position_error_m = (core::position_I(f.state.back()) - desired.at(t_end).position).norm();

  const ComputedControls u = computed_controls(run);
  const int n = static_cast<int>(std::floor(t_end / fast_step_s + 1e-9));
  for (int i = 0; i < core::kControlSize; ++i) {
    const double threshold = 1e-4 * (limits.max(i) - limits.min(i));
    int changes = 0;
    double previous = 0.0;
    for (int k = 1; k < n; ++k) {
      const double d = u((k + 0.5) * fast_step_s)(i) - u((k - 0.5) * fast_step_s)(i);
      if (std::abs(d) < threshold) continue;
      if (previous != 0.0 && d * previous < 0.0) ++changes;
      previous = d;
    }
    m.sign_changes_per_s[i] = t_end > 0.0 ? changes / t_end : 0.0;
  }
  return m;
}

}  // namespace tss::inverse
