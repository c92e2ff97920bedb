// solver.saturation: the constrained fast and slow problems against brute force and the KKT
// conditions on small cases, the rate limits of every method, and the report of the held
// intervals through the library's entry point.
#include <gtest/gtest.h>

#include <cmath>

#include "model_fixtures.hpp"
#include "tss/core/units.hpp"
#include "tss/inverse/fast_problem.hpp"
#include "tss/inverse/slow_problem.hpp"
#include "tss/models/compiled_models.hpp"
#include "tss/trajectory/maneuvers.hpp"

using namespace tss;

namespace {

using Model = model::LinearAeroModel;

Model bo105_hover(double rate_limit_deg_s = INFINITY) {
  model::Helicopter heli = test::helicopter("bo105");
  heli.limits.rate_per_s.setConstant(core::deg_to_rad(rate_limit_deg_s));
  return model::make_model(heli, 0.0);
}

struct Trimmed {
  model::StateOf<Model> x;
  core::Control u;
};

Trimmed hover_trim(const Model& m) {
  const auto side_step = trajectory::make_trajectory(trajectory::SideStep{});
  const auto trim = inverse::initial_trim(m, *side_step);
  EXPECT_EQ(trim.status, core::SolverStatus::kConverged);
  return {trim.state, trim.control};
}

// The fast problem's residual, written out again from its definition (paper Sec. III with the
// rate term of TssOptions::fast_rate_time_s).
Eigen::Vector3d attitude_residual(const model::StateOf<Model>& x, const Eigen::Vector3d& attitude,
                                  double rate_time) {
  const Eigen::Vector3d euler(x(core::kPhi), x(core::kTheta), x(core::kPsi));
  const Eigen::Vector3d euler_rate =
      core::euler_rate_matrix(x(core::kPhi), x(core::kTheta)) * core::rates_B(x);
  return euler - attitude + rate_time * euler_rate;
}

struct FastCase {
  Model model;
  Trimmed trim;
  inverse::TssOptions options;
  inverse::CommandSpline commands;
  Eigen::Vector3d target;
};

FastCase roll_demand(double roll_deg, double rate_limit_deg_s = INFINITY) {
  FastCase c{bo105_hover(rate_limit_deg_s), {}, {}, {}, {}};
  c.trim = hover_trim(c.model);
  c.options.saturation = inverse::SaturationMode::kHold;
  const inverse::SlowControl z0(c.trim.u(core::kDeltaC), c.trim.x(core::kPhi),
                                c.trim.x(core::kTheta), c.trim.x(core::kPsi));
  c.commands = inverse::CommandSpline(0.0, c.options.slow_step_s, z0);
  c.commands.push_node(z0, inverse::SlowControl::Zero());
  c.target = Eigen::Vector3d(c.trim.x(core::kPhi) + core::deg_to_rad(roll_deg),
                             c.trim.x(core::kTheta) + core::deg_to_rad(0.5 * roll_deg),
                             c.trim.x(core::kPsi));
  return c;
}

Eigen::Vector3d fast_part(const core::Control& u) {
  return {u(core::kDeltaA), u(core::kDeltaB), u(core::kDeltaP)};
}

}  // namespace

