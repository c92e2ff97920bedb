// Rules every input file obeys, whatever its kind (issue 39's findings on hand-written files):
// a key given twice is an error naming both lines (yaml-cpp keeps both and the reader would see
// the first), a second YAML document (`---`) is an error (it would be dropped), and the rules
// over the whole flight are located at the key that breaks them: the desired path under the
// ground, the turbulence's defaults taken from the path.
#include <gtest/gtest.h>

#include <string>

#include "maneuver_text.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/model_file.hpp"
#include "tss/io/mte_standard_file.hpp"

using namespace tss;

namespace {

// kValidManeuver's lines: 1 name, 2 model, 3 builtin, 4 trajectory, 5 kind, 6 duration,
// 7 speed, 8 east, 9 down, 10 solver, 11 slow_step; appended text starts at line 12.
std::string error_with(const std::string& appended) {
  return test::parse_error_of(std::string(test::kValidManeuver) + appended);
}

// `text` with its first `from` replaced by `to` (which must be there).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

}  // namespace

TEST(InputFileRules, AKeyGivenTwiceIsAnErrorNamingBothLines) {
  // The issue's cases: a hop's height, the solver's method, the environment's altitude.
  const std::string hop = R"(name: hop
model: {builtin: bo105}
trajectory:
  kind: hurdle_hop
  height: 10
  height: 40
)";
  EXPECT_EQ(test::parse_error_of(hop),
            "m.yaml:6: trajectory.height: given twice (first at line 5): a key may appear once");
  EXPECT_EQ(error_with("  method: tss\n  method: lo\n"),
            "m.yaml:13: solver.method: given twice (first at line 12): a key may appear once");
  EXPECT_NE(error_with("environment:\n  altitude_m: 100\n  altitude_m: 200\n")
                .find("m.yaml:14: environment.altitude_m: given twice (first at line 13)"),
            std::string::npos);
  // At any depth, in flow style too, and inside lists.
  EXPECT_NE(error_with("environment:\n  wind: {speed_mps: 3, speed_mps: 5}\n")
                .find("environment.wind.speed_mps: given twice"),
            std::string::npos);
  EXPECT_NE(error_with("environment:\n  wind:\n    gusts:\n      - {amplitude_mps: 1, "
                       "amplitude_mps: 2, duration_s: 1, from_deg: 0}\n")
                .find("environment.wind.gusts[0].amplitude_mps: given twice"),
            std::string::npos);
  // A top-level section twice.
  EXPECT_NE(error_with("solver:\n  slow_step: 0.5\n")
                .find("m.yaml:12: solver: given twice (first at line 10)"),
            std::string::npos);
}

TEST(InputFileRules, ASecondYamlDocumentIsAnError) {
  // The issue's case: `method: lo` after a `---` flew TSS with defaults, ok.
  EXPECT_EQ(error_with("---\nsolver: {method: lo}\n"),
            "m.yaml:12: a second YAML document starts here ('---'): a file holds one document, "
            "and the rest would be ignored");
  // Broken YAML after it, which was ignored too, is the same error (it is not parsed).
  EXPECT_NE(error_with("---\n: [\n").find("m.yaml:12: a second YAML document"), std::string::npos)
      << error_with("---\n: [\n");
  // A line starting with ',' (yaml-cpp's LoadAll loops on it without end): refused at once.
  EXPECT_NE(test::parse_error_of(", zero sideslip.\nname: x\n")
                .find("m.yaml:1: expected a mapping at the top level"),
            std::string::npos)
      << test::parse_error_of(", zero sideslip.\nname: x\n");
  // A `---` opening the one document (after comments) is YAML's own and fine.
  EXPECT_EQ(test::parse_error_of("# a comment\n---\n" + std::string(test::kValidManeuver)), "");
}

TEST(InputFileRules, ModelAndStandardFilesObeyThemToo) {
  const std::string model = "name: x\nmass_kg: 2200\nmass_kg: 2300\n";
  try {
    io::parse_model(model, "model.yaml");
    FAIL() << "a model file with a key twice was read";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("mass_kg: given twice (first at line 2)"),
              std::string::npos)
        << e.what();
  }
  try {
    io::parse_mte_standard("name: s\n---\nname: t\n", "standard.yaml");
    FAIL() << "a standard file with two documents was read";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(InputFileRules, ThePathUnderTheGroundIsAnErrorAtTheGround) {
  // The issue's case: the ground 5 m below the origin, a path descending 10 m in 10 s (it flew
  // `ok` with the c.g. 2 m underground). Under the ground from t = 5 s; sampled every 0.01 s.
  const std::string descending =
      test::valid_maneuver_with("down: \"-100\"", "down: \"t\"") +
      "environment:\n  ground_altitude_m: -5\n  ground_effect: false\n";
  EXPECT_EQ(test::parse_error_of(descending),
            "m.yaml:13: environment.ground_altitude_m: the desired path goes under the ground "
            "at t = 5.01 s (its c.g. 0.01 m below it): move the ground or the path");
  // The same path over a ground 11 m down is fine.
  const std::string above = test::valid_maneuver_with("down: \"-100\"", "down: \"t\"") +
                            "environment:\n  ground_altitude_m: -11\n  ground_effect: false\n";
  EXPECT_EQ(test::parse_error_of(above), "");
}

TEST(InputFileRules, TheTurbulencesDefaultsFromThePathAreLocated) {
  // A hover (no airspeed for the spectra) with turbulence and no airspeed_mps: the error was
  // "m.yaml: environment.wind.turbulence.airspeed_mps: ..." from the solve, with no line.
  const std::string hover =
      test::valid_maneuver_with("speed: \"30\"", "speed: \"0.5\"") +
      "environment:\n  ground_altitude_m: -200\n  ground_effect: false\n  wind:\n"
      "    turbulence:\n      wind_20ft_mps: 3\n";
  EXPECT_NE(test::parse_error_of(hover).find("m.yaml:17: environment.wind.turbulence.airspeed_mps: "
                                             "the path's mean airspeed is 0.5"),
            std::string::npos)
      << test::parse_error_of(hover);
  // (Line 17: the turbulence mapping's first line.) Starting 1 m above the ground, outside the
  // low-altitude model: at the same line.
  const std::string low =
      replaced(test::valid_maneuver_with("speed: \"30\"", "speed: \"0.5\""), "down: \"-100\"",
               "down: \"-1\"") +
      "environment:\n  ground_altitude_m: 0\n  ground_effect: false\n"
      "  wind:\n    turbulence:\n      wind_20ft_mps: 3\n      airspeed_mps: 20\n";
  EXPECT_NE(test::parse_error_of(low).find("m.yaml:17: environment.wind.turbulence.height_m"),
            std::string::npos)
      << test::parse_error_of(low);
}
