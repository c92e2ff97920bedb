#pragma once
// The slow (outer) problem of one interval [t0, t0 + Delta_t] (paper Sec. II-III):
// unknowns the augmented slow control z = (delta_C, phi, theta, psi), constant over the
// interval, with omega = 0 (eq. 9); the fast controls take their quasi-steady values
// u_F_bar(z) from zero angular acceleration (eq. 10; one Newton step is exact for the linear
// model, eq. 20) and their forces enter the translational equations (eq. 11). The position
// at the end of the interval comes from the cubic-helix expansion (eq. 18, Appendix) or from
// RK4 on eq. 11; the conditions R(t1) = R_target and the extra condition (sideslip or
// heading) are solved by NLopt LD_SLSQP with bounds, and re-checked after NLopt stops.
//
// Cost: SLSQP gets the Jacobian of the conditions from the previous interval, kept up to date
// by Broyden's secant update from the points it evaluates (one residual evaluation per point
// instead of five for a forward difference), and stops as soon as a point meets the conditions
// to 1e-9. Where that does not converge quickly it restarts with forward-difference Jacobians.
#include <algorithm>
#include <cmath>
#include <string>

#include "tss/core/solver_status.hpp"
#include "tss/inverse/command_spline.hpp"
#include "tss/inverse/nlopt_slsqp.hpp"
#include "tss/inverse/options.hpp"
#include "tss/model/linear_aero_model.hpp"
#include "tss/model/model_concept.hpp"
#include "tss/sim/counted_dynamics.hpp"
#include "tss/trajectory/frenet.hpp"

namespace tss::inverse {

struct SlowStart {
  core::Vector3<double> position_I;
  core::Vector3<double> velocity_I;
};

struct SlowSolution {
  core::SolverStatus status = core::SolverStatus::kMaxIterations;
  SlowControl z = SlowControl::Zero();      // (delta_C, phi, theta, psi)
  core::Vector3<double> fast_controls_bar;  // quasi-steady (delta_A, delta_B, delta_P)
  trajectory::TrajectoryPoint start_point;  // R, R_dot, R_ddot, R_dddot at t0 with z
  double position_residual_m = 0.0;
  double extra_residual = 0.0;
  int iterations = 0;         // objective/constraint evaluations by NLopt
  int violated_control = -1;  // role index when saturated
  std::string message;
};

template <model::RotorcraftModel Model>
class SlowProblem {
 public:
  SlowProblem(sim::CountedDynamics<Model>& dynamics, const TssOptions& options,
              const Constraint& constraint, const core::Control& trim_control)
      : f_(dynamics),
        options_(options),
        constraint_(constraint),
        trim_control_(trim_control),
        opt_(4) {
    const double equality_tol[4] = {1e-10, 1e-10, 1e-10, 1e-10};
    const double inequality_tol[6] = {1e-10, 1e-10, 1e-10, 1e-10, 1e-10, 1e-10};
    opt_.set_objective(&SlowProblem::objective, this);
    opt_.add_equalities(4, &SlowProblem::equalities, this, equality_tol);
    opt_.add_inequalities(6, &SlowProblem::fast_limits, this, inequality_tol);
    opt_.set_xtol_rel(1e-12);
  }

  // NLopt holds a pointer to this object.
  SlowProblem(const SlowProblem&) = delete;
  SlowProblem& operator=(const SlowProblem&) = delete;

