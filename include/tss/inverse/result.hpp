#pragma once
// What an inverse simulation returns: status and message, the control histories, the
// verifying forward simulation and its outcome, the initial trim, figures of merit, and the
// cost split by phase: what every method reports, with each method's own details beside it
// (details: TssDetails or StepDetails). One type for every method and every model.
#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "tss/core/solver_status.hpp"
#include "tss/inverse/command_spline.hpp"
#include "tss/inverse/saturation.hpp"
#include "tss/model/trim.hpp"
#include "tss/sim/control_history.hpp"
#include "tss/sim/forward_simulation.hpp"

namespace tss::inverse {

enum class Method { kTss, kLo, kIntegration };

inline const char* to_string(Method m) {
  switch (m) {
    case Method::kTss:
      return "tss";
    case Method::kLo:
      return "lo";
    case Method::kIntegration:
      return "integration";
  }
  return "?";
}

struct SlowRecord {
  double t_start_s = 0.0;
  SlowControl z = SlowControl::Zero();      // (delta_C, phi, theta, psi)
  core::Vector3<double> fast_controls_bar;  // quasi-steady (delta_A, delta_B, delta_P)
  double position_residual_m = 0.0;
  int evaluations = 0;
};

struct PhaseCost {
  double cpu_seconds = 0.0;
  std::uint64_t rhs_evaluations = 0;
};

struct InverseStats {
  PhaseCost slow, fast, verification;
  long slow_evaluations = 0;   // residual evaluations inside NLopt and the polish
  long newton_iterations = 0;  // fast problem
  std::uint64_t rhs_total() const {
    return slow.rhs_evaluations + fast.rhs_evaluations + verification.rhs_evaluations;
  }
  double cpu_total() const {
    return slow.cpu_seconds + fast.cpu_seconds + verification.cpu_seconds;
  }
};

// Figures of merit of a run, computed from its verifying simulation (inverse/metrics.hpp).
struct RunMetrics {
  double max_position_error_m = 0.0;
  double final_position_error_m = 0.0;
  core::Vector3<double> peak_rates_deg_s = core::Vector3<double>::Zero();
  core::Vector3<double> final_rates_deg_s =
      core::Vector3<double>::Zero();  // max |p|,|q|,|r| over the last 2 s
  bool within_limits = true;          // every control inside its position and rate limits
  // solver.saturation: hold. From the end of the last saturation interval to the time the
  // position error falls below kRecoveredErrorM for good (NaN: no saturation, or never).
  double recovery_time_s = std::numeric_limits<double>::quiet_NaN();
  // Oscillation measure: sign changes per second of the control increment from one delta_t
  // to the next, counting increments above 1e-4 of the control's range. A smooth control
  // changes direction at its few extrema (well under 1/s); a step-to-step oscillation
  // approaches 1/delta_t (16/s at the paper's steps).
  std::array<double, core::kControlSize> sign_changes_per_s{};
};

// What only the two-timescale method reports, beside the common result (as Drake keeps a
// solver's details beside its MathematicalProgramResult): InverseResult::details.
struct TssDetails {
  bool drift_correction = true;  // the scheme: drift-corrected (default) or the paper's
  std::vector<SlowRecord> slow;  // one per slow interval solved
  // hold: slow intervals solved by the held problem (a control on a limit or not: the
  // attitude-rate bound alone also counts).
  int held_slow_intervals = 0;
};

// What only LO and the integration method report.
struct StepDetails {
  double look_ahead_s = 0.0;  // delta_tau: outputs matched this long after each step's start
  bool slsqp_steps = false;   // each step minimised by SLSQP (solver.lo_solver), else Newton
};

using MethodDetails = std::variant<TssDetails, StepDetails>;

// The verifying forward simulation's outcome: the flight itself is InverseResult::flown.
struct Verification {
  bool ok = false;      // flown to end_time_s with finite states
  std::string message;  // why not, with the time
  sim::Integrator integrator = sim::Integrator::kRk4;
};

// Models with power data (model/power_support.hpp): per sample of the verifying flight, what
// the engines delivered and could deliver there (inverse/power_limit.hpp). Empty otherwise.
struct PowerHistory {
  std::vector<double> engine_power_W, available_power_W;      // at the engines
  std::vector<double> main_rotor_torque_Nm, torque_limit_Nm;  // at the main-rotor mast
  std::vector<double> main_rotor_power_W;
  bool empty() const { return engine_power_W.empty(); }
  std::size_t size() const { return engine_power_W.size(); }
  void reserve(std::size_t n) {
    for (auto* v : columns()) v->reserve(n);
  }
  void truncate(std::size_t n) {  // the first n samples (a run stopped at one of them)
    for (auto* v : columns()) v->resize(std::min(n, v->size()));
  }

