#pragma once
// Options of the inverse methods: plain structs with the paper's defaults and a validity
// check that names the field and says what is wrong (the YAML layer only fills these).
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "tss/core/extra_condition.hpp"
#include "tss/inverse/option_problem.hpp"
#include "tss/inverse/saturation.hpp"
#include "tss/numerics/newton.hpp"
#include "tss/sim/forward_simulation.hpp"
#include "tss/trajectory/scalar_function.hpp"

namespace tss::inverse {

using core::ExtraCondition;
// Where the slow states go over one slow interval with its slow control held (docs/method.md):
//  - kCubicTaylor: R0 + V tau + a tau^2/2 + j tau^3/6 with the quasi-steady acceleration and
//    its jerk along the flow; one expansion everywhere, smooth in the slow control;
//  - kCubicHelix: the paper's Frenet helix (eq. 18, Appendix), with its hover and rectilinear
//    branches; its arc-length series converges only for tau < V / |a|, and the switch between
//    its branches puts a step into the slow solution (0.5 m/s);
//  - kRk4: RK4 on (R, V), step delta_eta: the reference, 4 balances per step.
enum class SlowPredictor { kCubicHelix, kRk4, kCubicTaylor };

struct Constraint {
  // {kind, value} as before schedules existed; the schedule last, where there is one.
  Constraint(ExtraCondition kind_ = ExtraCondition::kSideslip, double value_rad_ = 0.0,
             trajectory::ScalarFunctionPtr heading_schedule_rad_ = nullptr)
      : kind(kind_),
        value_rad(value_rad_),
        heading_schedule_rad(std::move(heading_schedule_rad_)) {}

  ExtraCondition kind = ExtraCondition::kSideslip;
  double value_rad = 0.0;  // beta or psi
  // kHeading only: a heading that changes along the maneuver, psi(t) in rad (a course that
  // turns the nose: the hovering turn, the pirouette's nose on the centre). When given,
  // value_rad is not used.
  trajectory::ScalarFunctionPtr heading_schedule_rad;

  // What the extra condition asks at time t: beta_spec, or psi(t).
  double target_rad(double t_s) const {
    return heading_schedule_rad ? heading_schedule_rad->eval(t_s).value : value_rad;
  }
};

struct TssOptions {
  double slow_step_s = 0.25;               // Delta_t
  int fast_intervals = 4;                  // N, delta_t = Delta_t / N
  double integration_step_s = 1.0 / 32.0;  // delta_eta (RK4)
  bool drift_correction = true;            // interleave slow, fast and verification (default)
  double drift_bandwidth_rad_s = 1.0;      // critically damped decay of the tracking error
  SlowPredictor predictor = SlowPredictor::kCubicTaylor;  // the paper's: kCubicHelix
  bool neglect_fast_control_forces = false;       // u_F_bar' = 0 in the slow forces (paper Fig. 10)
  double attitude_filter_frequency_rad_s = 20.0;  // omega_n of the command filter
  double attitude_filter_damping = 1.0;           // zeta of the command filter
  // Feed the filter 2 zeta / omega_n ahead to cancel its lag. Off by default: on the Bo-105
  // (drift-corrected) it cuts the error of the slalom, side-step and 20 s turn 1.7-4 times
  // (not the hurdle-hop's), but it makes the Puma's slow loop ring until a control saturates
  // (docs, attitude-command filter).
  bool attitude_filter_lead = false;
  // Fast-problem output: attitude error + rate_time_s * Euler-rate error at the end of each
  // delta_t. 0 is the paper's pure end-attitude condition (see the docs: it rings at delta_t).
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
  // The settings that matter only with saturation = kHold (solver.saturation_* in a file).
  struct HoldOptions {
    // The slow problem of an interval whose conditions cannot be met inside the limits
    // minimises |R(t1) - R_target|^2 + (w * extra-condition error)^2, w in m per rad: 10 makes
    // 1 deg of sideslip or heading weigh as 0.17 m of position.
    double extra_weight_m_per_rad = 10.0;
    // How fast the slow problem may move the roll and pitch commands from the previous
    // interval's (rad/s); a solution that moves them faster is held to it (heading too, in a
    // held interval). 30 deg/s: above the 19 deg/s the shipped slalom asks for (so no shipped
    // result changes), inside what full cyclic gives (faster lets the hold chase its target with
    // attitudes the fast problem cannot follow: docs, actuator limits).
    double attitude_rate_rad_s = 30.0 * M_PI / 180.0;
    // The fast problem's rate time (as fast_rate_time_s) in a sub-interval whose exact
    // solution leaves the box of its controls, s. A rate-held cyclic reaches the commanded
    // attitude still turning, and the nearly end-attitude condition (0.1 s) then overshoots and
    // chases it; weighing the rate error more brakes the turn in time.
    double fast_rate_time_s = 0.7;
    // The held slow problem judges a slow control by the error it leaves this long after
    // the start of its interval (its acceleration held), against the drift-corrected path then,
    // s; up to slow_step_s: at the end of the interval. At the interval's end the greedy choice
    // after a held collective tilts at the attitude-rate bound toward an acceleration of several
    // g and cannot unwind in time: the slow loop swings the pitch command between its +-80 deg
    // bounds. Both defaults are the middle of the region where the hurdle-hop family of
    // examples/saturation/recovery.py comes back on all four helicopters (docs, actuator
    // limits: the table, and how it falls off around them).
    double horizon_s = 1.5;

