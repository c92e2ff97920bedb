#pragma once
// The held slow problem of one interval (solver.saturation: hold): where the square problem
// has no solution inside the limits (or one that tilts faster than hold.attitude_rate_rad_s),
// the point of the box (collective within its range and its rate limit from the previous
// interval's, tilt and heading bounds, the attitude within the attitude-rate bound, u_F_bar
// within its limits) that minimises the weighted error it leaves:
//
//   rho = (R(t_H) - R_target(t_H), tau (V(t_H) - V_target(t_H)), w (extra-condition error))
//
// at t_H = t0 + hold.horizon_s (the slow control's acceleration held; looking past the
// interval keeps the hold from tilting toward accelerations it cannot unwind in time), tau =
// 1 / drift_bandwidth (the velocity error counts as the position error it makes one time
// constant later; without it the greedy position-only objective trades all the speed for
// height), w = hold.extra_weight_m_per_rad. SLSQP minimises 1/2 |rho|^2 with the u_F_bar
// limits as inequalities and forward-difference Jacobians.
#include <algorithm>
#include <cmath>
#include <string>

#include "tss/core/solver_status.hpp"
#include "tss/inverse/options.hpp"
#include "tss/inverse/power_limit.hpp"
#include "tss/inverse/saturation.hpp"
#include "tss/inverse/slow_conditions.hpp"
#include "tss/inverse/slow_solution.hpp"
#include "tss/model/model_concept.hpp"
#include "tss/numerics/finite_difference.hpp"
#include "tss/numerics/slsqp.hpp"

namespace tss::inverse {

template <model::RotorcraftModel Model>
class HeldSlowProblem final : private numerics::SlsqpProblem {
 public:
  // Relative step 1e-10 in z or relative change 1e-14 of the error; enough evaluations for
  // the 4 unknowns to settle on their bounds.
  static constexpr numerics::SlsqpSettings kSettings{1e-10, 1e-10, 1e-14};
  static constexpr int kMaxEvaluations = 200;
  // A small pull toward the warm start picks one point where several leave the same error.
  static constexpr double kRegularisation = 1e-8;
  // The collective this close (native unit) to a side of its box is on it.
  static constexpr double kOnBoundSlack = 1e-9;
  // Newton steps for the unconstrained demand (twice the square problem's polish).
  static constexpr int kUnconstrainedSteps = 8;

  HeldSlowProblem(SlowConditions<Model>& conditions, const TssOptions& options)
      : conditions_(conditions), options_(options), slsqp_(4, 0, 6, *this, kSettings) {
    slsqp_.set_max_evaluations(kMaxEvaluations);
  }
  HeldSlowProblem(const HeldSlowProblem&) = delete;
  HeldSlowProblem& operator=(const HeldSlowProblem&) = delete;