  // Solves one interval from `start` so that R(t0 + Delta_t) = target; z_guess warm-starts.
  SlowSolution solve(const SlowStart& start, const core::Vector3<double>& target_position_I,
                     const SlowControl& z_guess) {
    start_ = start;
    target_ = target_position_I;
    guess_ = z_guess;
    evaluations_ = 0;
    evaluation_.z.setConstant(NAN);  // a new start and target: forget the cached point
    update_fast_jacobian(z_guess);

    const auto& lim = f_.model().limits();
    // Bounds: collective within its range; tilt below 80 deg, away from eq. 4's singularity.
    constexpr double kMaxTilt = 1.4;
    const double lower[4] = {lim.min(core::kDeltaC), -kMaxTilt, -kMaxTilt, z_guess(3) - 3.0};
    const double upper[4] = {lim.max(core::kDeltaC), kMaxTilt, kMaxTilt, z_guess(3) + 3.0};
    opt_.set_bounds(lower, upper);
    double z[4];  // NLopt rejects a start outside the bounds
    for (int i = 0; i < 4; ++i) z[i] = std::clamp(z_guess(i), lower[i], upper[i]);
    SlowSolution sol;
    // Secant Jacobians from the previous interval first; forward differences if that stalls.
    found_ = false;
    if (have_jacobian_) run_slsqp(z, Gradients::kSecant, kSecantEvaluations, sol);
    if (!found_) run_slsqp(z, Gradients::kFiniteDifference, options_.max_slow_iterations, sol);
    if (found_) {
      for (int i = 0; i < 4; ++i) z[i] = found_z_(i);
    }
    sol.z = Eigen::Map<const SlowControl>(z);
    // Accept only what the residuals say (polish by Newton on the square system if SLSQP
    // stopped just short).
    Residuals r = found_ ? found_residuals_ : residuals(sol.z);
    for (int k = 0; k < 4 && r.position.norm() > options_.position_tolerance_m; ++k) {
      newton_polish(sol.z);
      r = residuals(sol.z);
    }
    sol.iterations = evaluations_;
    sol.position_residual_m = r.position.norm();
    sol.extra_residual = r.extra;
    sol.fast_controls_bar = r.fast_controls;
    sol.start_point = r.point;
    sol.violated_control = violated(r.fast_controls, sol.z(0));
    if (sol.position_residual_m <= options_.position_tolerance_m && std::abs(r.extra) < 1e-6 &&
        sol.violated_control < 0) {
      sol.status = core::SolverStatus::kConverged;
    } else if (sol.violated_control >= 0) {
      sol.status = core::SolverStatus::kSaturated;
    } else if (!sol.z.allFinite()) {
      sol.status = core::SolverStatus::kNonFinite;
    }
    return sol;
  }

  // Evaluations SLSQP gets with secant Jacobians before it falls back to finite differences.
  static constexpr int kSecantEvaluations = 12;

  // Slow states at the end of the interval from `start` with the slow control z held.
  SlowStart predict_end(const SlowStart& start, const SlowControl& z) {
    start_ = start;
    target_.setZero();
    guess_ = z;
    evaluation_.z.setConstant(NAN);
    update_fast_jacobian(z);
    const Residuals r = residuals(z);
    return {r.end_position, r.end_velocity};
  }

  // Quasi-steady fast controls and translational acceleration at velocity V_I with the slow
  // control z and omega = 0.
  struct QuasiSteady {
    core::Vector3<double> fast_controls;
    core::Vector3<double> acceleration_I;
  };
  QuasiSteady quasi_steady(const core::Vector3<double>& velocity_I, const SlowControl& z) {
    core::State x = state_at(velocity_I, z);
    core::Control u = control_of(z, fast_guess_);
    core::State xdot = f_(x, u);
    for (int k = 0; k < 3 && core::rates_B(xdot).norm() > 1e-13; ++k) {
      const core::Vector3<double> step = fast_jacobian_lu_.solve(core::rates_B(xdot));
      u(core::kDeltaA) -= step(0);
      u(core::kDeltaB) -= step(1);
      u(core::kDeltaP) -= step(2);
      xdot = f_(x, u);
    }
    QuasiSteady q{{u(core::kDeltaA), u(core::kDeltaB), u(core::kDeltaP)}, core::velocity_I(xdot)};
    if (options_.neglect_fast_control_forces) {
      // The paper's Fig. 10 comparison: fast controls at trim in the force equations.
      const core::Control u_trim_fast =
          control_of(z, {trim_control_(core::kDeltaA), trim_control_(core::kDeltaB),
                         trim_control_(core::kDeltaP)});
      q.acceleration_I = core::velocity_I(f_(x, u_trim_fast));
    }
    return q;
  }

  static core::Control control_of(const SlowControl& z, const core::Vector3<double>& fast) {
    core::Control u;
    u << fast(0), fast(1), z(0), fast(2);
    return u;
  }

