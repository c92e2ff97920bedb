// The two-timescale solver end to end on the library API: tracking, steadiness, smoothness,
// C1 commands, the slow condition, open-loop replay, the paper's scheme, and the effect of
// neglecting the fast-control forces.
#include <gtest/gtest.h>

#include "tss/core/units.hpp"
#include "tss_fixtures.hpp"

using namespace tss;
using test::fly;

namespace {
inverse::TssOptions defaults() { return {}; }
}  // namespace

// Robust across vehicles: a hurdle-hop and a side-step on each helicopter within 1 m.
class AcrossVehicles : public ::testing::TestWithParam<const char*> {};

TEST_P(AcrossVehicles, HurdleHopAndSideStepWithinOneMetre) {
  const auto hop = fly(GetParam(), trajectory::make_trajectory(trajectory::HurdleHop{}),
                       test::sideslip(), defaults());
  ASSERT_TRUE(hop.result.ok()) << hop.result.message;
  EXPECT_LT(hop.metrics.max_position_error_m, 1.0);
  EXPECT_LT(hop.metrics.final_rates_deg_s.maxCoeff(), 1.0);
  const auto step = fly(GetParam(), trajectory::make_trajectory(trajectory::SideStep{}),
                        test::heading(), defaults());
  ASSERT_TRUE(step.result.ok()) << step.result.message;
  EXPECT_LT(step.metrics.max_position_error_m, 1.0);
  EXPECT_LT(step.metrics.final_rates_deg_s.maxCoeff(), 1.0);
}

INSTANTIATE_TEST_SUITE_P(Helicopters, AcrossVehicles, ::testing::ValuesIn(test::kHelicopters));

TEST(TssSolver, SlowConditionIsMetAtEveryInterval) {
  const auto f =
      fly("bo105", trajectory::make_trajectory(trajectory::Slalom{}), test::sideslip(), defaults());
  ASSERT_TRUE(f.result.ok()) << f.result.message;
  ASSERT_NE(f.result.tss(), nullptr);  // the method's own details, and not the baselines'
  EXPECT_EQ(f.result.steps(), nullptr);
  EXPECT_TRUE(f.result.tss()->drift_correction);
  ASSERT_EQ(f.result.tss()->slow.size(), 160u);
  for (const auto& s : f.result.tss()->slow)
    EXPECT_LE(s.position_residual_m, 1e-6) << "t = " << s.t_start_s;
}

TEST(TssSolver, ControlsAreSmoothAndTheMeasureDetectsOscillation) {
  const auto f = fly("bo105", trajectory::make_trajectory(trajectory::HurdleHop{}),
                     test::sideslip(), defaults());
  ASSERT_TRUE(f.result.ok());
  for (int i = 0; i < core::kControlSize; ++i) {
    EXPECT_LT(f.metrics.sign_changes_per_s[i], 1.0) << core::kControlNames[i];
  }
  // The measure is not vacuous: superimpose a +-0.1 deg step-to-step alternation on delta_B.
  inverse::InverseResult shaken = f.result;
  sim::PiecewiseConstantControl alternating;
  const double dt = defaults().fast_step_s();
  for (int k = 0; k * dt < 30.0; ++k) {
    core::Control u = f.result.fast_controls(k * dt + 0.5 * dt);
    u(core::kDeltaB) += (k % 2 ? 1 : -1) * core::deg_to_rad(0.1);
    alternating.push_back(k * dt, u);
  }
  shaken.fast_controls = alternating;
  const auto m = inverse::compute_metrics(shaken, *f.desired, f.model->limits(), dt);
  EXPECT_GT(m.sign_changes_per_s[core::kDeltaB], 10.0);
}

TEST(TssSolver, AttitudeCommandsAreC1InBothSchemes) {
  for (bool drift : {true, false}) {
    inverse::TssOptions o;
    o.drift_correction = drift;
    const auto f =
        fly("bo105", trajectory::make_trajectory(trajectory::Slalom{}), test::sideslip(), o);
    ASSERT_TRUE(f.result.ok());
    const auto& c = f.result.commands;
    for (double t = o.slow_step_s; t < 39.0; t += o.slow_step_s) {  // at every node
      inverse::SlowControl v_lo, v_hi, r_lo, r_hi;
      c.eval(t - 1e-9, v_lo, r_lo);
      c.eval(t + 1e-9, v_hi, r_hi);
      EXPECT_LT((v_hi - v_lo).norm(), 1e-7) << t;
      EXPECT_LT((r_hi - r_lo).norm(), 1e-6) << t;
    }
  }
}

