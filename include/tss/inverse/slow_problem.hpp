#pragma once
// The slow (outer) problem of one interval [t0, t0 + Delta_t] (paper Sec. II-III): unknowns
// the augmented slow control z = (delta_C, phi, theta, psi), constant over the interval,
// with omega = 0 (eq. 9). Its parts, one job each:
//  - QuasiSteadyBalance (quasi_steady.hpp): u_F_bar(z) and the acceleration (eqs. 10-11);
//  - predict_slow_states (slow_prediction.hpp): R and V at the end of the interval;
//  - SlowJacobians (slow_jacobians.hpp): the conditions' Jacobians, secant or differenced;
//  - this class: the conditions R(t1) = R_target and the extra condition (sideslip or
//    heading), bounds, SLSQP (numerics/slsqp.hpp) and the re-check after it stops.
//
// Cost: SLSQP gets the Jacobian of the conditions from the previous interval, kept up to date
// by Broyden's secant update (one residual evaluation per point instead of five for a forward
// difference), and stops as soon as a point meets the conditions far inside the tolerance.
// Where that does not converge quickly it restarts with forward-difference Jacobians.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "tss/core/solver_status.hpp"
#include "tss/inverse/command_spline.hpp"
#include "tss/inverse/options.hpp"
#include "tss/inverse/quasi_steady.hpp"
#include "tss/inverse/saturation.hpp"
#include "tss/inverse/slow_jacobians.hpp"
#include "tss/inverse/slow_prediction.hpp"
#include "tss/model/model_concept.hpp"
#include "tss/model/rigid_body.hpp"
#include "tss/numerics/box_least_squares.hpp"
#include "tss/numerics/newton.hpp"
#include "tss/numerics/slsqp.hpp"
#include "tss/sim/counted_dynamics.hpp"

namespace tss::inverse {

// Where one slow interval [t0, t1] should take the slow states.
struct SlowTarget {
  core::Vector3<double> position_I = core::Vector3<double>::Zero();  // R(t1): the condition
  core::Vector3<double> velocity_I = core::Vector3<double>::Zero();  // V(t1)
  // The path at t0 + hold.horizon_s (TssOptions), position and velocity.
  core::Vector3<double> horizon_position_I = core::Vector3<double>::Zero();
  core::Vector3<double> horizon_velocity_I = core::Vector3<double>::Zero();
};

struct SlowSolution {
  core::SolverStatus status = core::SolverStatus::kMaxIterations;
  SlowControl z = SlowControl::Zero();      // (delta_C, phi, theta, psi)
  core::Vector3<double> fast_controls_bar;  // quasi-steady (delta_A, delta_B, delta_P)
  trajectory::TrajectoryPoint start_point;  // R, R_dot, R_ddot, R_dddot at t0 with z
  double position_residual_m = 0.0;
  double extra_residual = 0.0;
  int iterations = 0;         // condition evaluations by SLSQP and the polish
  int violated_control = -1;  // role index when saturated
  LimitViolation violation;   // of the collective's rate limit, when that is what failed
  std::string message;
  // solver.saturation: hold. The collective on a bound of its box (position limits and the
  // rate limit from the previous interval's) or asked beyond it, the quasi-steady fast
  // controls u_F_bar on their position limits, and the unconstrained square solution where
  // Newton found one.
  numerics::Bound held_collective = numerics::Bound::kFree;
  LimitKind held_collective_kind = LimitKind::kPosition;
  numerics::BoundSet<3> held_quasi_steady{numerics::Bound::kFree, numerics::Bound::kFree,
                                          numerics::Bound::kFree};
  bool held() const {
    if (held_collective != numerics::Bound::kFree) return true;
    for (auto b : held_quasi_steady)
      if (b != numerics::Bound::kFree) return true;
    return false;
  }
  SlowControl unconstrained_z = SlowControl::Constant(NAN);
  // hold: the interval was solved by the held problem (not the square one), with or without a
  // control on a limit: its conditions were out of reach inside the limits or the
  // attitude-rate bound.
  bool solved_held = false;
};

template <model::RotorcraftModel Model>
class SlowProblem : private numerics::SlsqpProblem {
 public:
  // Evaluations SLSQP gets with secant Jacobians before it falls back to finite differences.
  static constexpr int kSecantEvaluations = 12;
  // A point that meets the conditions this much tighter than the tolerance ends SLSQP: the
  // system is square, so there is nothing left to optimise.
  static constexpr double kEarlyStopFraction = 1e-3;
  static constexpr double kEarlyStopExtraRad = 1e-9;
  // SLSQP's own tolerances: each condition within 1e-10 (m or rad), and a relative step of
  // 1e-12, both well inside what the re-check below accepts.
  static constexpr numerics::SlsqpSettings kSlsqpSettings{1e-12, 1e-10};
  // Newton steps that may polish a point SLSQP left just short of the tolerance, with the
  // forward-difference step of their fresh Jacobians.
  static constexpr int kPolishSteps = 4;
  static constexpr double kPolishDifferenceStep = 1e-7;
  // An attitude change this far (rad) past the attitude-rate bound still counts as within it.
  static constexpr double kAttitudeRateSlack = 1e-12;
  // Below this mid-interval speed (m/s) sideslip is undefined and the heading is held instead.
  static constexpr double kSideslipMinSpeedMps = 1.0;

