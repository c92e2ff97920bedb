#pragma once
// Flying a maneuver file: the model it names, about its trim speed, through the method its
// solver section chooses. The one place the command, the Python module and the tests turn a
// parsed maneuver into a result.
#include <string>

#include "tss/inverse/result.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/model/control_limits.hpp"

namespace tss::io {

struct FlownManeuver {
  std::string model_name;
  model::ControlLimits limits;  // the flown model's (with the maneuver's rate overrides)
  inverse::InverseResult result;
};

FlownManeuver solve_maneuver(const Maneuver& m);

}  // namespace tss::io