    std::optional<OptionProblem> problem() const;
  } hold;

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

  // At most this many fast intervals per slow interval: beyond it the fast problem's steps are
  // shorter than any actuator responds to, and the run would not finish.
  static constexpr int kMaxFastIntervals = 1000;

  // The one validity check: the first field that is wrong (its name in this struct, `hold.`
  // for the hold settings) and why, or nothing.
  std::optional<OptionProblem> problem() const;
  bool is_valid(std::string* why) const { return detail::valid(problem(), why); }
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

  // The one validity check, as TssOptions::problem.
  std::optional<OptionProblem> problem() const;
  bool is_valid(std::string* why) const { return detail::valid(problem(), why); }
};

// ---- The checks. Messages say what is wrong and give the value, so that every layer (a C++
// caller, a maneuver file, a command-line override) reports the same words after its own name
// for the field.

inline std::optional<OptionProblem> TssOptions::HoldOptions::problem() const {
  using detail::non_negative, detail::positive;
  if (auto p = positive("extra_weight_m_per_rad", extra_weight_m_per_rad)) return p;
  if (auto p = positive("attitude_rate_rad_s", attitude_rate_rad_s)) return p;
  if (auto p = non_negative("fast_rate_time_s", fast_rate_time_s)) return p;
  if (auto p = non_negative("horizon_s", horizon_s)) return p;
  return std::nullopt;
}

inline std::optional<OptionProblem> TssOptions::problem() const {
  using detail::non_negative, detail::positive, detail::text;
  if (auto p = positive("slow_step_s", slow_step_s)) return p;
  if (fast_intervals < 1 || fast_intervals > kMaxFastIntervals) {
    return OptionProblem{"fast_intervals", "must be a positive integer of at most " +
                                               std::to_string(kMaxFastIntervals) + ", got " +
                                               std::to_string(fast_intervals)};
  }
  if (auto p = positive("integration_step_s", integration_step_s)) return p;
  if (!integration_step_divides_fast_step()) {
    return OptionProblem{"integration_step_s",
                         text(integration_step_s) +
                             " s must divide delta_t = slow_step / fast_intervals = " +
                             text(fast_step_s()) + " s (at most 10^6 steps)"};
  }
  if (auto p = positive("drift_bandwidth_rad_s", drift_bandwidth_rad_s)) return p;
  if (auto p = positive("attitude_filter_frequency_rad_s", attitude_filter_frequency_rad_s))
    return p;
  if (auto p = positive("attitude_filter_damping", attitude_filter_damping)) return p;
  if (auto p = non_negative("fast_rate_time_s", fast_rate_time_s)) return p;
  if (auto p = positive("position_tolerance_m", position_tolerance_m)) return p;
  if (auto p = positive("extra_condition_tolerance_rad", extra_condition_tolerance_rad)) return p;
  if (auto p = positive("attitude_tolerance_rad", attitude_tolerance_rad)) return p;
  if (!(max_tilt_rad > 0.0 && max_tilt_rad < 0.5 * M_PI))
    return OptionProblem{"max_tilt_rad", "must lie in (0, pi/2), got " + text(max_tilt_rad)};
  if (auto p = positive("max_heading_change_rad", max_heading_change_rad)) return p;
  if (max_slow_iterations < 1) return OptionProblem{"max_slow_iterations", "must be at least 1"};
  if (max_newton_iterations < 1)
    return OptionProblem{"max_newton_iterations", "must be at least 1"};
  if (jacobian_update == numerics::JacobianUpdate::kFixed)
    return OptionProblem{"jacobian_update", "must be carried or fresh"};
  if (auto p = hold.problem()) return OptionProblem{"hold." + p->field, p->message};
  return std::nullopt;
}

inline std::optional<OptionProblem> LoOptions::problem() const {
  using detail::positive, detail::text;
  if (auto p = positive("step_s", step_s)) return p;
  if (auto p = positive("integration_step_s", integration_step_s)) return p;
  const double steps = step_s / integration_step_s, look = delay_s / integration_step_s;
  if (std::abs(steps - std::round(steps)) > 1e-9 || steps > 1e6) {
    return OptionProblem{
        "integration_step_s",
        text(integration_step_s) + " s must divide step_s = " + text(step_s) + " s"};
  }
  if (!(delay_s > 0.0) || !std::isfinite(delay_s) || !(delay_s >= step_s - 1e-12) ||
      std::abs(look - std::round(look)) > 1e-9 || look > 1e6) {
    return OptionProblem{"delay_s", text(delay_s) +
                                        " s must be a multiple of the integration "
                                        "step " +
                                        text(integration_step_s) +
                                        " s and at least delta_t = " + text(step_s) + " s"};
  }
  if (auto p = positive("position_tolerance_m", position_tolerance_m)) return p;
  if (max_newton_iterations < 1)
    return OptionProblem{"max_newton_iterations", "must be at least 1"};
  if (jacobian_update == numerics::JacobianUpdate::kFixed)
    return OptionProblem{"jacobian_update", "must be carried or fresh"};
  return std::nullopt;
}

}  // namespace tss::inverse