  SlowProblem(sim::CountedDynamics<Model>& dynamics, const TssOptions& options,
              const Constraint& constraint, const model::StateOf<Model>& trim_state,
              const core::Control& trim_control)
      : f_(dynamics),
        options_(options),
        constraint_(constraint),
        balance_(dynamics, trim_state, trim_control, options.neglect_fast_control_forces,
                 options.jacobian_update),
        slsqp_(4, 4, 6, *this, kSlsqpSettings) {}

  // The optimizer holds a reference to this object.
  SlowProblem(const SlowProblem&) = delete;
  SlowProblem& operator=(const SlowProblem&) = delete;

  // Solves one interval from `start` so that R(t0 + Delta_t) = target.position_I; z_guess
  // warm-starts and is the previous interval's solution, which the collective's rate limit is
  // measured from. The target's velocities and horizon point are hold mode's objective only.
  SlowSolution solve(const SlowStart& start, const SlowTarget& target, const SlowControl& z_guess) {
    target_ = target;
    SlowSolution sol = solve_square(start, target.position_I, z_guess);
    const auto& lim = f_.model().limits();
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
    if (sol.status == core::SolverStatus::kConverged && !tilts_too_fast) return sol;
    return solve_held(sol, z_guess);
  }

 private:
  // The square problem: the conditions met exactly, the collective within its range.
  SlowSolution solve_square(const SlowStart& start, const core::Vector3<double>& target_position_I,
                            const SlowControl& z_guess) {
    begin_interval(start, target_position_I, z_guess);
    const auto& lim = f_.model().limits();
    const double tilt = options_.max_tilt_rad, heading = options_.max_heading_change_rad;
    const double lower[4] = {lim.min(core::kDeltaC), -tilt, -tilt, z_guess(3) - heading};
    const double upper[4] = {lim.max(core::kDeltaC), tilt, tilt, z_guess(3) + heading};
    slsqp_.set_bounds(lower, upper);
    double z[4];  // SLSQP rejects a start outside the bounds
    for (int i = 0; i < 4; ++i) z[i] = std::clamp(z_guess(i), lower[i], upper[i]);
    SlowSolution sol;
    // Secant Jacobians from the previous interval first; forward differences if that stalls.
    found_ = false;
    const bool secant = options_.jacobian_update == numerics::JacobianUpdate::kCarried;
    if (secant && jacobians_.valid) run_slsqp(z, Gradients::kSecant, kSecantEvaluations, sol);
    if (!found_) run_slsqp(z, Gradients::kFiniteDifference, options_.max_slow_iterations, sol);
    sol.z = found_ ? found_z_ : SlowControl(Eigen::Map<const SlowControl>(z));
    // Accept only what the residuals say (polished by Newton on the square system if SLSQP
    // stopped just short).
    Conditions c = found_ ? found_conditions_ : conditions(sol.z);
    if (c.position_error.norm() > options_.position_tolerance_m) {
      sol.z = polish(sol.z);
      c = conditions(sol.z);
    }
    sol.iterations = evaluations_;
    sol.position_residual_m = c.position_error.norm();
    sol.extra_residual = c.extra;
    sol.fast_controls_bar = c.prediction.fast_controls_bar;
    sol.start_point = c.prediction.start_point;
    sol.violated_control = violated(c.prediction.fast_controls_bar, sol.z(0));
    if (sol.position_residual_m <= options_.position_tolerance_m &&
        std::abs(c.extra) < options_.extra_condition_tolerance_rad && sol.violated_control < 0) {
      sol.status = core::SolverStatus::kConverged;
    } else if (sol.violated_control >= 0) {
      sol.status = core::SolverStatus::kSaturated;
    } else if (!sol.z.allFinite()) {
      sol.status = core::SolverStatus::kNonFinite;
    }
    return sol;
  }

