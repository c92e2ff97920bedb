// Overrides of a maneuver's fields (the Python package's dotted keys): the same maneuver as
// the file edited by hand, the file's own errors still at their lines, and an override's
// error naming the override.
#include <gtest/gtest.h>

#include "maneuver_text.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/maneuver_file.hpp"

using namespace tss;

using test::parse_error_of;

TEST(ManeuverOverrides, AreTheFileEditedByHand) {
  const std::string edited =
      test::valid_maneuver_with("  slow_step: 0.25", "  slow_step: 0.5\n  method: lo");
  const io::Maneuver by_hand = io::parse_maneuver(
      test::valid_maneuver_with("  speed: \"30\"", "  speed: \"20 + t\""), "m.yaml", ".");
  const io::Maneuver overridden = io::parse_maneuver(
      test::kValidManeuver, "m.yaml", ".",
      {{"trajectory.speed", "\"20 + t\""}, {"solver.slow_step", "0.5"}, {"solver.method", "lo"}});
  const io::Maneuver edited_solver = io::parse_maneuver(edited, "m.yaml", ".");
  EXPECT_EQ(overridden.solver.tss.slow_step_s, 0.5);
  EXPECT_EQ(overridden.solver.method, inverse::Method::kLo);
  EXPECT_EQ(overridden.solver.tss.slow_step_s, edited_solver.solver.tss.slow_step_s);
  for (double t : {0.0, 3.0, 9.5}) {
    EXPECT_EQ(overridden.trajectory->at(t).position, by_hand.trajectory->at(t).position) << t;
  }
  // The file's value, when not overridden, is untouched.
  EXPECT_NEAR(
      io::parse_maneuver(test::kValidManeuver, "m.yaml", ".", {}).trajectory->at(5.0).position(0),
      150.0, 1e-9);
}

TEST(ManeuverOverrides, AddMissingSectionsAndLaterOnesWin) {
  const io::Maneuver m = io::parse_maneuver(
      test::kValidManeuver, "m.yaml", ".",
      {{"constraint.heading_deg", "10"}, {"solver.method", "lo"}, {"solver.method", "tss"}});
  EXPECT_EQ(m.constraint.kind, inverse::ExtraCondition::kHeading);
  EXPECT_NEAR(m.constraint.value_rad, 10.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(m.solver.method, inverse::Method::kTss);
}

TEST(ManeuverOverrides, TheFilesOwnErrorKeepsItsLine) {
  const std::string bad = test::valid_maneuver_with("  slow_step: 0.25", "  slow_stepp: 0.25");
  EXPECT_EQ(parse_error_of(bad, {{"trajectory.duration", "20"}}).rfind("m.yaml:11: unknown key", 0),
            0u);
}

TEST(ManeuverOverrides, AnOverridesErrorNamesTheOverride) {
  EXPECT_EQ(parse_error_of(test::kValidManeuver,
                           {{"solver.slow_step", "0.5"}, {"trajectory.durtion", "5"}}),
            "m.yaml:0: override trajectory.durtion=5: unknown key 'durtion' in trajectory");
  EXPECT_EQ(parse_error_of(test::kValidManeuver, {{"trajectory.duration", "-5"}}),
            "m.yaml:0: override trajectory.duration=-5: trajectory.duration: must be positive, "
            "got -5");
  EXPECT_EQ(parse_error_of(test::kValidManeuver, {{"trajectory.kind.x", "1"}}),
            "m.yaml:0: override trajectory.kind.x=1: trajectory.kind is not a mapping");
  EXPECT_EQ(parse_error_of(test::kValidManeuver, {{".x", "1"}}),
            "m.yaml:0: override .x=1: a key part is empty");
  EXPECT_NE(
      parse_error_of(test::kValidManeuver, {{"name", "[unclosed"}}).find("the value is not YAML"),
      std::string::npos);
  // A value of the wrong kind where the file would have a mapping.
  EXPECT_EQ(parse_error_of(test::kValidManeuver, {{"solver", "3"}})
                .rfind("m.yaml:0: override solver=3: ", 0),
            0u);
}