 private:
  struct Residuals {
    core::Vector3<double> position;
    core::Vector3<double> end_position, end_velocity;
    double extra = 0.0;
    core::Vector3<double> fast_controls;
    trajectory::TrajectoryPoint point;
  };

  core::State state_at(const core::Vector3<double>& velocity_I, const SlowControl& z) const {
    core::State x = core::State::Zero();
    core::velocity_I(x) = velocity_I;
    core::position_I(x) = start_.position_I;
    x(core::kPhi) = z(1);
    x(core::kTheta) = z(2);
    x(core::kPsi) = z(3);
    return x;
  }

  enum class Gradients { kSecant, kFiniteDifference };

  void run_slsqp(double* z, Gradients gradients, int max_evaluations, SlowSolution& sol) {
    gradients_ = gradients;
    previous_.z.setConstant(NAN);  // no secant pair across restarts
    opt_.set_maxeval(max_evaluations);
    double objective_value = 0.0;
    const nlopt_result status = opt_.optimize(z, objective_value);
    if (status < 0 && status != NLOPT_FORCED_STOP && status != NLOPT_ROUNDOFF_LIMITED)
      sol.message = "NLopt SLSQP status " + std::to_string(static_cast<int>(status));
  }

  // A point that meets the conditions a thousand times tighter than the solution is judged by
  // ends SLSQP's iterations: the system is square, so there is nothing left to optimise.
  bool meets_conditions(const Residuals& r, const SlowControl& z) const {
    return r.position.norm() <= 1e-3 * options_.position_tolerance_m && std::abs(r.extra) <= 1e-9 &&
           violated(r.fast_controls, z(0)) < 0;
  }

  void update_fast_jacobian(const SlowControl& z) {
    fast_guess_ << trim_control_(core::kDeltaA), trim_control_(core::kDeltaB),
        trim_control_(core::kDeltaP);
    const core::State x = state_at(start_.velocity_I, z);
    core::Matrix3<double> J;
    const double h = 1e-6;
    const core::Control u0 = control_of(z, fast_guess_);
    const core::Vector3<double> w0 = core::rates_B(f_(x, u0));
    for (int j = 0; j < 3; ++j) {
      core::Vector3<double> fast = fast_guess_;
      fast(j) += h;
      J.col(j) = (core::rates_B(f_(x, control_of(z, fast))) - w0) / h;
    }
    fast_jacobian_lu_.compute(J);
  }

  Residuals residuals(const SlowControl& z) {
    ++evaluations_;
    Residuals r;
    const QuasiSteady q0 = quasi_steady(start_.velocity_I, z);
    r.fast_controls = q0.fast_controls;
    r.point.position = start_.position_I;
    r.point.velocity = start_.velocity_I;
    r.point.acceleration = q0.acceleration_I;
    core::Vector3<double> end_position, end_velocity, mid_velocity;
    if (options_.predictor == SlowPredictor::kCubicHelix) {
      // Third derivative by differentiating eq. 11 along the flow: jerk = (d a / d V) a, by a
      // forward difference (exact to roundoff where a is affine in V, as for the linear-aero
      // model; O(eps |a|^2) otherwise).
      const double eps = 1e-3;
      const core::Vector3<double> ap =
          quasi_steady(start_.velocity_I + eps * q0.acceleration_I, z).acceleration_I;
      r.point.jerk = (ap - q0.acceleration_I) / eps;
      const auto end = trajectory::predict_cubic_helix(r.point, options_.slow_step_s);
      end_position = end.position;
      end_velocity = end.velocity;
      mid_velocity = trajectory::predict_cubic_helix(r.point, 0.5 * options_.slow_step_s).velocity;
    } else {
      integrate_rk4(z, end_position, end_velocity, mid_velocity);
    }
    r.end_position = end_position;
    r.end_velocity = end_velocity;
    r.position = end_position - target_;
    if (constraint_.kind == ExtraCondition::kHeading || mid_velocity.norm() < 1.0) {
      // Sideslip is undefined near hover: hold the heading there.
      const double psi_target =
          constraint_.kind == ExtraCondition::kHeading ? constraint_.value_rad : guess_(3);
      r.extra = z(3) - psi_target;
    } else {
      const core::Vector3<double> v_B = core::dcm_IB(z(1), z(2), z(3)).transpose() * mid_velocity;
      r.extra =
          std::asin(std::clamp(v_B(1) / mid_velocity.norm(), -1.0, 1.0)) - constraint_.value_rad;
    }
    return r;
  }

