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
#include "tss/inverse/options.hpp"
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
  };
  static constexpr std::array<bool, core::kControlSize> kAllControls{true, true, true, true};

 public:
  LoSolver(const Model& model, const trajectory::DesiredTrajectory& desired,
           const Constraint& constraint, const LoOptions& options)
      : model_(model), desired_(desired), constraint_(constraint), options_(options) {}

  void set_progress(ProgressCallback progress) { progress_ = std::move(progress); }

  using State = model::StateOf<Model>;

  // x0, u0: the trimmed initial state (internal states included) and controls.
  InverseResult solve(const State& x0, const core::Control& u0) {
    InverseResult result;
    result.method =
        options_.delay_s > options_.step_s * (1.0 + 1e-9) ? Method::kLo : Method::kIntegration;
    result.controls_piecewise_constant = true;
    if (const auto problem = options_.problem()) {  // a caller of this class, not solve()
      result.status = core::SolverStatus::kInvalidInput;
      result.message = "invalid options: lo." + problem->text();
      return result;
    }
    result.fast_step_s = options_.step_s;
    const SlowControl z0(u0(core::kDeltaC), x0(core::kPhi), x0(core::kTheta), x0(core::kPsi));
    result.commands = CommandSpline(0.0, options_.step_s, z0);  // no attitude commands in LO
    sim::CountedDynamics<Model> f(model_);
    const int steps = static_cast<int>(std::floor(desired_.duration_s() / options_.step_s + 1e-9));
    const int look_ahead =
        static_cast<int>(std::lround(options_.delay_s / options_.integration_step_s));
    const int per_step =
        static_cast<int>(std::lround(options_.step_s / options_.integration_step_s));
    const double h = options_.integration_step_s;
    result.fast_controls.reserve(static_cast<std::size_t>(steps) + 1);  // no growth in the loop
    numerics::NewtonSettings settings;
    settings.max_iterations = options_.max_newton_iterations;
    settings.tolerance = options_.position_tolerance_m;
    settings.update = options_.jacobian_update;

    const double c0 = phase_seconds_now();
    State x = x0;
    core::Control u = u0, u_before = u0;
    numerics::NewtonJacobian<4> jacobian;  // carried from step to step, refreshed when it stalls
    // Except for the integration method: its outputs at the end of one short step make the
    // system ill-conditioned, and a carried Jacobian or an extrapolated start leaves
    // tolerance-level chatter in the controls (8.3 sign changes/s on the slalom instead of
    // 0.95), so each of its steps starts afresh from the last controls.
    const bool carry_over = options_.delay_s > options_.step_s * (1.0 + 1e-9);
    const bool newton = options_.step_solver == LoOptions::StepSolver::kNewton;
    const bool hold = options_.saturation == SaturationMode::kHold;
    std::optional<LoSlsqpStep<Model>> slsqp;  // its optimizer only when it is used
    if (!newton) slsqp.emplace(f, options_, constraint_);
    for (int k = 0; k < steps; ++k) {
      const double t = k * options_.step_s;
      const auto des = desired_.at(t + options_.delay_s);
      StepOutcome step;
      const ControlBox box = step_box(model_.limits(), u, options_.step_s);
      auto output_error = [&](const core::Control& uk, bool) {
        return look_ahead_output_error(sim::rk4_steps(f, x, uk, h, look_ahead), des.position,
                                       constraint_);
      };
      if (newton) {
        // Linear extrapolation from the two previous steps starts Newton closer (as in the
        // fast problem).
        const core::Control start = carry_over && k > 0 ? core::Control(2.0 * u - u_before) : u;
        numerics::NewtonJacobian<4> this_step_only;
        const auto outcome = numerics::solve_newton<4>(output_error, start, settings,
                                                       carry_over ? jacobian : this_step_only);
        result.stats.newton_iterations += outcome.iterations;
        const LimitViolation v =
            first_limit_violation(model_.limits(), u, options_.step_s, outcome.x, kAllControls);
        step.status = outcome.status;
        step.u = outcome.x;
        step.residual = outcome.residual;
        step.iterations = outcome.iterations;
        step.counted = "Newton iterations";
        step.violated = v.control;
        step.violation = v;
        if (step.status == core::SolverStatus::kConverged && step.violated >= 0)
          step.status = core::SolverStatus::kSaturated;
        if (step.status != core::SolverStatus::kConverged && hold) {
          // The best controls inside the step's box, from Newton's answer where it has one.
          numerics::BoxGaussNewtonSettings box_settings;
          box_settings.tolerance = options_.position_tolerance_m;
          const auto held = numerics::solve_box_gauss_newton<4, 4>(
              output_error, outcome.x.allFinite() ? outcome.x : u, box.lo, box.hi, box_settings);
          result.stats.newton_iterations += held.iterations;
          step.bounds = held.bounds;
          step.unconstrained = outcome.x;
          step.unconstrained_converged = outcome.status == core::SolverStatus::kConverged;
          step.u = held.x;
          step.residual = held.residual;
          // As in the fast problem: any finite point of the box is this step's best.
          step.status = held.finite && held.x.allFinite() ? core::SolverStatus::kConverged
                                                          : core::SolverStatus::kNonFinite;
          step.unmet = !held.residual_met;
        }
      } else {
        // Warm start: the last controls. Stop mode: within the position limits as published
        // (a rate beyond its limit is then a saturation); hold: within the step's box.
        const auto outcome = hold ? slsqp->solve(x, des.position, u, box.lo, box.hi)
                                  : slsqp->solve(x, des.position, u);
        result.stats.slow_evaluations += outcome.evaluations;
        step.status = outcome.status;
        step.u = outcome.u;
        step.residual = outcome.residual;
        step.iterations = outcome.evaluations;
        step.counted = "SLSQP evaluations";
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
          step.unmet =
              step.residual.template lpNorm<Eigen::Infinity>() > options_.position_tolerance_m;
        }
      }
      if (step.status == core::SolverStatus::kConverged) {
        record_step_hold(step, u, t, box);
        const bool on_a_bound =
            std::any_of(step.bounds.begin(), step.bounds.end(),
                        [](numerics::Bound b) { return b != numerics::Bound::kFree; });
        if (step.unmet && !on_a_bound) ++result.unmet_held_steps;
      }
      if (step.status != core::SolverStatus::kConverged) {
        result.status = step.status;
        result.failure_time_s = t;
        result.end_time_s = t;
        if (result.status == core::SolverStatus::kSaturated) {
          const int c = step.violated;
          result.failed_control = c;
          const LimitViolation v = step.violation.control >= 0
                                       ? step.violation
                                       : LimitViolation{c, LimitKind::kPosition, 0.0};
          result.failed_limit = v.kind;
          result.message = limit_message(t, v, step.u(c), model_.limits());
        } else {
          result.message = "no convergence at t = " + std::to_string(t) + " s: output residual " +
                           std::to_string(step.residual.template lpNorm<Eigen::Infinity>()) +
                           " after " + std::to_string(step.iterations) + " " + step.counted;
        }
        break;
      }
      const core::Control outcome_u = step.u;
      u_before = u;
      u = outcome_u;
      result.fast_controls.push_back(t, u);
      x = sim::rk4_steps(f, x, u, h, per_step);
      result.end_time_s = t + options_.step_s;
      if (progress_) progress_(result.end_time_s, desired_.duration_s());
    }
    result.stats.slow.cpu_seconds = phase_seconds_now() - c0;
    result.stats.slow.rhs_evaluations = f.evaluations();
    result.saturation_mode = options_.saturation;
    result.saturations = std::move(saturations_.intervals());
    saturations_ = SaturationLog();
    inverse::verify(model_, x0, options_.integration_step_s, options_.verification_integrator,
                    result);
    return result;
  }

 private:
  // The controls a held step kept on a bound of its box, over [t, t + delta_t].
  void record_step_hold(const StepOutcome& step, const core::Control& previous, double t,
                        const ControlBox& box) {
    const auto& lim = model_.limits();
    for (int c = 0; c < core::kControlSize; ++c) {
      if (step.bounds[c] == numerics::Bound::kFree) continue;
      const bool upper = step.bounds[c] == numerics::Bound::kUpper;
      const LimitKind kind = (upper ? box.hi(c) == lim.max(c) : box.lo(c) == lim.min(c))
                                 ? LimitKind::kPosition
                                 : LimitKind::kRate;
      const double excess =
          step.unconstrained_converged
              ? demand_beyond(lim, c, kind, previous(c), step.unconstrained(c), options_.step_s)
              : std::numeric_limits<double>::quiet_NaN();
      saturations_.record(c, kind, HoldingProblem::kStep, t, t + options_.step_s, excess);
    }
  }

  const Model& model_;

  const trajectory::DesiredTrajectory& desired_;
  Constraint constraint_;
  LoOptions options_;
  ProgressCallback progress_;
  SaturationLog saturations_;
};

}  // namespace tss::inverse