 public:
  // The conditions of one interval at z, as the solver sees them: for diagnostics and tests.
  struct ConditionsAt {
    core::Vector3<double> position_error;        // R(t1) - R_target, m
    core::Vector3<double> end_velocity_I;        // V(t1), m/s
    double extra = 0.0;                          // beta or psi error, rad
    core::Vector3<double> fast_controls_bar;     // u_F_bar
    core::Vector3<double> start_acceleration_I;  // the slow control's acceleration at t0, m/s^2
  };
  ConditionsAt conditions_at(const SlowStart& start, const core::Vector3<double>& target_position_I,
                             const SlowControl& z_guess, const SlowControl& z) {
    begin_interval(start, target_position_I, z_guess);
    const Conditions c = conditions(z);
    return {c.position_error, c.prediction.end_velocity, c.extra, c.prediction.fast_controls_bar,
            c.prediction.start_point.acceleration};
  }

  // Slow states at the end of the interval from `start` with the slow control z held.
  SlowStart predict_end(const SlowStart& start, const SlowControl& z) {
    begin_interval(start, core::Vector3<double>::Zero(), z);
    const Conditions c = conditions(z);
    return {c.prediction.end_position, c.prediction.end_velocity};
  }

 private:
  enum class Gradients { kSecant, kFiniteDifference };

  struct Conditions {
    core::Vector3<double> position_error;  // R(t1) - R_target, m
    double extra = 0.0;                    // beta - beta_spec or psi - psi_spec, rad
    SlowPrediction prediction;
    Eigen::Matrix<double, 4, 1> equalities() const {
      return {position_error(0), position_error(1), position_error(2), extra};
    }
  };

  void begin_interval(const SlowStart& start, const core::Vector3<double>& target,
                      const SlowControl& z_guess) {
    start_ = start;
    target_position_ = target;
    guess_ = z_guess;
    evaluations_ = 0;
    cached_.values.z.setConstant(NAN);  // a new start and target: forget the cached point
    balance_.prepare(start.position_I, start.velocity_I, z_guess);
  }

  Conditions conditions(const SlowControl& z) {
    ++evaluations_;
    Conditions c;
    c.prediction = predict_slow_states(
        [&](const core::Vector3<double>& V) { return balance_.solve(start_.position_I, V, z); },
        start_, options_);
    c.position_error = c.prediction.end_position - target_position_;
    const core::Vector3<double>& v_mid = c.prediction.mid_velocity;
    // Sideslip is undefined near hover: hold the heading there.
    if (constraint_.kind == ExtraCondition::kHeading || v_mid.norm() < kSideslipMinSpeedMps) {
      const double psi_target =
          constraint_.kind == ExtraCondition::kHeading ? constraint_.value_rad : guess_(3);
      c.extra = z(3) - psi_target;
    } else {
      const core::Vector3<double> v_B = core::dcm_IB(z(1), z(2), z(3)).transpose() * v_mid;
      c.extra = model::sideslip_from_velocity_B_rad(v_B) - constraint_.value_rad;
    }
    return c;
  }

  // u_F_bar within limits: (u - max, min - u) <= 0 for delta_A, delta_B, delta_P.
  Eigen::Matrix<double, 6, 1> fast_limit_values(const core::Vector3<double>& fast) const {
    const auto& lim = f_.model().limits();
    const int roles[3] = {core::kDeltaA, core::kDeltaB, core::kDeltaP};
    Eigen::Matrix<double, 6, 1> g;
    for (int k = 0; k < 3; ++k) {
      g(k) = fast(k) - lim.max(roles[k]);
      g(3 + k) = lim.min(roles[k]) - fast(k);
    }
    return g;
  }

  SlowConditionValues values_of(const SlowControl& z, const Conditions& c) const {
    return {z, c.equalities(), fast_limit_values(c.prediction.fast_controls_bar)};
  }

  int violated(const core::Vector3<double>& fast, double collective) const {
    const core::Control u =
        QuasiSteadyBalance<Model>::control_of(SlowControl(collective, 0, 0, 0), fast);
    return f_.model().limits().first_violation(u, model::kLimitTolerance);
  }