  // RK4 on the slow states (R, V) with the quasi-steady acceleration, step delta_eta.
  void integrate_rk4(const SlowControl& z, core::Vector3<double>& end_position,
                     core::Vector3<double>& end_velocity, core::Vector3<double>& mid_velocity) {
    const int n = std::max(
        1, static_cast<int>(std::lround(options_.slow_step_s / options_.integration_step_s)));
    const double h = options_.slow_step_s / n;
    core::Vector3<double> R = start_.position_I, V = start_.velocity_I;
    mid_velocity = V;
    for (int k = 0; k < n; ++k) {
      const core::Vector3<double> a1 = quasi_steady(V, z).acceleration_I;
      const core::Vector3<double> a2 = quasi_steady(V + 0.5 * h * a1, z).acceleration_I;
      const core::Vector3<double> a3 = quasi_steady(V + 0.5 * h * a2, z).acceleration_I;
      const core::Vector3<double> a4 = quasi_steady(V + h * a3, z).acceleration_I;
      R += h * V + (h * h / 6.0) * (a1 + a2 + a3);
      V += (h / 6.0) * (a1 + 2 * a2 + 2 * a3 + a4);
      if (2 * (k + 1) == n) mid_velocity = V;
    }
    end_position = R;
    end_velocity = V;
  }

  Eigen::Matrix<double, 4, 1> constraint_vector(const Residuals& r) const {
    return {r.position(0), r.position(1), r.position(2), r.extra};
  }

  void newton_polish(SlowControl& z) {
    const Residuals r0 = residuals(z);
    Eigen::Matrix<double, 4, 4> J;
    for (int j = 0; j < 4; ++j) {
      SlowControl zp = z;
      zp(j) += 1e-7;
      J.col(j) = (constraint_vector(residuals(zp)) - constraint_vector(r0)) / 1e-7;
    }
    z -= J.fullPivLu().solve(constraint_vector(r0));
  }

  int violated(const core::Vector3<double>& fast, double collective) const {
    const auto& lim = f_.model().limits();
    const core::Control u = control_of(SlowControl(collective, 0, 0, 0), fast);
    return lim.first_violation(u, 1e-9);
  }

  // NLopt callbacks. Objective: stay close to the warm start (the conditions are square, so
  // this only picks among solutions when several exist).
  static double objective(unsigned n, const double* x, double* grad, void* data) {
    auto* self = static_cast<SlowProblem*>(data);
    double value = 0.0;
    for (unsigned i = 0; i < n; ++i) {
      const double d = x[i] - self->guess_(i);
      value += 0.5 * d * d;
      if (grad) grad[i] = d;
    }
    return value;
  }

  // Equalities (R(t1) - target, extra condition) and inequalities (u_F_bar within limits) at
  // z, with their Jacobians when asked. NLopt asks for both at the same point, one after the
  // other: the second call is served from the cache, so each point costs one residual
  // evaluation (plus four for a forward-difference Jacobian).
  struct Evaluation {
    SlowControl z = SlowControl::Constant(NAN);
    bool has_jacobian = false;
    Eigen::Matrix<double, 4, 1> equalities = Eigen::Matrix<double, 4, 1>::Zero();
    Eigen::Matrix<double, 6, 1> inequalities = Eigen::Matrix<double, 6, 1>::Zero();
  };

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

