#pragma once
// Trim in straight and level flight by Newton's method on the model's own derivative, for any
// model of the concept. Unknowns z = (phi, theta, psi, delta_A, delta_B, delta_C, delta_P,
// the model's internal states); residuals: the six accelerations (V_dot_I, omega_dot_B), one
// condition that fixes the heading freedom (zero or given sideslip in forward flight, given
// heading at hover or when asked), and the derivatives of the internal states. The Euler-angle
// derivatives vanish with the rates, which level flight holds at zero; the position
// derivative is the prescribed velocity.
#include <Eigen/Dense>
#include <cmath>
#include <optional>
#include <string>

#include "tss/core/extra_condition.hpp"
#include "tss/core/solver_status.hpp"
#include "tss/core/state.hpp"
#include "tss/model/environment_support.hpp"
#include "tss/model/model_concept.hpp"
#include "tss/model/rigid_body.hpp"
#include "tss/model/trim_guess.hpp"
#include "tss/numerics/newton.hpp"

namespace tss::model {

struct TrimRequest {
  using Condition = core::ExtraCondition;
  double speed_mps = 0.0;
  double track_rad = 0.0;  // direction of the ground velocity, from north
  Condition condition = Condition::kSideslip;
  double sideslip_rad = 0.0;
  double heading_rad = 0.0;
  // Where the aircraft is (north-east-down, m): the trim is an equilibrium there, for a model
  // whose derivative reads its position (an altitude of its own, as JSBSim's); R_D = 0 is the
  // origin's altitude.
  core::Vector3<double> position_NED_m = core::Vector3<double>::Zero();
  // The air the trim is in (a steady wind over the point, the density at altitude, the height
  // above the ground); none: calm ISA sea-level air. The speed and track stay over the ground
  // and the sideslip is relative to the air.
  std::optional<env::LocalAir> air = std::nullopt;

