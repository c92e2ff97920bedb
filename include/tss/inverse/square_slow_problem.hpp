#pragma once
// The square slow problem of one interval (paper Sec. II-III): the slow control z =
// (delta_C, phi, theta, psi) that meets the four conditions R(t1) = R_target and the extra
// condition exactly (SlowConditions), the collective within its range, the tilt and the heading
// change within their bounds, u_F_bar within its limits; SLSQP (numerics/slsqp.hpp) staying
// closest to the warm start, then a re-check of what it found.
//
// Cost: SLSQP gets the Jacobian of the conditions from the previous interval, kept up to date
// by Broyden's secant update (one residual evaluation per point instead of five for a forward
// difference), and stops as soon as a point meets the conditions far inside the tolerance.
// Where that does not converge quickly it restarts with forward-difference Jacobians.
#include <algorithm>
#include <cmath>
#include <string>

#include "tss/core/solver_status.hpp"
#include "tss/inverse/options.hpp"
#include "tss/inverse/slow_conditions.hpp"
#include "tss/inverse/slow_jacobians.hpp"
#include "tss/inverse/slow_solution.hpp"
#include "tss/model/model_concept.hpp"
#include "tss/numerics/slsqp.hpp"

namespace tss::inverse {

template <model::RotorcraftModel Model>
class SquareSlowProblem : private numerics::SlsqpProblem {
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
  // Newton steps that may polish a point SLSQP left just short of the tolerance.
  static constexpr int kPolishSteps = 4;

  SquareSlowProblem(SlowConditions<Model>& conditions, const TssOptions& options)
      : conditions_(conditions), options_(options), slsqp_(4, 4, 6, *this, kSlsqpSettings) {}

  // The optimizer holds a reference to this object.
  SquareSlowProblem(const SquareSlowProblem&) = delete;
  SquareSlowProblem& operator=(const SquareSlowProblem&) = delete;

  // The conditions met exactly from `start` toward target_position_I, warm-started at z_guess.
  SlowSolution solve(const SlowStart& start, const core::Vector3<double>& target_position_I,
                     double extra_target_rad, const SlowControl& z_guess) {
    conditions_.begin_interval(start, target_position_I, extra_target_rad, z_guess);
    cached_.values.z.setConstant(NAN);  // a new start and target: forget the cached point
    const auto& lim = conditions_.limits();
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
    At c = found_ ? found_conditions_ : conditions_.at(sol.z);
    if (c.position_error.norm() > options_.position_tolerance_m) {
      sol.z = conditions_.newton_from(sol.z, kPolishSteps).x;
      c = conditions_.at(sol.z);
    }
    record(c, sol);
    const bool finite = sol.z.allFinite() && sol.fast_controls_bar.allFinite() &&
                        std::isfinite(sol.position_residual_m);
    int violated = conditions_.violated(c.prediction.fast_controls_bar, sol.z(0));
    bool met = finite && meets_tolerances(sol);
    // SLSQP stopped against a limit without meeting the conditions (stop mode): whether that is
    // a saturation is for Newton on the conditions without the limits to say. A saturation is a
    // solution of the conditions that needs a control beyond its limit; a point that does not
    // meet them has diverged or stalled, whatever controls it implies, and says so.
    if (finite && !met && violated >= 0 && options_.saturation == SaturationMode::kStop) {
      const SlowControl z_free = conditions_.newton_from(sol.z, kDiagnosisSteps).x;
      if (z_free.allFinite()) {
        const At free = conditions_.at(z_free);
        SlowSolution trial = sol;
        trial.z = z_free;
        record(free, trial);
        if (trial.fast_controls_bar.allFinite() && meets_tolerances(trial)) {
          sol = trial;
          met = true;
          violated = conditions_.violated(free.prediction.fast_controls_bar, z_free(0));
        }
      }
    }
    sol.iterations = conditions_.evaluations();
    if (!finite) {
      sol.status = core::SolverStatus::kNonFinite;
    } else if (met) {
      sol.violated_control = violated;
      sol.status = violated < 0 ? core::SolverStatus::kConverged : core::SolverStatus::kSaturated;
    } else if (violated >= 0 && within_one_travel(sol)) {
      // No solution found, but the estimate lies beyond a limit by less than the control's own
      // travel: the limit binds (a model whose response ends at its stop has no solution beyond
      // it for Newton to find). Further out the estimate has diverged and says nothing.
      sol.violated_control = violated;
      sol.status = core::SolverStatus::kSaturated;
    } else {
      sol.status = core::SolverStatus::kMaxIterations;
    }
    return sol;
  }

