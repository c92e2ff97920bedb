#pragma once
// The one entry point of an inverse simulation, for any model of the concept:
//
//   tss::inverse::SolveOptions options;          // method, scheme, every setting
//   const auto result = tss::inverse::solve(model, desired, constraint, options);
//   if (!result.ok()) std::puts(result.message.c_str());
//
// It validates the options (messages name the fields of SolveOptions), trims the model at the
// trajectory's start, runs the chosen method, flies the verifying simulation and computes the
// figures of merit. Nothing throws: every failure is a result that is not ok, with a status
// and a message. The command, the tests and the Python package all go through here.
#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include "tss/inverse/held_outcome.hpp"
#include "tss/inverse/initial_condition.hpp"
#include "tss/inverse/lo_solver.hpp"
#include "tss/inverse/metrics.hpp"
#include "tss/inverse/options.hpp"
#include "tss/inverse/power_limit.hpp"
#include "tss/inverse/result.hpp"
#include "tss/inverse/run_air.hpp"
#include "tss/inverse/solve_options.hpp"
#include "tss/inverse/tss_solver.hpp"
#include "tss/model/environment_support.hpp"
#include "tss/model/model_concept.hpp"
#include "tss/trajectory/desired_trajectory.hpp"

namespace tss::inverse {

namespace detail {
inline InverseResult failed_run(const SolveOptions& options, core::SolverStatus status,
                                std::string message) {
  InverseResult r;
  r.method = options.method;
  if (options.method == Method::kTss) {
    r.details = TssDetails{options.tss.drift_correction, {}, 0};
  } else {
    const LoOptions baseline = options.lo();
    r.details =
        StepDetails{baseline.delay_s, baseline.step_solver == LoOptions::StepSolver::kSlsqp};
  }
  r.status = status;
  r.message = std::move(message);
  r.failure_time_s = 0.0;
  return r;
}

inline bool valid_inputs(const trajectory::DesiredTrajectory& desired, const Constraint& constraint,
                         const SolveOptions& options, std::string& why) {
  const double T = desired.duration_s();
  if (!(T > 0.0) || !std::isfinite(T)) {
    why = "desired trajectory: duration must be positive and finite, got " + std::to_string(T);
    return false;
  }
  if (T > SolveOptions::kMaxDurationS) {
    why = "desired trajectory: " + core::number_text(T) +
          " s is longer than the 3600 s (one hour) a maneuver may last";
    return false;
  }
  if (const auto p = options.problem(T)) {
    why = p->text();
    return false;
  }
  if (!std::isfinite(constraint.value_rad)) {
    why = "constraint.value_rad must be finite";
    return false;
  }
  if (constraint.heading_schedule_rad && constraint.kind != ExtraCondition::kHeading) {
    why = "constraint.heading_schedule_rad is a heading: give it with ExtraCondition::kHeading";
    return false;
  }
  if (!std::isfinite(constraint.target_rad(0.0)) || !std::isfinite(constraint.target_rad(T))) {
    why = "constraint: the heading schedule is not finite";
    return false;
  }
  const auto p0 = desired.at(0.0);
  if (!p0.position.allFinite() || !p0.velocity.allFinite()) {
    why = "desired trajectory: not finite at t = 0";
    return false;
  }
  return true;
}
}  // namespace detail

namespace detail {
// The options with their steps shortened, all by one factor (their ratios, which the checks
// require, hold), until a whole number of the method's outer steps (TSS: slow intervals; LO and
// integration: control steps) spans the maneuver, so that every run reaches the end of its
// course. A duration that is already a multiple keeps its steps exactly; otherwise they shrink
// by less than one step in the number of steps (a 45.1 s pirouette: 0.25 -> 0.249171 s).
inline SolveOptions fitted_to_duration(SolveOptions o, double duration_s) {
  const double outer = o.method == Method::kTss ? o.tss.slow_step_s : o.tss.fast_step_s();
  const double n = duration_s / outer;
  if (std::abs(n - std::round(n)) <= 1e-9 * std::max(1.0, n)) return o;
  const double factor = duration_s / std::ceil(n) / outer;
  o.tss.slow_step_s *= factor;
  o.tss.integration_step_s *= factor;
  o.lo_delay_s *= factor;
  return o;
}

// solve() once its options, trajectory and constraint have been checked.
template <model::RotorcraftModel Model>
InverseResult solve_checked(const Model& model, const trajectory::DesiredTrajectory& desired,
                            const Constraint& constraint, const SolveOptions& given_options,
                            const model::StateOf<Model>& x0, const core::Control& u0,
                            const env::AirField* air) {
  if (!x0.allFinite() || !u0.allFinite()) {
    return detail::failed_run(given_options, core::SolverStatus::kInvalidInput,
                              "invalid initial state: not finite");
  }
  const SolveOptions options = fitted_to_duration(given_options, desired.duration_s());
  try {
    InverseResult result;
    if (options.method == Method::kTss) {
      TssSolver<Model> solver(model, desired, constraint, options.tss);
      solver.set_progress(options.progress);
      solver.set_air(air);
      result = solver.solve(x0, u0);
    } else {
      LoSolver<Model> solver(model, desired, constraint, options.lo());
      solver.set_progress(options.progress);
      solver.set_air(air);
      result = solver.solve(x0, u0);
    }
    result.power = power_history(model, result.flown, air);
    if (options.tss.saturation == SaturationMode::kStop) stop_at_power_limit(result);
    result.metrics = compute_metrics(result, desired, model.limits(), result.fast_step_s);
    judge_held_run(result);
    return result;
  } catch (const std::exception& e) {  // out of memory, optimizer set-up: no result to keep
    return detail::failed_run(options, core::SolverStatus::kAborted,
                              std::string("inverse simulation aborted: ") + e.what());
  }
}

// The air the run flies in, or a failed run that says why the model or the environment
// cannot be flown.
template <model::RotorcraftModel Model>
std::optional<InverseResult> air_problem(const Model& model,
                                         const trajectory::DesiredTrajectory& desired,
                                         const SolveOptions& options, RunAir& air) {
  if (auto p = model::environment_problem(model, options.environment)) {
    return failed_run(options, core::SolverStatus::kInvalidInput, "environment: " + *p);
  }
  air = air_for_run(options.environment, desired);
  if (!air.problem.empty())
    return failed_run(options, core::SolverStatus::kInvalidInput, air.problem);
  return std::nullopt;
}
}  // namespace detail

// From a given initial state and controls (a simulator's own trim, say): x0 holds the
// model's internal states after the 12 rigid-body ones.
template <model::RotorcraftModel Model>
InverseResult solve(const Model& model, const trajectory::DesiredTrajectory& desired,
                    const Constraint& constraint, const SolveOptions& options,
                    const model::StateOf<Model>& x0, const core::Control& u0) {
  std::string why;
  if (!detail::valid_inputs(desired, constraint, options, why)) {
    return detail::failed_run(options, core::SolverStatus::kInvalidInput,
                              "invalid options: " + why);
  }
  RunAir air;
  if (auto failed = detail::air_problem(model, desired, options, air)) return *failed;
  return detail::solve_checked(model, desired, constraint, options, x0, u0, air.get());
}

// Trimmed at the trajectory's start (straight and level at its initial speed, heading along
// its initial velocity, or the constraint's heading at t = 0 when it holds one), then solved.
template <model::RotorcraftModel Model>
InverseResult solve(const Model& model, const trajectory::DesiredTrajectory& desired,
                    const Constraint& constraint, const SolveOptions& options) {
  std::string why;
  if (!detail::valid_inputs(desired, constraint, options, why)) {
    return detail::failed_run(options, core::SolverStatus::kInvalidInput,
                              "invalid options: " + why);
  }
  RunAir air;
  if (auto failed = detail::air_problem(model, desired, options, air)) return *failed;
  model::BasicTrimResult<Model::kStateSize> trim;
  try {
    trim = initial_trim(model, desired, constraint, air.get());
  } catch (const std::exception& e) {
    return detail::failed_run(options, core::SolverStatus::kAborted,
                              std::string("initial trim aborted: ") + e.what());
  }
  if (trim.status != core::SolverStatus::kConverged) {
    InverseResult r = detail::failed_run(options, core::SolverStatus::kTrimFailed,
                                         "initial trim failed: " + trim.message);
    r.initial_trim = model::rigid_body_part(trim);
    return r;
  }
  InverseResult result = detail::solve_checked(model, desired, constraint, options, trim.state,
                                               trim.control, air.get());
  result.initial_trim = model::rigid_body_part(trim);
  return result;
}

}  // namespace tss::inverse
