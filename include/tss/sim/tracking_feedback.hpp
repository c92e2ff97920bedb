#pragma once
// A tracking feedback for flying an inverse solution in a simulator other than the model it was
// computed on (the user's own, or JSBSim's time stepping: docs/jsbsim.md's closed-loop replay).
// The solution's controls are the feed-forward, and a linear feedback acts on the error from the
// solution's own flight,
//   u(t) = u_ff(t) + K e(t),   e = x_ref(t) - x   (the 12 rigid-body states),
// with the velocity and position errors turned from north-east-down into the frame of the
// reference's heading relative to the heading K was designed at (one gain serves a turn) and
// the heading error wrapped to [-pi, pi). K (4 x 12, control units per state unit) is the
// parameter; tracking_gain() gives the discrete linear-quadratic regulator of a linearisation
// about a trim with Bryson weights (1 / acceptable error^2), the weights below. The feedback is
// not clamped: the caller sees where u leaves the control limits.
#include <Eigen/Dense>
#include <string>

#include "tss/core/state.hpp"
#include "tss/model/control_limits.hpp"

namespace tss::sim {

// The errors and control moves the regulator accepts (Bryson's rule); tighter numbers, stiffer
// loop. The defaults hold JSBSim's AH-1S within 1 m of the 30 m hurdle-hop and the slalom.
struct TrackingWeights {
  double position_m = 1.0;
  double velocity_mps = 1.0;
  double attitude_rad = 0.05;
  double rate_rad_s = 0.2;
  double control_fraction = 0.1;  // of each control's full range

  bool is_valid(std::string* why = nullptr) const;
};

struct TrackingFeedback {
  Eigen::Matrix<double, core::kControlSize, core::kRigidBodyStateSize> gain =
      Eigen::Matrix<double, core::kControlSize, core::kRigidBodyStateSize>::Zero();
  double design_heading_rad = 0.0;  // the heading of the linearisation K was designed at

  // K e for the state x and the reference x_ref (control units).
  core::Control correction(const core::StateVector<double, core::kRigidBodyStateSize>& x,
                           const core::StateVector<double, core::kRigidBodyStateSize>& x_ref) const;
};

// The regulator of x' = A x + B u (the rigid-body 12 x 12 and 12 x 4 of a linearisation about a
// trim at design_heading_rad), sampled every dt_s (the simulator's step). Throws
// std::invalid_argument for bad weights or sizes.
TrackingFeedback tracking_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                               const model::ControlLimits& limits, double design_heading_rad,
                               double dt_s, const TrackingWeights& weights = {});

}  // namespace tss::sim
