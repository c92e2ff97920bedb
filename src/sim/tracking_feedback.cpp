// The tracking feedback of a closed-loop replay (tss/sim/tracking_feedback.hpp).
#include "tss/sim/tracking_feedback.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "tss/hq/stabilizer.hpp"

namespace tss::sim {

bool TrackingWeights::is_valid(std::string* why) const {
  for (const auto& [name, value] :
       {std::pair{"position_m", position_m}, std::pair{"velocity_mps", velocity_mps},
        std::pair{"attitude_rad", attitude_rad}, std::pair{"rate_rad_s", rate_rad_s},
        std::pair{"control_fraction", control_fraction}}) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      if (why) *why = std::string(name) + ": must be positive and finite";
      return false;
    }
  }
  return true;
}

namespace {
double wrapped_rad(double angle) {
  const double two_pi = 2.0 * std::numbers::pi;
  return angle - two_pi * std::floor((angle + std::numbers::pi) / two_pi);
}
}  // namespace

core::Control TrackingFeedback::correction(
    const core::StateVector<double, core::kRigidBodyStateSize>& x,
    const core::StateVector<double, core::kRigidBodyStateSize>& x_ref) const {
  core::StateVector<double, core::kRigidBodyStateSize> e = x_ref - x;
  e(core::kPsi) = wrapped_rad(e(core::kPsi));
  // North-east errors into the design heading's frame: turned by -(psi_ref - psi_design).
  const double turn = -(x_ref(core::kPsi) - design_heading_rad);
  const double c = std::cos(turn), s = std::sin(turn);
  for (const auto& [north, east] :
       {std::pair{core::kVN, core::kVE}, std::pair{core::kRN, core::kRE}}) {
    const double n = e(north), east_error = e(east);
    e(north) = c * n - s * east_error;
    e(east) = s * n + c * east_error;
  }
  return gain * e;
}

TrackingFeedback tracking_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                               const model::ControlLimits& limits, double design_heading_rad,
                               double dt_s, const TrackingWeights& weights) {
  std::string why;
  if (!weights.is_valid(&why)) throw std::invalid_argument("tracking weights: " + why);
  constexpr int n = core::kRigidBodyStateSize;
  if (A.rows() < n || A.cols() < n || B.rows() < n || B.cols() != core::kControlSize)
    throw std::invalid_argument("tracking_gain: A must be at least 12 x 12 and B 12 x 4");
  if (!(dt_s > 0.0)) throw std::invalid_argument("tracking_gain: dt_s must be positive");
  const hq::StabilizerWeights w{.velocity_mps = weights.velocity_mps,
                                .rate_rad_s = weights.rate_rad_s,
                                .attitude_rad = weights.attitude_rad,
                                .position_m = weights.position_m,
                                .control_fraction = weights.control_fraction};
  TrackingFeedback f;
  f.gain = hq::stabilizing_gain(A.topLeftCorner(n, n), B.topRows(n), limits.max - limits.min, dt_s,
                                w);
  f.design_heading_rad = design_heading_rad;
  return f;
}

}  // namespace tss::sim
