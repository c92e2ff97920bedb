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
      {"altitude",
       "m",
       d.altitude_m,
       R::kAny,
       {},
       "height above the origin (R_D = -altitude)",
       0,
       500},
      {"duration", "s", d.duration_s, R::kPositive, {}, "length of the maneuver", 5, 30},
  };
  k.duration_s = [](const KindValues& v) { return v["duration"]; };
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
  k.heading_problem = [](const KindValues&) { return std::optional<std::string>(); };
  return k;
}

}  // namespace tss::trajectory