// A demand of 20 deg of roll and 10 of pitch within delta_t = 1/16 s is far beyond the cyclic:
// the held solution lies in the box and no point of a 25^3 grid over it does better.
TEST(HeldFastProblem, BeyondThePositionLimitsNoPointOfTheBoxDoesBetter) {
  FastCase c = roll_demand(20.0);
  sim::CountedDynamics<Model> f(c.model);
  inverse::FastProblem<Model> fast(f, c.options);
  const Eigen::Vector3d guess = fast_part(c.trim.u);
  const auto r = fast.solve(c.trim.x, 0.0, c.commands, c.target, Eigen::Vector3d::Zero(), guess);
  ASSERT_EQ(r.status, core::SolverStatus::kConverged);
  ASSERT_TRUE(r.any_held());
  EXPECT_TRUE(r.unconstrained_converged);
  const auto& lim = c.model.limits();
  auto cost = [&](const Eigen::Vector3d& u) {
    return attitude_residual(fast.integrate(c.trim.x, 0.0, c.commands, u), c.target,
                             c.options.hold.fast_rate_time_s)
        .squaredNorm();
  };
  const double held_cost = cost(r.fast_controls);
  double grid_min = INFINITY;
  const int n = 24;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b)
      for (int p = 0; p <= n; ++p) {
        Eigen::Vector3d u;
        const double s[3] = {double(a) / n, double(b) / n, double(p) / n};
        for (int k = 0; k < 3; ++k) {
          const int role = inverse::kFastRoles[k];
          u(k) = lim.min(role) + s[k] * (lim.max(role) - lim.min(role));
        }
        grid_min = std::min(grid_min, cost(u));
      }
  EXPECT_LE(held_cost, grid_min * (1.0 + 1e-9));
  // KKT by central differences: components inside the box stationary, those on a bound
  // pushed outward.
  for (int k = 0; k < 3; ++k) {
    const int role = inverse::kFastRoles[k];
    const double u = r.fast_controls(k);
    EXPECT_GE(u, lim.min(role) - 1e-12);
    EXPECT_LE(u, lim.max(role) + 1e-12);
    Eigen::Vector3d up = r.fast_controls, down = r.fast_controls;
    const double h = 1e-6;
    up(k) += h;
    down(k) -= h;
    const double g = (cost(up) - cost(down)) / (2.0 * h);
    if (u == lim.max(role)) {
      EXPECT_LT(g, 1e-6) << "component " << k;
    } else if (u == lim.min(role)) {
      EXPECT_GT(g, -1e-6) << "component " << k;
    } else {
      EXPECT_NEAR(g, 0.0, 1e-6 * (1.0 + held_cost)) << "component " << k;
    }
  }
  // The lateral cyclic, which the roll demand needs most of, is reported held at its range:
  // the exact solution asked for it beyond (the braked held solution may stop short).
  EXPECT_NE(r.held[0].side, numerics::Bound::kFree);
  EXPECT_EQ(r.held[0].kind, inverse::LimitKind::kPosition);
  const int role = core::kDeltaA;
  EXPECT_TRUE(r.held[0].side == numerics::Bound::kUpper ? r.unconstrained(0) > lim.max(role)
                                                        : r.unconstrained(0) < lim.min(role));
}

// With a rate limit of 20 deg/s the box of one step is +-1.25 deg around the trim controls:
// the held controls stay inside it, the demand is reported as a rate limit, and no point of
// a grid over the box does better.
TEST(HeldFastProblem, ARateLimitIsABoxAroundThePreviousControls) {
  FastCase c = roll_demand(2.0, 20.0);
  sim::CountedDynamics<Model> f(c.model);
  inverse::FastProblem<Model> fast(f, c.options);
  const Eigen::Vector3d guess = fast_part(c.trim.u);
  const auto r = fast.solve(c.trim.x, 0.0, c.commands, c.target, Eigen::Vector3d::Zero(), guess);
  ASSERT_EQ(r.status, core::SolverStatus::kConverged);
  ASSERT_TRUE(r.any_held());
  const double reach = core::deg_to_rad(20.0) * c.options.fast_step_s();
  for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(r.fast_controls(k) - guess(k)), reach + 1e-12);
  EXPECT_EQ(r.held[0].kind, inverse::LimitKind::kRate);
  auto cost = [&](const Eigen::Vector3d& u) {
    return attitude_residual(fast.integrate(c.trim.x, 0.0, c.commands, u), c.target,
                             c.options.hold.fast_rate_time_s)
        .squaredNorm();
  };
  const double held_cost = cost(r.fast_controls);
  const int n = 20;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b)
      for (int p = 0; p <= n; ++p) {
        const Eigen::Vector3d u =
            guess +
            reach * Eigen::Vector3d(2.0 * a / n - 1.0, 2.0 * b / n - 1.0, 2.0 * p / n - 1.0);
        ASSERT_GE(cost(u), held_cost * (1.0 - 1e-9));
      }
}

// Stop mode, the same demand: saturated, nothing held, the unconstrained solution reported.
TEST(HeldFastProblem, StopModeReportsTheViolationAndHoldsNothing) {
  FastCase c = roll_demand(20.0);
  c.options.saturation = inverse::SaturationMode::kStop;
  sim::CountedDynamics<Model> f(c.model);
  inverse::FastProblem<Model> fast(f, c.options);
  const auto r =
      fast.solve(c.trim.x, 0.0, c.commands, c.target, Eigen::Vector3d::Zero(), fast_part(c.trim.u));
  EXPECT_EQ(r.status, core::SolverStatus::kSaturated);
  EXPECT_EQ(r.violated_control, core::kDeltaA);
  EXPECT_EQ(r.violation.kind, inverse::LimitKind::kPosition);
  EXPECT_GT(r.violation.excess, 0.0);
  EXPECT_FALSE(r.any_held());
}

