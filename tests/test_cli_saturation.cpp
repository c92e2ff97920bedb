// solver.saturation end to end through the command: the acceptance cases of the saturation
// contract (docs/maneuver-format.md, "Actuator limits").
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>
#include <vector>

#include "cli_fixtures.hpp"
#include "tss/core/units.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/model_registry.hpp"

using namespace tss_test;

namespace {

std::string example(const std::string& name) {
  return tss_test::data_dir() + "/../examples/saturation/" + name + ".yaml";
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The limits of the model a maneuver file flies, as the command loads them.
tss::model::ControlLimits limits_of(const std::string& maneuver_path) {
  const auto m = tss::io::load_maneuver_file(maneuver_path);
  return tss::io::model_limits(tss::io::make_any_model(m));
}

const char* const kControls[] = {"delta_A", "delta_B", "delta_C", "delta_P"};

// Every CSV row inside the position limits; consecutive rows inside the rate limits. The
// cyclic and pedals are constant over delta_t = 1/16 s (the shipped steps) and ramp over it;
// the two-timescale collective is sampled every row (delta_eta = 1/32 s).
void expect_rows_within_limits(const Csv& csv, const tss::model::ControlLimits& lim,
                               bool collective_is_spline) {
  const double delta_t = 1.0 / 16.0;
  const auto& t = csv["t"];
  for (int c = 0; c < 4; ++c) {
    const auto& u = csv[kControls[c]];
    for (std::size_t k = 0; k < csv.rows(); ++k) {
      ASSERT_GE(u[k], lim.min(c) - 2e-8) << kControls[c] << " at t = " << t[k];
      ASSERT_LE(u[k], lim.max(c) + 2e-8) << kControls[c] << " at t = " << t[k];
    }
    if (!lim.has_rate_limit(c)) continue;
    for (std::size_t k = 0; k + 2 < csv.rows(); ++k) {
      const double step = c == 2 && collective_is_spline ? t[k + 1] - t[k] : delta_t;
      // 2e-8: the CSV's 8 decimals of a control.
      ASSERT_LE(std::abs(u[k + 1] - u[k]), lim.rate_per_s(c) * step + 2e-8)
          << kControls[c] << " rate at t = " << t[k];
    }
  }
}

}  // namespace

TEST(CliSaturation, TheImpossibleHopStopsInStopModeAsBefore) {
  const auto r = run("'" + example("hurdle_hop_60m_10s") + "' --saturation stop --report r.json",
                     "sat_hop_stop");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("control delta_C saturates"), std::string::npos) << r.output;
  const auto report = read_json(r.dir / "r.json");
  EXPECT_EQ(report["saturation_mode"], "stop");
  EXPECT_EQ(report["saturated_control"], "delta_C");
  EXPECT_TRUE(report["saturation_intervals"].empty());
  EXPECT_EQ(report["held_slow_intervals"], 0);
  EXPECT_EQ(report["unmet_held_steps"], 0);  // counted in hold mode only
}

TEST(CliSaturation, TheImpossibleHopInHoldModeRunsToTheEndInsideTheLimits) {
  const std::string path = example("hurdle_hop_60m_10s");
  const auto r = run("'" + path + "' -o hop.csv --report r.json", "sat_hop_hold");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("saturated: held"), std::string::npos) << r.output;
  const Csv csv = read_csv(r.dir / "hop.csv");
  EXPECT_NEAR(csv["t"].back(), 25.0, 1e-9);
  expect_rows_within_limits(csv, limits_of(path), true);

  const auto report = read_json(r.dir / "r.json");
  EXPECT_EQ(report["status"], "ok");
  EXPECT_EQ(report["saturation_mode"], "hold");
  EXPECT_TRUE(report["saturated"].get<bool>());
  const auto& intervals = report["saturation_intervals"];
  ASSERT_FALSE(intervals.empty());
  double last_end = 0.0;
  bool collective = false;
  for (const auto& s : intervals) {
    EXPECT_LT(s["start_s"].get<double>(), s["end_s"].get<double>());
    last_end = std::max(last_end, s["end_s"].get<double>());
    collective |= s["control"] == "delta_C" && s["limit"] == "position";
  }
  EXPECT_TRUE(collective) << intervals.dump(1);
  EXPECT_GE(report["held_slow_intervals"].get<int>(), 5);  // the collective's held intervals

  // The CSV's delta_C_sat marks the rows of the collective's intervals.
  const auto& sat = csv["delta_C_sat"];
  double marked = 0.0;
  for (double v : sat) marked += v;
  EXPECT_GT(marked, 0.0);
}

