#pragma once
// Where the slow states (R, V) are at the end of a slow interval with the slow control held:
// the cubic Taylor expansion in time (the default), the paper's cubic-helix (Frenet) expansion
// of eq. 18 and the Appendix, or RK4 on eq. 11 (options.hpp, SlowPredictor).
// `balance(V_I)` gives the quasi-steady fast controls and acceleration at velocity V_I
// (QuasiSteadyBalance::solve with the interval's z).
#include <algorithm>
#include <cmath>

#include "tss/core/state.hpp"
#include "tss/inverse/options.hpp"
#include "tss/numerics/rk4.hpp"
#include "tss/trajectory/frenet.hpp"

namespace tss::inverse {

struct SlowStart {
  core::Vector3<double> position_I;
  core::Vector3<double> velocity_I;
};

struct SlowPrediction {
  trajectory::TrajectoryPoint start_point;  // R, R_dot, R_ddot, R_dddot at the start
  core::Vector3<double> fast_controls_bar;  // u_F_bar at the start
  core::Vector3<double> end_position, end_velocity;
  core::Vector3<double> mid_velocity;  // at half the interval (the sideslip condition's)
};

// Step of the forward difference along the flow for the expansions' jerk, s: the jerk is
// (d a / d V) a, exact to roundoff where a is affine in V (the linear-aero model) and
// O(eps |a|^2) otherwise.
inline constexpr double kJerkDifferenceStep = 1e-3;

template <typename Balance>
SlowPrediction predict_slow_states(Balance&& balance, const SlowStart& start,
                                   const TssOptions& options) {
  SlowPrediction p;
  const auto q0 = balance(start.velocity_I);
  p.fast_controls_bar = q0.fast_controls;
  p.start_point.position = start.position_I;
  p.start_point.velocity = start.velocity_I;
  p.start_point.acceleration = q0.acceleration_I;
  const double dt = options.slow_step_s;
  if (options.predictor != SlowPredictor::kRk4) {
    const double eps = kJerkDifferenceStep;
    const core::Vector3<double> ap =
        balance(core::Vector3<double>(start.velocity_I + eps * q0.acceleration_I)).acceleration_I;
    p.start_point.jerk = (ap - q0.acceleration_I) / eps;
    const auto at = [&](double tau) {
      return options.predictor == SlowPredictor::kCubicHelix
                 ? trajectory::predict_cubic_helix(p.start_point, tau)
                 : trajectory::predict_cubic_taylor(p.start_point, tau);
    };
    const auto end = at(dt);
    p.end_position = end.position;
    p.end_velocity = end.velocity;
    p.mid_velocity = at(0.5 * dt).velocity;
    return p;
  }
  // RK4 on (R, V) with the quasi-steady acceleration, step delta_eta.
  using SlowStates = Eigen::Matrix<double, 6, 1>;
  const int n = std::max(1, static_cast<int>(std::lround(dt / options.integration_step_s)));
  const double h = dt / n;
  auto flow = [&](double, const SlowStates& y) {
    SlowStates dy;
    dy.head<3>() = y.tail<3>();
    dy.tail<3>() = balance(core::Vector3<double>(y.tail<3>())).acceleration_I;
    return dy;
  };
  SlowStates y;
  y << start.position_I, start.velocity_I;
  p.mid_velocity = start.velocity_I;
  for (int k = 0; k < n; ++k) {
    y = numerics::rk4_step(flow, k * h, y, h);
    if (2 * (k + 1) == n) p.mid_velocity = y.tail<3>();
  }
  p.end_position = y.head<3>();
  p.end_velocity = y.tail<3>();
  return p;
}

}  // namespace tss::inverse
