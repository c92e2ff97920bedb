// The single-timescale baselines: LO tracks with its look-ahead, the integration method
// diverges on the hurdle-hop, and what happens after the maneuver, measured.
#include <gtest/gtest.h>

#include "tss/models/compiled_models.hpp"
#include "tss_fixtures.hpp"

using namespace tss;

namespace {

struct LoFlight {
  inverse::InverseResult result;
  inverse::RunMetrics metrics;
};

LoFlight fly_lo(const std::string& heli, const trajectory::DesiredTrajectory& desired,
                inverse::Constraint constraint, double delay_s) {
  const double V0 = desired.at(0.0).velocity.norm();
  const auto m =
      model::make_model(test::helicopter(heli), V0 > 1.0 ? core::knots_to_mps(60.0) : 0.0);
  const auto trim = inverse::initial_trim(m, desired);
  inverse::LoOptions o;
  o.delay_s = delay_s;
  LoFlight f;
  f.result = inverse::LoSolver(m, desired, constraint, o).solve(trim.state, trim.control);
  f.metrics = inverse::compute_metrics(f.result, desired, m.limits(), o.step_s);
  return f;
}

// Half peak-to-peak of roll and yaw angle (deg) after t_from.
double attitude_amplitude_deg(const sim::Trajectory& flown, double t_from) {
  double amplitude = 0.0;
  for (int i : {core::kPhi, core::kPsi}) {
    double lo = 1e9, hi = -1e9;
    for (std::size_t k = 0; k < flown.time_s.size(); ++k) {
      if (flown.time_s[k] < t_from) continue;
      lo = std::min(lo, flown.state[k](i));
      hi = std::max(hi, flown.state[k](i));
    }
    amplitude = std::max(amplitude, 0.5 * (hi - lo) * core::kRadToDeg);
  }
  return amplitude;
}

}  // namespace

TEST(LoSolver, LookAheadTracksTheHurdleHopOnAllHelicopters) {
  const auto hop = trajectory::make_trajectory(trajectory::HurdleHop{});
  for (const char* heli : test::kHelicopters) {
    const auto f = fly_lo(heli, *hop, test::sideslip(), 0.5);
    ASSERT_TRUE(f.result.ok()) << heli << ": " << f.result.message;
    EXPECT_LT(f.metrics.max_position_error_m, 1.0) << heli;
    EXPECT_TRUE(f.metrics.within_limits) << heli;
    EXPECT_TRUE(f.result.controls_piecewise_constant);
    // The baselines' own details, and none of the two-timescale method's.
    ASSERT_NE(f.result.steps(), nullptr) << heli;
    EXPECT_EQ(f.result.tss(), nullptr) << heli;
    EXPECT_DOUBLE_EQ(f.result.steps()->look_ahead_s, 0.5) << heli;
    EXPECT_FALSE(f.result.steps()->slsqp_steps) << heli;
  }
}

TEST(LoSolver, OutputsAreMetAtTheLookAheadTime) {
  // With delta_tau = delta_t (the integration method) each step's end position is R_des.
  const auto step = trajectory::make_trajectory(trajectory::SideStep{});
  const auto f = fly_lo("bo105", *step, test::heading(), 1.0 / 16.0);
  ASSERT_TRUE(f.result.ok()) << f.result.message;
  for (std::size_t k = 0; k < f.result.flown.time_s.size(); k += 2) {  // every delta_t
    EXPECT_LT(
        (core::position_I(f.result.flown.state[k]) - step->at(f.result.flown.time_s[k]).position)
            .norm(),
        1e-5);
  }
}

TEST(LoSolver, IntegrationMethodDivergesOnTheHurdleHopAndSaysWhere) {
  const auto hop = trajectory::make_trajectory(trajectory::HurdleHop{});
  const auto f = fly_lo("bo105", *hop, test::sideslip(), 1.0 / 16.0);
  EXPECT_EQ(f.result.status, core::SolverStatus::kSaturated) << f.result.message;
  EXPECT_GT(f.result.failure_time_s, 5.0);
  EXPECT_LT(f.result.failure_time_s, 21.0);
  EXPECT_NE(f.result.message.find("saturates at t ="), std::string::npos);
  // The roll rate grows before it fails: peak |p| twice the TSS solution's 2.3 deg/s. (It
  // reached 14.9 deg/s before the shipped models had rate limits, which stop the run 0.125 s
  // earlier, at 14.44 s, on the lateral cyclic's rate.)
  EXPECT_GT(f.metrics.peak_rates_deg_s(0), 4.6);
}

