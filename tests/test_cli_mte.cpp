// The MTE features through the command itself: --mte-report, `mte` and `mte --min-time`,
// with their exit codes, and bad MTE input as located errors (exit 2).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_fixtures.hpp"

using tss_test::run;

namespace {

std::string course(const std::string& kind) {
  return "'" + tss_test::data_dir() + "/../examples/mte/" + kind + ".yaml'";
}

}  // namespace

TEST(CliMte, MteReportPrintsTheAssessment) {
  const auto r = run(course("ads33_hovering_turn") + " --mte-report", "mte_report");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("MTE `hovering_turn`, class cargo_utility"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("| final_heading |"), std::string::npos);
  EXPECT_NE(r.output.find("Feasible: the controls stay within"), std::string::npos);
  // The report has both sections.
  const auto j = run(course("ads33_hovering_turn") + " --report r.json -q", "mte_json");
  ASSERT_EQ(j.exit_code, 0) << j.output;
  std::ifstream in(j.dir / "r.json");
  const auto report = nlohmann::json::parse(in);
  EXPECT_EQ(report["mte"]["mte"], "hovering_turn");
  EXPECT_TRUE(report["mte"]["feasible"].get<bool>());
  EXPECT_TRUE(report["hq_metrics"]["control_margins"].contains("delta_P"));
}

TEST(CliMte, MinTimeFindsTheBoundaryAsJson) {
  const auto r = run("mte " + course("ads33_hovering_turn") + " --min-time --tolerance 0.05 --json",
                     "mte_min_time");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["status"], "found");
  const double feasible = j["feasible"]["completion_time_s"],
               infeasible = j["infeasible"]["completion_time_s"];
  EXPECT_LT(infeasible, feasible);
  EXPECT_LE(feasible - infeasible, 0.05 * feasible + 1e-9);
  EXPECT_FALSE(j["infeasible"]["limit"].is_null());
}

TEST(CliMte, BadMteInputIsALocatedError) {
  const auto hop = run("mte '" + tss_test::maneuver("hurdle_hop") + "' --min-time", "mte_hop");
  EXPECT_EQ(hop.exit_code, 2);
  EXPECT_NE(hop.output.find("not a mission task element"), std::string::npos) << hop.output;
  const auto radius = run(course("ads33_pirouette") + " --set trajectory.radius=0", "mte_radius");
  EXPECT_EQ(radius.exit_code, 2);
  EXPECT_NE(radius.output.find("trajectory.radius: must be positive"), std::string::npos)
      << radius.output;
  const auto time =
      run(course("ads33_hovering_turn") + " --set trajectory.turn_time=-3", "mte_time");
  EXPECT_EQ(time.exit_code, 2);
  EXPECT_NE(time.output.find("trajectory.turn_time"), std::string::npos) << time.output;
  const auto ramp = run(course("ads33_pirouette") + " --set trajectory.ramp_time=30", "mte_ramp");
  EXPECT_EQ(ramp.exit_code, 2);
  EXPECT_NE(ramp.output.find("trajectory.ramp_time: two ramps of 30 s do not fit in a lap"),
            std::string::npos)
      << ramp.output;
  const auto constraint =
      run(course("ads33_hover") + " --set constraint.heading_deg=10", "mte_constraint");
  EXPECT_EQ(constraint.exit_code, 2);
  EXPECT_NE(constraint.output.find("sets the heading itself"), std::string::npos)
      << constraint.output;
}
