#pragma once
// A trimmed reference flight condition and the aerodynamic derivatives about it.
#include <Eigen/Core>

#include "tss/core/rotation.hpp"
#include "tss/core/state.hpp"
#include "tss/model/trim_guess.hpp"

namespace tss::model {

// Rows of the derivative matrices: specific forces (N/kg) and inertia-coupled angular
// accelerations (rad/s^2, Padfield's 'primed' form) in body axes.
enum AeroRow : int { kFx = 0, kFy, kFz, kPdot, kQdot, kRdot, kAeroRows };
// Columns of the state derivatives: body velocity (m/s) and body rates (rad/s).
enum AeroStateColumn : int { kU = 0, kV, kW, kPc, kQc, kRc, kAeroStateColumns };

struct AeroDerivatives {
  Eigen::Matrix<double, kAeroRows, kAeroStateColumns> state =
      Eigen::Matrix<double, kAeroRows, kAeroStateColumns>::Zero();
  // Columns in role order (delta_A, delta_B, delta_C, delta_P).
  Eigen::Matrix<double, kAeroRows, core::kControlSize> control =
      Eigen::Matrix<double, kAeroRows, core::kControlSize>::Zero();
};

// Level, wings-level-in-sideslip (v_B = 0) trim at one airspeed.
struct FlightCondition {
  double speed_mps = 0.0;
  double phi_rad = 0.0;
  double theta_rad = 0.0;
  core::Vector3<double> velocity_B_mps = core::Vector3<double>::Zero();  // (u_e, 0, w_e)
  core::Control controls = core::Control::Zero();  // trim controls, native unit
  AeroDerivatives derivatives;
};

// The 12-state vector of steady flight at this condition, heading psi, at the origin.
inline core::State reference_state(const FlightCondition& fc, double psi_rad = 0.0) {
  core::State x = core::State::Zero();
  core::velocity_I(x) = core::dcm_IB(fc.phi_rad, fc.theta_rad, psi_rad) * fc.velocity_B_mps;
  x(core::kPhi) = fc.phi_rad;
  x(core::kTheta) = fc.theta_rad;
  x(core::kPsi) = psi_rad;
  return x;
}

// A tabulated trim as the starting point of trim() (12-state models).
inline TrimGuess<core::kRigidBodyStateSize> trim_guess_of(const FlightCondition& fc) {
  TrimGuess<core::kRigidBodyStateSize> guess;
  guess.phi_rad = fc.phi_rad;
  guess.theta_rad = fc.theta_rad;
  guess.controls = fc.controls;
  return guess;
}

// Linear blend (1 - s) * a + s * b of every field; s in [0, 1].
inline FlightCondition interpolate(const FlightCondition& a, const FlightCondition& b, double s) {
  auto mix = [s](const auto& lo, const auto& hi) { return (1.0 - s) * lo + s * hi; };
  FlightCondition c;
  c.speed_mps = mix(a.speed_mps, b.speed_mps);
  c.phi_rad = mix(a.phi_rad, b.phi_rad);
  c.theta_rad = mix(a.theta_rad, b.theta_rad);
  c.velocity_B_mps = mix(a.velocity_B_mps, b.velocity_B_mps);
  c.controls = mix(a.controls, b.controls);
  c.derivatives.state = mix(a.derivatives.state, b.derivatives.state);
  c.derivatives.control = mix(a.derivatives.control, b.derivatives.control);
  return c;
}

// How a model tabulated at flight conditions is taken about a requested speed (a model that
// holds at every speed ignores it).
enum class ConditionSelection {
  kNearest,      // the tabulated speed nearest to the requested one (default)
  kInterpolate,  // linear interpolation of derivatives and trim between tabulated speeds
};

}  // namespace tss::model
