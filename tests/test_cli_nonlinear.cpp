// The nonlinear models through the command: trim (text and --json), analyze, validate, and
// the shipped nonlinear maneuver file of each vehicle.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_fixtures.hpp"

using namespace tss_test;

TEST(CliNonlinear, TrimConvergesAndPrintsTheRotor) {
  const CommandRun text = run("trim --model bo105_nonlinear --speed 30.87", "nl_trim");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("trim converged"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("rotor     power"), std::string::npos) << text.output;
  const CommandRun json = run("trim --model bo105_nonlinear --speed 30.87 --json", "nl_trim_json");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const auto j = nlohmann::json::parse(json.output);
  EXPECT_EQ(j["status"], "converged");
  EXPECT_LT(j["residual"].get<double>(), 1e-9);
  const auto& theta0 = j["controls"]["delta_C"];
  EXPECT_NEAR(theta0["deg"].get<double>(), theta0["rad"].get<double>() * 180.0 / M_PI, 1e-9);
  // 60 kt: between the flight test's 12.1 deg and the model's own validation (docs).
  EXPECT_NEAR(theta0["deg"].get<double>(), 12.1, 1.5);
  EXPECT_GT(j["rotor"]["total_power_kW"].get<double>(), 100.0);
  EXPECT_GT(j["rotor"]["inflow_lambda_i0"].get<double>(), 0.0);
  EXPECT_TRUE(j["rotor"]["flapping_deg"].contains("beta_1c"));
  // The linear model has no rotor block, but the same fields otherwise.
  const CommandRun linear = run("trim --model bo105 --json", "nl_trim_linear");
  ASSERT_EQ(linear.exit_code, 0) << linear.output;
  EXPECT_FALSE(nlohmann::json::parse(linear.output).contains("rotor"));
}

TEST(CliNonlinear, AnalyzePrintsPolesAndZeros) {
  const CommandRun r = run("analyze bo105_nonlinear --json", "nl_analyze");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["poles"].size(), 12u);
  EXPECT_FALSE(j["transmission_zeros"].empty());
  EXPECT_EQ(run("analyze lynx_nonlinear --speed 0", "nl_analyze_hover").exit_code, 0);
}

TEST(CliNonlinear, ValidateReportsTheTargetsMet) {
  const CommandRun r = run("validate bo105_nonlinear", "nl_validate");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Targets met: trim 58 of 58, derivatives 107 of 112, modes 45 of 47."),
            std::string::npos)
      << r.output;
  EXPECT_EQ(run("validate bo105", "nl_validate_linear").exit_code, 2);  // not a nonlinear model
}

TEST(CliNonlinear, ShippedManeuverOfEachVehicleFliesWithinOneMetre) {
  for (const char* vehicle : {"bo105", "lynx", "puma"}) {
    const std::string name = std::string("hurdle_hop_") + vehicle + "_nonlinear";
    const CommandRun r = run("'" + maneuver(name) + "' --report r.json", name);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(r.dir / "r.json");
    const auto report = nlohmann::json::parse(in);
    EXPECT_EQ(report["status"], "ok");
    EXPECT_LT(report["max_position_error_m"].get<double>(), 1.0) << vehicle;
    EXPECT_NE(report["model"].get<std::string>().find("nonlinear"), std::string::npos);
  }
}

TEST(CliNonlinear, BadModelFileInAManeuverIsLocated) {
  const CommandRun r = run("trim --model-file /nonexistent/x.yaml", "nl_missing");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("error: /nonexistent/x.yaml"), std::string::npos) << r.output;
}
