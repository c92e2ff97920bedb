// The pilot's stick in the run's CSV and report (pilot_stick_report.hpp).
#include "pilot_stick_report.hpp"

#include <cmath>
#include <string>

#include "mte_json.hpp"
#include "tss/mte/hq_metrics.hpp"

namespace tss::io::detail {

std::optional<hq::PilotStick> pilot_stick_of(const RunDescription& run) {
  const Maneuver& m = *run.maneuver;
  const sim::Trajectory& f = run.result->flown;
  if (!m.response_type || m.response_type->types.empty() || f.time_s.size() < 3)
    return std::nullopt;
  hq::FlownResponse flown;
  flown.time_s = f.time_s;
  for (const core::State& x : f.state) {
    flown.phi_rad.push_back(x(core::kPhi));
    flown.theta_rad.push_back(x(core::kTheta));
    flown.psi_rad.push_back(x(core::kPsi));
    flown.height_m.push_back(-x(core::kRD));
    const double c = std::cos(x(core::kPsi)), s = std::sin(x(core::kPsi));
    flown.forward_speed_mps.push_back(c * x(core::kVN) + s * x(core::kVE));
    flown.lateral_speed_mps.push_back(-s * x(core::kVN) + c * x(core::kVE));
  }
  return hq::pilot_stick(m.response_type->types, m.response_type->equivalent_delay_s.value_or(0.0),
                         flown);
}

namespace {
// The control slot each inceptor's metrics are computed in (hq_metrics takes four controls).
int slot_of(const std::string& column) {
  if (column == "stick_lateral") return core::kDeltaA;
  if (column == "stick_longitudinal") return core::kDeltaB;
  if (column == "stick_collective") return core::kDeltaC;
  return core::kDeltaP;
}
}  // namespace

nlohmann::json pilot_stick_object(const hq::PilotStick& stick, const RunDescription& run) {
  const sim::Trajectory& f = run.result->flown;
  // The sticks as the controls of a flight, each on its travel -1..1, continuous (step 0).
  sim::Trajectory sticks;
  sticks.time_s = f.time_s;
  sticks.state = f.state;
  sticks.control.assign(f.time_s.size(), core::Control::Zero());
  for (const hq::StickAxis& axis : stick.axes)
    for (std::size_t k = 0; k < axis.position.size(); ++k)
      sticks.control[k](slot_of(axis.column)) = axis.position[k];
  model::ControlLimits travel;
  travel.min = core::Control::Constant(-1.0);
  travel.max = core::Control::Constant(1.0);
  const nlohmann::json metrics = hq_object(mte::hq_metrics(sticks, travel, {}, {}));

  nlohmann::json axes;
  for (const hq::StickAxis& axis : stick.axes) {
    double peak = 0.0;
    nlohmann::json beyond = nullptr;
    for (std::size_t k = 0; k < axis.position.size(); ++k) {
      peak = std::max(peak, std::abs(axis.position[k]));
      if (beyond.is_null() && std::abs(axis.position[k]) > 1.0) beyond = f.time_s[k];
    }
    const std::string slot(core::kControlNames[slot_of(axis.column)]);
    axes[axis.column] = {{"inceptor", axis.name},
                         {"command_model", axis.command_model},
                         {"peak_deflection", peak},
                         {"first_beyond_travel_s", beyond},
                         {"quickness", metrics["control_quickness"][slot]},
                         {"margin", metrics["control_margins"][slot]},
                         {"rms_rate_fraction_per_s",
                          metrics["rms_control_rate_fraction_per_s"][slot]}};
  }
  return {{"equivalent_delay_s", stick.equivalent_delay_s},
          {"assumption", "ideal model following: the aircraft flies the command models' "
                         "response behind the equivalent delay"},
          {"travel", "-1..1 from the start's trim; quickness, margins and rates in fractions of "
                     "the travel from stop to stop"},
          {"axes", axes}};
}

}  // namespace tss::io::detail
