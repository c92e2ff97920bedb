#pragma once
// Power metrics of a flown time history, for models with power data (inverse::PowerHistory):
// the peak engine power, main-rotor (mast) power and mast torque, and the smallest margins
// to the power available and the torque limit, each with its time (docs/mte.md).
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "tss/inverse/result.hpp"

namespace tss::mte {

struct Extreme {
  double value = std::numeric_limits<double>::quiet_NaN();
  double time_s = std::numeric_limits<double>::quiet_NaN();
};

struct PowerMetrics {
  Extreme peak_engine_power_W, peak_main_rotor_power_W, peak_main_rotor_torque_Nm;
  // Smallest (limit - needed); NaN where the model has no such limit. Negative: over it.
  Extreme smallest_power_margin_W, smallest_torque_margin_Nm;
};

inline PowerMetrics power_metrics(const std::vector<double>& time_s,
                                  const inverse::PowerHistory& h) {
  PowerMetrics m;
  auto track = [&](Extreme& e, double v, double t, bool larger) {
    if (!std::isfinite(v)) return;
    if (std::isnan(e.value) || (larger ? v > e.value : v < e.value)) e = {v, t};
  };
  for (std::size_t k = 0; k < h.size() && k < time_s.size(); ++k) {
    const double t = time_s[k];
    track(m.peak_engine_power_W, h.engine_power_W[k], t, true);
    track(m.peak_main_rotor_power_W, h.main_rotor_power_W[k], t, true);
    track(m.peak_main_rotor_torque_Nm, h.main_rotor_torque_Nm[k], t, true);
    track(m.smallest_power_margin_W, h.available_power_W[k] - h.engine_power_W[k], t, false);
    track(m.smallest_torque_margin_Nm, h.torque_limit_Nm[k] - h.main_rotor_torque_Nm[k], t, false);
  }
  return m;
}

}  // namespace tss::mte
