// Bad input through the command: every case exits 2 with `error: FILE:LINE: ...` naming the
// file, the line and the field, and none crashes (the asan pass runs these too).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "cli_fixtures.hpp"
#include "maneuver_text.hpp"

using namespace tss_test;

namespace {

// Line numbers below refer to tss::test::kValidManeuver (maneuver_text.hpp).
std::string with(const std::string& from, const std::string& to) {
  return tss::test::valid_maneuver_with(from, to);
}

const char* kTableManeuver = "trajectory:\n  kind: table\n  file: path.csv\n";
const char* kModelManeuver = "model:\n  file: heli.yaml\ntrajectory: {kind: hurdle_hop}\n";

struct BadInput {
  std::string name;
  std::string maneuver;                                    // m.yaml
  std::vector<std::pair<std::string, std::string>> files;  // written beside it
  std::string file;                                        // the one the error names
  int line;
  std::string message;  // part of what follows FILE:LINE:
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

std::vector<BadInput> cases() {
  return {
      {"YamlSyntax",
       "trajectory: {kind: hurdle_hop\nsolver: 1\n",
       {},
       "m.yaml",
       2,
       "YAML syntax error at column"},
      {"EmptyFile", "", {}, "m.yaml", 1, "expected a mapping at the top level"},
      // A check about a key the file leaves to its default points at the section and says so
      // (it used to throw from yaml-cpp and print line 0).
      {"DefaultedSpeedTooLowForTheHop",
       "model: {builtin: bo105, trim_speed: 30}\n"
       "trajectory: {kind: hurdle_hop, start: 1, hop_duration: 5, duration: 60}\n"
       "constraint: {sideslip_deg: 0}\nsolver: {method: integration}\n",
       {},
       "m.yaml",
       2,
       "trajectory.speed (default 30): desired speed is smaller than the east/down rates"},
      // Found by tests/test_properties.cpp: a built-in kind integrated its path over the
      // duration before the duration was checked (std::bad_alloc for 1e12 s).
      {"HugeDurationOfABuiltInKind",
       "trajectory:\n  kind: slalom\n  duration: 1e12\n",
       {},
       "m.yaml",
       3,
       "trajectory.duration: 1e+12 s is longer than the 3600 s"},
      {"GivenSpeedTooLowForTheHop",
       "trajectory:\n  kind: hurdle_hop\n  hop_duration: 5\n  speed: 30\n",
       {},
       "m.yaml",
       4,
       "trajectory.speed: desired speed is smaller than the east/down rates"},
      {"UnknownKey",
       with("  slow_step: 0.25", "  slow_stepp: 0.25"),
       {},
       "m.yaml",
       11,
       "unknown key 'slow_stepp' in solver"},
      {"MissingRequiredKey",
       with("  down: \"-100\"\n", ""),
       {},
       "m.yaml",
       5,
       "missing required field 'trajectory.down'"},
      {"WrongType",
       with("slow_step: 0.25", "slow_step: fast"),
       {},
       "m.yaml",
       11,
       "solver.slow_step: expected a number, got 'fast'"},
      {"SectionNotAMapping",
       with("solver:\n  slow_step: 0.25", "solver: 3"),
       {},
       "m.yaml",
       10,
       "solver"},
      {"NegativeStep",
       with("slow_step: 0.25", "slow_step: -1"),
       {},
       "m.yaml",
       11,
       "solver.slow_step: must be positive"},
      {"ZeroIntegrationStep",
       with("slow_step: 0.25", "slow_step: 0.25\n  integration_step: 0"),
       {},
       "m.yaml",
       12,
       "solver.integration_step: must be positive"},
      {"NonFiniteStep",
       with("slow_step: 0.25", "slow_step: .nan"),
       {},
       "m.yaml",
       11,
       "solver.slow_step: must be finite"},
      {"InfiniteStep",
       with("slow_step: 0.25", "slow_step: .inf"),
       {},
       "m.yaml",
       11,
       "solver.slow_step: must be finite"},
      {"FractionalFastIntervals",
       with("slow_step: 0.25", "slow_step: 0.25\n  fast_intervals: 2.5"),
       {},
       "m.yaml",
       12,
       "solver.fast_intervals: must be a positive integer"},
      {"ZeroFastIntervals",
       with("slow_step: 0.25", "slow_step: 0.25\n  fast_intervals: 0"),
       {},
       "m.yaml",
       12,
       "solver.fast_intervals: must be a positive integer"},
      {"IntegrationStepNotDividing",
       with("slow_step: 0.25", "slow_step: 0.25\n  integration_step: 0.05"),
       {},
       "m.yaml",
       12,
       "0.05 s must divide delta_t"},
      {"ZeroDuration",
       with("duration: 10", "duration: 0"),
       {},
       "m.yaml",
       6,
       "trajectory.duration: must be positive"},
      {"NegativeDuration",
       with("duration: 10", "duration: -5"),
       {},
       "m.yaml",
       6,
       "trajectory.duration: must be positive"},
      {"DurationOverAnHour",
       with("duration: 10", "duration: 1e9"),
       {},
       "m.yaml",
       6,
       "trajectory.duration: 1e+09 s is longer than the 3600 s"},
      {"TurnWithNegativeStart",
       "trajectory: {kind: turn, start: -100}\n",
       {},
       "m.yaml",
       1,
       "trajectory.start: must not be negative, got -100 s"},
      {"HopCutOffByItsDuration",
       "trajectory:\n  kind: hurdle_hop\n  hop_duration: 25\n  duration: 20\n",
       {},
       "m.yaml",
       4,
       "trajectory.duration: 20 s is shorter than start + hop_duration = 26 s"},
      // A block section is located at its first line (yaml-cpp marks the mapping there).
      {"HopCutOffByTheDefaultDuration",
       "trajectory:\n  kind: hurdle_hop\n  start: 15\n",
       {},
       "m.yaml",
       2,
       "trajectory.duration (default 30): 30 s is shorter than start + hop_duration = 35 s"},
      {"HeadingHeldInATurn",
       "trajectory: {kind: turn}\nconstraint:\n  heading_deg: 0\n",
       {},
       "m.yaml",
       3,
       "constraint.heading_deg: a turn of 180 deg cannot hold its heading"},
      {"TrimSpeedFarFromTheInitialSpeed",
       "model:\n  builtin: bo105\n  trim_speed: 0\ntrajectory: {kind: hurdle_hop}\n",
       {},
       "m.yaml",
       3,
       "model.trim_speed: 0 m/s is more than 20 kt (one table step) from the trajectory's "
       "initial speed 30 m/s"},
      {"BuiltinOverAnHour",
       "trajectory:\n  kind: turn\n  turn_duration: 1e12\n",
       {},
       "m.yaml",
       2,
       "longer than the 3600 s"},
      {"TooManyIntegrationSteps",
       with("slow_step: 0.25", "slow_step: 1e-6\n  fast_intervals: 1\n  integration_step: 1e-6"),
       {},
       "m.yaml",
       13,
       "RK4 steps over the maneuver (at most 10^6)"},
      {"ExpressionSyntax",
       with("down: \"-100\"", "down: \"-100 + sin(t\""),
       {},
       "m.yaml",
       9,
       "at position"},
      {"ExpressionNonFinite",
       with("down: \"-100\"", "down: \"-100 + sqrt(5 - t)\""),
       {},
       "m.yaml",
       9,
       "not finite"},
      {"SpeedBelowEastDownRates",
       with("down: \"-100\"", "down: \"-100 - 40*t\""),
       {},
       "m.yaml",
       7,
       "desired speed is smaller than the east/down rates"},
      {"UnknownBuiltinModel",
       with("builtin: bo105", "builtin: ah1g"),
       {},
       "m.yaml",
       3,
       "model.builtin: unknown built-in model 'ah1g'"},
      {"UnknownKind",
       with("kind: expression", "kind: loop"),
       {},
       "m.yaml",
       5,
       "trajectory.kind: unknown kind 'loop'"},
      {"ModelFileMissing", kModelManeuver, {}, "m.yaml", 2, "model.file: cannot open"},
      {"ModelFileYamlSyntax",
       kModelManeuver,
       {{"heli.yaml", "name: [x\n"}},
       "heli.yaml",
       2,
       "YAML syntax error"},
      {"ModelFileMissingField",
       kModelManeuver,
       {{"heli.yaml", "name: x\nmass_kg: 2200\n"}},
       "heli.yaml",
       1,
       "missing required field"},
      {"ModelFileBadLimits",
       kModelManeuver,
       {{"heli.yaml",
         "name: x\ngravity_mps2: 9.81\nmass_kg: 2200\n"
         "inertia_kgm2: {Ixx: 1433.0, Iyy: 4973.0, Izz: 4099.0, Ixz: 660.0}\n"
         "control_limits_deg:\n  theta_0: [24.0, 0.0]\n  theta_1s: [-12.0, 12.0]\n"
         "  theta_1c: [-8.0, 8.0]\n  theta_0tr: [-10.0, 25.0]\n"}},
       "heli.yaml",
       6,
       "theta_0: min (24.0) must be below max (0.0)"},
      {"TableFileMissing", kTableManeuver, {}, "m.yaml", 3, "trajectory.file: cannot open"},
      {"TableMissingColumn",
       kTableManeuver,
       {{"path.csv", "t,R_N,R_E\n0,0,0\n1,30,0\n"}},
       "path.csv",
       1,
       "missing column(s) R_D"},
      {"TableShortRow",
       kTableManeuver,
       {{"path.csv", "t,R_N,R_E,R_D\n0,0,0,-100\n1,30,0\n"}},
       "path.csv",
       3,
       "3 cells, the header has 4"},
      {"TableNotANumber",
       kTableManeuver,
       {{"path.csv", "t,R_N,R_E,R_D\n0,0,0,-100\n1,30,east,-100\n"}},
       "path.csv",
       3,
       "column R_E: expected a finite number, got 'east'"},
      {"TableTimesNotIncreasing",
       kTableManeuver,
       {{"path.csv", "t,R_N,R_E,R_D\n0,0,0,-100\n1,30,0,-100\n1,60,0,-100\n"}},
       "path.csv",
       4,
       "times must increase"},
      {"TableOneRow",
       kTableManeuver,
       {{"path.csv", "t,R_N,R_E,R_D\n0,0,0,-100\n"}},
       "path.csv",
       2,
       "a table needs at least two rows"},
  };
}

class BadInputThroughTheCommand : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputThroughTheCommand, ExitsTwoNamingFileLineAndField) {
  const BadInput& c = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("tss_bad_input_" + c.name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "m.yaml") << c.maneuver;
  for (const auto& [name, text] : c.files) std::ofstream(dir / name) << text;

