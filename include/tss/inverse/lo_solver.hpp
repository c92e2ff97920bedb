#pragma once
// The single-timescale baselines of the paper's comparison, on the full 12-state model:
//  - local optimization (LO, the paper's ref. 18): all four controls constant over
//    delta_t = 1/16 s, chosen so that the outputs (R_N, R_E, R_D, beta or psi) meet the
//    desired ones a look-ahead delta_tau = 0.5 s later with the controls held over it;
//  - the classic integration method (Hess et al., Thomson and Bradley): the same with the
//    outputs matched at the end of the step (delta_tau = delta_t).
// Each step is a square 4x4 system solved by the shared Newton solver (numerics/newton.hpp),
// or, as the paper's LO was, minimised by SLSQP (inverse/lo_slsqp_step.hpp),
// with the same forward differences, Jacobian reuse, tolerances and RK4 as the two-timescale
// method. A step whose solution leaves the control limits (position, or rate from the
// previous step) is reported as saturation (solver.saturation: stop) or replaced by the best
// controls inside the step's box (hold: box-constrained Gauss-Newton, or SLSQP's bounds).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "tss/inverse/lo_slsqp_step.hpp"
#include "tss/inverse/model_failure.hpp"
#include "tss/inverse/options.hpp"
#include "tss/inverse/power_limit.hpp"
#include "tss/inverse/result.hpp"
#include "tss/inverse/verification.hpp"
#include "tss/model/model_concept.hpp"
#include "tss/model/rigid_body.hpp"
#include "tss/numerics/box_least_squares.hpp"
#include "tss/numerics/newton.hpp"
#include "tss/sim/counted_dynamics.hpp"
#include "tss/sim/rk4.hpp"
#include "tss/trajectory/desired_trajectory.hpp"

namespace tss::inverse {

template <model::RotorcraftModel Model>
class LoSolver {
  // One step's solution, whichever solver found it.
  struct StepOutcome {
    core::SolverStatus status = core::SolverStatus::kMaxIterations;
    core::Control u = core::Control::Zero();
    OutputError residual = OutputError::Zero();
    int iterations = 0;
    const char* counted = "";  // what `iterations` counts
    int violated = -1;         // a control outside (Newton) or on (SLSQP) its limits
    LimitViolation violation;  // what `violated` needed, where known
    // hold: the controls on a bound of the step's box, and the unconstrained answer.
    numerics::BoundSet<4> bounds{};
    core::Control unconstrained = core::Control::Constant(NAN);
    bool unconstrained_converged = false;
    bool unmet = false;  // hold: the box's best point missed the tolerance

    // What a step solver returned, before the limits are looked at.
    static StepOutcome found(core::SolverStatus status, const core::Control& u,
                             const OutputError& residual, int iterations, const char* counted) {
      StepOutcome step;
      step.status = status;
      step.u = u;
      step.residual = residual;
      step.iterations = iterations;
      step.counted = counted;
      return step;
    }
  };
  static constexpr std::array<bool, core::kControlSize> kAllControls{true, true, true, true};

 public:
  LoSolver(const Model& model, const trajectory::DesiredTrajectory& desired,
           const Constraint& constraint, const LoOptions& options)
      : model_(model), desired_(desired), constraint_(constraint), options_(options) {}

  void set_progress(ProgressCallback progress) { progress_ = std::move(progress); }
  // The environment flown in (not owned); none: calm ISA sea-level air.
  void set_air(const env::AirField* air) { air_ = air; }

  using State = model::StateOf<Model>;