// The verifying flight is checked through an independent integrator: the computed controls
// flown by CVODE (BDF, tolerances 1e-10) from the trimmed state follow the RK4 flight to
// within RK4's own error and stay on the path.
TEST(TssSolver, ControlsReplayedByCvodeReproduceTheFlight) {
  const auto f = fly("lynx", trajectory::make_trajectory(trajectory::HurdleHop{}), test::sideslip(),
                     defaults());
  ASSERT_TRUE(f.result.ok());
  sim::SimulationOptions cvode;
  cvode.integrator = sim::Integrator::kCvode;
  const auto replay =
      sim::simulate(*f.model, f.trim.state, inverse::computed_controls(f.result), 0.0, 30.0, cvode);
  ASSERT_TRUE(replay.ok) << replay.message;
  ASSERT_EQ(replay.size(), f.result.flown.size());
  double worst = 0.0, worst_path = 0.0;
  for (std::size_t k = 0; k < replay.size(); ++k) {
    worst = std::max(
        worst,
        (core::position_I(replay.state[k]) - core::position_I(f.result.flown.state[k])).norm());
    worst_path = std::max(
        worst_path,
        (core::position_I(replay.state[k]) - f.desired->at(replay.time_s[k]).position).norm());
  }
  EXPECT_LT(worst, 0.05);
  EXPECT_GT(worst, 0.0);  // two integrators, not the same call twice
  EXPECT_LT(worst_path, 1.0);
}

TEST(TssSolver, ControlsStayWithinTheirLimits) {
  const auto f = fly("puma", trajectory::make_trajectory(trajectory::HurdleHop{}), test::sideslip(),
                     defaults());
  ASSERT_TRUE(f.result.ok());
  EXPECT_TRUE(f.metrics.within_limits);
}

TEST(TssSolver, PaperSchemeHurdleHopWithinFiveMetresAndSteady) {
  const auto f = fly("bo105", trajectory::make_trajectory(trajectory::HurdleHop{}),
                     test::sideslip(), test::paper_scheme());
  ASSERT_TRUE(f.result.ok()) << f.result.message;
  EXPECT_LT(f.metrics.max_position_error_m, 5.0);
  EXPECT_LT(f.metrics.final_position_error_m, 5.0);
  EXPECT_LT(f.metrics.final_rates_deg_s.maxCoeff(), 1.0);
  // Open loop is worse than drift-corrected, which is why the latter is the default.
  const auto d = fly("bo105", trajectory::make_trajectory(trajectory::HurdleHop{}),
                     test::sideslip(), defaults());
  EXPECT_LT(d.metrics.max_position_error_m, f.metrics.max_position_error_m);
}

TEST(TssSolver, NeglectingFastControlForcesWorsensPaperSchemeTurns) {
  trajectory::Turn turn;
  turn.turn_duration_s = 20.0;
  for (auto dir : {trajectory::Turn::Direction::kLeft, trajectory::Turn::Direction::kRight}) {
    turn.direction = dir;
    const auto with_forces =
        fly("bo105", trajectory::make_trajectory(turn), test::sideslip(), test::paper_scheme());
    inverse::TssOptions neglect = test::paper_scheme();
    neglect.neglect_fast_control_forces = true;
    const auto without = fly("bo105", trajectory::make_trajectory(turn), test::sideslip(), neglect);
    ASSERT_TRUE(with_forces.result.ok() && without.result.ok());
    EXPECT_GT(without.metrics.max_position_error_m, 1.5 * with_forces.metrics.max_position_error_m)
        << with_forces.metrics.max_position_error_m << " vs "
        << without.metrics.max_position_error_m;
  }
}

TEST(TssSolver, HelixAndRk4PredictorsAgree) {
  inverse::TssOptions rk4 = defaults();
  rk4.predictor = inverse::SlowPredictor::kRk4;
  const auto a = fly("bo105", trajectory::make_trajectory(trajectory::HurdleHop{}),
                     test::sideslip(), defaults());
  const auto b =
      fly("bo105", trajectory::make_trajectory(trajectory::HurdleHop{}), test::sideslip(), rk4);
  ASSERT_TRUE(a.result.ok() && b.result.ok());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.result.tss()->slow.size(); ++i) {
    worst = std::max(worst, std::abs(a.result.tss()->slow[i].z(0) - b.result.tss()->slow[i].z(0)));
  }
  EXPECT_LT(worst, 2e-3);  // rad of collective over the whole maneuver
  EXPECT_LT(b.metrics.max_position_error_m, 1.0);
}