  const CommandRun r = run("'" + (dir / "m.yaml").string() + "'", "bad_" + c.name);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const std::string located =
      "error: " + (dir / c.file).string() + ":" + std::to_string(c.line) + ": ";
  EXPECT_EQ(r.output.rfind(located, 0), 0u) << "expected " << located << "\ngot " << r.output;
  EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInputThroughTheCommand, ::testing::ValuesIn(cases()),
                         [](const auto& test) { return test.param.name; });

TEST(BadInputFile, MissingFileAndDirectoryNameTheFileAndTheReason) {
  const CommandRun missing = run("/nonexistent/m.yaml", "missing_file");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.output.rfind("error: /nonexistent/m.yaml:0: cannot read maneuver file: No "
                                 "such file or directory",
                                 0),
            0u)
      << missing.output;
  // An existing path that cannot be read as a file.
  const fs::path dir = fs::temp_directory_path() / "tss_bad_input_dir.yaml";
  fs::create_directories(dir);
  const CommandRun unreadable = run("'" + dir.string() + "'", "unreadable_file");
  EXPECT_EQ(unreadable.exit_code, 2);
  EXPECT_EQ(unreadable.output.rfind(
                "error: " + dir.string() + ":0: cannot read maneuver file: is a directory", 0),
            0u)
      << unreadable.output;
}

}  // namespace
