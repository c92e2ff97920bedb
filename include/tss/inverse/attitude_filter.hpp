#pragma once
// Second-order filter of the attitude commands (paper Sec. III, fast timescale):
//   y_ddot = omega_n^2 (c(t) - y) - 2 zeta omega_n y_dot,
// so that the attitude the fast problem tracks has a smooth angular acceleration at the
// interval bounds. Its lag for a ramp is 2 zeta / omega_n; with `lead` the filter is fed the
// command that far ahead, c(t + 2 zeta / omega_n), which removes that lag (past the last
// computed node the command is extrapolated along its slope).
#include "tss/inverse/command_spline.hpp"

namespace tss::inverse {

class AttitudeFilter {
 public:
  AttitudeFilter(double omega_n_rad_s, double zeta, bool lead)
      : wn_(omega_n_rad_s), zeta_(zeta), lead_s_(lead ? 2.0 * zeta / omega_n_rad_s : 0.0) {}

  void reset(const core::Vector3<double>& attitude_rad) {
    y_ = attitude_rad;
    y_dot_.setZero();
  }
  const core::Vector3<double>& attitude() const { return y_; }
  const core::Vector3<double>& rate() const { return y_dot_; }

  // Advances from t0 to t1 with RK4 sub-steps no longer than 1/(4 omega_n).
  void advance(double t0, double t1, const CommandSpline& commands) {
    const int n = std::max(1, static_cast<int>(std::ceil((t1 - t0) * 4.0 * wn_)));
    const double h = (t1 - t0) / n;
    auto accel = [&](double t, const core::Vector3<double>& y, const core::Vector3<double>& yd) {
      const core::Vector3<double> c = commands.value(t + lead_s_).tail<3>();
      return core::Vector3<double>(wn_ * wn_ * (c - y) - 2.0 * zeta_ * wn_ * yd);
    };
    for (int k = 0; k < n; ++k) {
      const double t = t0 + k * h;
      const core::Vector3<double> k1v = y_dot_, k1a = accel(t, y_, y_dot_);
      const core::Vector3<double> k2v = y_dot_ + 0.5 * h * k1a;
      const core::Vector3<double> k2a = accel(t + 0.5 * h, y_ + 0.5 * h * k1v, k2v);
      const core::Vector3<double> k3v = y_dot_ + 0.5 * h * k2a;
      const core::Vector3<double> k3a = accel(t + 0.5 * h, y_ + 0.5 * h * k2v, k3v);
      const core::Vector3<double> k4v = y_dot_ + h * k3a;
      const core::Vector3<double> k4a = accel(t + h, y_ + h * k3v, k4v);
      y_ += (h / 6.0) * (k1v + 2 * k2v + 2 * k3v + k4v);
      y_dot_ += (h / 6.0) * (k1a + 2 * k2a + 2 * k3a + k4a);
    }
  }

 private:
  double wn_, zeta_, lead_s_;
  core::Vector3<double> y_ = core::Vector3<double>::Zero();
  core::Vector3<double> y_dot_ = core::Vector3<double>::Zero();
};

}  // namespace tss::inverse
