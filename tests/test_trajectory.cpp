// Desired trajectories: the paper's formulas, derivatives against finite differences, and
// the speed-defined kinds that integrate R_N.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tss/trajectory/cubic_spline.hpp"
#include "tss/trajectory/expression_function.hpp"
#include "tss/trajectory/maneuvers.hpp"

using namespace tss::trajectory;
using std::numbers::pi;

namespace {

// Each derivative equals the central difference of the one below it.
void expect_consistent_derivatives(const DesiredTrajectory& traj, double t, double tol) {
  const double h = 1e-4;
  const TrajectoryPoint p = traj.at(t), a = traj.at(t + h), b = traj.at(t - h);
  EXPECT_LT(((a.position - b.position) / (2 * h) - p.velocity).norm(), tol) << "t = " << t;
  EXPECT_LT(((a.velocity - b.velocity) / (2 * h) - p.acceleration).norm(), tol) << "t = " << t;
  EXPECT_LT(((a.acceleration - b.acceleration) / (2 * h) - p.jerk).norm(), tol) << "t = " << t;
}

}  // namespace

TEST(Trajectory, HurdleHopIsThePapersFormulaAtConstantSpeed) {
  const auto traj = make_trajectory(HurdleHop{});
  EXPECT_DOUBLE_EQ(traj->duration_s(), 30.0);
  for (double t : {0.0, 0.5, 3.0, 7.7, 11.0, 15.2, 20.9, 25.0}) {
    const double expected_down = (t <= 1 || t >= 21)
                                     ? -100.0
                                     : -100.0 - 2.5 * (8 + std::cos(6 * pi * (t - 1) / 20) -
                                                       9 * std::cos(2 * pi * (t - 1) / 20));
    const auto p = traj->at(t);
    EXPECT_NEAR(p.position(2), expected_down, 1e-12) << t;
    EXPECT_NEAR(p.position(1), 0.0, 1e-15);
    EXPECT_NEAR(p.velocity.norm(), 30.0, 1e-12) << t;
    expect_consistent_derivatives(*traj, t + 0.013, 1e-5);
  }
  EXPECT_NEAR(traj->at(11.0).position(2), -140.0, 1e-12);  // the 40 m hop
  // R_N is the integral of sqrt(V^2 - V_D^2): check against an independent trapezoid rule.
  double north = 0.0;
  const double h = 1e-3;
  for (double t = 0.0; t < 30.0 - 1e-12; t += h) {
    const double a = traj->at(t).velocity(2), b = traj->at(t + h).velocity(2);
    north += 0.5 * h * (std::sqrt(900.0 - a * a) + std::sqrt(900.0 - b * b));
  }
  EXPECT_NEAR(traj->at(30.0).position(0), north, 1e-5);
  EXPECT_LT(north, 895.0);  // the climb costs ground distance
}

TEST(Trajectory, SlalomIsThePapersFormula) {
  const auto traj = make_trajectory(Slalom{});
  const double k = 50.0 / (27 * std::sqrt(3.0));
  for (double t : {4.0, 6.0, 12.5, 20.0, 34.0, 36.0}) {
    const double tau = t - 5;
    const double expected = (t <= 5 || t >= 35) ? 0.0
                                                : k * (32 * std::sin(2 * pi * tau / 30) -
                                                       20 * std::sin(4 * pi * tau / 30) +
                                                       2 * std::sin(8 * pi * tau / 30));
    EXPECT_NEAR(traj->at(t).position(1), expected, 1e-12) << t;
    EXPECT_NEAR(traj->at(t).velocity.norm(), 30.0, 1e-12);
    expect_consistent_derivatives(*traj, t + 0.01, 1e-5);
  }
  // The formula's overall width is exactly 100 m (+-50 m). Over the 865 m flown north
  // that is an aspect ratio of 0.116; the paper quotes 0.118.
  double east_max = 0, east_min = 0;
  for (double t = 5; t <= 35; t += 0.001) {
    east_max = std::max(east_max, traj->at(t).position(1));
    east_min = std::min(east_min, traj->at(t).position(1));
  }
  EXPECT_NEAR(east_max, 50.0, 1e-5);
  EXPECT_NEAR(east_min, -50.0, 1e-5);
  const double length = traj->at(35).position(0) - traj->at(5).position(0);
  EXPECT_NEAR((east_max - east_min) / length, 0.118, 0.003);
}

TEST(Trajectory, SideStepMoves15MetresEastFromHover) {
  const auto traj = make_trajectory(SideStep{});
  EXPECT_EQ(traj->at(0.0).velocity.norm(), 0.0);
  EXPECT_NEAR(traj->at(6.0).position(1), 7.5, 1e-12);  // half-way at mid-time
  EXPECT_NEAR(traj->at(11.0).position(1), 15.0, 1e-12);
  EXPECT_NEAR(traj->at(14.0).position(1), 15.0, 1e-12);
  for (double t : {1.2, 4.0, 10.5}) expect_consistent_derivatives(*traj, t, 1e-5);
}