  const Evaluation& evaluate(const double* x, bool with_jacobian) {
    const SlowControl z = Eigen::Map<const SlowControl>(x);
    Evaluation& e = evaluation_;
    if (e.z == z && (e.has_jacobian || !with_jacobian)) return e;
    if (e.z != z) {
      const Residuals r = residuals(z);
      e.z = z;
      e.has_jacobian = false;
      e.equalities = constraint_vector(r);
      e.inequalities = fast_limit_values(r.fast_controls);
      if (gradients_ == Gradients::kSecant) secant_update(e);
      if (meets_conditions(r, z)) {
        found_ = true;
        found_z_ = z;
        found_residuals_ = r;
        opt_.force_stop();
      }
    }
    if (with_jacobian && gradients_ == Gradients::kFiniteDifference) {
      for (int j = 0; j < 4; ++j) {
        SlowControl zp = z;
        const double h = 1e-7 * (1.0 + std::abs(z(j)));
        zp(j) += h;
        const Residuals rp = residuals(zp);
        equality_jacobian_.col(j) = (constraint_vector(rp) - e.equalities) / h;
        inequality_jacobian_.col(j) = (fast_limit_values(rp.fast_controls) - e.inequalities) / h;
      }
      have_jacobian_ = true;
    }
    e.has_jacobian = with_jacobian;
    return e;
  }

  // Broyden's update from the previous point SLSQP evaluated: the Jacobians change only
  // along the step, just enough to reproduce the observed change of the conditions.
  void secant_update(const Evaluation& e) {
    if (previous_.z.allFinite()) {
      const SlowControl dz = e.z - previous_.z;
      const double dz2 = dz.squaredNorm();
      if (dz2 > 1e-28) {
        equality_jacobian_ +=
            (e.equalities - previous_.equalities - equality_jacobian_ * dz) * dz.transpose() / dz2;
        inequality_jacobian_ +=
            (e.inequalities - previous_.inequalities - inequality_jacobian_ * dz) * dz.transpose() /
            dz2;
      }
    }
    previous_ = e;
  }

  // NLopt's gradient layout: grad[i * n + j] = d c_i / d x_j.
  template <int M>
  static void copy_out(const Eigen::Matrix<double, M, 1>& values,
                       const Eigen::Matrix<double, M, 4>& jacobian, double* result, double* grad) {
    for (int i = 0; i < M; ++i) result[i] = values(i);
    if (grad) {
      for (int i = 0; i < M; ++i)
        for (int j = 0; j < 4; ++j) grad[i * 4 + j] = jacobian(i, j);
    }
  }

  static void equalities(unsigned, double* result, unsigned, const double* x, double* grad,
                         void* data) {
    auto* self = static_cast<SlowProblem*>(data);
    const Evaluation& e = self->evaluate(x, grad != nullptr);
    copy_out<4>(e.equalities, self->equality_jacobian_, result, grad);
  }

  // u_F_bar within limits: (u - max, min - u) <= 0 for delta_A, delta_B, delta_P.
  static void fast_limits(unsigned, double* result, unsigned, const double* x, double* grad,
                          void* data) {
    auto* self = static_cast<SlowProblem*>(data);
    const Evaluation& e = self->evaluate(x, grad != nullptr);
    copy_out<6>(e.inequalities, self->inequality_jacobian_, result, grad);
  }

  sim::CountedDynamics<Model>& f_;
  TssOptions options_;
  Constraint constraint_;
  core::Control trim_control_;
  NloptSlsqp opt_;
  SlowStart start_;
  core::Vector3<double> target_;
  SlowControl guess_;
  core::Vector3<double> fast_guess_;
  Eigen::PartialPivLU<core::Matrix3<double>> fast_jacobian_lu_;
  Evaluation evaluation_, previous_;
  Gradients gradients_ = Gradients::kFiniteDifference;
  bool have_jacobian_ = false;  // the Jacobians below hold a previous interval's
  Eigen::Matrix<double, 4, 4> equality_jacobian_ = Eigen::Matrix<double, 4, 4>::Zero();
  Eigen::Matrix<double, 6, 4> inequality_jacobian_ = Eigen::Matrix<double, 6, 4>::Zero();
  bool found_ = false;  // a point met the conditions; SLSQP was stopped there
  SlowControl found_z_ = SlowControl::Zero();
  Residuals found_residuals_;
  int evaluations_ = 0;
};

// Compiled once in src/inverse/instantiations.cpp (TSS_NO_EXTERN_TEMPLATES: compile here).
#ifndef TSS_NO_EXTERN_TEMPLATES
extern template class SlowProblem<model::LinearAeroModel>;
#endif

}  // namespace tss::inverse