namespace {

// The slow problem asked to climb 3 m in one 0.25 s interval from hover: no collective can.
// The held point is inside every limit and no feasible point of a grid over its box (the
// collective's range, the attitude within saturation_attitude_rate * Delta_t of the previous
// interval's) does better on the held objective (docs/maneuver-format.md), measured at the end
// of the interval (horizon 0) or 1.5 s ahead with the acceleration held (the default).
void expect_held_point_beats_its_box(double horizon_s) {
  const Model m = bo105_hover();
  const Trimmed t = hover_trim(m);
  inverse::TssOptions o;
  o.saturation = inverse::SaturationMode::kHold;
  o.hold.horizon_s = horizon_s;
  const inverse::Constraint heading{core::ExtraCondition::kHeading, 0.0};
  sim::CountedDynamics<Model> f(m);
  inverse::SlowProblem<Model> slow(f, o, heading, t.x, t.u);
  const inverse::SlowStart start{core::position_I(t.x), core::velocity_I(t.x)};
  inverse::SlowTarget target;
  target.position_I = start.position_I + Eigen::Vector3d(0.2, -0.1, -3.0);
  target.velocity_I = Eigen::Vector3d(0.0, 0.0, -12.0);  // climbing, as the target asks
  target.horizon_position_I = start.position_I + Eigen::Vector3d(0.5, -0.3, -15.0);
  target.horizon_velocity_I = Eigen::Vector3d(0.0, 0.0, -10.0);
  const inverse::SlowControl guess(t.u(core::kDeltaC), t.x(core::kPhi), t.x(core::kTheta),
                                   t.x(core::kPsi));
  const auto sol = slow.solve(start, target, guess);
  ASSERT_EQ(sol.status, core::SolverStatus::kConverged) << sol.message;
  ASSERT_TRUE(sol.held());
  EXPECT_EQ(sol.held_collective.side, numerics::Bound::kUpper);
  EXPECT_EQ(sol.held_collective.kind, inverse::LimitKind::kPosition);
  EXPECT_GT(sol.position_residual_m, 1.0);
  const auto& lim = m.limits();
  EXPECT_LE(sol.z(0), lim.max(core::kDeltaC) + 1e-12);

  const double w = o.hold.extra_weight_m_per_rad;
  const double tau = 1.0 / o.drift_bandwidth_rad_s;
  const double h = horizon_s;
  auto cost = [&](const inverse::SlowControl& z, bool* feasible) {
    const auto c = slow.conditions_at(start, target, guess, z);
    *feasible = true;
    for (int k = 0; k < 3; ++k) {
      const int role = inverse::kFastRoles[k];
      if (c.fast_controls_bar(k) > lim.max(role) || c.fast_controls_bar(k) < lim.min(role))
        *feasible = false;
    }
    // The velocity error counts as the position error it makes one 1 / drift_bandwidth later.
    if (h <= o.slow_step_s) {
      return c.position_error.squaredNorm() +
             tau * tau * (c.end_velocity_I - target.velocity_I).squaredNorm() +
             w * w * c.extra * c.extra;
    }
    const Eigen::Vector3d a = c.start_acceleration_I;  // from hover: V0 = 0
    const Eigen::Vector3d r = start.position_I + 0.5 * h * h * a - target.horizon_position_I;
    const Eigen::Vector3d v = h * a - target.horizon_velocity_I;
    return r.squaredNorm() + tau * tau * v.squaredNorm() + w * w * c.extra * c.extra;
  };
  bool feasible = false;
  const double held_cost = cost(sol.z, &feasible);
  EXPECT_TRUE(feasible);
  const double turn = o.hold.attitude_rate_rad_s * o.slow_step_s;
  const int n = 8;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b)
      for (int c = 0; c <= n; ++c)
        for (int d = 0; d <= n; ++d) {
          const inverse::SlowControl z(
              lim.min(core::kDeltaC) + (lim.max(core::kDeltaC) - lim.min(core::kDeltaC)) * a / n,
              guess(1) + turn * (2.0 * b / n - 1.0), guess(2) + turn * (2.0 * c / n - 1.0),
              guess(3) + turn * (2.0 * d / n - 1.0));
          bool ok = false;
          const double value = cost(z, &ok);
          if (ok) {
            ASSERT_GE(value, held_cost * (1.0 - 1e-6)) << z.transpose();
          }
        }
}

}  // namespace