TEST(TssSolver, InfeasibleManeuverReportsSaturationWithTimeAndControl) {
  trajectory::HurdleHop hop;  // 50 m in 10 s: more collective than the range has
  hop.height_m = 50.0;
  hop.hop_duration_s = 10.0;
  hop.duration_s = 20.0;
  const auto f = fly("bo105", trajectory::make_trajectory(hop), test::sideslip(), defaults());
  EXPECT_EQ(f.result.status, core::SolverStatus::kSaturated) << f.result.message;
  EXPECT_GE(f.result.failed_control, 0);
  EXPECT_GT(f.result.failure_time_s, 1.0);
  EXPECT_NE(f.result.message.find("saturates at t ="), std::string::npos) << f.result.message;
  // Partial results are kept up to the failure.
  EXPECT_NEAR(f.result.flown.time_s.back(), f.result.end_time_s, 1e-9);
}

TEST(TssSolver, CvodeVerificationAgreesWithRk4) {
  inverse::TssOptions cvode = defaults();
  cvode.verification_integrator = sim::Integrator::kCvode;
  const auto a = fly("bo105", trajectory::make_trajectory(trajectory::SideStep{}), test::heading(),
                     defaults());
  const auto b =
      fly("bo105", trajectory::make_trajectory(trajectory::SideStep{}), test::heading(), cvode);
  ASSERT_TRUE(a.result.ok() && b.result.ok());
  ASSERT_EQ(a.result.flown.state.size(), b.result.flown.state.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < a.result.flown.state.size(); ++k) {
    worst = std::max(worst, (core::position_I(a.result.flown.state[k]) -
                             core::position_I(b.result.flown.state[k]))
                                .norm());
  }
  EXPECT_LT(worst, 1e-3);  // m: RK4 at 1/32 s against CVODE at 1e-10
  EXPECT_LT(b.metrics.max_position_error_m, 1.0);
}

// Fresh Jacobians (forward differences at every Newton iterate and every SLSQP point) solve
// the same problems as the carried, secant-updated ones: the same flight to the solvers'
// tolerances, at a higher cost.
TEST(TssSolver, FreshJacobiansFlyTheSameHopAtAHigherCost) {
  inverse::TssOptions fresh;
  fresh.jacobian_update = numerics::JacobianUpdate::kFresh;
  const auto hop = trajectory::make_trajectory(trajectory::HurdleHop{});
  const auto a = fly("bo105", hop, test::sideslip(), defaults());
  const auto b = fly("bo105", hop, test::sideslip(), fresh);
  ASSERT_TRUE(a.result.ok());
  ASSERT_TRUE(b.result.ok()) << b.result.message;
  double worst = 0.0;
  for (std::size_t k = 0; k < a.result.flown.size(); ++k) {
    worst = std::max(worst, (core::position_I(a.result.flown.state[k]) -
                             core::position_I(b.result.flown.state[k]))
                                .norm());
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(b.result.stats.rhs_total(), a.result.stats.rhs_total());
}

// The drift-corrected scheme keeps the fast problem's converged integrations as the verifying
// flight (TssOptions::reuse_fast_flight). It must be that flight: an independent replay of
// the computed controls from the initial state (sim::simulate, as the independent
// verification flies it) gives the same states, and the independent verification the same
// result.
TEST(TssSolver, TheReusedFastFlightIsTheVerifyingFlight) {
  for (const char* heli : test::kHelicopters) {
    const auto hop = trajectory::make_trajectory(trajectory::HurdleHop{});
    const auto reused = fly(heli, hop, test::sideslip(), defaults());
    ASSERT_TRUE(reused.result.ok()) << heli << ": " << reused.result.message;
    EXPECT_EQ(reused.result.stats.verification.rhs_evaluations, 0u);
    const auto replay = sim::simulate(*reused.model, reused.trim.state,
                                      inverse::computed_controls(reused.result), 0.0, 30.0);
    ASSERT_EQ(replay.size(), reused.result.flown.size()) << heli;
    double worst = 0.0;
    for (std::size_t k = 0; k < replay.size(); ++k) {
      EXPECT_EQ(replay.time_s[k], reused.result.flown.time_s[k]);
      worst = std::max(worst, (core::position_I(replay.state[k]) -
                               core::position_I(reused.result.flown.state[k]))
                                  .norm());
      if (k + 1 < replay.size()) {
        EXPECT_EQ(replay.control[k], reused.result.flown.control[k]) << heli << " k = " << k;
      }
    }
    EXPECT_LT(worst, 1e-9) << heli;
    inverse::TssOptions independent;
    independent.reuse_fast_flight = false;
    const auto flown_again = fly(heli, hop, test::sideslip(), independent);
    EXPECT_GT(flown_again.result.stats.verification.rhs_evaluations, 0u);
    EXPECT_EQ(flown_again.metrics.max_position_error_m, reused.metrics.max_position_error_m);
    EXPECT_EQ(flown_again.result.flown.state.back(), reused.result.flown.state.back());
  }
}
