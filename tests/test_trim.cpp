// Trim by Newton on the full model: it reproduces the tables' trim at tabulated conditions,
// and a trimmed state stays put.
#include <gtest/gtest.h>

#include <cmath>

#include "model_fixtures.hpp"
#include "tss/core/units.hpp"
#include "tss/model/trim.hpp"
#include "tss/models/linear_aero/helicopter.hpp"
#include "tss/sim/forward_simulation.hpp"

using namespace tss;

namespace {
model::TrimRequest level(double speed_mps) {
  model::TrimRequest req;
  req.speed_mps = speed_mps;
  return req;
}
}  // namespace

class TrimAtTable : public ::testing::TestWithParam<const char*> {};

TEST_P(TrimAtTable, ReproducesTheTabulatedTrim) {
  const auto& heli = test::helicopter(GetParam());
  for (const auto& fc : heli.conditions) {
    // Start the Newton iteration away from the answer so that it has work to do.
    model::FlightCondition guess = fc;
    guess.theta_rad += 0.05;
    guess.phi_rad -= 0.03;
    guess.controls.array() += 0.02;
    const auto m = model::make_model(heli, fc.speed_mps);
    const core::State expected = model::reference_state(fc);
    model::TrimRequest req = level(fc.speed_mps);
    req.track_rad = std::atan2(expected(core::kVE), expected(core::kVN));
    const auto result = model::trim(m, req, model::trim_guess_of(guess));
    ASSERT_EQ(result.status, core::SolverStatus::kConverged) << result.message;
    EXPECT_NEAR(result.state(core::kPhi), fc.phi_rad, 1e-9);
    EXPECT_NEAR(result.state(core::kTheta), fc.theta_rad, 1e-9);
    EXPECT_NEAR(result.state(core::kPsi), 0.0, 1e-9);
    EXPECT_LT((result.control - fc.controls).lpNorm<Eigen::Infinity>(), 1e-9);
    EXPECT_LT(m.derivative(result.state, result.control).head<9>().lpNorm<Eigen::Infinity>(), 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(AllHelicopters, TrimAtTable, ::testing::ValuesIn(test::kHelicopters));

TEST(Trim, OffTableSpeedConvergesWithZeroSideslip) {
  const auto& heli = test::helicopter("bo105");
  const auto m = model::make_model(heli, 30.0);  // nearest table: 60 kt = 30.87 m/s
  const auto result = model::trim(m, level(30.0));
  ASSERT_EQ(result.status, core::SolverStatus::kConverged) << result.message;
  EXPECT_LT(result.residual_norm, 1e-11);
  EXPECT_NEAR(model::velocity_B(result.state)(1), 0.0, 1e-10);
  EXPECT_NEAR(result.state(core::kVN), 30.0, 1e-12);
  // Slower than the reference: the linear model asks for a different collective.
  EXPECT_GT(std::abs(result.control(core::kDeltaC) - m.reference().controls(core::kDeltaC)), 1e-5);
}

TEST(Trim, HoverHoldsTheRequestedHeading) {
  const auto m = model::make_model(test::helicopter("lynx"), 0.0);
  model::TrimRequest req = level(0.0);
  req.heading_rad = 0.7;
  const auto result = model::trim(m, req);
  ASSERT_EQ(result.status, core::SolverStatus::kConverged) << result.message;
  EXPECT_NEAR(result.state(core::kPsi), 0.7, 1e-12);
}

TEST(Trim, ReportsSaturationInsteadOfHidingIt) {
  auto heli = test::helicopter("bo105");
  heli.limits.max(core::kDeltaC) = heli.conditions[3].controls(core::kDeltaC) - 0.01;
  const auto result = model::trim(model::make_model(heli, 30.87), level(30.87));
  EXPECT_EQ(result.status, core::SolverStatus::kSaturated);
  EXPECT_NE(result.message.find("delta_C"), std::string::npos) << result.message;
}

// A trimmed state stays put: the flight path is a straight line at constant velocity.
class TrimStaysPut : public ::testing::TestWithParam<std::tuple<const char*, double>> {};

TEST_P(TrimStaysPut, ThirtySecondsOfRk4DriftLessThanAMicrometre) {
  const auto& [name, speed_kt] = GetParam();
  const double V = core::knots_to_mps(speed_kt);
  const auto m = model::make_model(test::helicopter(name), V);
  const auto trimmed = model::trim(m, level(V));
  ASSERT_EQ(trimmed.status, core::SolverStatus::kConverged) << trimmed.message;
  EXPECT_LT(m.derivative(trimmed.state, trimmed.control).head<9>().lpNorm<Eigen::Infinity>(), 1e-9);
  const auto run =
      sim::simulate(m, trimmed.state, sim::ConstantControl{trimmed.control}, 0.0, 30.0);
  ASSERT_TRUE(run.ok);
  double drift = 0.0;
  for (std::size_t k = 0; k < run.time_s.size(); ++k) {
    const core::Vector3<double> expected =
        core::position_I(trimmed.state) + run.time_s[k] * core::velocity_I(trimmed.state);
    drift = std::max(drift, (core::position_I(run.state[k]) - expected).norm());
  }
  EXPECT_LT(drift, 1e-6) << name << " at " << speed_kt << " kt";
}

INSTANTIATE_TEST_SUITE_P(SeveralConditions, TrimStaysPut,
                         ::testing::Combine(::testing::ValuesIn(test::kHelicopters),
                                            ::testing::Values(0.0, 60.0, 120.0)));