  bool meets_conditions(const Conditions& c, const SlowControl& z) const {
    return c.position_error.norm() <= kEarlyStopFraction * options_.position_tolerance_m &&
           std::abs(c.extra) <= kEarlyStopExtraRad &&
           violated(c.prediction.fast_controls_bar, z(0)) < 0;
  }

  // Newton on the square system (position and extra condition), fresh Jacobians.
  SlowControl polish(const SlowControl& z) {
    numerics::NewtonSettings settings;
    settings.max_iterations = kPolishSteps;
    settings.tolerance = options_.position_tolerance_m;
    settings.finite_difference_step = kPolishDifferenceStep;
    settings.update = numerics::JacobianUpdate::kFresh;
    return numerics::solve_newton<4>(
               [&](const SlowControl& zz, bool) { return conditions(zz).equalities(); }, z,
               settings)
        .x;
  }

  void run_slsqp(double* z, Gradients gradients, int max_evaluations, SlowSolution& sol) {
    gradients_ = gradients;
    jacobians_.forget_previous_point();
    slsqp_.set_max_evaluations(max_evaluations);
    const numerics::SlsqpOutcome out = slsqp_.minimize(z);
    if (out.stop == numerics::SlsqpStop::kFailure)
      sol.message = "NLopt SLSQP status " + std::to_string(out.nlopt_code);
  }

  // The conditions at x, with their Jacobians when asked. SLSQP asks for the equalities and
  // the inequalities at the same point one after the other: the second is served from this
  // cache, so each point costs one evaluation (plus four for a forward-difference Jacobian).
  struct Cached {
    SlowConditionValues values;
    bool has_jacobian = false;
  };
  const SlowConditionValues& evaluate(const double* x, bool with_jacobian) {
    const SlowControl z = Eigen::Map<const SlowControl>(x);
    Cached& e = cached_;
    if (e.values.z == z && (e.has_jacobian || !with_jacobian)) return e.values;
    if (e.values.z != z) {
      const Conditions c = conditions(z);
      e.values = values_of(z, c);
      e.has_jacobian = false;
      if (gradients_ == Gradients::kSecant) jacobians_.secant_update(e.values);
      if (meets_conditions(c, z)) {
        found_ = true;
        found_z_ = z;
        found_conditions_ = c;
        slsqp_.force_stop();
      }
    }
    if (with_jacobian && gradients_ == Gradients::kFiniteDifference) {
      jacobians_.compute([&](const SlowControl& zp) { return values_of(zp, conditions(zp)); },
                         e.values);
    }
    e.has_jacobian = with_jacobian;
    return e.values;
  }

  template <int M>
  static void copy_out(const Eigen::Matrix<double, M, 1>& values,
                       const Eigen::Matrix<double, M, 4>& jacobian, double* result, double* grad) {
    Eigen::Map<Eigen::Matrix<double, M, 1>> out(result);
    out = values;
    if (grad) {
      Eigen::Map<Eigen::Matrix<double, M, 4, Eigen::RowMajor>> out_jacobian(grad);
      out_jacobian = jacobian;
    }
  }