namespace {

// A hold-mode run through the command whose position error is back under 1 m within 10 s of
// the end of its last saturation (the acceptance of the hold), read from its CSV and report.
void expect_back_on_the_path_within_10s(const std::string& path, const std::string& tag) {
  const auto r = run("'" + path + "' -o hop.csv --report r.json", tag);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Csv csv = read_csv(r.dir / "hop.csv");
  expect_rows_within_limits(csv, limits_of(path), true);
  const auto report = read_json(r.dir / "r.json");
  double last_end = 0.0;
  for (const auto& s : report["saturation_intervals"])
    last_end = std::max(last_end, s["end_s"].get<double>());
  ASSERT_GT(last_end, 0.0) << tag;
  // From the CSV: the first row after which the error stays under 1 m to the end.
  const auto& t = csv["t"];
  const auto& e = csv["position_error_m"];
  double worst = 0.0, back_at = NAN;
  for (std::size_t k = 0; k < csv.rows(); ++k) {
    worst = std::max(worst, e[k]);
    if (e[k] >= 1.0) back_at = NAN;
    if (e[k] < 1.0 && std::isnan(back_at)) back_at = t[k];
  }
  EXPECT_GT(worst, 1.0) << "the hop cannot be flown: the helicopter falls behind";
  ASSERT_FALSE(std::isnan(back_at)) << tag << ": never back under 1 m";
  EXPECT_LT(back_at - last_end, 10.0) << tag;
  EXPECT_GE(t.back() - back_at, 5.0) << tag << ": back under 1 m for at least 5 s";
  // The report's recovery time says the same.
  ASSERT_TRUE(report["recovery_time_s"].is_number()) << tag;
  EXPECT_NEAR(report["recovery_time_s"].get<double>(), std::max(0.0, back_at - last_end), 1e-6)
      << tag;
}

// A copy of a saturation example with some of its text replaced, in the test's directory.
std::string edited_example(const std::string& name, const std::string& tag,
                           const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text = read_text(example(name));
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const fs::path dir = fs::temp_directory_path() / ("tss_cli_edit_" + tag);
  fs::create_directories(dir);
  const fs::path path = dir / (name + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace

// With position limits only (rates of 1000 deg/s, which never bind).
TEST(CliSaturation, WithPositionLimitsOnlyTheHopComesBackToThePathWithin10s) {
  expect_back_on_the_path_within_10s(example("hurdle_hop_60m_10s_position_limits"),
                                     "sat_hop_recovery");
}

// With the model files' assumed rate limits, on the linear and the nonlinear Bo-105. Before
// the hold's look-ahead (solver.saturation_horizon) and braked fast problem
// (solver.saturation_rate_time) this hop departed (607 m, 214 m at the end).
TEST(CliSaturation, WithTheAssumedRateLimitsTheHopComesBackToThePathWithin10s) {
  expect_back_on_the_path_within_10s(example("hurdle_hop_60m_10s"), "sat_hop_rates");
  expect_back_on_the_path_within_10s(
      edited_example("hurdle_hop_60m_10s", "nonlinear",
                     {{"builtin: bo105", "builtin: bo105_nonlinear"}}),
      "sat_hop_rates_nonlinear");
}

// Two neighbours of that hop which departed with the braked fast problem alone (horizon 0,
// README's table): 50 m in 10 s and 45 m in 12 s.
TEST(CliSaturation, NeighbouringHopsComeBackToo) {
  expect_back_on_the_path_within_10s(
      edited_example("hurdle_hop_60m_10s", "h50", {{"height: 60", "height: 50"}}), "sat_hop_50");
  expect_back_on_the_path_within_10s(
      edited_example("hurdle_hop_60m_10s", "h45",
                     {{"height: 60", "height: 45"}, {"hop_duration: 10", "hop_duration: 12"}}),
      "sat_hop_45");
}

TEST(CliSaturation, LoAndIntegrationHoldTheSameWayAndReportIt) {
  const std::string path = example("hurdle_hop_60m_10s");
  for (const std::string method : {"lo", "integration"}) {
    const auto r = run("'" + path + "' --method " + method + " -o hop.csv --report r.json",
                       "sat_hop_" + method);
    // Flown to the end inside the limits; where the held flight is not back on the path by
    // then, the run says so (exit 3; it was exit 0 on 4cfc282, 45 m off at the end).
    ASSERT_TRUE(r.exit_code == 0 ||
                (r.exit_code == 3 &&
                 r.output.find("hold: not back on the path by the end") != std::string::npos))
        << r.output;
    const Csv csv = read_csv(r.dir / "hop.csv");
    EXPECT_NEAR(csv["t"].back(), 25.0, 1e-9);
    expect_rows_within_limits(csv, limits_of(path), false);
    const auto report = read_json(r.dir / "r.json");
    ASSERT_FALSE(report["saturation_intervals"].empty()) << method;
    EXPECT_EQ(report["saturation_intervals"][0]["problem"], "step");
    // Steps whose best point in the box missed the path with no control on a bound are
    // counted, not hidden: lo meets two on this hop (measured), every one a step of the run.
    const int unmet = report["unmet_held_steps"].get<int>();
    EXPECT_GE(unmet, method == "lo" ? 1 : 0) << method;
    EXPECT_LE(unmet, static_cast<int>(csv["t"].size())) << method;
  }
}

TEST(CliSaturation, ABindingRateLimitOnTheSideStepIsReportedAndTheTargetStillReached) {
  const std::string path = example("side_step_slow_cyclic");
  const auto lim = limits_of(path);
  ASSERT_NEAR(lim.rate_per_s(tss::core::kDeltaA), tss::core::deg_to_rad(2.4), 1e-15);
  const auto r = run("'" + path + "' -o step.csv --report r.json", "sat_side_step");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Csv csv = read_csv(r.dir / "step.csv");
  expect_rows_within_limits(csv, lim, true);
  const auto report = read_json(r.dir / "r.json");
  bool rate = false;
  for (const auto& s : report["saturation_intervals"])
    rate |= s["control"] == "delta_A" && s["limit"] == "rate";
  EXPECT_TRUE(rate) << report["saturation_intervals"].dump(1);
  EXPECT_LT(report["final_position_error_m"].get<double>(), 1.0);
  // And in stop mode the same file ends at the rate limit.
  const auto stopped = run("'" + path + "' --saturation stop", "sat_side_step_stop");
  EXPECT_EQ(stopped.exit_code, 3);
  EXPECT_NE(stopped.output.find("delta_A rate-saturates"), std::string::npos) << stopped.output;
}

// Maneuvers that never saturate give the same CSV in both modes, byte for byte: every shipped
// maneuver, with each method.
TEST(CliSaturation, ShippedManeuversGiveTheSameCsvInBothModes) {
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(tss_test::data_dir() + "/maneuvers")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().stem().string();
    const char* const variants[] = {"tss", "tss --no-drift-correction", "lo", "integration"};
    for (const std::string method : variants) {
      const std::string tag =
          "sat_same_" + name + "_" + method.substr(0, 3) + std::to_string(method.size());
      const std::string common = "'" + entry.path().string() + "' -q --method " + method;
      const auto stop = run(common + " --saturation stop -o out.csv", tag + "_stop");
      if (stop.exit_code == 3) continue;  // this method saturates on this maneuver
      const auto hold = run(common + " --saturation hold -o out.csv", tag + "_hold");
      ASSERT_EQ(stop.exit_code, 0) << name << " " << method << ": " << stop.output;
      ASSERT_EQ(hold.exit_code, 0) << name << " " << method << ": " << hold.output;
      EXPECT_EQ(read_text(stop.dir / "out.csv"), read_text(hold.dir / "out.csv"))
          << name << " " << method;
      ++compared;
    }
  }
  EXPECT_GE(compared, 30) << "most shipped maneuvers fly with every method without saturating";
}

TEST(CliSaturation, BadSaturationValuesAreLocatedErrors) {
  const fs::path dir = fs::temp_directory_path() / "tss_cli_sat_bad";
  fs::create_directories(dir);
  const std::string text = read_text(example("side_step_slow_cyclic"));
  {
    std::ofstream(dir / "mode.yaml")
        << std::string(text).replace(text.find("saturation: hold"), 16, "saturation: clamp");
    const auto r = run("'" + (dir / "mode.yaml").string() + "'", "sat_bad_mode");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("mode.yaml:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("solver.saturation: expected stop or hold"), std::string::npos)
        << r.output;
  }
  {
    std::ofstream(dir / "rate.yaml")
        << std::string(text).replace(text.find("theta_1c: 2.4"), 13, "theta_1c: -1");
    const auto r = run("'" + (dir / "rate.yaml").string() + "'", "sat_bad_rate");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("rate.yaml:15:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("model.control_rate_limits_deg_s.theta_1c: must be positive"),
              std::string::npos)
        << r.output;
  }
  for (const std::string key : {"saturation_horizon", "saturation_rate_time"}) {
    std::ofstream(dir / (key + ".yaml")) << text << "  " << key << ": -0.5\n";
    const auto r = run("'" + (dir / (key + ".yaml")).string() + "'", "sat_bad_" + key);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find(key + ".yaml:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("solver." + key + ": must not be negative"), std::string::npos)
        << r.output;
  }
  const auto r =
      run("'" + example("side_step_slow_cyclic") + "' --saturation clamp", "sat_bad_cli");
  EXPECT_EQ(r.exit_code, 1) << r.output;
}