 private:
  using At = typename SlowConditions<Model>::At;
  enum class Gradients { kSecant, kFiniteDifference };
  // Newton steps that decide whether an unconverged point against a limit is a saturation.
  static constexpr int kDiagnosisSteps = 10;

  static void record(const At& c, SlowSolution& sol) {
    sol.position_residual_m = c.position_error.norm();
    sol.extra_residual = c.extra;
    sol.fast_controls_bar = c.prediction.fast_controls_bar;
    sol.start_point = c.prediction.start_point;
  }
  // Every control of (collective, u_F_bar) within one travel of its range.
  bool within_one_travel(const SlowSolution& sol) const {
    const core::Control u = QuasiSteadyBalance<Model>::control_of(
        SlowControl(sol.z(0), 0, 0, 0), sol.fast_controls_bar);
    const auto& lim = conditions_.limits();
    for (int i = 0; i < core::kControlSize; ++i) {
      const double travel = lim.max(i) - lim.min(i);
      if (!(u(i) > lim.min(i) - travel && u(i) < lim.max(i) + travel)) return false;
    }
    return true;
  }
  bool meets_tolerances(const SlowSolution& sol) const {
    return sol.position_residual_m <= options_.position_tolerance_m &&
           std::abs(sol.extra_residual) < options_.extra_condition_tolerance_rad;
  }

  bool meets_conditions(const At& c, const SlowControl& z) const {
    return c.position_error.norm() <= kEarlyStopFraction * options_.position_tolerance_m &&
           std::abs(c.extra) <= kEarlyStopExtraRad &&
           conditions_.violated(c.prediction.fast_controls_bar, z(0)) < 0;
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
      const At c = conditions_.at(z);
      e.values = conditions_.values_of(z, c);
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
      jacobians_.compute(
          [&](const SlowControl& zp) { return conditions_.values_of(zp, conditions_.at(zp)); },
          e.values);
    }
    e.has_jacobian = with_jacobian;
    return e.values;
  }

  // SlsqpProblem. Objective: stay close to the warm start (the conditions are square, so this
  // only picks among solutions when several exist).
  double objective(const double* x, double* grad) override {
    const SlowControl& guess = conditions_.guess();
    double value = 0.0;
    for (int i = 0; i < 4; ++i) {
      const double d = x[i] - guess(i);
      value += 0.5 * d * d;
      if (grad) grad[i] = d;
    }
    return value;
  }
  void equalities(const double* x, double* values, double* jacobian) override {
    copy_to_slsqp<4>(evaluate(x, jacobian != nullptr).equalities, jacobians_.equality, values,
                     jacobian);
  }
  void inequalities(const double* x, double* values, double* jacobian) override {
    copy_to_slsqp<6>(evaluate(x, jacobian != nullptr).inequalities, jacobians_.inequality, values,
                     jacobian);
  }

  SlowConditions<Model>& conditions_;
  const TssOptions& options_;
  numerics::Slsqp slsqp_;
  Cached cached_;
  SlowJacobians jacobians_;  // carried from interval to interval
  Gradients gradients_ = Gradients::kFiniteDifference;
  bool found_ = false;  // a point met the conditions; SLSQP was stopped there
  SlowControl found_z_ = SlowControl::Zero();
  At found_conditions_;
};

}  // namespace tss::inverse