TEST(HeldSlowProblem, AnImpossibleClimbLeavesTheLeastWeightedErrorAtTheIntervalsEnd) {
  expect_held_point_beats_its_box(0.0);
}

TEST(HeldSlowProblem, AnImpossibleClimbLeavesTheLeastWeightedErrorAtTheHorizon) {
  expect_held_point_beats_its_box(1.5);
}

// The collective's rate limit holds the slow problem's collective within rate * Delta_t of the
// previous interval's, and stop mode names the rate.
TEST(HeldSlowProblem, TheCollectiveRateLimitBoundsTheStepFromThePreviousInterval) {
  const double rate_deg_s = 4.0;
  const Model m = bo105_hover(rate_deg_s);
  const Trimmed t = hover_trim(m);
  const inverse::Constraint heading{core::ExtraCondition::kHeading, 0.0};
  const inverse::SlowStart start{core::position_I(t.x), core::velocity_I(t.x)};
  const Eigen::Vector3d target = start.position_I + Eigen::Vector3d(0.0, 0.0, -0.1);
  const inverse::SlowControl guess(t.u(core::kDeltaC), t.x(core::kPhi), t.x(core::kTheta),
                                   t.x(core::kPsi));
  for (auto mode : {inverse::SaturationMode::kStop, inverse::SaturationMode::kHold}) {
    inverse::TssOptions o;
    o.saturation = mode;
    sim::CountedDynamics<Model> f(m);
    inverse::SlowProblem<Model> slow(f, o, heading, t.x, t.u);
    // Climbing at 0.8 m/s: 0.1 m up at the end of the interval, 1.2 m at the 1.5 s horizon.
    inverse::SlowTarget climb{target, Eigen::Vector3d(0.0, 0.0, -0.8)};
    climb.horizon_position_I = start.position_I + Eigen::Vector3d(0.0, 0.0, -1.2);
    climb.horizon_velocity_I = climb.velocity_I;
    const auto sol = slow.solve(start, climb, guess);
    const double reach = core::deg_to_rad(rate_deg_s) * o.slow_step_s;
    if (mode == inverse::SaturationMode::kStop) {
      EXPECT_EQ(sol.status, core::SolverStatus::kSaturated);
      EXPECT_EQ(sol.violated_control, core::kDeltaC);
      EXPECT_EQ(sol.violation.kind, inverse::LimitKind::kRate);
      EXPECT_GT(std::abs(sol.z(0) - guess(0)), reach);  // what it needed
    } else {
      ASSERT_EQ(sol.status, core::SolverStatus::kConverged);
      EXPECT_LE(std::abs(sol.z(0) - guess(0)), reach + 1e-12);
      EXPECT_EQ(sol.held_collective.side, numerics::Bound::kUpper);
      EXPECT_EQ(sol.held_collective.kind, inverse::LimitKind::kRate);
    }
  }
}

namespace {

// Every flown control inside its position limits and, between consecutive samples, its rate
// limits (InverseResult's convention: a piecewise-constant control ramps over delta_t).
void expect_flown_within_limits(const inverse::InverseResult& r, const model::ControlLimits& lim) {
  const auto& f = r.flown;
  for (std::size_t k = 0; k + 1 < f.time_s.size(); ++k) {
    for (int c = 0; c < core::kControlSize; ++c) {
      ASSERT_GE(f.control[k](c), lim.min(c) - 1e-9) << "t = " << f.time_s[k] << ", control " << c;
      ASSERT_LE(f.control[k](c), lim.max(c) + 1e-9) << "t = " << f.time_s[k] << ", control " << c;
      if (k + 2 < f.time_s.size() && lim.has_rate_limit(c)) {
        const bool spline = c == core::kDeltaC && !r.controls_piecewise_constant;
        const double step = spline ? f.time_s[k + 1] - f.time_s[k] : r.fast_step_s;
        ASSERT_LE(std::abs(f.control[k + 1](c) - f.control[k](c)), lim.rate_per_s(c) * step + 1e-9)
            << "t = " << f.time_s[k] << ", control " << c;
      }
    }
  }
}

// The hurdle-hop beyond the Bo-105's collective: 60 m in 10 s at 60 kt, 15 s of level flight
// after it (examples/saturation/hurdle_hop_60m_10s.yaml).
trajectory::DesiredTrajectoryPtr impossible_hop() {
  trajectory::HurdleHop hop;
  hop.speed_mps = 30.87;
  hop.height_m = 60.0;
  hop.hop_duration_s = 10.0;
  hop.duration_s = 25.0;
  return trajectory::make_trajectory(hop);
}

}  // namespace

