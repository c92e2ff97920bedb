// Maneuver files: the shipped ones load with the paper's steps; bad ones give exit-2 errors
// naming file, line and field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "maneuver_text.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/model_file.hpp"

using namespace tss;

namespace {

using test::kValidManeuver;

std::string error_of(const std::string& text, const std::string& base = ".") {
  try {
    io::parse_maneuver(text, "m.yaml", base);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

std::string with(const std::string& from, const std::string& to) {
  return test::valid_maneuver_with(from, to);
}

}  // namespace

TEST(ManeuverFile, ShippedManeuversLoadWithThePapersSteps) {
  for (const auto& entry :
       std::filesystem::directory_iterator(io::data_directory() + "/maneuvers")) {
    if (entry.path().extension() != ".yaml") continue;
    const io::Maneuver m = io::load_maneuver_file(entry.path().string());
    EXPECT_EQ(m.solver.tss.slow_step_s, 0.25) << entry.path();
    EXPECT_EQ(m.solver.tss.fast_step_s(), 1.0 / 16.0);
    EXPECT_EQ(m.solver.tss.integration_step_s, 1.0 / 32.0);
    EXPECT_TRUE(m.solver.tss.drift_correction);
    EXPECT_GT(m.trajectory->duration_s(), 10.0);
  }
}

TEST(ManeuverFile, ValidExpressionFileParses) {
  const io::Maneuver m = io::parse_maneuver(kValidManeuver, "m.yaml", ".");
  EXPECT_EQ(m.name, "test");
  EXPECT_NEAR(m.trajectory->at(5.0).position(0), 150.0, 1e-9);
  EXPECT_EQ(m.constraint.kind, inverse::ExtraCondition::kSideslip);
}

TEST(ManeuverFile, UnknownKeyNamesTheKeyAndLine) {
  const std::string msg = error_of(with("  slow_step: 0.25", "  slow_stepp: 0.25"));
  EXPECT_EQ(msg.rfind("m.yaml:11: unknown key 'slow_stepp' in solver", 0), 0u) << msg;
}

TEST(ManeuverFile, MissingRequiredKey) {
  const std::string msg = error_of(with("  down: \"-100\"\n", ""));
  EXPECT_NE(msg.find("missing required field 'trajectory.down'"), std::string::npos) << msg;
}

TEST(ManeuverFile, WrongTypesAndBadValues) {
  EXPECT_NE(error_of(with("slow_step: 0.25", "slow_step: fast"))
                .find("solver.slow_step: expected a number, got 'fast'"),
            std::string::npos);
  EXPECT_NE(
      error_of(with("slow_step: 0.25", "slow_step: -1")).find("solver.slow_step: must be positive"),
      std::string::npos);
  EXPECT_NE(error_of(with("slow_step: 0.25", "slow_step: .nan")).find("must be finite"),
            std::string::npos);
  EXPECT_NE(error_of(with("slow_step: 0.25", "slow_step: 0.25\n  fast_intervals: 2.5"))
                .find("solver.fast_intervals: must be a positive integer"),
            std::string::npos);
  EXPECT_NE(error_of(with("slow_step: 0.25", "slow_step: 0.25\n  integration_step: 0.05"))
                .find("solver.integration_step: 0.05 s must divide delta_t"),
            std::string::npos);
  EXPECT_NE(
      error_of(with("duration: 10", "duration: 0")).find("trajectory.duration: must be positive"),
      std::string::npos);
}

TEST(ManeuverFile, ExpressionErrorsGivePositionOrTime) {
  const std::string syntax = error_of(with("down: \"-100\"", "down: \"-100 + sin(t\""));
  EXPECT_NE(syntax.find("trajectory.down:"), std::string::npos) << syntax;
  EXPECT_NE(syntax.find("at position"), std::string::npos) << syntax;
  EXPECT_EQ(syntax.rfind("m.yaml:9:", 0), 0u) << syntax;
  const std::string nonfinite = error_of(with("down: \"-100\"", "down: \"-100 + sqrt(5 - t)\""));
  EXPECT_NE(nonfinite.find("not finite"), std::string::npos) << nonfinite;
  const std::string too_slow = error_of(with("down: \"-100\"", "down: \"-100 - 40*t\""));
  EXPECT_NE(too_slow.find("desired speed is smaller than the east/down rates"), std::string::npos)
      << too_slow;
}

TEST(ManeuverFile, UnknownModelAndKind) {
  EXPECT_NE(error_of(with("builtin: bo105", "builtin: ah1g"))
                .find("model.builtin: unknown built-in model 'ah1g'"),
            std::string::npos);
  EXPECT_NE(
      error_of(with("kind: expression", "kind: loop")).find("trajectory.kind: unknown kind 'loop'"),
      std::string::npos);
}

TEST(ManeuverFile, TableTrajectoryAndItsErrors) {
  const auto dir = std::filesystem::temp_directory_path() / "tss_table_test";
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& body) {
    std::ofstream(dir / "path.csv") << "t,R_N,R_E,R_D\n" << body;
  };
  const std::string text = "trajectory:\n  kind: table\n  file: path.csv\n";
  write("0,0,0,-100\n1,30,0,-100\n2,60,0,-100\n3,90,0,-100\n");
  const io::Maneuver m = io::parse_maneuver(text, "m.yaml", dir.string());
  EXPECT_NEAR(m.trajectory->at(1.5).position(0), 45.0, 1e-9);
  EXPECT_DOUBLE_EQ(m.trajectory->duration_s(), 3.0);
  write("0,0,0,-100\n1,30,0,-100\n1,60,0,-100\n");
  EXPECT_NE(error_of(text, dir.string()).find("path.csv:4: times must increase"), std::string::npos)
      << error_of(text, dir.string());
  EXPECT_NE(error_of("trajectory:\n  kind: table\n  file: nothere.csv\n", dir.string())
                .find("cannot open"),
            std::string::npos);
  // A name longer than the system allows (the fuzzer's find: std::filesystem::exists threw).
  const std::string long_name =
      "trajectory:\n  kind: table\n  file: " + std::string(300, 'x') + ".csv\n";
  EXPECT_EQ(error_of(long_name, dir.string()).rfind("m.yaml:3: trajectory.file: cannot open", 0),
            0u)
      << error_of(long_name, dir.string());
}

TEST(ManeuverFile, YamlSyntaxErrorHasLineAndColumn) {
  const std::string msg = error_of("trajectory: {kind: hurdle_hop\nsolver: 1\n");
  EXPECT_NE(msg.find("YAML syntax error at column"), std::string::npos) << msg;
}
