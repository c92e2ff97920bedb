#pragma once
// The registry of built-in maneuver kinds (kind.hpp). A new kind adds its file in kinds/ and
// one line below.
#include <string>
#include <vector>

#include "tss/trajectory/kind.hpp"
#include "tss/trajectory/kinds/hurdle_hop.hpp"
#include "tss/trajectory/kinds/side_step.hpp"
#include "tss/trajectory/kinds/slalom.hpp"
#include "tss/trajectory/kinds/turn.hpp"

namespace tss::trajectory {

inline const std::vector<TrajectoryKind>& builtin_kinds() {
  static const std::vector<TrajectoryKind> kinds = {
      hurdle_hop_kind(),
      slalom_kind(),
      side_step_kind(),
      turn_kind(),
  };
  return kinds;
}

inline const TrajectoryKind* find_builtin_kind(const std::string& name) {
  for (const auto& k : builtin_kinds()) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

}  // namespace tss::trajectory
