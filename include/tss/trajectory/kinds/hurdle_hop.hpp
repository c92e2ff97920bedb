#pragma once
// `kind: hurdle_hop`: the paper's climb over an obstacle and back down at constant speed.
#include "tss/trajectory/kind.hpp"
#include "tss/trajectory/kinds/parts_fit.hpp"
#include "tss/trajectory/maneuvers.hpp"

namespace tss::trajectory {

inline TrajectoryKind hurdle_hop_kind() {
  using R = KindParameter::Range;
  const HurdleHop d;
  TrajectoryKind k;
  k.name = "hurdle_hop";
  k.description = "climb over an obstacle and back at constant speed (paper Sec. IV)";
  k.parameters = {
      {"speed", "m/s", d.speed_mps, R::kPositive, {}, "airspeed, constant", 5, 60},
      {"height", "m", d.height_m, R::kAny, {}, "height of the hop", -20, 60},
      {"start", "s", d.start_s, R::kAny, {}, "when the hop begins", 0, 5},
      {"hop_duration", "s", d.hop_duration_s, R::kPositive, {}, "length of the hop", 2, 30},
      altitude_parameter(d.altitude_m),
      duration_parameter(d.duration_s, 40),
  };
  k.check = [](const KindValues& v) { return part_fits(v, "hop_duration"); };
  k.build = [](const KindValues& v) {
    HurdleHop m;
    m.speed_mps = v["speed"];
    m.height_m = v["height"];
    m.start_s = v["start"];
    m.hop_duration_s = v["hop_duration"];
    m.altitude_m = v["altitude"];
    m.duration_s = v["duration"];
    return make_trajectory(m);
  };
  return k;
}

}  // namespace tss::trajectory
