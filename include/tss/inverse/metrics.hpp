#pragma once
// Figures of merit of an inverse-simulation run, computed from its verifying simulation:
// tracking error, peak and post-maneuver body rates, limits, and a control-smoothness measure.
#include <array>
#include <cmath>

#include "tss/core/units.hpp"
#include "tss/inverse/result.hpp"
#include "tss/model/control_limits.hpp"
#include "tss/trajectory/desired_trajectory.hpp"

namespace tss::inverse {

// RunMetrics is declared in result.hpp (every result carries its own).
inline RunMetrics compute_metrics(const InverseResult& run,
                                  const trajectory::DesiredTrajectory& desired,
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
  }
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
