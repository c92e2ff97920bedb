#pragma once
// The check the paper's maneuvers share: a maneuver's part (the hop, the step) must start at
// or after t = 0 and end within the duration, or the file would fly half a hop, or start
// trimmed in the middle of one.
#include <optional>
#include <string>

#include "tss/core/number_text.hpp"
#include "tss/trajectory/kind.hpp"

namespace tss::trajectory {

inline std::optional<KindProblem> part_fits(const KindValues& v, const std::string& part_key) {
  const double start = v["start"], part = v[part_key], duration = v["duration"];
  if (start < 0.0)
    return KindProblem{"start", "must not be negative, got " + core::number_text(start) + " s"};
  if (start + part > duration + 1e-9) {
    return KindProblem{"duration", core::number_text(duration) + " s is shorter than start + " +
                                       part_key + " = " + core::number_text(start + part) +
                                       " s: the maneuver would be cut off"};
  }
  return std::nullopt;
}

}  // namespace tss::trajectory