// Every method in hold mode flies the 60 m hurdle-hop in 10 s to the end inside the limits.
TEST(HoldMode, EveryMethodFliesTheImpossibleHopToTheEndInsideTheLimits) {
  model::Helicopter heli = test::helicopter("bo105");
  heli.limits.rate_per_s << core::deg_to_rad(16.0), core::deg_to_rad(24.0), core::deg_to_rad(24.0),
      core::deg_to_rad(35.0);
  const Model m = model::make_model(heli, core::knots_to_mps(60.0));
  const auto desired = impossible_hop();
  const inverse::Constraint sideslip{core::ExtraCondition::kSideslip, 0.0};
  for (auto method : {inverse::Method::kTss, inverse::Method::kLo, inverse::Method::kIntegration}) {
    inverse::SolveOptions o;
    o.method = method;
    o.tss.saturation = inverse::SaturationMode::kStop;
    const auto stopped = inverse::solve(m, *desired, sideslip, o);
    EXPECT_EQ(stopped.status, core::SolverStatus::kSaturated) << inverse::to_string(method);
    o.tss.saturation = inverse::SaturationMode::kHold;
    const auto held = inverse::solve(m, *desired, sideslip, o);
    SCOPED_TRACE(inverse::to_string(method));
    // Flown to the end; 15 s of level flight after the hop are not enough to come back to a
    // path 60 m up, and the run says so (it was ok on 4cfc282, 19.5 m off at the end by TSS).
    ASSERT_TRUE(held.verification.ok) << held.message;
    if (!held.ok()) {
      EXPECT_EQ(held.status, core::SolverStatus::kSaturated);
      EXPECT_EQ(held.message.rfind("hold: not back on the path by the end", 0), 0u)
          << held.message;
      EXPECT_GT(held.metrics.final_position_error_m, 1.0);
    }
    EXPECT_NEAR(held.end_time_s, 25.0, 1e-9);
    ASSERT_FALSE(held.saturations.empty());
    EXPECT_TRUE(held.metrics.within_limits);
    expect_flown_within_limits(held, m.limits());
    bool collective = false;
    for (const auto& s : held.saturations) collective |= s.control == core::kDeltaC;
    EXPECT_TRUE(collective) << "the collective is what the hop needs more of";
  }
}

// With position limits only (no rate limits), the drift-corrected scheme brings the
// helicopter back to the path after the collective is free again: under 1 m within 10 s of
// the last saturation, on the path at the end (tests/test_cli_saturation.cpp flies the same
// with the shipped rate limits).
TEST(HoldMode, TheDriftCorrectedSchemeRecoversFromTheHeldCollective) {
  model::Helicopter heli = test::helicopter("bo105");
  heli.limits.rate_per_s.setConstant(INFINITY);  // position limits only
  const Model m = model::make_model(heli, core::knots_to_mps(60.0));
  const auto desired = impossible_hop();
  inverse::SolveOptions o;
  o.tss.saturation = inverse::SaturationMode::kHold;
  const auto r = inverse::solve(m, *desired, {core::ExtraCondition::kSideslip, 0.0}, o);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_FALSE(r.saturations.empty());
  double last_end = 0.0;
  for (const auto& s : r.saturations) last_end = std::max(last_end, s.end_s);
  EXPECT_GT(r.metrics.max_position_error_m, 5.0);
  ASSERT_TRUE(std::isfinite(r.metrics.recovery_time_s));
  EXPECT_LT(r.metrics.recovery_time_s, 10.0);
  EXPECT_LT(r.metrics.final_position_error_m, 0.01);
  for (std::size_t k = 0; k < r.flown.time_s.size(); ++k) {
    if (r.flown.time_s[k] < last_end + 10.0) continue;
    EXPECT_LT((core::position_I(r.flown.state[k]) - desired->at(r.flown.time_s[k]).position).norm(),
              1.0);
  }
}