TEST(Trajectory, TurnsReverseTheTrackWhileAcceleratingTo40) {
  for (auto dir : {Turn::Direction::kLeft, Turn::Direction::kRight}) {
    Turn turn;
    turn.direction = dir;
    turn.turn_duration_s = 20.0;
    const auto traj = make_trajectory(turn);
    EXPECT_DOUBLE_EQ(traj->duration_s(), 27.5);
    // Steady for 2.5 s.
    EXPECT_NEAR(traj->at(2.4).velocity(0), 30.0, 1e-12);
    EXPECT_NEAR(traj->at(2.4).acceleration.norm(), 0.0, 1e-12);
    const auto end = traj->at(27.0);
    EXPECT_NEAR(end.velocity(0), -40.0, 1e-9);
    EXPECT_NEAR(end.velocity(1), 0.0, 1e-9);
    EXPECT_NEAR(end.position(2), -100.0, 1e-12);
    // Left: the aircraft ends up west of its start line.
    const double east = traj->at(22.5).position(1);
    EXPECT_TRUE(dir == Turn::Direction::kLeft ? east < -100.0 : east > 100.0) << east;
    for (double t : {3.0, 8.0, 12.5, 20.0}) expect_consistent_derivatives(*traj, t, 1e-4);
  }
}

TEST(Trajectory, ExpressionMatchesTheBuiltinHurdleHop) {
  auto speed = std::make_shared<ExpressionFunction>("30");
  auto east = std::make_shared<ExpressionFunction>("0");
  auto down = std::make_shared<ExpressionFunction>(
      "t <= 1 || t >= 21 ? -100 : -100 - 2.5*(8 + cos(0.3*pi*(t-1)) - 9*cos(0.1*pi*(t-1)))");
  const SpeedEastDownTrajectory expr(speed, east, down, 30.0);
  const auto builtin = make_trajectory(HurdleHop{});
  for (double t : {0.5, 5.0, 11.3, 18.0, 29.0}) {
    const auto a = expr.at(t), b = builtin->at(t);
    // Derivatives by 5 ms central differences: O(h^2) errors, integrated into R_N.
    EXPECT_NEAR((a.position - b.position).norm(), 0.0, 1e-4) << t;
    EXPECT_NEAR((a.velocity - b.velocity).norm(), 0.0, 1e-4) << t;
    EXPECT_NEAR((a.acceleration - b.acceleration).norm(), 0.0, 1e-4) << t;
    EXPECT_NEAR((a.jerk - b.jerk).norm(), 0.0, 1e-3) << t;
  }
}

TEST(Trajectory, ExpressionSyntaxErrorGivesThePosition) {
  try {
    ExpressionFunction f("sin(t");
    FAIL();
  } catch (const ExpressionError& e) {
    EXPECT_GT(e.position(), 0);
  }
}

TEST(Trajectory, CubicSplineInterpolatesAndIsTwiceContinuous) {
  std::vector<double> t, y;
  for (int k = 0; k <= 40; ++k) {
    t.push_back(0.25 * k);
    y.push_back(std::sin(0.25 * k));
  }
  const CubicSpline s(t, y);
  for (double x : {0.3, 2.0, 5.55, 9.1}) {
    EXPECT_NEAR(s.eval(x).value, std::sin(x), 2e-4);
    EXPECT_NEAR(s.eval(x).d1, std::cos(x), 3e-3);
  }
  // C2 across a knot.
  EXPECT_NEAR(s.eval(5.0 - 1e-9).d2, s.eval(5.0 + 1e-9).d2, 1e-6);
}

// A table of straight flight must start and end in straight flight: the ends carry the
// table's slope, and beyond them the spline goes straight on (the solvers look past the end).
TEST(Trajectory, CubicSplineKeepsTheEndSlopesAndExtrapolatesStraight) {
  const CubicSpline line({0.0, 1.0, 2.0, 3.0}, {0.0, 30.0, 60.0, 90.0});
  for (double x : {0.0, 1.5, 3.0, 3.5, -0.5}) {
    EXPECT_NEAR(line.eval(x).value, 30.0 * x, 1e-9) << x;
    EXPECT_NEAR(line.eval(x).d1, 30.0, 1e-9) << x;
    EXPECT_NEAR(line.eval(x).d2, 0.0, 1e-9) << x;
  }
  std::vector<double> t, y;
  for (int k = 0; k <= 8; ++k) {
    t.push_back(k);
    y.push_back(k * k * k);
  }
  const CubicSpline curve(t, y);
  for (double end : {0.0, 8.0}) {  // C2 through the ends: curvature is zero on both sides
    const auto in = curve.eval(end == 0.0 ? 1e-9 : end - 1e-9),
               out = curve.eval(end == 0.0 ? -1e-9 : end + 1e-9);
    EXPECT_NEAR(in.value, out.value, 1e-6);
    EXPECT_NEAR(in.d1, out.d1, 1e-6);
    EXPECT_NEAR(in.d2, out.d2, 1e-6);
  }
}
