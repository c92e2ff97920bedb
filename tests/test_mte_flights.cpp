// The ADS-33 courses flown at their default aggressiveness (the acceptance: within
// 0.5 m of the course with controls in limits, on the linear and the nonlinear Bo-105), their
// assessment, and the agility boundary's monotonicity (a shorter time than the boundary
// reaches a limit, a longer one does not).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "mte_courses.hpp"
#include "test_paths.hpp"
#include "tss/io/agility.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/mte_report.hpp"
#include "tss/io/solve_maneuver.hpp"

using namespace tss;

namespace {

std::string course_text(const std::string& kind, const std::string& model) {
  return "model: {builtin: " + model + "}\ntrajectory: {kind: " + kind + "}\n";
}

// The shipped course file examples/mte/KIND.yaml.
std::string course_file(const std::string& kind) {
  return tss_test::data_dir() + "/../examples/mte/" + kind + ".yaml";
}

struct Flown {
  io::Maneuver maneuver;
  io::FlownManeuver flown;
  mte::MteAssessment assessment;
};

Flown fly_maneuver(io::Maneuver m) {
  Flown f;
  f.maneuver = std::move(m);
  f.flown = io::solve_maneuver(f.maneuver);
  const io::RunDescription run{&f.maneuver, f.flown.model_name, &f.flown.limits, &f.flown.result,
                               0.0};
  f.assessment = *io::assess_mte(run);
  return f;
}

Flown fly(const std::string& kind, const std::string& model,
          const std::vector<io::Override>& overrides = {}) {
  return fly_maneuver(io::parse_maneuver(course_text(kind, model), kind + ".yaml", ".", overrides));
}

}  // namespace

class CourseOnBo105 : public ::testing::TestWithParam<std::tuple<std::string, const char*>> {};

// The nonlinear Bo-105's file without its power section (no power limit): a model file in
// the temporary directory.
std::string bo105_nonlinear_without_power() {
  const std::string path =
      (std::filesystem::temp_directory_path() / "tss_bo105_nonlinear_no_power.yaml").string();
  std::ifstream in(tss_test::data_dir() + "/models/bo105_nonlinear.yaml");
  std::string text(std::istreambuf_iterator<char>(in), {});
  text = text.substr(0, text.find("\npower:\n") + 1);
  std::ofstream(path) << text;
  return path;
}

// The shipped file of each course (its solver settings said and explained in it).
TEST_P(CourseOnBo105, FliesWithinHalfAMetreInLimits) {
  const auto [kind, model] = GetParam();
  const std::vector<io::Override> set = {{"model.builtin", model}};
  if (kind == "ads33_vertical" && std::string(model) == "bo105_nonlinear") {
    // The bob-up's 25 ft in 4 s asks the nonlinear Bo-105 for 632 kW at 2.0 s, 1 % more than
    // the 626 kW its file assumes available: it stops there on power. docs/environment.md.
    const Flown limited = fly_maneuver(io::load_maneuver_file(course_file(kind), set));
    EXPECT_EQ(limited.flown.result.status, core::SolverStatus::kSaturated);
    EXPECT_EQ(limited.flown.result.failed_limit, inverse::LimitKind::kPower);
    EXPECT_FALSE(limited.assessment.feasible());
    const auto& p = limited.flown.result.power;
    EXPECT_LT(p.engine_power_W.back() / p.available_power_W.back(), 1.02);
  }
  // Without the power limit the bob-up flies, as the acceptance asks of the controls (the
  // course file names only its model and kind).
  const bool without_power = kind == "ads33_vertical" && std::string(model) == "bo105_nonlinear";
  const Flown f =
      without_power
          ? fly_maneuver(io::parse_maneuver("model: {file: '" + bo105_nonlinear_without_power() +
                                                "'}\ntrajectory: {kind: " + kind + "}\n",
                                            kind + ".yaml", ".", {}))
          : fly_maneuver(io::load_maneuver_file(course_file(kind), set));
  const auto& r = f.flown.result;
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_LT(r.metrics.max_position_error_m, 0.5);
  EXPECT_TRUE(r.metrics.within_limits);
  EXPECT_TRUE(f.assessment.feasible());
  EXPECT_TRUE(f.assessment.has_standard || f.assessment.mte == "depart_abort");
  // The items the inverse simulation tracks are met by construction: their value is the
  // residual tracking error, well inside the standard's desired band.
  for (const auto& item : f.assessment.items) {
    if (item.basis == mte::Basis::kTracked) {
      EXPECT_EQ(item.rating, mte::Rating::kDesired) << item.item.item << " " << item.value;
    }
  }
  // The heading the course sets is flown (its constraint): the nose within 2 deg.
  if (f.maneuver.constraint.kind == inverse::ExtraCondition::kHeading) {
    double worst = 0.0;
    for (std::size_t k = 0; k < r.flown.size(); ++k) {
      const double psi_des = f.maneuver.constraint.target_rad(r.flown.time_s[k]);
      worst = std::max(worst, std::abs(r.flown.state[k](core::kPsi) - psi_des));
    }
    // The command filter's lag (2 zeta / omega_n = 0.1 s) at the hovering turn's 42 deg/s peak
    // yaw rate leaves about a degree.
    EXPECT_LT(worst, core::deg_to_rad(2.0));
  }
}