// The paper (AH-1G) sees LO leave a 1.4 s roll/yaw oscillation after the hurdle-hop. On the
// Bo-105 neither LO nor TSS oscillates after t = 21 s (docs, methods study): assert that.
TEST(LoSolver, NoPostManeuverOscillationOnTheBo105HurdleHop) {
  const auto hop = trajectory::make_trajectory(trajectory::HurdleHop{});
  const auto lo = fly_lo("bo105", *hop, test::sideslip(), 0.5);
  const auto tss = test::fly("bo105", hop, test::sideslip(), inverse::TssOptions{});
  ASSERT_TRUE(lo.result.ok() && tss.result.ok());
  EXPECT_LT(attitude_amplitude_deg(lo.result.flown, 22.0), 0.01);
  EXPECT_LT(attitude_amplitude_deg(tss.result.flown, 22.0), 0.01);
}

TEST(LoSolver, CountsSolveAndVerificationEvaluations) {
  // Solve: at least one 0.5 s look-ahead (16 RK4 steps) per 1/16 s step; verification: one
  // 30 s RK4 flight, exactly 4 x 32 x 30 evaluations.
  const auto hop = trajectory::make_trajectory(trajectory::HurdleHop{});
  const auto f = fly_lo("bo105", *hop, test::sideslip(), 0.5);
  EXPECT_GT(f.result.stats.slow.rhs_evaluations,
            30u * 16u * 16u * 4u);  // >= one look-ahead per step
  EXPECT_EQ(f.result.stats.verification.rhs_evaluations, 4u * 30u * 32u);
}

// LO as published (SLSQP on the squared look-ahead error, forward-difference gradients, the
// control limits as bounds) and LO by Newton on the square system solve the same problem at
// every step: their controls agree to the solvers' tolerance, and the published one costs
// more derivative evaluations.
TEST(LoSolver, SlsqpAsPublishedGivesTheNewtonControls) {
  const auto hop = trajectory::make_trajectory(trajectory::HurdleHop{});
  const auto m = model::make_model(test::helicopter("bo105"), core::knots_to_mps(60.0));
  inverse::SolveOptions newton;
  newton.method = inverse::Method::kLo;
  inverse::SolveOptions slsqp = newton;
  slsqp.lo_solver = inverse::LoOptions::StepSolver::kSlsqp;
  slsqp.tss.jacobian_update = numerics::JacobianUpdate::kFresh;
  const auto a = inverse::solve(m, *hop, test::sideslip(), newton);
  const auto b = inverse::solve(m, *hop, test::sideslip(), slsqp);
  ASSERT_TRUE(a.ok()) << a.message;
  ASSERT_TRUE(b.ok()) << b.message;
  ASSERT_EQ(a.fast_controls.size(), b.fast_controls.size());
  // Both meet |e| < 1e-6 at every look-ahead; the control difference that allows, through
  // the look-ahead sensitivity (about 1e-2 m per mrad), is far below 1e-5 rad.
  double worst = 0.0;
  for (double t = 0.5 / 16.0; t < 30.0; t += 1.0 / 16.0)
    worst = std::max(worst, (a.fast_controls(t) - b.fast_controls(t)).lpNorm<Eigen::Infinity>());
  EXPECT_LT(worst, 1e-5);
  EXPECT_NEAR(a.metrics.max_position_error_m, b.metrics.max_position_error_m, 1e-4);
  EXPECT_GT(b.stats.rhs_total(), 2 * a.stats.rhs_total());
  EXPECT_GT(b.stats.slow_evaluations, 0);
}

// With the limits as bounds, SLSQP cannot leave them: a hop beyond the helicopter's range
// ends as saturation with the control on its bound, at the step and on the control where
// Newton's unconstrained solution leaves the range (delta_B at 3.375 s), not as a wrong answer.
TEST(LoSolver, SlsqpReportsSaturationWhereNewtonLeavesTheRange) {
  trajectory::HurdleHop tall;
  tall.height_m = 50.0;
  tall.hop_duration_s = 10.0;
  tall.duration_s = 20.0;
  const auto hop = trajectory::make_trajectory(tall);
  const auto m = model::make_model(test::helicopter("bo105"), core::knots_to_mps(60.0));
  inverse::SolveOptions newton;
  newton.method = inverse::Method::kLo;
  inverse::SolveOptions slsqp = newton;
  slsqp.lo_solver = inverse::LoOptions::StepSolver::kSlsqp;
  const auto a = inverse::solve(m, *hop, test::sideslip(), newton);
  const auto b = inverse::solve(m, *hop, test::sideslip(), slsqp);
  ASSERT_EQ(a.status, core::SolverStatus::kSaturated) << a.message;
  ASSERT_EQ(b.status, core::SolverStatus::kSaturated) << b.message;
  EXPECT_EQ(b.failed_control, a.failed_control);
  EXPECT_EQ(b.failure_time_s, a.failure_time_s);
  EXPECT_TRUE(b.metrics.within_limits);
  EXPECT_FALSE(a.fast_controls.size() == 0);
}
