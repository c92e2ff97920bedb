#pragma once
// Options of the inverse methods: plain structs with the paper's defaults and a validity
// check that names the field and says what is wrong (the YAML layer only fills these).
#include <cmath>
#include <string>

#include "tss/core/extra_condition.hpp"
#include "tss/inverse/saturation.hpp"
#include "tss/numerics/newton.hpp"
#include "tss/sim/forward_simulation.hpp"

namespace tss::inverse {

using core::ExtraCondition;
enum class SlowPredictor { kCubicHelix, kRk4 };

struct Constraint {
  ExtraCondition kind = ExtraCondition::kSideslip;
  double value_rad = 0.0;  // beta or psi
};

struct TssOptions {
  double slow_step_s = 0.25;               // Delta_t
  int fast_intervals = 4;                  // N, delta_t = Delta_t / N
  double integration_step_s = 1.0 / 32.0;  // delta_eta (RK4)
  bool drift_correction = true;            // interleave slow, fast and verification (default)
  double drift_bandwidth_rad_s = 1.0;      // critically damped decay of the tracking error
  SlowPredictor predictor = SlowPredictor::kCubicHelix;
  bool neglect_fast_control_forces = false;       // u_F_bar' = 0 in the slow forces (paper Fig. 10)
  double attitude_filter_frequency_rad_s = 20.0;  // omega_n of the command filter
  double attitude_filter_damping = 1.0;           // zeta of the command filter
  // Feed the filter 2 zeta / omega_n ahead to cancel its lag. Off by default: on the Bo-105
  // (drift-corrected) it cuts the error of the slalom, side-step and 20 s turn 1.7-4 times
  // (not the hurdle-hop's), but it makes the Puma's slow loop ring until a control saturates
  // (README, attitude-command filter).
  bool attitude_filter_lead = false;
  // Fast-problem output: attitude error + rate_time_s * Euler-rate error at the end of each
  // delta_t. 0 is the paper's pure end-attitude condition (see README: it rings at delta_t).
  double fast_rate_time_s = 0.1;
  double position_tolerance_m = 1e-6;  // slow problem: |R(t_i) - R_target| after NLopt
  // Slow problem: |beta - beta_spec| or |psi - psi_spec| accepted after NLopt (rad). Looser
  // than the position test: the extra condition is met to ~1e-9 rad in practice, and 1e-6
  // rad of sideslip is 3e-5 m of lateral velocity at 30 m/s.
  double extra_condition_tolerance_rad = 1e-6;
  double attitude_tolerance_rad = 1e-9;  // fast problem Newton
  // Slow-problem bounds on roll and pitch (rad): the helicopter never tilts this far in the
  // shipped maneuvers, and it keeps SLSQP away from eq. 4's singularity at 90 deg pitch.
  double max_tilt_rad = 1.4;
  // Slow-problem bound on the heading change within one slow interval (rad).
  double max_heading_change_rad = 3.0;
  int max_slow_iterations = 200;
  int max_newton_iterations = 10;
  // carried: Jacobians reused between sub-intervals with Broyden updates, secant Jacobians in
  // the slow problem (the default); fresh: forward differences at every Newton iterate and
  // every SLSQP point (the textbook method, for comparisons).
  numerics::JacobianUpdate jacobian_update = numerics::JacobianUpdate::kCarried;
  sim::Integrator verification_integrator = sim::Integrator::kRk4;
  // Drift-corrected scheme with RK4: the fast problem's converged integration of each
  // sub-interval starts from the flown state with the final controls, so it IS the verifying
  // flight of that sub-interval; keep it instead of flying it again (bit-identical, one
  // forward simulation cheaper). false: fly the verification independently afterwards.
  bool reuse_fast_flight = true;
  // What a control at its position or rate limit does (inverse/saturation.hpp).
  SaturationMode saturation = SaturationMode::kStop;
  // hold: the slow problem of an interval whose conditions cannot be met inside the limits
  // minimises |R(t1) - R_target|^2 + (w * extra-condition error)^2, w in m per rad: 10 makes
  // 1 deg of sideslip or heading weigh as 0.17 m of position.
  double saturation_extra_weight_m_per_rad = 10.0;
  // hold: how fast the slow problem may move the roll and pitch commands from the previous
  // interval's (rad/s); a solution that moves them faster is held to it (heading too, in a
  // held interval). 30 deg/s: above the 19 deg/s the shipped slalom asks for (so no shipped
  // result changes), inside what full cyclic gives (faster lets the hold chase its target with
  // attitudes the fast problem cannot follow: README, actuator limits).
  double saturation_attitude_rate_rad_s = 30.0 * M_PI / 180.0;
  // hold: the fast problem's rate time (as fast_rate_time_s) in a sub-interval whose exact
  // solution leaves the box of its controls, s. A rate-held cyclic reaches the commanded
  // attitude still turning, and the nearly end-attitude condition (0.1 s) then overshoots and
  // chases it; weighing the rate error more brakes the turn in time.
  double saturation_rate_time_s = 0.7;
  // hold: the held slow problem judges a slow control by the error it leaves this long after
  // the start of its interval (its acceleration held), against the drift-corrected path then,
  // s; up to slow_step_s: at the end of the interval. At the interval's end the greedy choice
  // after a held collective tilts at the attitude-rate bound toward an acceleration of several
  // g and cannot unwind in time: the slow loop swings the pitch command between its +-80 deg
  // bounds. Both defaults are the middle of the region where the hurdle-hop family of
  // examples/saturation/recovery.py comes back on all four helicopters (README, actuator
  // limits: the table, and how it falls off around them).
  double saturation_horizon_s = 1.5;

