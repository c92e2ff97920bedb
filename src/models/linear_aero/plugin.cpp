// The linear-aero plug-in's trim-speed rule.
#include "tss/models/linear_aero/plugin.hpp"

#include <cmath>
#include <stdexcept>

#include "tss/core/number_text.hpp"
#include "tss/core/units.hpp"

namespace tss::io {

std::string LinearAeroPlugin::trim_speed_problem(const Source& s, double trim_speed_mps,
                                                 bool trim_speed_given, double initial_speed_mps,
                                                 model::ConditionSelection selection) {
  // The linear aerodynamics hold near their reference: more than one table step (20 kt) away
  // from the initial speed, the helicopter would start where they do not apply.
  if (trim_speed_given && std::abs(trim_speed_mps - initial_speed_mps) > core::knots_to_mps(20.0)) {
    return core::number_text(trim_speed_mps) +
           " m/s is more than 20 kt (one table step) from the trajectory's initial speed " +
           core::number_text(initial_speed_mps) +
           " m/s: the linear aerodynamics would not hold there";
  }
  try {  // the aerodynamics must exist at the trim speed (interpolation stays in the tables)
    model::select_condition(s, trim_speed_mps, selection);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace tss::io
