#pragma once
// The paper's maneuvers (Sec. IV) as built-in trajectories, with the paper's numbers as
// defaults. Altitudes are heights above the origin (R_D = -altitude).
#include <memory>
#include <numbers>

#include "tss/trajectory/component_trajectories.hpp"

namespace tss::trajectory {

// V = 30 m/s, R_E = 0, R_D = -100 - (40/16)(8 + cos(6 pi (t-1)/20) - 9 cos(2 pi (t-1)/20))
// for 1 < t < 21 s.
struct HurdleHop {
  double speed_mps = 30.0;
  double height_m = 40.0;
  double start_s = 1.0;
  double hop_duration_s = 20.0;
  double altitude_m = 100.0;
  double duration_s = 30.0;

  // The same shape flown `factor` times slower and longer (cost-scaling studies).
  HurdleHop stretched(double factor) const {
    HurdleHop h = *this;
    h.start_s *= factor;
    h.hop_duration_s *= factor;
    h.duration_s *= factor;
    return h;
  }
};

// V = 30 m/s, R_E = scale * 50/(27 sqrt 3) (32 sin(2 pi tau/30) - 20 sin(4 pi tau/30)
// + 2 sin(8 pi tau/30)), tau = t - 5, for 5 < t < 35 s, R_D = -100.
struct Slalom {
  double speed_mps = 30.0;
  double lateral_scale = 1.0;
  double start_s = 5.0;
  double slalom_duration_s = 30.0;
  double altitude_m = 100.0;
  double duration_s = 40.0;
};

// From hover: R_N = 0, R_E = (15/16)(8 + cos(3 pi (t-1)/10) - 9 cos(pi (t-1)/10)) for
// 1 < t < 11 s, then 15 m; R_D = -100.
struct SideStep {
  double distance_m = 15.0;
  double start_s = 1.0;
  double step_duration_s = 10.0;
  double altitude_m = 100.0;
  double duration_s = 15.0;
};

// The paper gives no formula for its 180-degree level turn accelerating from 30 to 40 m/s.
// Ours: steady for start_s = 2.5 s, then over turn_duration_s = T the speed and the ground
// track both follow the smooth transition S of SmoothTransition:
//   V(t) = V0 + (V1 - V0) S(t - 2.5), chi(t) = -+ pi S(t - 2.5) (left: chi decreasing),
// then steady flight at V1 on the reciprocal track for settle_s.
struct Turn {
  enum class Direction { kLeft, kRight } direction = Direction::kLeft;
  double initial_speed_mps = 30.0;
  double final_speed_mps = 40.0;
  double turn_angle_deg = 180.0;
  double start_s = 2.5;
  double turn_duration_s = 40.0;
  double settle_s = 5.0;
  double altitude_m = 100.0;
  double duration_s() const { return start_s + turn_duration_s + settle_s; }
};

inline DesiredTrajectoryPtr make_trajectory(const HurdleHop& m) {
  using S = SmoothTransition;
  return std::make_shared<SpeedEastDownTrajectory>(
      std::make_shared<Constant>(m.speed_mps), std::make_shared<Constant>(0.0),
      std::make_shared<S>(-m.altitude_m, -m.height_m, m.start_s, 0.5 * m.hop_duration_s,
                          S::Shape::kHop),
      m.duration_s);
}

inline DesiredTrajectoryPtr make_trajectory(const Slalom& m) {
  const double k = m.lateral_scale * 50.0 / (27.0 * std::sqrt(3.0));
  const double w = 2.0 * std::numbers::pi / m.slalom_duration_s;
  auto east = std::make_shared<SineSeries>(
      std::vector<SineSeries::Term>{{32.0 * k, w}, {-20.0 * k, 2.0 * w}, {2.0 * k, 4.0 * w}},
      m.start_s, m.start_s + m.slalom_duration_s);
  return std::make_shared<SpeedEastDownTrajectory>(std::make_shared<Constant>(m.speed_mps), east,
                                                   std::make_shared<Constant>(-m.altitude_m),
                                                   m.duration_s);
}

inline DesiredTrajectoryPtr make_trajectory(const SideStep& m) {
  using S = SmoothTransition;
  return std::make_shared<NorthEastDownTrajectory>(
      std::make_shared<Constant>(0.0),
      std::make_shared<S>(0.0, m.distance_m, m.start_s, m.step_duration_s, S::Shape::kStep),
      std::make_shared<Constant>(-m.altitude_m), m.duration_s);
}

inline DesiredTrajectoryPtr make_trajectory(const Turn& m) {
  using S = SmoothTransition;
  const double sign = m.direction == Turn::Direction::kLeft ? -1.0 : 1.0;
  return std::make_shared<SpeedTrackDownTrajectory>(
      std::make_shared<S>(m.initial_speed_mps, m.final_speed_mps - m.initial_speed_mps, m.start_s,
                          m.turn_duration_s, S::Shape::kStep),
      std::make_shared<S>(0.0, sign * m.turn_angle_deg * std::numbers::pi / 180.0, m.start_s,
                          m.turn_duration_s, S::Shape::kStep),
      std::make_shared<Constant>(-m.altitude_m), m.duration_s());
}

}  // namespace tss::trajectory
