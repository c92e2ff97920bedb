#pragma once
// The slow (outer) problem of one interval [t0, t0 + Delta_t] (paper Sec. II-III):
// unknowns the augmented slow control z = (delta_C, phi, theta, psi), constant over the
// interval, with omega = 0 (eq. 9); the fast controls take their quasi-steady values
// u_F_bar(z) from zero angular acceleration (eq. 10; one Newton step is exact for the linear
// model, eq. 20) and their forces enter the translational equations (eq. 11). The position
// at the end of the interval comes from the cubic-helix expansion (eq. 18, Appendix) or from
// RK4 on eq. 11; the conditions R(t1) = R_target and the extra condition (sideslip or
// heading) are solved by NLopt LD_SLSQP with bounds, and re-checked after NLopt stops.
#include <cmath>
#include <nlopt.hpp>
#include <string>
#include <vector>

#include "tss/core/solver_status.hpp"
#include "tss/inverse/command_spline.hpp"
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
        opt_(nlopt::LD_SLSQP, 4) {
    opt_.set_min_objective(&SlowProblem::objective, this);
    opt_.add_equality_mconstraint(&SlowProblem::equalities, this, std::vector<double>(4, 1e-10));
    opt_.add_inequality_mconstraint(&SlowProblem::fast_limits, this, std::vector<double>(6, 1e-10));
    opt_.set_xtol_rel(1e-12);
    opt_.set_maxeval(options.max_slow_iterations);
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
    update_fast_jacobian(z_guess);

    const auto& lim = f_.model().limits();
    // Bounds: collective within its range; tilt below 80 deg, away from eq. 4's singularity.
    constexpr double kMaxTilt = 1.4;
    opt_.set_lower_bounds({lim.min(core::kDeltaC), -kMaxTilt, -kMaxTilt, z_guess(3) - 3.0});
    opt_.set_upper_bounds({lim.max(core::kDeltaC), kMaxTilt, kMaxTilt, z_guess(3) + 3.0});
    std::vector<double> z(z_guess.data(), z_guess.data() + 4);
    for (int i = 0; i < 4; ++i) {  // NLopt rejects a start outside the bounds
      z[i] = std::clamp(z[i], opt_.get_lower_bounds()[i], opt_.get_upper_bounds()[i]);
    }
    SlowSolution sol;
    double objective_value = 0.0;
    try {
      opt_.optimize(z, objective_value);
    } catch (const std::exception& e) {
      sol.message = e.what();  // roundoff_limited and friends: re-checked below
    }
    sol.z = Eigen::Map<const SlowControl>(z.data());
    // SLSQP stops on small steps; accept only what the residuals say (polish by Newton on the
    // square system if SLSQP stopped just short).
    Residuals r = residuals(sol.z);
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

  // Slow states at the end of the interval from `start` with the slow control z held.
  SlowStart predict_end(const SlowStart& start, const SlowControl& z) {
    start_ = start;
    target_.setZero();
    guess_ = z;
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
      // Third derivative by differentiating eq. 11 along the flow: jerk = (d a / d V) a.
      const double eps = 1e-3;
      const core::Vector3<double> ap =
          quasi_steady(start_.velocity_I + eps * q0.acceleration_I, z).acceleration_I;
      const core::Vector3<double> am =
          quasi_steady(start_.velocity_I - eps * q0.acceleration_I, z).acceleration_I;
      r.point.jerk = (ap - am) / (2.0 * eps);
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

  static void equalities(unsigned m, double* result, unsigned n, const double* x, double* grad,
                         void* data) {
    auto* self = static_cast<SlowProblem*>(data);
    const SlowControl z = Eigen::Map<const SlowControl>(x);
    const Residuals r = self->residuals(z);
    const auto c = self->constraint_vector(r);
    for (unsigned i = 0; i < m; ++i) result[i] = c(i);
    if (grad) {
      for (unsigned j = 0; j < n; ++j) {
        SlowControl zp = z;
        const double h = 1e-7 * (1.0 + std::abs(z(j)));
        zp(j) += h;
        const auto cp = self->constraint_vector(self->residuals(zp));
        for (unsigned i = 0; i < m; ++i) grad[i * n + j] = (cp(i) - c(i)) / h;
      }
    }
  }

  // u_F_bar within limits: (u - max, min - u) <= 0 for delta_A, delta_B, delta_P.
  static void fast_limits(unsigned m, double* result, unsigned n, const double* x, double* grad,
                          void* data) {
    auto* self = static_cast<SlowProblem*>(data);
    const auto& lim = self->f_.model().limits();
    const SlowControl z = Eigen::Map<const SlowControl>(x);
    const int roles[3] = {core::kDeltaA, core::kDeltaB, core::kDeltaP};
    auto fill = [&](const core::Vector3<double>& fast, double* out) {
      for (int k = 0; k < 3; ++k) {
        out[k] = fast(k) - lim.max(roles[k]);
        out[3 + k] = lim.min(roles[k]) - fast(k);
      }
    };
    const core::Vector3<double> fast = self->quasi_steady(self->start_.velocity_I, z).fast_controls;
    fill(fast, result);
    if (grad) {
      double plus[6];
      for (unsigned j = 0; j < n; ++j) {
        SlowControl zp = z;
        const double h = 1e-7 * (1.0 + std::abs(z(j)));
        zp(j) += h;
        fill(self->quasi_steady(self->start_.velocity_I, zp).fast_controls, plus);
        for (unsigned i = 0; i < m; ++i) grad[i * n + j] = (plus[i] - result[i]) / h;
      }
    }
  }

  sim::CountedDynamics<Model>& f_;
  TssOptions options_;
  Constraint constraint_;
  core::Control trim_control_;
  nlopt::opt opt_;
  SlowStart start_;
  core::Vector3<double> target_;
  SlowControl guess_;
  core::Vector3<double> fast_guess_;
  Eigen::PartialPivLU<core::Matrix3<double>> fast_jacobian_lu_;
  int evaluations_ = 0;
};

// Compiled once in src/inverse/instantiations.cpp (TSS_NO_EXTERN_TEMPLATES: compile here).
#ifndef TSS_NO_EXTERN_TEMPLATES
extern template class SlowProblem<model::LinearAeroModel>;
#endif

}  // namespace tss::inverse
