#pragma once
// Trim in straight and level flight by Newton's method on the full nonlinear model.
// Unknowns z = (phi, theta, psi, delta_A, delta_B, delta_C, delta_P); residuals: the six
// accelerations (V_dot_I, omega_dot_B) and one condition that fixes the heading freedom,
// zero sideslip (beta = beta_spec) in forward flight or psi = psi_spec (always at hover).
#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "tss/core/solver_status.hpp"
#include "tss/core/state.hpp"
#include "tss/model/linear_aero_model.hpp"
#include "tss/model/rigid_body.hpp"

namespace tss::model {

struct TrimRequest {
  double speed_mps = 0.0;
  double track_rad = 0.0;  // direction of the ground velocity, from north
  enum class Condition { kSideslip, kHeading } condition = Condition::kSideslip;
  double sideslip_rad = 0.0;
  double heading_rad = 0.0;
};

struct TrimOptions {
  int max_iterations = 30;
  double tolerance = 1e-11;  // infinity norm of the residuals
  double finite_difference_step = 1e-7;
};

struct TrimResult {
  core::SolverStatus status = core::SolverStatus::kMaxIterations;
  int iterations = 0;
  double residual_norm = 0.0;
  core::State state = core::State::Zero();
  core::Control control = core::Control::Zero();
  std::string message;
};

namespace detail {
using TrimVector = Eigen::Matrix<double, 7, 1>;

inline core::State trim_state(const TrimRequest& req, const TrimVector& z) {
  core::State x = core::State::Zero();
  x(core::kVN) = req.speed_mps * std::cos(req.track_rad);
  x(core::kVE) = req.speed_mps * std::sin(req.track_rad);
  x(core::kPhi) = z(0);
  x(core::kTheta) = z(1);
  x(core::kPsi) = z(2);
  return x;
}

template <typename Model>
TrimVector trim_residual(const Model& model, const TrimRequest& req, bool heading_condition,
                         const TrimVector& z) {
  const core::State x = trim_state(req, z);
  const core::State xdot = model.derivative(x, core::Control(z.tail<4>()));
  TrimVector r;
  r.head<3>() = core::velocity_I(xdot);
  r.segment<3>(3) = core::rates_B(xdot);
  if (heading_condition) {
    r(6) = z(2) - req.heading_rad;
  } else {
    r(6) = std::asin(velocity_B(x)(1) / req.speed_mps) - req.sideslip_rad;
  }
  return r;
}
}  // namespace detail

template <typename Model>
TrimResult trim(const Model& model, const TrimRequest& req, const FlightCondition& guess,
                const TrimOptions& options = {}) {
  using detail::TrimVector;
  const bool heading_condition =
      req.condition == TrimRequest::Condition::kHeading || req.speed_mps < 1e-6;
  TrimVector z;
  z << guess.phi_rad, guess.theta_rad, heading_condition ? req.heading_rad : req.track_rad,
      guess.controls;
  auto residual = [&](const TrimVector& zz) {
    return detail::trim_residual(model, req, heading_condition, zz);
  };

  TrimResult result;
  TrimVector r = residual(z);
  for (result.iterations = 0; result.iterations < options.max_iterations; ++result.iterations) {
    if (!r.allFinite()) {
      result.status = core::SolverStatus::kNonFinite;
      break;
    }
    if (r.lpNorm<Eigen::Infinity>() < options.tolerance) {
      result.status = core::SolverStatus::kConverged;
      break;
    }
    Eigen::Matrix<double, 7, 7> J;
    for (int j = 0; j < 7; ++j) {
      TrimVector zp = z, zm = z;
      zp(j) += options.finite_difference_step;
      zm(j) -= options.finite_difference_step;
      J.col(j) = (residual(zp) - residual(zm)) / (2.0 * options.finite_difference_step);
    }
    const Eigen::FullPivLU<Eigen::Matrix<double, 7, 7>> lu(J);
    if (!lu.isInvertible()) {
      result.status = core::SolverStatus::kSingular;
      break;
    }
    const TrimVector dz = lu.solve(r);
    // Damped step: halve until the residual decreases (the model is mildly nonlinear).
    double lambda = 1.0;
    TrimVector z_new = z - dz, r_new = residual(z_new);
    for (int k = 0; k < 10 && !(r_new.norm() < r.norm()); ++k) {
      lambda *= 0.5;
      z_new = z - lambda * dz;
      r_new = residual(z_new);
    }
    z = z_new;
    r = r_new;
  }
  result.residual_norm = r.lpNorm<Eigen::Infinity>();
  result.state = detail::trim_state(req, z);
  result.control = z.tail<4>();
  if (result.status == core::SolverStatus::kConverged) {
    const int bad = model.limits().first_violation(result.control);
    if (bad >= 0) {
      result.status = core::SolverStatus::kSaturated;
      result.message = std::string("trim needs ") + std::string(core::kControlNames[bad]) +
                       " outside its limits";
    } else {
      result.message = "trim converged";
    }
  } else if (result.message.empty()) {
    result.message = "trim did not converge: residual " + std::to_string(result.residual_norm);
  }
  return result;
}

}  // namespace tss::model

namespace tss::model {
// Trim starting from the model's own reference condition.
template <typename Model>
requires requires(const Model& m) { m.reference(); }
TrimResult trim(const Model& model, const TrimRequest& req, const TrimOptions& options = {}) {
  return trim(model, req, model.reference(), options);
}
}  // namespace tss::model