  core::Vector3<double> wind_I_mps() const {
    return air ? air->wind_I_mps : core::Vector3<double>::Zero();
  }
  double airspeed_mps() const {
    const core::Vector3<double> v(speed_mps * std::cos(track_rad), speed_mps * std::sin(track_rad),
                                  0.0);
    return (v - wind_I_mps()).norm();
  }
};

struct TrimOptions {
  int max_iterations = 30;
  double tolerance = 1e-11;  // infinity norm of the residuals
  double finite_difference_step = 1e-7;
};

template <int StateSize>
struct BasicTrimResult {
  core::SolverStatus status = core::SolverStatus::kMaxIterations;
  int iterations = 0;
  double residual_norm = 0.0;
  core::StateVector<double, StateSize> state = core::StateVector<double, StateSize>::Zero();
  core::Control control = core::Control::Zero();
  std::string message;
};
using TrimResult = BasicTrimResult<core::kRigidBodyStateSize>;

// The same result with only the 12 rigid-body states (for reports that do not know the model).
template <int StateSize>
TrimResult rigid_body_part(const BasicTrimResult<StateSize>& t) {
  TrimResult r;
  r.status = t.status;
  r.iterations = t.iterations;
  r.residual_norm = t.residual_norm;
  r.state = t.state.template head<core::kRigidBodyStateSize>();
  r.control = t.control;
  r.message = t.message;
  return r;
}

namespace detail {
template <int StateSize>
using TrimVector = Eigen::Matrix<double, 7 + StateSize - core::kRigidBodyStateSize, 1>;

template <int StateSize>
core::StateVector<double, StateSize> trim_state(const TrimRequest& req,
                                                const TrimVector<StateSize>& z) {
  core::StateVector<double, StateSize> x = core::StateVector<double, StateSize>::Zero();
  core::position_I(x) = req.position_NED_m;
  x(core::kVN) = req.speed_mps * std::cos(req.track_rad);
  x(core::kVE) = req.speed_mps * std::sin(req.track_rad);
  x(core::kPhi) = z(0);
  x(core::kTheta) = z(1);
  x(core::kPsi) = z(2);
  x.template tail<StateSize - core::kRigidBodyStateSize>() =
      z.template tail<StateSize - core::kRigidBodyStateSize>();
  return x;
}

// Direction of the velocity relative to the air, from north (the ground track in calm air).
inline double air_track_rad(const TrimRequest& req) {
  if (!req.air) return req.track_rad;
  const core::Vector3<double> v(req.speed_mps * std::cos(req.track_rad),
                                req.speed_mps * std::sin(req.track_rad), 0.0);
  const core::Vector3<double> v_air = v - req.air->wind_I_mps;
  return std::atan2(v_air(1), v_air(0));
}

// Sideslip is undefined at rest relative to the air: the heading is held there.
inline bool holds_heading(const TrimRequest& req) {
  if (req.condition == core::ExtraCondition::kHeading) return true;
  return req.air ? req.airspeed_mps() < 1e-6 : req.speed_mps < 1e-6;
}
}  // namespace detail

// The trim residuals at z (exposed for tests).
template <RotorcraftModel Model>
detail::TrimVector<Model::kStateSize> trim_residual(
    const Model& model, const TrimRequest& req, const detail::TrimVector<Model::kStateSize>& z) {
  constexpr int N = Model::kStateSize, kInternal = N - core::kRigidBodyStateSize;
  const StateOf<Model> x = detail::trim_state<N>(req, z);
  const core::Control u(z.template segment<4>(3));
  const StateOf<Model> xdot =
      req.air ? derivative_in_air(model, x, u, *req.air) : model.derivative(x, u);
  detail::TrimVector<N> r;
  r.template head<3>() = core::velocity_I(xdot);
  r.template segment<3>(3) = core::rates_B(xdot);
  r(6) = detail::holds_heading(req)
             ? z(2) - req.heading_rad
             : (req.air ? sideslip_in_wind_rad(x, req.air->wind_I_mps) : sideslip_rad(x)) -
                   req.sideslip_rad;
  r.template tail<kInternal>() = xdot.template tail<kInternal>();
  return r;
}

template <RotorcraftModel Model>
BasicTrimResult<Model::kStateSize> trim(const Model& model, const TrimRequest& req,
                                        const TrimGuess<Model::kStateSize>& guess,
                                        const TrimOptions& options = {}) {
  constexpr int N = Model::kStateSize;
  using Vector = detail::TrimVector<N>;
  Vector z;
  z.template head<7>() << guess.phi_rad, guess.theta_rad,
      detail::holds_heading(req) ? req.heading_rad : detail::air_track_rad(req), guess.controls;
  z.template tail<N - core::kRigidBodyStateSize>() = guess.internal;

  numerics::NewtonSettings settings;
  settings.max_iterations = options.max_iterations;
  settings.tolerance = options.tolerance;
  settings.finite_difference_step = options.finite_difference_step;
  settings.difference = numerics::FiniteDifference::kCentral;
  settings.update = numerics::JacobianUpdate::kFresh;
  settings.max_backtracks = 10;  // the model may be strongly nonlinear away from trim
  const auto outcome = numerics::solve_newton<Vector::RowsAtCompileTime>(
      [&](const Vector& zz, bool) { return trim_residual(model, req, zz); }, z, settings);

  BasicTrimResult<N> result;
  result.status = outcome.status;
  result.iterations = outcome.iterations;
  result.residual_norm = outcome.residual.template lpNorm<Eigen::Infinity>();
  result.state = detail::trim_state<N>(req, outcome.x);
  result.control = outcome.x.template segment<4>(3);
  if (result.status == core::SolverStatus::kConverged) {
    const int bad = model.limits().first_violation(result.control);
    if (bad >= 0) {
      result.status = core::SolverStatus::kSaturated;
      result.message = std::string("trim needs ") + std::string(core::kControlNames[bad]) +
                       " outside its limits";
    } else {
      result.message = "trim converged";
    }
  } else {
    result.message = "trim did not converge (" + std::string(core::to_string(result.status)) +
                     "): residual " + std::to_string(result.residual_norm) +
                     " (from the model's initial_trim_guess, or level attitude and mid-range "
                     "controls for a model without one: a start nearer the trim may converge)";
  }
  return result;
}

// The starting point: the model's own guess if it offers one, else level attitude,
// mid-range controls and zero internal states.
template <RotorcraftModel Model>
TrimGuess<Model::kStateSize> default_trim_guess(const Model& model, double speed_mps) {
  if constexpr (requires { model.initial_trim_guess(speed_mps); }) {
    return model.initial_trim_guess(speed_mps);
  } else {
    TrimGuess<Model::kStateSize> guess;
    guess.controls = 0.5 * (model.limits().min + model.limits().max);
    return guess;
  }
}

template <RotorcraftModel Model>
BasicTrimResult<Model::kStateSize> trim(const Model& model, const TrimRequest& req,
                                        const TrimOptions& options = {}) {
  return trim(model, req, default_trim_guess(model, req.speed_mps), options);
}

}  // namespace tss::model
