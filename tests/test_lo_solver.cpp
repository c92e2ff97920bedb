// The single-timescale baselines: LO tracks with its look-ahead, the integration method
// diverges on the hurdle-hop, and what happens after the maneuver, measured.
#include <gtest/gtest.h>

#include "tss/inverse/lo_solver.hpp"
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
  // The roll rate grows before it fails: peak |p| far above the TSS solution's 2.3 deg/s.
  EXPECT_GT(f.metrics.peak_rates_deg_s(0), 8.0);
}

// The paper (AH-1G) sees LO leave a 1.4 s roll/yaw oscillation after the hurdle-hop. On the
// Bo-105 neither LO nor TSS oscillates after t = 21 s (README, methods study): assert that.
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