  // After the square problem of the same interval (conditions already begun): its solution,
  // the target, and the previous interval's z (the rate limits' and attitude-rate bound's
  // reference).
  // ceiling: the power limit's collective ceiling (power_limit.hpp), infinite without one.
  SlowSolution solve(const SlowSolution& square, const SlowTarget& target,
                     const SlowControl& z_guess, const CollectiveCeiling& ceiling = {}) {
    target_ = target;
    const auto& lim = conditions_.limits();
    const double tilt = options_.max_tilt_rad, heading = options_.max_heading_change_rad;
    core::Control previous = core::Control::Zero();
    previous(core::kDeltaC) = z_guess(0);
    const ControlBox box = step_box(lim, previous, options_.slow_step_s);
    // The attitude moves at most hold.attitude_rate_rad_s from the previous interval's:
    // a held interval cannot chase its target with attitudes the fast problem cannot reach.
    const double turn = options_.hold.attitude_rate_rad_s * options_.slow_step_s;
    const double lower[4] = {box.lo(core::kDeltaC), std::max(-tilt, z_guess(1) - turn),
                             std::max(-tilt, z_guess(2) - turn),
                             z_guess(3) - std::min(heading, turn)};
    double collective_hi = box.hi(core::kDeltaC);
    const bool power_bound = cap_collective(box.lo(core::kDeltaC), collective_hi, ceiling);
    const double upper[4] = {collective_hi, std::min(tilt, z_guess(1) + turn),
                             std::min(tilt, z_guess(2) + turn),
                             z_guess(3) + std::min(heading, turn)};
    slsqp_.set_bounds(lower, upper);
    double z[4];
    const SlowControl from = square.z.allFinite() ? square.z : z_guess;
    for (int i = 0; i < 4; ++i) z[i] = std::clamp(from(i), lower[i], upper[i]);
    at_point_.z.setConstant(NAN);
    const numerics::SlsqpOutcome out = slsqp_.minimize(z);

    SlowSolution sol;
    sol.solved_held = true;
    sol.z = Eigen::Map<const SlowControl>(z);
    const At c = conditions_.at(sol.z);
    sol.position_residual_m = c.position_error.norm();
    sol.extra_residual = c.extra;
    sol.fast_controls_bar = c.prediction.fast_controls_bar;
    sol.start_point = c.prediction.start_point;
    sol.unconstrained_z = unconstrained_solution(from);
    numerics::Bound side = numerics::Bound::kFree;
    if (sol.z(0) <= lower[0] + kOnBoundSlack) side = numerics::Bound::kLower;
    if (sol.z(0) >= upper[0] - kOnBoundSlack) side = numerics::Bound::kUpper;
    sol.held_collective = classify_held(lim, core::kDeltaC, side, lower[0], upper[0], z_guess(0),
                                        sol.unconstrained_z(0), options_.slow_step_s);
    if (power_bound)
      mark_power_hold(sol.held_collective, ceiling, upper[0], sol.unconstrained_z(0));
    const Eigen::Matrix<double, 6, 1> g =
        conditions_.fast_limit_values(c.prediction.fast_controls_bar);
    for (int k = 0; k < 3; ++k) {
      if (g(k) >= -kOnBoundSlack) sol.held_quasi_steady[k] = numerics::Bound::kUpper;
      if (g(3 + k) >= -kOnBoundSlack) sol.held_quasi_steady[k] = numerics::Bound::kLower;
    }
    const bool met = sol.position_residual_m <= options_.position_tolerance_m &&
                     std::abs(c.extra) < options_.extra_condition_tolerance_rad;
    sol.iterations = conditions_.evaluations();
    // Whatever point SLSQP stopped at is the best this interval can do: the collective and the
    // attitude are inside their bounds by construction, and u_F_bar, which is not flown (the
    // fast problem holds the flown cyclic and pedals), is reported where it sits on or beyond
    // a limit. An interval that only the attitude-rate bound keeps from its target is a
    // consequence of an earlier saturation. Only a non-finite point fails.
    if (!sol.z.allFinite() || !c.position_error.allFinite()) {
      sol.status = core::SolverStatus::kNonFinite;
      sol.message = "hold: non-finite slow solution (NLopt SLSQP status " +
                    std::to_string(out.nlopt_code) + ")";
      return sol;
    }
    sol.status = core::SolverStatus::kConverged;
    if (met) {  // no hold needed after all
      sol.held_collective.side = numerics::Bound::kFree;
      sol.held_quasi_steady.fill(numerics::Bound::kFree);
    } else {
      for (int k = 0; k < 3; ++k) {  // beyond a limit counts as on it
        if (g(k) > 0.0) sol.held_quasi_steady[k] = numerics::Bound::kUpper;
        if (g(3 + k) > 0.0) sol.held_quasi_steady[k] = numerics::Bound::kLower;
      }
    }
    return sol;
  }

 private:
  using At = typename SlowConditions<Model>::At;
  using Weighted = Eigen::Matrix<double, 7, 1>;
  using Stacked = Eigen::Matrix<double, 13, 1>;  // (rho, u_F_bar limits)

  // Newton on the square system without bounds from z: the demand beyond the limits (NaN
  // where it finds none).
  SlowControl unconstrained_solution(const SlowControl& z) {
    const auto out = conditions_.newton_from(z, kUnconstrainedSteps);
    return out.status == core::SolverStatus::kConverged ? out.x : SlowControl::Constant(NAN);
  }