  // x0, u0: the trimmed initial state (internal states included) and controls. Each step of
  // delta_t: the step's box, its solution (step_by_newton or step_by_slsqp), the holds it
  // records or the failure it ends the run with, then the step flown.
  InverseResult solve(const State& x0, const core::Control& u0) {
    InverseResult result;
    result.method = look_ahead() ? Method::kLo : Method::kIntegration;
    result.controls_piecewise_constant = true;
    result.details =
        StepDetails{options_.delay_s, options_.step_solver == LoOptions::StepSolver::kSlsqp};
    if (const auto problem = options_.problem()) {  // a caller of this class, not solve()
      result.status = core::SolverStatus::kInvalidInput;
      result.message = "invalid options: lo." + problem->text();
      return result;
    }
    result.fast_step_s = options_.step_s;
    const SlowControl z0(u0(core::kDeltaC), x0(core::kPhi), x0(core::kTheta), x0(core::kPsi));
    result.commands = CommandSpline(0.0, options_.step_s, z0);  // no attitude commands in LO
    sim::CountedDynamics<Model> f(model_, air_);
    const int steps = static_cast<int>(std::floor(desired_.duration_s() / options_.step_s + 1e-9));
    const int per_step =
        static_cast<int>(std::lround(options_.step_s / options_.integration_step_s));
    result.fast_controls.reserve(static_cast<std::size_t>(steps) + 1);  // no growth in the loop

    const double c0 = phase_seconds_now();
    State x = x0;
    core::Control u = u0, u_before = u0;
    numerics::NewtonJacobian<4> jacobian;     // carried from step to step, refreshed when it stalls
    std::optional<LoSlsqpStep<Model>> slsqp;  // its optimizer only when it is used
    if (options_.step_solver == LoOptions::StepSolver::kSlsqp)
      slsqp.emplace(f, options_, constraint_.kind);
    for (int k = 0; k < steps; ++k) {
      const double t = k * options_.step_s;
      try {  // a model's exception ends the run at this step, the steps before it kept
        const double t_target = t + options_.delay_s;
        const core::Vector3<double> target_position = desired_.at(t_target).position;
        const LookAheadTarget target{target_position, constraint_.target_rad(t_target), t,
                                     f.wind_I_mps(t_target, target_position)};
        ControlBox box = step_box(model_.limits(), u, options_.step_s);
        // hold, with a power limit: the collective no higher than the power allows here.
        const CollectiveCeiling ceiling = ceilings_.at(t, x, u, air_);
        const bool power_bound =
            cap_collective(box.lo(core::kDeltaC), box.hi(core::kDeltaC), ceiling);
        const core::Control* before = k > 0 ? &u_before : nullptr;
        const StepOutcome step =
            slsqp ? step_by_slsqp(*slsqp, x, target, u, box, result.stats)
                  : step_by_newton(f, x, target, u, before, box, jacobian, result.stats);
        if (step.status == core::SolverStatus::kConverged) {
          record_step_hold(step, u, t, box, power_bound ? &ceiling : nullptr);
          const bool on_a_bound =
              std::any_of(step.bounds.begin(), step.bounds.end(),
                          [](numerics::Bound b) { return b != numerics::Bound::kFree; });
          if (step.unmet && !on_a_bound) ++result.unmet_held_steps;
        }
        if (step.status != core::SolverStatus::kConverged) {
          stop_at(step, t, result);
          break;
        }
        u_before = u;
        u = step.u;
        result.fast_controls.push_back(t, u);
        x = sim::rk4_steps(f, t, x, u, options_.integration_step_s, per_step);
        result.end_time_s = t + options_.step_s;
        if (progress_) progress_(result.end_time_s, desired_.duration_s());
      } catch (const std::exception& e) {
        record_model_failure(e, t, result);
        break;
      }
    }
    result.stats.slow.cpu_seconds = phase_seconds_now() - c0;
    result.stats.slow.rhs_evaluations = f.evaluations() + ceilings_.take_evaluations();
    result.saturation_mode = options_.saturation;
    result.saturations = std::move(saturations_.intervals());
    saturations_ = SaturationLog();
    inverse::verify(model_, x0, options_.integration_step_s, options_.verification_integrator,
                    result, air_);
    return result;
  }

 private:
  // LO looks ahead past its step; the integration method matches at the step's end.
  bool look_ahead() const { return options_.delay_s > options_.step_s * (1.0 + 1e-9); }

  // The outputs a look-ahead after the step with the controls uk held, minus the target.
  OutputError output_error(sim::CountedDynamics<Model>& f, const State& x,
                           const LookAheadTarget& target, const core::Control& uk) const {
    const int look_ahead_steps =
        static_cast<int>(std::lround(options_.delay_s / options_.integration_step_s));
    return look_ahead_output_error(
        sim::rk4_steps(f, target.from_time_s, x, uk, options_.integration_step_s, look_ahead_steps),
        target, constraint_.kind);
  }

  // One step by Newton on the square system from the last controls u (u_before: the step
  // before, for the extrapolated start; null on the first step); hold: the best controls
  // inside the box where Newton's leave it or fail.
  StepOutcome step_by_newton(sim::CountedDynamics<Model>& f, const State& x,
                             const LookAheadTarget& target, const core::Control& u,
                             const core::Control* u_before, const ControlBox& box,
                             numerics::NewtonJacobian<4>& jacobian, InverseStats& stats) const {
    auto residual = [&](const core::Control& uk, bool) { return output_error(f, x, target, uk); };
    numerics::NewtonSettings settings;
    settings.max_iterations = options_.max_newton_iterations;
    settings.tolerance = options_.position_tolerance_m;
    settings.update = options_.jacobian_update;
    // Except for the integration method, the Jacobian is carried from step to step and Newton
    // starts from a linear extrapolation of the two previous steps (as in the fast problem).
    // The integration method's outputs at the end of one short step make the system
    // ill-conditioned, and a carried Jacobian or an extrapolated start leaves tolerance-level
    // chatter in the controls (8.3 sign changes/s on the slalom instead of 0.95), so each of
    // its steps starts afresh from the last controls.
    const bool carry_over = look_ahead();
    const core::Control start = carry_over && u_before ? core::Control(2.0 * u - *u_before) : u;
    numerics::NewtonJacobian<4> this_step_only;
    const auto outcome = numerics::solve_newton<4>(residual, start, settings,
                                                   carry_over ? jacobian : this_step_only);
    stats.newton_iterations += outcome.iterations;
    LimitViolation v =
        first_limit_violation(model_.limits(), u, options_.step_s, outcome.x, kAllControls);
    // hold: a collective above a box capped by the power's ceiling is held too.
    if (v.control < 0 && outcome.x(core::kDeltaC) > box.hi(core::kDeltaC) + model::kLimitTolerance)
      v = {core::kDeltaC, LimitKind::kPower, outcome.x(core::kDeltaC) - box.hi(core::kDeltaC)};
    StepOutcome step = StepOutcome::found(outcome.status, outcome.x, outcome.residual,
                                          outcome.iterations, "Newton iterations");
    step.violated = v.control;
    step.violation = v;
    if (step.status == core::SolverStatus::kConverged && step.violated >= 0)
      step.status = core::SolverStatus::kSaturated;
    if (step.status == core::SolverStatus::kConverged ||
        options_.saturation != SaturationMode::kHold)
      return step;
    // The best controls inside the step's box, from Newton's answer where it has one.
    numerics::BoxGaussNewtonSettings box_settings;
    box_settings.tolerance = options_.position_tolerance_m;
    const auto held = numerics::solve_box_gauss_newton<4, 4>(
        residual, outcome.x.allFinite() ? outcome.x : u, box.lo, box.hi, box_settings);
    stats.newton_iterations += held.iterations;
    step.bounds = held.bounds;
    step.unconstrained = outcome.x;
    step.unconstrained_converged = outcome.status == core::SolverStatus::kConverged;
    step.u = held.x;
    step.residual = held.residual;
    // As in the fast problem: any finite point of the box is this step's best.
    step.status = held.finite && held.x.allFinite() ? core::SolverStatus::kConverged
                                                    : core::SolverStatus::kNonFinite;
    step.unmet = !held.residual_met;
    return step;
  }

