// The Appendix's cubic-helix expansion: 4th-order accurate on a circular helix, exact
// rectilinear and hover branches, and the frame flip at an inflection point.
#include <gtest/gtest.h>

#include <cmath>

#include "tss/trajectory/frenet.hpp"

using namespace tss::trajectory;
using tss::core::Vector3;

namespace {

// Circular helix of radius a, pitch rate c, angular rate w: R = (a cos wt, a sin wt, c t).
TrajectoryPoint helix(double t, double a = 200.0, double w = 0.15, double c = -3.0) {
  TrajectoryPoint p;
  const double cs = std::cos(w * t), sn = std::sin(w * t);
  p.position << a * cs, a * sn, c * t;
  p.velocity << -a * w * sn, a * w * cs, c;
  p.acceleration << -a * w * w * cs, -a * w * w * sn, 0.0;
  p.jerk << a * w * w * w * sn, -a * w * w * w * cs, 0.0;
  return p;
}

}  // namespace

TEST(Frenet, CircularHelixInvariantsAreExact) {
  const double a = 200.0, w = 0.15, c = -3.0;
  const FrenetFrame f = frenet_frame(helix(1.0));
  ASSERT_EQ(f.branch, FrenetBranch::kHelix);
  const double denom = a * a + c * c / (w * w);
  EXPECT_NEAR(f.curvature, a / denom, 1e-12);
  EXPECT_NEAR(f.torsion, (c / w) / denom, 1e-12);
  EXPECT_NEAR(f.curvature_ds, 0.0, 1e-12);
  EXPECT_LT((f.L_IF.transpose() * f.L_IF - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

TEST(Frenet, PredictionErrorShrinksLikeDeltaTToTheFourth) {
  const TrajectoryPoint p0 = helix(0.0);
  double previous = 0.0;
  for (double dt : {2.0, 1.0, 0.5, 0.25}) {
    const auto pred = predict_cubic_helix(p0, dt);
    EXPECT_EQ(pred.branch, FrenetBranch::kHelix);
    const double error = (pred.position - helix(dt).position).norm();
    if (previous > 0.0) {
      const double order = std::log2(previous / error);
      EXPECT_GT(order, 3.8) << dt;
      EXPECT_LT(order, 4.6) << dt;
    }
    previous = error;
  }
}

TEST(Frenet, RectilinearBranchFollowsTheSpeedProfile) {
  TrajectoryPoint p;
  p.velocity << 30.0, 0.0, -2.0;
  p.acceleration = 0.5 * p.velocity.normalized();  // along the path only
  p.jerk = 0.1 * p.velocity.normalized();
  const auto pred = predict_cubic_helix(p, 2.0);
  EXPECT_EQ(pred.branch, FrenetBranch::kRectilinear);
  const double s = p.velocity.norm() * 2.0 + 0.5 * 4.0 / 2 + 0.1 * 8.0 / 6;
  EXPECT_LT((pred.position - s * p.velocity.normalized()).norm(), 1e-12);
}

TEST(Frenet, HoverBranchIsTheCubicTaylorExpansion) {
  TrajectoryPoint p;
  p.position << 1.0, 2.0, -100.0;
  p.acceleration << 0.0, 0.8, -0.1;
  p.jerk << 0.0, 0.2, 0.0;
  const auto pred = predict_cubic_helix(p, 0.5);
  EXPECT_EQ(pred.branch, FrenetBranch::kHover);
  const Vector3<double> expected = p.position + 0.125 * p.acceleration + (0.125 / 6) * p.jerk;
  EXPECT_LT((pred.position - expected).norm(), 1e-14);
}

TEST(Frenet, NormalFlipsAtAnInflectionPointWithoutLosingAccuracy) {
  // Planar S-curve: R_E = A sin(w t) at 30 m/s north; curvature changes sign at t = 0.
  const double A = 20.0, w = 0.4, V = 30.0;
  auto point = [&](double t) {
    TrajectoryPoint p;
    p.position << V * t, A * std::sin(w * t), -100.0;
    p.velocity << V, A * w * std::cos(w * t), 0.0;
    p.acceleration << 0.0, -A * w * w * std::sin(w * t), 0.0;
    p.jerk << 0.0, -A * w * w * w * std::cos(w * t), 0.0;
    return p;
  };
  const FrenetFrame before = frenet_frame(point(-1.0)), after = frenet_frame(point(1.0));
  ASSERT_EQ(before.branch, FrenetBranch::kHelix);
  ASSERT_EQ(after.branch, FrenetBranch::kHelix);
  EXPECT_LT(before.L_IF.col(1).dot(after.L_IF.col(1)), -0.99);  // normal turned over
  EXPECT_LT(before.L_IF.col(2).dot(after.L_IF.col(2)), -0.99);  // and the binormal with it
  for (double t0 : {-1.0, 1.0}) {
    const auto pred = predict_cubic_helix(point(t0), 0.25);
    EXPECT_LT((pred.position - point(t0 + 0.25).position).norm(), 1e-4) << t0;
  }
}
