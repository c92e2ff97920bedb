#pragma once
// `kind: turn`: a level turn changing speed (the paper's 180-degree turn, 30 to 40 m/s).
#include "tss/core/number_text.hpp"
#include "tss/trajectory/kind.hpp"
#include "tss/trajectory/maneuvers.hpp"

namespace tss::trajectory {

inline TrajectoryKind turn_kind() {
  using R = KindParameter::Range;
  const Turn d;
  TrajectoryKind k;
  k.name = "turn";
  k.description = "level turn changing speed; duration = start + turn_duration + settle";
  k.parameters = {
      {"direction", "", 0.0, R::kAny, {"left", "right"}, "which way the track turns", 0, 0},
      {"initial_speed", "m/s", d.initial_speed_mps, R::kPositive, {}, "airspeed before", 5, 50},
      {"final_speed", "m/s", d.final_speed_mps, R::kPositive, {}, "airspeed after", 5, 50},
      {"turn_angle_deg", "deg", d.turn_angle_deg, R::kAny, {}, "change of track", -360, 360},
      {"start", "s", d.start_s, R::kAny, {}, "steady flight before the turn", 0, 5},
      {"turn_duration", "s", d.turn_duration_s, R::kPositive, {}, "length of the turn", 5, 40},
      {"settle", "s", d.settle_s, R::kAny, {}, "steady flight after the turn", 0, 10},
      altitude_parameter(d.altitude_m),
  };
  k.duration_s = [](const KindValues& v) { return v["start"] + v["turn_duration"] + v["settle"]; };
  k.check = [](const KindValues& v) -> std::optional<KindProblem> {
    for (const char* key : {"start", "settle"}) {
      if (v[key] < 0.0) {
        return KindProblem{key, "must not be negative, got " + core::number_text(v[key]) + " s"};
      }
    }
    return std::nullopt;
  };
  k.build = [](const KindValues& v) {
    Turn m;
    m.direction = v["direction"] == 0.0 ? Turn::Direction::kLeft : Turn::Direction::kRight;
    m.initial_speed_mps = v["initial_speed"];
    m.final_speed_mps = v["final_speed"];
    m.turn_angle_deg = v["turn_angle_deg"];
    m.start_s = v["start"];
    m.turn_duration_s = v["turn_duration"];
    m.settle_s = v["settle"];
    m.altitude_m = v["altitude"];
    return make_trajectory(m);
  };
  // The heading follows the track: a fixed heading would be a flat turn in sideslip.
  k.heading_problem = [](const KindValues& v) -> std::optional<std::string> {
    if (v["turn_angle_deg"] == 0.0) return std::nullopt;
    return "a turn of " + core::number_text(v["turn_angle_deg"]) +
           " deg cannot hold its heading; constrain the sideslip (constraint.sideslip_deg)";
  };
  return k;
}

}  // namespace tss::trajectory