  // One step by SLSQP, warm-started at the last controls u. Stop mode: within the position
  // limits as published (a rate beyond its limit is then a saturation); hold: within the
  // step's box.
  StepOutcome step_by_slsqp(LoSlsqpStep<Model>& slsqp, const State& x,
                            const LookAheadTarget& target, const core::Control& u,
                            const ControlBox& box, InverseStats& stats) const {
    const bool hold = options_.saturation == SaturationMode::kHold;
    const auto outcome =
        hold ? slsqp.solve(x, target, u, box.lo, box.hi) : slsqp.solve(x, target, u);
    stats.slow_evaluations += outcome.evaluations;
    StepOutcome step = StepOutcome::found(outcome.status, outcome.u, outcome.residual,
                                          outcome.evaluations, "SLSQP evaluations");
    step.violated = outcome.bound_control;
    const LimitViolation v =
        first_limit_violation(model_.limits(), u, options_.step_s, outcome.u, kAllControls);
    if (step.status == core::SolverStatus::kConverged && v.control >= 0) {
      step.status = core::SolverStatus::kSaturated;
      step.violated = v.control;
      step.violation = v;
    }
    if (hold && step.u.allFinite() && step.status != core::SolverStatus::kConverged) {
      step.status = core::SolverStatus::kConverged;  // SLSQP's point inside the box
      step.bounds = outcome.bounds;
      step.unmet = step.residual.template lpNorm<Eigen::Infinity>() > options_.position_tolerance_m;
    }
    return step;
  }

  // The run ends at the step from t that found no controls: a limit, or no convergence.
  void stop_at(const StepOutcome& step, double t, InverseResult& result) const {
    result.status = step.status;
    result.failure_time_s = t;
    result.end_time_s = t;
    if (result.status == core::SolverStatus::kSaturated) {
      set_limit_failure(result, t, step.violated, step.violation, step.u(step.violated),
                        model_.limits());
    } else {
      result.message = "no convergence at t = " + std::to_string(t) + " s: output residual " +
                       std::to_string(step.residual.template lpNorm<Eigen::Infinity>()) +
                       " after " + std::to_string(step.iterations) + " " + step.counted;
    }
  }

  // The controls a held step kept on a bound of its box (or asked beyond it), over
  // [t, t + delta_t].
  // ceiling: the power's ceiling where it capped the collective's box, else null.
  void record_step_hold(const StepOutcome& step, const core::Control& previous, double t,
                        const ControlBox& box, const CollectiveCeiling* ceiling) {
    for (int c = 0; c < core::kControlSize; ++c) {
      const double demand = step.unconstrained_converged ? step.unconstrained(c)
                                                         : std::numeric_limits<double>::quiet_NaN();
      HeldLimit held = classify_held(model_.limits(), c, step.bounds[c], box.lo(c), box.hi(c),
                                     previous(c), demand, options_.step_s);
      if (c == core::kDeltaC && ceiling) mark_power_hold(held, *ceiling, box.hi(c), demand);
      if (held.held()) saturations_.record(c, held, HoldingProblem::kStep, t, t + options_.step_s);
    }
  }

  const Model& model_;

  const trajectory::DesiredTrajectory& desired_;
  Constraint constraint_;
  LoOptions options_;
  ProgressCallback progress_;
  const env::AirField* air_ = nullptr;
  SaturationLog saturations_;
  // hold: the power's ceilings on each step's collective, at the step's start.
  CollectiveCeilings<Model> ceilings_{model_, options_.saturation};
};

}  // namespace tss::inverse
