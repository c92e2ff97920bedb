#pragma once
// The slow (outer) problem of one interval [t0, t0 + Delta_t] (paper Sec. II-III): unknowns
// the augmented slow control z = (delta_C, phi, theta, psi), constant over the interval,
// with omega = 0 (eq. 9). Its parts, one job each:
//  - QuasiSteadyBalance (quasi_steady.hpp): u_F_bar(z) and the acceleration (eqs. 10-11);
//  - predict_slow_states (slow_prediction.hpp): R and V at the end of the interval;
//  - SlowConditions (slow_conditions.hpp): the conditions at z, counted;
//  - SquareSlowProblem (square_slow_problem.hpp): the conditions met exactly, by SLSQP;
//  - HeldSlowProblem (held_slow_problem.hpp): solver.saturation: hold, the least weighted
//    error inside the limits;
//  - this class: which of the two an interval needs, and the collective's rate limit.
#include <cmath>
#include <optional>

#include "tss/core/solver_status.hpp"
#include "tss/inverse/held_slow_problem.hpp"
#include "tss/inverse/options.hpp"
#include "tss/inverse/power_limit.hpp"
#include "tss/inverse/saturation.hpp"
#include "tss/inverse/slow_conditions.hpp"
#include "tss/inverse/slow_solution.hpp"
#include "tss/inverse/square_slow_problem.hpp"
#include "tss/model/model_concept.hpp"
#include "tss/sim/counted_dynamics.hpp"

namespace tss::inverse {

template <model::RotorcraftModel Model>
class SlowProblem {
 public:
  // An attitude change this far (rad) past the attitude-rate bound still counts as within it.
  static constexpr double kAttitudeRateSlack = 1e-12;

  SlowProblem(sim::CountedDynamics<Model>& dynamics, const TssOptions& options,
              const Constraint& constraint, const model::StateOf<Model>& trim_state,
              const core::Control& trim_control)
      : options_(options),
        conditions_(dynamics, options_, constraint, trim_state, trim_control),
        square_(conditions_, options_) {}

  // The problems hold references to this object's members.
  SlowProblem(const SlowProblem&) = delete;
  SlowProblem& operator=(const SlowProblem&) = delete;

  // Solves one interval from `start` so that R(t0 + Delta_t) = target.position_I; z_guess
  // warm-starts and is the previous interval's solution, which the collective's rate limit is
  // measured from. The target's velocities and horizon point are hold mode's objective only.
  // hold: the collective stays at or below `ceiling` too (the power limit, power_limit.hpp).
  SlowSolution solve(const SlowStart& start, const SlowTarget& target, const SlowControl& z_guess,
                     const CollectiveCeiling& ceiling = {}) {
    SlowSolution sol = square_.solve(start, target.position_I, target.extra_rad, z_guess);
    const auto& lim = conditions_.limits();
    if (sol.status == core::SolverStatus::kConverged && lim.has_rate_limit(core::kDeltaC)) {
      core::Control previous = core::Control::Zero(), now = core::Control::Zero();
      previous(core::kDeltaC) = z_guess(0);
      now(core::kDeltaC) = sol.z(0);
      sol.violation = first_limit_violation(lim, previous, options_.slow_step_s, now,
                                            {false, false, true, false});
      if (sol.violation.control >= 0) {
        sol.status = core::SolverStatus::kSaturated;
        sol.violated_control = core::kDeltaC;
      }
    }
    if (options_.saturation == SaturationMode::kStop) return sol;
    // hold: an exact solution that tilts faster than hold.attitude_rate_rad_s is held to
    // it too. The drift correction after a saturation asks for large corrections, and the
    // square problem meets them with attitude jumps (34 deg of pitch in one interval on the
    // hurdle-hop below the collective) that rate-limited cyclic cannot follow.
    const double turn = options_.hold.attitude_rate_rad_s * options_.slow_step_s;
    const bool tilts_too_fast = std::abs(sol.z(1) - z_guess(1)) > turn + kAttitudeRateSlack ||
                                std::abs(sol.z(2) - z_guess(2)) > turn + kAttitudeRateSlack;
    const bool over_ceiling = sol.z(0) > ceiling.value_rad + model::kLimitTolerance;
    if (sol.status == core::SolverStatus::kConverged && !tilts_too_fast && !over_ceiling)
      return sol;
    if (!held_) held_.emplace(conditions_, options_);  // its optimizer only once needed
    return held_->solve(sol, target, z_guess, ceiling);
  }

  // The conditions of one interval at z, as the solver sees them: for diagnostics and tests.
  struct ConditionsAt {
    core::Vector3<double> position_error;        // R(t1) - R_target, m
    core::Vector3<double> end_velocity_I;        // V(t1), m/s
    double extra = 0.0;                          // beta or psi error, rad
    core::Vector3<double> fast_controls_bar;     // u_F_bar
    core::Vector3<double> start_acceleration_I;  // the slow control's acceleration at t0, m/s^2
  };
  ConditionsAt conditions_at(const SlowStart& start, const SlowTarget& target,
                             const SlowControl& z_guess, const SlowControl& z) {
    conditions_.begin_interval(start, target.position_I, target.extra_rad, z_guess);
    const auto c = conditions_.at(z);
    return {c.position_error, c.prediction.end_velocity, c.extra, c.prediction.fast_controls_bar,
            c.prediction.start_point.acceleration};
  }

  // Slow states at the end of the interval from `start` with the slow control z held.
  SlowStart predict_end(const SlowStart& start, const SlowControl& z) {
    conditions_.begin_interval(start, core::Vector3<double>::Zero(), 0.0, z);
    const auto c = conditions_.at(z);
    return {c.prediction.end_position, c.prediction.end_velocity};
  }

 private:
  TssOptions options_;  // before the parts, which refer to it
  SlowConditions<Model> conditions_;
  SquareSlowProblem<Model> square_;
  std::optional<HeldSlowProblem<Model>> held_;
};

}  // namespace tss::inverse
