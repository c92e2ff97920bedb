#pragma once
// Second-order filter of the attitude commands (paper Sec. III, fast timescale):
//   y_ddot = omega_n^2 (c(t) - y) - 2 zeta omega_n y_dot,
// so that the attitude the fast problem tracks has a smooth angular acceleration at the
// interval bounds. Its lag for a ramp is 2 zeta / omega_n; with `lead` the filter is fed the
// command that far ahead, c(t + 2 zeta / omega_n), which removes that lag (past the last
// computed node the command is extrapolated along its slope).
#include <algorithm>
#include <cmath>

#include "tss/inverse/command_spline.hpp"
#include "tss/numerics/rk4.hpp"

namespace tss::inverse {

class AttitudeFilter {
 public:
  AttitudeFilter(double omega_n_rad_s, double zeta, bool lead)
      : wn_(omega_n_rad_s), zeta_(zeta), lead_s_(lead ? 2.0 * zeta / omega_n_rad_s : 0.0) {}

  void reset(const core::Vector3<double>& attitude_rad) {
    y_.head<3>() = attitude_rad;
    y_.tail<3>().setZero();
  }
  core::Vector3<double> attitude() const { return y_.head<3>(); }
  core::Vector3<double> rate() const { return y_.tail<3>(); }

  // Advances from t0 to t1 with RK4 sub-steps no longer than 1/(4 omega_n).
  void advance(double t0, double t1, const CommandSpline& commands) {
    const int n = std::max(1, static_cast<int>(std::ceil((t1 - t0) * 4.0 * wn_)));
    const double h = (t1 - t0) / n;
    auto flow = [&](double t, const FilterState& s) {
      const core::Vector3<double> c = commands.value(t + lead_s_).tail<3>();
      FilterState ds;
      ds.head<3>() = s.tail<3>();
      ds.tail<3>() = wn_ * wn_ * (c - s.head<3>()) - 2.0 * zeta_ * wn_ * s.tail<3>();
      return ds;
    };
    for (int k = 0; k < n; ++k) y_ = numerics::rk4_step(flow, t0 + k * h, y_, h);
  }

 private:
  using FilterState = Eigen::Matrix<double, 6, 1>;  // (attitude, attitude rate)
  double wn_, zeta_, lead_s_;
  FilterState y_ = FilterState::Zero();
};

}  // namespace tss::inverse
