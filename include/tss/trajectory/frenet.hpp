#pragma once
// The paper's Appendix: the c.g. path near t0 as a cubic helix in the Frenet triad,
//   xi(s) = (s - s^3 k1^2/6,  s^2 k1/2 + s^3 k1'/6,  s^3 k1 k2/6),
//   s(tau) = V tau + V_dot tau^2/2 + V_ddot tau^3/6,   R(t0 + tau) = R0 + L_IF xi(s),
// with the rectilinear branch R = R0 + (R_dot/V) s. At hover the helix expansion breaks down
// (k1 s grows like |a| tau / V); there we use the cubic Taylor expansion
// R0 + R_dot tau + R_ddot tau^2/2 + R_dddot tau^3/6, which the helix matches to third order.
// (The paper writes R = R0 for hover; with that branch a helicopter at rest could never be
// predicted to move, and the side-step from hover could not start.)
#include <cmath>

#include "tss/trajectory/desired_trajectory.hpp"

namespace tss::trajectory {

enum class FrenetBranch { kHelix, kRectilinear, kHover };

struct FrenetOptions {
  double hover_speed_mps = 0.5;         // below: hover branch
  double min_normal_accel_mps2 = 1e-9;  // |n| below: rectilinear branch
};

struct FrenetFrame {
  core::Matrix3<double> L_IF = core::Matrix3<double>::Identity();  // columns t, n, b
  double speed = 0.0, speed_dot = 0.0, speed_ddot = 0.0;
  double curvature = 0.0, curvature_ds = 0.0, torsion = 0.0;  // k1 (1/m), dk1/ds, k2 (1/m)
  FrenetBranch branch = FrenetBranch::kHover;
};

// Frame and path invariants from R_dot, R_ddot, R_dddot at t0.
inline FrenetFrame frenet_frame(const TrajectoryPoint& p, const FrenetOptions& opt = {}) {
  FrenetFrame f;
  const auto& v = p.velocity;
  const auto& a = p.acceleration;
  const auto& j = p.jerk;
  f.speed = v.norm();
  if (f.speed < opt.hover_speed_mps) return f;
  const double V = f.speed;
  f.speed_dot = v.dot(a) / V;
  f.speed_ddot = (a.squaredNorm() + v.dot(j) - f.speed_dot * f.speed_dot) / V;
  const core::Vector3<double> n = a - v * (f.speed_dot / V);
  const double n_norm = n.norm();
  const core::Vector3<double> tangent = v / V;
  if (n_norm < opt.min_normal_accel_mps2) {
    f.branch = FrenetBranch::kRectilinear;
    f.L_IF.col(0) = tangent;
    return f;
  }
  f.branch = FrenetBranch::kHelix;
  f.L_IF.col(0) = tangent;
  f.L_IF.col(1) = n / n_norm;
  f.L_IF.col(2) = v.cross(n) / (V * n_norm);
  const core::Vector3<double> c = v.cross(a), c_dot = v.cross(j);
  const double c_norm = c.norm();  // = V |n|
  f.curvature = c_norm / (V * V * V);
  const double curvature_dot =
      c.dot(c_dot) / (c_norm * V * V * V) - 3.0 * f.curvature * f.speed_dot / V;
  f.curvature_ds = curvature_dot / V;
  f.torsion = v.dot(a.cross(j)) / (c_norm * c_norm);
  return f;
}

struct PathPrediction {
  core::Vector3<double> position;
  core::Vector3<double> velocity;
  FrenetBranch branch;
};

// The cubic Taylor expansion in time, R0 + R_dot tau + R_ddot tau^2/2 + R_dddot tau^3/6: the
// helix's hover branch, used everywhere. Third order like the helix, but with no branch and no
// series in the arc length, whose radius of convergence V / |a| shrinks to 0 at hover.
inline PathPrediction predict_cubic_taylor(const TrajectoryPoint& p, double tau) {
  return {p.position + tau * p.velocity + (tau * tau / 2) * p.acceleration +
              (tau * tau * tau / 6) * p.jerk,
          p.velocity + tau * p.acceleration + (tau * tau / 2) * p.jerk, FrenetBranch::kHover};
}

inline PathPrediction predict_cubic_helix(const TrajectoryPoint& p, double tau,
                                          const FrenetOptions& opt = {}) {
  const FrenetFrame f = frenet_frame(p, opt);
  if (f.branch == FrenetBranch::kHover) return predict_cubic_taylor(p, tau);
  const double s = f.speed * tau + f.speed_dot * tau * tau / 2 + f.speed_ddot * tau * tau * tau / 6;
  const double s_dot = f.speed + f.speed_dot * tau + f.speed_ddot * tau * tau / 2;
  if (f.branch == FrenetBranch::kRectilinear) {
    return {p.position + f.L_IF.col(0) * s, f.L_IF.col(0) * s_dot, f.branch};
  }
  const double k1 = f.curvature, k1s = f.curvature_ds, k2 = f.torsion;
  const core::Vector3<double> xi(s - s * s * s * k1 * k1 / 6, s * s * k1 / 2 + s * s * s * k1s / 6,
                                 s * s * s * k1 * k2 / 6);
  const core::Vector3<double> xi_s(1 - s * s * k1 * k1 / 2, s * k1 + s * s * k1s / 2,
                                   s * s * k1 * k2 / 2);
  return {p.position + f.L_IF * xi, f.L_IF * xi_s * s_dot, f.branch};
}

}  // namespace tss::trajectory
