#pragma once
// The pilot's inceptors of a flown flight through the response types' command models
// (command_model.hpp). Under ideal model following the aircraft flies the command model's
// response (behind the equivalent delay), so the stick that makes the command model give the
// flown attitude, rate or speed history is the pilot's:
//   attitude (ACAH):  stick = (x'' + 2 zeta w x' + w^2 (x - x_0)) / (K w^2),  x = phi or theta
//   rate:             stick = (T x'' + x') / K,           x = phi, theta or psi
//   vertical rate:    stick = (T h'' + h') / K,           h = height (climb rate h' = -V_D)
//   translational:    stick = (T v' + v - v_0) / K,       v = ground speed along (across) the
//                                                            heading
// with x_0, v_0 the flight's start (the trim the stick is centred at), the derivatives those of a
// natural cubic spline through the samples (C2: the command models need x''), and each stick
// evaluated at t + delay (it leads the aircraft by the equivalent delay; held at the end).
// A post-process of the flown states: no solver runs (docs/hq.md "The pilot's stick").
#include <optional>
#include <string>
#include <vector>

#include "tss/hq/small_amplitude.hpp"

namespace tss::hq {

// The flown flight as the command models see it: per sample, SI units and rad.
struct FlownResponse {
  std::vector<double> time_s;
  std::vector<double> phi_rad, theta_rad, psi_rad;  // Euler angles (psi unwrapped here)
  std::vector<double> height_m;                     // -R_D
  std::vector<double> forward_speed_mps, lateral_speed_mps;  // ground speed in heading axes
};

// One inceptor: its position per sample, -1..1 (centred at the start's trim; beyond 1 the
// command model would need more than its travel), and which command model it went through.
struct StickAxis {
  std::string name;    // "lateral stick", "longitudinal stick", "pedals", "collective"
  std::string column;  // the CSV's column: stick_lateral, stick_longitudinal, ...
  std::string command_model;
  std::vector<double> position;
};

struct PilotStick {
  std::vector<StickAxis> axes;  // only those with a command model, in the order above
  double equivalent_delay_s = 0.0;
};

// Throws std::invalid_argument for fewer than 3 samples or mismatched lengths.
PilotStick pilot_stick(const ResponseTypes& types, double equivalent_delay_s,
                       const FlownResponse& flown);

}  // namespace tss::hq