INSTANTIATE_TEST_SUITE_P(Ads33, CourseOnBo105,
                         ::testing::Combine(::testing::ValuesIn(test::ads33_courses()),
                                            ::testing::Values("bo105", "bo105_nonlinear")),
                         [](const auto& param_info) {
                           return std::string(std::get<0>(param_info.param)) + "_" +
                                  std::get<1>(param_info.param);
                         });

// The pirouette's standard on the flown flight: tracked items desired, the lap time the
// course's, and the hover after it stable within the desired 5 s.
TEST(MteAssessment, PirouetteItemsAndBases) {
  const Flown f = fly("ads33_pirouette", "bo105");
  ASSERT_TRUE(f.assessment.has_standard);
  std::map<std::string, mte::ItemAssessment> by_item;
  for (const auto& i : f.assessment.items) by_item[i.item.item] = i;
  EXPECT_EQ(by_item.at("distance_from_circle").basis, mte::Basis::kTracked);
  EXPECT_LT(std::abs(by_item.at("distance_from_circle").value), 0.5);
  EXPECT_EQ(by_item.at("lap_time").basis, mte::Basis::kCourse);
  EXPECT_DOUBLE_EQ(by_item.at("lap_time").value, 45.0);
  EXPECT_EQ(by_item.at("lap_time").rating, mte::Rating::kDesired);
  EXPECT_EQ(by_item.at("time_to_stable_hover").basis, mte::Basis::kFlown);
  EXPECT_LT(by_item.at("time_to_stable_hover").value, 5.0);
}

// The hover's clock runs from the start of the deceleration until the flight stays within the
// desired 3 ft of the hover point (and the height and heading bands). The tracked flight is
// the course to a few centimetres, so the time is the course's own, found here from the
// course's geometry alone: the first time it is within 3 ft of its end point. Against the
// Scout/Attack entry (3 s desired, 8 s adequate): desired at a 3 s deceleration, adequate at
// 6 s.
TEST(MteAssessment, HoverTimeToStableHoverIsTheCoursesWithinTheBand) {
  for (const double deceleration_s : {3.0, 6.0}) {
    const Flown f = fly("ads33_hover", "bo105",
                        {{"trajectory.deceleration_time", std::to_string(deceleration_s)},
                         {"mte.class", "scout_attack"}});
    ASSERT_EQ(f.assessment.aircraft_class, "scout_attack");
    mte::ItemAssessment time;
    for (const auto& i : f.assessment.items)
      if (i.item.item == "time_to_stable_hover") time = i;
    const auto& course = *f.maneuver.trajectory;
    const auto end = course.at(course.duration_s()).position;
    double inside_s = 0.0;
    for (double t = 0.0; t <= course.duration_s(); t += 1e-3) {
      if ((course.at(t).position - end).head<2>().norm() <= core::feet_to_m(3)) {
        inside_s = t;
        break;
      }
    }
    const double approach_s = 2.0;
    EXPECT_NEAR(time.value, inside_s - approach_s, 0.1) << deceleration_s;
    EXPECT_EQ(time.rating, deceleration_s == 3.0 ? mte::Rating::kDesired : mte::Rating::kAdequate);
  }
}

// Bisection brackets the boundary; flying just either side of it again (independently of
// the search) gives the same verdicts.
TEST(AgilityBoundary, MonotoneAroundTheBoundary) {
  const std::string text = course_text("ads33_hovering_turn", "bo105");
  io::AgilityOptions o;
  o.relative_tolerance = 0.02;
  const auto b = io::find_agility_boundary(text, "turn.yaml", ".", {}, o);
  ASSERT_EQ(b.status, io::AgilityBoundary::Status::kFound);
  EXPECT_TRUE(b.feasible.feasible);
  EXPECT_FALSE(b.infeasible.feasible);
  EXPECT_GT(b.infeasible.factor, b.feasible.factor);
  EXPECT_LE(b.infeasible.factor - b.feasible.factor, 0.02 * b.feasible.factor + 1e-12);
  EXPECT_TRUE(b.infeasible.limit.reached);
  EXPECT_GE(b.infeasible.limit.control, 0);
  // A bounded search: the bracket doubles from 1, then halves to 2 %.
  EXPECT_LE(b.flights.size(), 12u);
  const double t_boundary = b.feasible.completion_time_s;
  const auto turn = [&](double turn_time) {
    return fly("ads33_hovering_turn", "bo105",
               {{"trajectory.turn_time", std::to_string(turn_time)}})
        .assessment.feasible();
  };
  EXPECT_FALSE(turn(0.9 * t_boundary));
  EXPECT_TRUE(turn(1.1 * t_boundary));
  EXPECT_TRUE(turn(2.0 * t_boundary));
}