 private:
  std::array<std::vector<double>*, 5> columns() {
    return {&engine_power_W, &available_power_W, &main_rotor_torque_Nm, &torque_limit_Nm,
            &main_rotor_power_W};
  }
};

struct InverseResult {
  core::SolverStatus status = core::SolverStatus::kConverged;
  std::string message;
  double failure_time_s = std::numeric_limits<double>::quiet_NaN();
  int failed_control = -1;                        // role index of a saturated control, or -1
  LimitKind failed_limit = LimitKind::kPosition;  // which of its limits, with failed_control
  // solver.saturation and, in hold mode, every span a control was held at a limit.
  SaturationMode saturation_mode = SaturationMode::kStop;
  std::vector<SaturationInterval> saturations;
  // hold: fast sub-intervals (tss) or steps (lo, integration) whose best point inside the box
  // still missed the tolerance with no control on a bound: a local minimum of the error inside
  // the limits, flown as the best found but not a saturation interval (none is recorded).
  int unmet_held_steps = 0;
  double end_time_s = 0.0;  // how far the controls were computed

  Method method = Method::kTss;
  double fast_step_s = 0.0;        // delta_t of the control history
  model::TrimResult initial_trim;  // rigid-body part of the trimmed initial state

  CommandSpline commands;                       // C1 delta_C and attitude commands
  sim::PiecewiseConstantControl fast_controls;  // (delta_A, delta_B, ., delta_P) per delta_t
  // LO and integration: all four controls are piecewise constant in fast_controls and there
  // are no attitude commands.
  bool controls_piecewise_constant = false;
  sim::Trajectory flown;  // verifying forward simulation
  PowerHistory power;     // along `flown`, for models with power data
  Verification verification;
  RunMetrics metrics;
  InverseStats stats;

  // The method's own details: TssDetails for Method::kTss, StepDetails for LO and the
  // integration method.
  MethodDetails details;

  bool ok() const { return status == core::SolverStatus::kConverged && verification.ok; }
  const TssDetails* tss() const { return std::get_if<TssDetails>(&details); }
  TssDetails* tss() { return std::get_if<TssDetails>(&details); }
  const StepDetails* steps() const { return std::get_if<StepDetails>(&details); }
};

// A run stopped by control `role` leaving its limits at t with `value`: the result's failed
// control, limit kind and message, for every method. v: the violation where the solver
// measured one (control -1 where only the control is known: reported against its range).
inline void set_limit_failure(InverseResult& r, double t, int role, LimitViolation v, double value,
                              const model::ControlLimits& limits) {
  if (v.control < 0) v = {role, LimitKind::kPosition, 0.0};
  r.failed_control = role;
  r.failed_limit = v.kind;
  r.message = limit_message(t, v, value, limits);
}

// Called by the solvers as simulated time advances: (time done, total time), in s.
using ProgressCallback = std::function<void(double, double)>;

// The computed open-loop control history u(t): fast controls per delta_t, collective from
// the C1 spline.
struct ComputedControls {
  const CommandSpline* commands;
  const sim::PiecewiseConstantControl* fast;
  bool piecewise_constant = false;
  core::Control operator()(double t) const {
    core::Control u = (*fast)(t);
    if (!piecewise_constant) u(core::kDeltaC) = commands->value(t)(0);
    return u;
  }
};

inline ComputedControls computed_controls(const InverseResult& r) {
  return {&r.commands, &r.fast_controls, r.controls_piecewise_constant};
}

}  // namespace tss::inverse
