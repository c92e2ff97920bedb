#pragma once
// `kind: slalom`: the paper's lateral weave at constant speed.
#include "tss/trajectory/kind.hpp"
#include "tss/trajectory/kinds/parts_fit.hpp"
#include "tss/trajectory/maneuvers.hpp"

namespace tss::trajectory {

inline TrajectoryKind slalom_kind() {
  using R = KindParameter::Range;
  const Slalom d;
  TrajectoryKind k;
  k.name = "slalom";
  k.description = "lateral weave at constant speed (paper Sec. IV)";
  k.parameters = {
      {"speed", "m/s", d.speed_mps, R::kPositive, {}, "airspeed, constant", 5, 60},
      {"lateral_scale",
       "",
       d.lateral_scale,
       R::kAny,
       {},
       "scale of the paper's lateral path",
       -2,
       2},
      {"start", "s", d.start_s, R::kAny, {}, "when the weave begins", 0, 5},
      {"slalom_duration", "s", d.slalom_duration_s, R::kPositive, {}, "length of the weave", 5, 40},
      altitude_parameter(d.altitude_m),
      duration_parameter(d.duration_s, 50),
  };
  k.check = [](const KindValues& v) { return part_fits(v, "slalom_duration"); };
  k.build = [](const KindValues& v) {
    Slalom m;
    m.speed_mps = v["speed"];
    m.lateral_scale = v["lateral_scale"];
    m.start_s = v["start"];
    m.slalom_duration_s = v["slalom_duration"];
    m.altitude_m = v["altitude"];
    m.duration_s = v["duration"];
    return make_trajectory(m);
  };
  return k;
}

}  // namespace tss::trajectory