  // hold: where the square problem has no solution inside the limits, the point of the box
  // (collective within its range and its rate limit from z_guess, tilt and heading bounds,
  // u_F_bar within its limits) that minimises the weighted error it leaves.
  SlowSolution solve_held(const SlowSolution& square, const SlowControl& z_guess) {
    const auto& lim = f_.model().limits();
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
    const double upper[4] = {box.hi(core::kDeltaC), std::min(tilt, z_guess(1) + turn),
                             std::min(tilt, z_guess(2) + turn),
                             z_guess(3) + std::min(heading, turn)};
    if (!hold_) hold_.emplace(*this);
    hold_->slsqp.set_bounds(lower, upper);
    double z[4];
    const SlowControl from = square.z.allFinite() ? square.z : z_guess;
    for (int i = 0; i < 4; ++i) z[i] = std::clamp(from(i), lower[i], upper[i]);
    hold_->forget();
    const numerics::SlsqpOutcome out = hold_->slsqp.minimize(z);

    SlowSolution sol;
    sol.solved_held = true;
    sol.z = Eigen::Map<const SlowControl>(z);
    const Conditions c = conditions(sol.z);
    sol.position_residual_m = c.position_error.norm();
    sol.extra_residual = c.extra;
    sol.fast_controls_bar = c.prediction.fast_controls_bar;
    sol.start_point = c.prediction.start_point;
    sol.unconstrained_z = unconstrained_solution(square.z.allFinite() ? square.z : z_guess);
    const double slack = 1e-9;
    if (sol.z(0) <= lower[0] + slack) sol.held_collective = numerics::Bound::kLower;
    if (sol.z(0) >= upper[0] - slack) sol.held_collective = numerics::Bound::kUpper;
    // A demand beyond the box is a saturation even where the look-ahead stays inside it.
    if (sol.held_collective == numerics::Bound::kFree) {
      if (sol.unconstrained_z(0) < lower[0]) sol.held_collective = numerics::Bound::kLower;
      if (sol.unconstrained_z(0) > upper[0]) sol.held_collective = numerics::Bound::kUpper;
    }
    const double bound = sol.held_collective == numerics::Bound::kUpper ? upper[0] : lower[0];
    sol.held_collective_kind =
        bound == (sol.held_collective == numerics::Bound::kUpper ? lim.max(core::kDeltaC)
                                                                 : lim.min(core::kDeltaC))
            ? LimitKind::kPosition
            : LimitKind::kRate;
    const Eigen::Matrix<double, 6, 1> g = fast_limit_values(c.prediction.fast_controls_bar);
    for (int k = 0; k < 3; ++k) {
      if (g(k) >= -slack) sol.held_quasi_steady[k] = numerics::Bound::kUpper;
      if (g(3 + k) >= -slack) sol.held_quasi_steady[k] = numerics::Bound::kLower;
    }
    const bool met = sol.position_residual_m <= options_.position_tolerance_m &&
                     std::abs(c.extra) < options_.extra_condition_tolerance_rad;
    sol.iterations = evaluations_;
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
      sol.held_collective = numerics::Bound::kFree;
      sol.held_quasi_steady.fill(numerics::Bound::kFree);
    } else {
      for (int k = 0; k < 3; ++k) {  // beyond a limit counts as on it
        if (g(k) > 0.0) sol.held_quasi_steady[k] = numerics::Bound::kUpper;
        if (g(3 + k) > 0.0) sol.held_quasi_steady[k] = numerics::Bound::kLower;
      }
    }
    return sol;
  }

  // Newton on the square system without bounds from z: the demand beyond the limits.
  SlowControl unconstrained_solution(const SlowControl& z) {
    numerics::NewtonSettings settings;
    settings.max_iterations = 2 * kPolishSteps;
    settings.tolerance = options_.position_tolerance_m;
    settings.finite_difference_step = kPolishDifferenceStep;
    settings.update = numerics::JacobianUpdate::kFresh;
    const auto out = numerics::solve_newton<4>(
        [&](const SlowControl& zz, bool) { return conditions(zz).equalities(); }, z, settings);
    return out.status == core::SolverStatus::kConverged ? out.x : SlowControl::Constant(NAN);
  }

  // The weighted error of one held interval, rho = (R(t_H) - R_target(t_H), tau (V(t_H) -
  // V_target(t_H)), w (extra-condition error)) at t_H = t0 + hold.horizon_s (the slow
  // control's acceleration held; looking past the interval keeps the hold from tilting toward
  // accelerations it cannot unwind in time), tau = 1 / drift_bandwidth (the velocity error
  // counts as the position error it makes one time constant later; without it the greedy
  // position-only objective trades all the speed for height), and the u_F_bar limits as
  // inequalities, with forward-difference Jacobians. SLSQP minimising 1/2 |rho|^2 on this is
  // the hold of one slow interval.
  struct HoldProblem final : numerics::SlsqpProblem {
    // Relative step 1e-10 in z or relative change 1e-14 of the error; enough evaluations for
    // the 4 unknowns to settle on their bounds.
    static constexpr numerics::SlsqpSettings kSettings{1e-10, 1e-10, 1e-14};
    static constexpr int kMaxEvaluations = 200;
    // A small pull toward the warm start picks one point where several leave the same error.
    static constexpr double kRegularisation = 1e-8;
    using Weighted = Eigen::Matrix<double, 7, 1>;