  double fast_step_s() const { return slow_step_s / fast_intervals; }
  // Whether the verifying flight is the fast problem's (see reuse_fast_flight).
  bool verification_reuses_fast_flight() const {
    return reuse_fast_flight && drift_correction &&
           verification_integrator == sim::Integrator::kRk4;
  }
  int rk4_steps_per_fast_interval() const {
    return static_cast<int>(std::lround(fast_step_s() / integration_step_s));
  }

  // delta_t / delta_eta is a whole number of RK4 steps (and not absurdly many).
  bool integration_step_divides_fast_step() const {
    const double ratio = fast_step_s() / integration_step_s;
    return std::abs(ratio - std::round(ratio)) <= 1e-9 && ratio >= 1.0 - 1e-9 && ratio <= 1e6;
  }

  // Field names in the messages are this struct's.
  bool is_valid(std::string* why) const {
    auto fail = [&](const std::string& m) {
      if (why) *why = m;
      return false;
    };
    auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
    if (!positive(slow_step_s)) return fail("slow_step_s must be positive and finite");
    if (fast_intervals < 1) return fail("fast_intervals must be a positive integer");
    if (!positive(integration_step_s))
      return fail("integration_step_s must be positive and finite");
    if (!integration_step_divides_fast_step())
      return fail(
          "integration_step_s must divide slow_step_s / fast_intervals (at most 10^6 steps)");
    if (!positive(drift_bandwidth_rad_s))
      return fail("drift_bandwidth_rad_s must be positive and finite");
    if (!positive(attitude_filter_frequency_rad_s))
      return fail("attitude_filter_frequency_rad_s must be positive and finite");
    if (!positive(attitude_filter_damping))
      return fail("attitude_filter_damping must be positive and finite");
    if (!(fast_rate_time_s >= 0.0) || !std::isfinite(fast_rate_time_s))
      return fail("fast_rate_time_s must be finite and not negative");
    if (!positive(position_tolerance_m)) return fail("position_tolerance_m must be positive");
    if (!positive(extra_condition_tolerance_rad))
      return fail("extra_condition_tolerance_rad must be positive");
    if (!positive(attitude_tolerance_rad)) return fail("attitude_tolerance_rad must be positive");
    if (!(max_tilt_rad > 0.0 && max_tilt_rad < 0.5 * M_PI))
      return fail("max_tilt_rad must lie in (0, pi/2)");
    if (!positive(max_heading_change_rad)) return fail("max_heading_change_rad must be positive");
    if (max_slow_iterations < 1) return fail("max_slow_iterations must be at least 1");
    if (max_newton_iterations < 1) return fail("max_newton_iterations must be at least 1");
    if (!positive(saturation_extra_weight_m_per_rad))
      return fail("saturation_extra_weight_m_per_rad must be positive and finite");
    if (!positive(saturation_attitude_rate_rad_s))
      return fail("saturation_attitude_rate_rad_s must be positive and finite");
    if (!(saturation_rate_time_s >= 0.0) || !std::isfinite(saturation_rate_time_s))
      return fail("saturation_rate_time_s must be finite and not negative");
    if (!(saturation_horizon_s >= 0.0) || !std::isfinite(saturation_horizon_s))
      return fail("saturation_horizon_s must be finite and not negative");
    return true;
  }
};

// The single-timescale baselines (inverse/lo_solver.hpp).
struct LoOptions {
  double step_s = 1.0 / 16.0;              // delta_t
  double integration_step_s = 1.0 / 32.0;  // delta_eta
  double delay_s = 0.5;                    // delta_tau; equal to step_s: integration method
  double position_tolerance_m = 1e-6;      // Newton stop on the output residual (m, rad)
  int max_newton_iterations = 20;
  // How each step's 4x4 problem is solved: Newton on the square system (default), or as the
  // paper's LO was, SLSQP minimising the squared output error within the control limits
  // (inverse/lo_slsqp_step.hpp).
  enum class StepSolver { kNewton, kSlsqp } step_solver = StepSolver::kNewton;
  // carried (default): Jacobian reused from step to step with Broyden updates; fresh: forward
  // differences at every Newton iterate. The integration method always uses a per-step one.
  numerics::JacobianUpdate jacobian_update = numerics::JacobianUpdate::kCarried;
  sim::Integrator verification_integrator = sim::Integrator::kRk4;
  SaturationMode saturation = SaturationMode::kStop;  // as TssOptions::saturation

  // Field names in the messages are this struct's.
  bool is_valid(std::string* why) const {
    auto fail = [&](const std::string& m) {
      if (why) *why = m;
      return false;
    };
    auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
    if (!positive(step_s)) return fail("step_s must be positive and finite");
    if (!positive(integration_step_s))
      return fail("integration_step_s must be positive and finite");
    const double steps = step_s / integration_step_s, look = delay_s / integration_step_s;
    if (std::abs(steps - std::round(steps)) > 1e-9 || steps > 1e6)
      return fail("integration_step_s must divide step_s");
    if (!positive(delay_s) || !(delay_s >= step_s - 1e-12) ||
        std::abs(look - std::round(look)) > 1e-9 || look > 1e6)
      return fail("delay_s must be a multiple of integration_step_s, at least step_s");
    if (!positive(position_tolerance_m)) return fail("position_tolerance_m must be positive");
    if (max_newton_iterations < 1) return fail("max_newton_iterations must be at least 1");
    if (jacobian_update == numerics::JacobianUpdate::kFixed)
      return fail("jacobian_update must be carried or fresh");
    return true;
  }
};

}  // namespace tss::inverse
