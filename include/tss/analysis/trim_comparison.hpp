#pragma once
// A model's level-flight trim beside published trim curves (the Bo-105 flight test of
// Padfield's Ch. 4): the model is trimmed at every published point's own speed, so nothing is
// interpolated on the published side.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "tss/core/units.hpp"
#include "tss/model/trim.hpp"

namespace tss::analysis {

struct TrimCurve {
  std::string quantity;  // Theta, theta0, theta1s, theta1c, theta0T (deg) or power (kW)
  std::string unit;      // "deg" or "kW"
  std::vector<double> speed_kt;
  std::vector<double> value;
};

struct TrimPointCheck {
  std::string quantity;
  double speed_kt = 0.0;
  double published = 0.0;
  double model = 0.0;
  double tolerance = 0.0;  // deg; 0: reported, not a target (power)
  bool converged = false;
  double difference() const { return model - published; }
  bool within() const { return tolerance <= 0.0 || std::abs(difference()) <= tolerance; }
};

// Issue 13's targets, deg: collective and longitudinal cyclic 1.5, pitch attitude 2, lateral
// cyclic and tail-rotor collective 3; power has none (ideal momentum theory under-predicts).
inline double trim_tolerance_deg(const std::string& quantity) {
  if (quantity == "theta0" || quantity == "theta1s") return 1.5;
  if (quantity == "Theta") return 2.0;
  if (quantity == "theta1c" || quantity == "theta0T") return 3.0;
  return 0.0;
}

// power_kW: the model's power at a trim (state, control); may be empty for models without one.
template <model::RotorcraftModel Model>
std::vector<TrimPointCheck> compare_trim(
    const Model& m, const std::vector<TrimCurve>& curves,
    const std::function<double(const model::StateOf<Model>&, const core::Control&)>& power_kW =
        {}) {
  std::vector<TrimPointCheck> checks;
  for (const TrimCurve& curve : curves) {
    if (curve.quantity == "power" && !power_kW) continue;
    for (std::size_t i = 0; i < curve.speed_kt.size(); ++i) {
      const double V = core::knots_to_mps(curve.speed_kt[i]);
      model::TrimRequest request{.speed_mps = V};
      if (V < 1.0) request.condition = core::ExtraCondition::kHeading;  // sideslip undefined
      const auto t = model::trim(m, request);
      TrimPointCheck c{curve.quantity,
                       curve.speed_kt[i],
                       curve.value[i],
                       0.0,
                       trim_tolerance_deg(curve.quantity),
                       t.status == core::SolverStatus::kConverged};
      if (curve.quantity == "Theta") c.model = core::rad_to_deg(t.state(core::kTheta));
      if (curve.quantity == "theta0") c.model = core::rad_to_deg(t.control(core::kDeltaC));
      if (curve.quantity == "theta1s") c.model = core::rad_to_deg(t.control(core::kDeltaB));
      if (curve.quantity == "theta1c") c.model = core::rad_to_deg(t.control(core::kDeltaA));
      if (curve.quantity == "theta0T") c.model = core::rad_to_deg(t.control(core::kDeltaP));
      if (curve.quantity == "power") c.model = power_kW(t.state, t.control);
      checks.push_back(c);
    }
  }
  return checks;
}

}  // namespace tss::analysis