    explicit HoldProblem(SlowProblem& p) : problem(p), slsqp(4, 0, 6, *this, kSettings) {
      slsqp.set_max_evaluations(kMaxEvaluations);
    }
    SlowProblem& problem;
    numerics::Slsqp slsqp;
    struct Point {
      SlowControl z = SlowControl::Constant(NAN);
      Weighted rho = Weighted::Zero();
      Eigen::Matrix<double, 6, 1> limits = Eigen::Matrix<double, 6, 1>::Zero();
      bool has_jacobian = false;
    } at_point;
    Eigen::Matrix<double, 7, 4> rho_jacobian = Eigen::Matrix<double, 7, 4>::Zero();
    Eigen::Matrix<double, 6, 4> limits_jacobian = Eigen::Matrix<double, 6, 4>::Zero();

    void forget() { at_point.z.setConstant(NAN); }
    void evaluate(const SlowControl& z, Weighted& rho, Eigen::Matrix<double, 6, 1>& g) {
      const Conditions c = problem.conditions(z);
      rho = problem.held_error(c);
      g = problem.fast_limit_values(c.prediction.fast_controls_bar);
    }
    const Point& at(const double* x, bool with_jacobian) {
      const SlowControl z = Eigen::Map<const SlowControl>(x);
      if (at_point.z != z) {
        at_point.z = z;
        evaluate(z, at_point.rho, at_point.limits);
        at_point.has_jacobian = false;
      }
      if (with_jacobian && !at_point.has_jacobian) {
        for (int j = 0; j < 4; ++j) {
          SlowControl zp = z;
          const double h = 1e-7 * (1.0 + std::abs(z(j)));
          zp(j) += h;
          Weighted rho;
          Eigen::Matrix<double, 6, 1> g;
          evaluate(zp, rho, g);
          rho_jacobian.col(j) = (rho - at_point.rho) / h;
          limits_jacobian.col(j) = (g - at_point.limits) / h;
        }
        at_point.has_jacobian = true;
      }
      return at_point;
    }
    double objective(const double* x, double* grad) override {
      const Point& p = at(x, grad != nullptr);
      const SlowControl d = p.z - problem.guess_;
      if (grad) {
        Eigen::Map<Eigen::Matrix<double, 4, 1>> g(grad);
        g = rho_jacobian.transpose() * p.rho + kRegularisation * d;
      }
      const double value = 0.5 * p.rho.squaredNorm() + 0.5 * kRegularisation * d.squaredNorm();
      return std::isfinite(value) ? value : HUGE_VAL;
    }
    void equalities(const double*, double*, double*) override {}
    void inequalities(const double* x, double* values, double* jacobian) override {
      const Point& p = at(x, jacobian != nullptr);
      copy_out<6>(p.limits, limits_jacobian, values, jacobian);
    }
  };

  // rho of HoldProblem at the conditions c (m): at t0 + hold.horizon_s with the slow
  // control's acceleration at t0 held, or at t1 for a horizon up to Delta_t.
  Eigen::Matrix<double, 7, 1> held_error(const Conditions& c) const {
    Eigen::Matrix<double, 7, 1> rho;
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

  // SlsqpProblem. Objective: stay close to the warm start (the conditions are square, so this
  // only picks among solutions when several exist).
  double objective(const double* x, double* grad) override {
    double value = 0.0;
    for (int i = 0; i < 4; ++i) {
      const double d = x[i] - guess_(i);
      value += 0.5 * d * d;
      if (grad) grad[i] = d;
    }
    return value;
  }
  void equalities(const double* x, double* values, double* jacobian) override {
    copy_out<4>(evaluate(x, jacobian != nullptr).equalities, jacobians_.equality, values, jacobian);
  }
  void inequalities(const double* x, double* values, double* jacobian) override {
    copy_out<6>(evaluate(x, jacobian != nullptr).inequalities, jacobians_.inequality, values,
                jacobian);
  }

  sim::CountedDynamics<Model>& f_;
  TssOptions options_;
  Constraint constraint_;
  QuasiSteadyBalance<Model> balance_;
  numerics::Slsqp slsqp_;
  SlowStart start_;
  core::Vector3<double> target_position_;  // the interval's condition (as target_.position_I)
  SlowControl guess_;
  Cached cached_;
  SlowJacobians jacobians_;
  Gradients gradients_ = Gradients::kFiniteDifference;
  bool found_ = false;  // a point met the conditions; SLSQP was stopped there
  SlowControl found_z_ = SlowControl::Zero();
  Conditions found_conditions_;
  int evaluations_ = 0;
  std::optional<HoldProblem> hold_;  // its optimizer only once an interval needs it
  SlowTarget target_;                // of the interval being solved
};

}  // namespace tss::inverse