  // rho at the conditions c (m): at t0 + hold.horizon_s with the slow control's acceleration
  // at t0 held, or at t1 for a horizon up to Delta_t.
  Weighted held_error(const At& c) const {
    Weighted rho;
    const double tau = 1.0 / options_.drift_bandwidth_rad_s;
    const double H = options_.hold.horizon_s;
    if (H > options_.slow_step_s) {
      const trajectory::TrajectoryPoint& p = c.prediction.start_point;
      rho.head<3>() =
          p.position + H * p.velocity + 0.5 * H * H * p.acceleration - target_.horizon_position_I;
      rho.segment<3>(3) = tau * (p.velocity + H * p.acceleration - target_.horizon_velocity_I);
    } else {
      rho.head<3>() = c.position_error;
      rho.segment<3>(3) = tau * (c.prediction.end_velocity - target_.velocity_I);
    }
    rho(6) = options_.hold.extra_weight_m_per_rad * c.extra;
    return rho;
  }

  Stacked stacked_at(const SlowControl& z) {
    const At c = conditions_.at(z);
    Stacked v;
    v << held_error(c), conditions_.fast_limit_values(c.prediction.fast_controls_bar);
    return v;
  }

  // rho and the limits at x, with their Jacobians when asked: SLSQP asks for the objective
  // and the inequalities at the same point one after the other.
  struct Point {
    SlowControl z = SlowControl::Constant(NAN);
    Weighted rho = Weighted::Zero();
    Eigen::Matrix<double, 6, 1> limits = Eigen::Matrix<double, 6, 1>::Zero();
    Eigen::Matrix<double, 7, 4> rho_jacobian = Eigen::Matrix<double, 7, 4>::Zero();
    Eigen::Matrix<double, 6, 4> limits_jacobian = Eigen::Matrix<double, 6, 4>::Zero();
    bool has_jacobian = false;
  };
  const Point& at(const double* x, bool with_jacobian) {
    const SlowControl z = Eigen::Map<const SlowControl>(x);
    if (at_point_.z != z) {
      at_point_.z = z;
      const Stacked v = stacked_at(z);
      at_point_.rho = v.head<7>();
      at_point_.limits = v.tail<6>();
      at_point_.has_jacobian = false;
    }
    if (with_jacobian && !at_point_.has_jacobian) {
      Stacked at_values;
      at_values << at_point_.rho, at_point_.limits;
      const Eigen::Matrix<double, 13, 4> J = numerics::difference_jacobian<13, 4>(
          [&](const SlowControl& zp) { return stacked_at(zp); }, z, at_values,
          SlowJacobians::kDifferenceStep);
      at_point_.rho_jacobian = J.topRows<7>();
      at_point_.limits_jacobian = J.bottomRows<6>();
      at_point_.has_jacobian = true;
    }
    return at_point_;
  }

  double objective(const double* x, double* grad) override {
    const Point& p = at(x, grad != nullptr);
    const SlowControl d = p.z - conditions_.guess();
    if (grad) {
      Eigen::Map<Eigen::Matrix<double, 4, 1>> g(grad);
      g = p.rho_jacobian.transpose() * p.rho + kRegularisation * d;
    }
    const double value = 0.5 * p.rho.squaredNorm() + 0.5 * kRegularisation * d.squaredNorm();
    return std::isfinite(value) ? value : HUGE_VAL;
  }
  void equalities(const double*, double*, double*) override {}
  void inequalities(const double* x, double* values, double* jacobian) override {
    const Point& p = at(x, jacobian != nullptr);
    copy_to_slsqp<6>(p.limits, p.limits_jacobian, values, jacobian);
  }

  SlowConditions<Model>& conditions_;
  const TssOptions& options_;
  numerics::Slsqp slsqp_;
  Point at_point_;
  SlowTarget target_;  // of the interval being solved
};

}  // namespace tss::inverse
