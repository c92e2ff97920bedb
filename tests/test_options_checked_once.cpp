// The options' rules live in their own validity check, called once by solve: a C++ caller, a
// maneuver file and a command-line flag are held to the same rule and told the same words,
// each after its own name for the field and its own location.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_fixtures.hpp"
#include "maneuver_text.hpp"
#include "tss/inverse/solve.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/models/compiled_models.hpp"

using namespace tss;

namespace {

const std::string kWords = "must be a positive integer of at most 1000, got 5000";

}  // namespace

TEST(OptionsCheckedOnce, FastIntervalsBeyondTheLimitFromCpp) {
  // A C++ caller was not held to the YAML layer's limit before: solve now refuses it.
  const io::Maneuver m = io::parse_maneuver(test::kValidManeuver, "m.yaml", ".");
  inverse::SolveOptions options = m.solver;
  options.tss.fast_intervals = 5000;
  const auto model = std::get<model::LinearAeroModel>(io::make_any_model(m));
  const auto r = inverse::solve(model, *m.trajectory, m.constraint, options);
  EXPECT_EQ(r.status, core::SolverStatus::kInvalidInput);
  EXPECT_EQ(r.message, "invalid options: tss.fast_intervals: " + kWords);
  EXPECT_EQ(options.problem()->text(), "tss.fast_intervals: " + kWords);
}

TEST(OptionsCheckedOnce, FastIntervalsBeyondTheLimitFromYaml) {
  const std::string text =
      test::valid_maneuver_with("  slow_step: 0.25", "  slow_step: 0.25\n  fast_intervals: 5000");
  EXPECT_EQ(test::parse_error_of(text), "m.yaml:12: solver.fast_intervals: " + kWords);
  EXPECT_EQ(test::parse_error_of(test::kValidManeuver, {{"solver.fast_intervals", "5000"}}),
            "m.yaml:0: override solver.fast_intervals=5000: solver.fast_intervals: " + kWords);
}

TEST(OptionsCheckedOnce, FastIntervalsBeyondTheLimitFromTheCommandLine) {
  const auto r =
      tss_test::run("'" + tss_test::maneuver("hurdle_hop") + "' --fast-intervals 5000", "fi5000");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("override solver.fast_intervals=5000: solver.fast_intervals: " + kWords),
            std::string::npos)
      << r.output;
  const auto s = tss_test::run(
      "'" + tss_test::maneuver("hurdle_hop") + "' --set solver.fast_intervals=5000", "set5000");
  EXPECT_EQ(s.output, r.output);
}

TEST(OptionsCheckedOnce, HoldSettingsAreCheckedAsAGroup) {
  inverse::TssOptions o;
  o.hold.horizon_s = -1.0;
  EXPECT_EQ(o.problem()->text(), "hold.horizon_s: must not be negative and must be finite, got -1");
  EXPECT_EQ(test::parse_error_of(test::kValidManeuver, {{"solver.saturation_horizon", "-1"}}),
            "m.yaml:0: override solver.saturation_horizon=-1: solver.saturation_horizon: must not "
            "be negative and must be finite, got -1");
}

TEST(OptionsCheckedOnce, AFixedJacobianIsRefusedByEveryMethodsOptions) {
  inverse::TssOptions tss;
  tss.jacobian_update = numerics::JacobianUpdate::kFixed;
  EXPECT_EQ(tss.problem()->field, "jacobian_update");
  inverse::LoOptions lo;
  lo.jacobian_update = numerics::JacobianUpdate::kFixed;
  EXPECT_EQ(lo.problem()->field, "jacobian_update");
}

TEST(OptionsCheckedOnce, AnLoProblemNamesTheSolveOptionsField) {
  inverse::SolveOptions o;
  o.method = inverse::Method::kLo;
  o.lo_delay_s = 0.3;  // not a whole number of 1/32 s steps
  EXPECT_EQ(o.problem()->field, "lo_delay_s");
  o.lo_delay_s = 0.5;
  o.lo_max_newton_iterations = 0;
  EXPECT_EQ(o.problem()->field, "lo_max_newton_iterations");
}

TEST(OptionsCheckedOnce, TheDurationRulesHoldForACppCaller) {
  inverse::SolveOptions o;
  o.tss.slow_step_s = 0.125;
  o.tss.fast_intervals = 4;
  o.tss.integration_step_s = 1.0 / 32768.0;  // 1.18e8 steps over an hour
  EXPECT_EQ(o.problem(3600.0)->field, "tss.integration_step_s");
  EXPECT_FALSE(o.problem(1.0).has_value());
}
