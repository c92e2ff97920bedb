#pragma once
// `kind: side_step`: the paper's lateral translation from hover to hover.
#include "tss/trajectory/kind.hpp"
#include "tss/trajectory/kinds/parts_fit.hpp"
#include "tss/trajectory/maneuvers.hpp"

namespace tss::trajectory {

inline TrajectoryKind side_step_kind() {
  using R = KindParameter::Range;
  const SideStep d;
  TrajectoryKind k;
  k.name = "side_step";
  k.description = "lateral translation from hover to hover (paper Sec. IV)";
  k.parameters = {
      {"distance", "m", d.distance_m, R::kAny, {}, "east displacement", -30, 30},
      {"start", "s", d.start_s, R::kAny, {}, "when the step begins", 0, 5},
      {"step_duration", "s", d.step_duration_s, R::kPositive, {}, "length of the step", 2, 20},
      altitude_parameter(d.altitude_m),
      duration_parameter(d.duration_s, 30),
  };
  k.check = [](const KindValues& v) { return part_fits(v, "step_duration"); };
  k.build = [](const KindValues& v) {
    SideStep m;
    m.distance_m = v["distance"];
    m.start_s = v["start"];
    m.step_duration_s = v["step_duration"];
    m.altitude_m = v["altitude"];
    m.duration_s = v["duration"];
    return make_trajectory(m);
  };
  return k;
}

}  // namespace tss::trajectory
