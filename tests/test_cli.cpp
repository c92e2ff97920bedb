// End to end through the command: every shipped maneuver in both schemes, exit codes, CSV
// and report contents.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_fixtures.hpp"

namespace fs = std::filesystem;

using namespace tss_test;

namespace {

const char* kPaperManeuvers[] = {"hurdle_hop",    "slalom_sideslip", "slalom_heading",
                                 "side_step",     "turn_left_40s",   "turn_right_40s",
                                 "turn_left_20s", "turn_right_20s"};

double max_abs(const std::vector<double>& v, std::size_t from = 0) {
  double m = 0.0;
  for (std::size_t k = from; k < v.size(); ++k) m = std::max(m, std::abs(v[k]));
  return m;
}

}  // namespace

class PaperManeuver : public ::testing::TestWithParam<const char*> {};

// Default (drift-corrected) scheme: within 1 m throughout, inside the limits, steady at the end.
TEST_P(PaperManeuver, DriftCorrectedTracksWithinOneMetreAndEndsSteady) {
  const std::string name = GetParam();
  const CommandRun r = run("'" + maneuver(name) + "' --report report.json", name);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("tss (drift-corrected)"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << "no progress bar on a pipe";
  const Csv csv = read_csv(r.dir / (name + ".csv"));
  ASSERT_GT(csv.rows(), 300u);
  double worst = 0.0;
  for (std::size_t k = 0; k < csv.rows(); ++k) {
    const double dn = csv["R_N"][k] - csv["R_N_des"][k], de = csv["R_E"][k] - csv["R_E_des"][k],
                 dd = csv["R_D"][k] - csv["R_D_des"][k];
    worst = std::max(worst, std::sqrt(dn * dn + de * de + dd * dd));
  }
  EXPECT_LT(worst, 1.0) << name;
  for (const char* c : {"delta_A_frac", "delta_B_frac", "delta_P_frac"})
    EXPECT_LE(max_abs(csv[c]), 1.0) << c;
  for (double f : csv["delta_C_frac"]) {
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
  }
  // The slow-timescale fractions use the same affine map as the applied controls' fractions.
  for (const std::string c : {"delta_A", "delta_B", "delta_P"}) {
    const auto& u = csv[c];
    const auto& f = csv[c + "_frac"];
    std::size_t far = 0;
    for (std::size_t k = 0; k < csv.rows(); ++k)
      if (std::abs(u[k] - u[0]) > std::abs(u[far] - u[0])) far = k;
    ASSERT_GT(std::abs(u[far] - u[0]), 1e-4) << c;
    const double gain = (f[far] - f[0]) / (u[far] - u[0]), offset = f[0] - gain * u[0];
    for (std::size_t k = 0; k < csv.rows(); k += 37)
      EXPECT_NEAR(csv[c + "_bar_frac"][k], gain * csv[c + "_bar"][k] + offset, 1e-4) << c;
  }
  const double t_end = csv["t"].back();
  std::size_t from = 0;
  while (csv["t"][from] < t_end - 2.0) ++from;
  for (const char* rate : {"p_deg_s", "q_deg_s", "r_deg_s"})
    EXPECT_LT(max_abs(csv[rate], from), 1.0) << rate;

  std::ifstream report_file(r.dir / "report.json");
  const auto report = nlohmann::json::parse(report_file);
  EXPECT_EQ(report["status"], "ok");
  EXPECT_EQ(report["method"], "tss");
  EXPECT_FALSE(report["saturated"].get<bool>());
  EXPECT_TRUE(report["failure_time_s"].is_null());
  EXPECT_NEAR(report["max_position_error_m"].get<double>(), worst, 1e-5);
  EXPECT_GT(report["rhs_evaluations"].get<double>(), 0.0);
  EXPECT_GT(report["cpu_seconds"].get<double>(), 0.0);
  for (double s : report["control_sign_changes_per_s"]) EXPECT_LT(s, 1.0) << "control oscillation";
}

// The paper's open-loop scheme runs every maneuver to completion and reports its figures.
TEST_P(PaperManeuver, PaperSchemeRunsToCompletion) {
  const std::string name = GetParam();
  const CommandRun r =
      run("'" + maneuver(name) + "' --no-drift-correction --report report.json -o paper.csv",
          name + "_paper");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream report_file(r.dir / "report.json");
  const auto report = nlohmann::json::parse(report_file);
  EXPECT_EQ(report["scheme"], "paper");
  EXPECT_TRUE(report["max_position_error_m"].is_number());
  EXPECT_TRUE(report["final_rates_deg_s"].is_array());
  if (name == "hurdle_hop") {
    EXPECT_LT(report["max_position_error_m"].get<double>(), 5.0);
    EXPECT_LT(report["final_position_error_m"].get<double>(), 5.0);
    for (double rate : report["final_rates_deg_s"]) EXPECT_LT(rate, 1.0);
  }
}

// The baselines on every shipped maneuver: LO converges on all of them, and so does the
// integration method except on the hurdle-hop, where it diverges until delta_A needs more
// than its rate limit at 14.44 s (docs, baselines: the inverse of its marginally unstable
// transmission zeros; without rate limits its position limit stops it at 14.56 s).
TEST_P(PaperManeuver, BaselinesConvergeExceptTheIntegrationMethodOnTheHurdleHop) {
  const std::string name = GetParam();
  for (const std::string method : {"lo", "integration"}) {
    const CommandRun r =
        run("'" + maneuver(name) + "' --method " + method + " --report report.json",
            name + "_" + method);
    std::ifstream report_file(r.dir / "report.json");
    const auto report = nlohmann::json::parse(report_file);
    EXPECT_EQ(report["method"], method);
    if (name == "hurdle_hop" && method == "integration") {
      ASSERT_EQ(r.exit_code, 3) << r.output;
      EXPECT_EQ(report["status"], "saturated");
      EXPECT_EQ(report["saturated_control"], "delta_A");
      EXPECT_EQ(report["saturated_limit"], "rate");
      EXPECT_NEAR(report["failure_time_s"].get<double>(), 14.4375, 1e-9);
      EXPECT_NE(report["message"].get<std::string>().find("delta_A rate-saturates"),
                std::string::npos);
    } else {
      ASSERT_EQ(r.exit_code, 0) << method << ": " << r.output;
      EXPECT_EQ(report["status"], "ok");
      EXPECT_LT(report["max_position_error_m"].get<double>(), 1.0) << method;
    }
  }
}

// The 20 s turns set solver.attitude_filter_frequency: 30 (their files say why): with the
// default 20 rad/s the filter's 0.1 s lag leaves them just over 1 m (docs, filter study).
TEST(Cli, TwentySecondTurnsNeedTheirFasterFilter) {
  for (const std::string name : {"turn_left_20s", "turn_right_20s"}) {
    std::ifstream in(maneuver(name));
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    const auto at = yaml.find("  attitude_filter_frequency: 30");
    ASSERT_NE(at, std::string::npos) << name;
    const fs::path defaulted = fs::temp_directory_path() / (name + "_default_filter.yaml");
    std::ofstream(defaulted) << yaml.erase(at,
                                           std::string("  attitude_filter_frequency: 30").size());
    auto max_error = [&](const std::string& file, const std::string& tag) {
      const CommandRun r = run("'" + file + "' --report report.json", tag);
      EXPECT_EQ(r.exit_code, 0) << r.output;
      std::ifstream report_file(r.dir / "report.json");
      return nlohmann::json::parse(report_file)["max_position_error_m"].get<double>();
    };
    EXPECT_LT(max_error(maneuver(name), name + "_shipped"), 1.0) << name;
    EXPECT_GT(max_error(defaulted.string(), name + "_default"), 1.0) << name;
  }
}

// solver.attitude_filter_lead feeds the filter its lag ahead: on the Bo-105 side-step it cuts
// the drift-corrected error about fourfold (0.16 -> 0.04 m), on the Puma it makes the slow loop
// ring until a control saturates, which is why it is off by default (docs, filter study).
TEST(Cli, AttitudeFilterLeadIsWiredHelpsTheBo105AndUpsetsThePuma) {
  const fs::path file = fs::temp_directory_path() / "tss_cli_lead.yaml";
  auto fly = [&](const char* heli, const char* lead, const std::string& tag) {
    std::ofstream(file) << "model: {builtin: " << heli
                        << "}\ntrajectory: {kind: side_step}\nconstraint: {heading_deg: 0}\n"
                           "solver: {attitude_filter_lead: "
                        << lead << "}\n";
    const CommandRun r = run("'" + file.string() + "' --report report.json", tag);
    std::ifstream report_file(r.dir / "report.json");
    return std::make_pair(r.exit_code,
                          nlohmann::json::parse(report_file)["max_position_error_m"].get<double>());
  };
  const auto off = fly("bo105", "false", "lead_off"), on = fly("bo105", "true", "lead_on");
  ASSERT_EQ(off.first, 0);
  ASSERT_EQ(on.first, 0);
  EXPECT_LT(on.second, 0.5 * off.second) << on.second << " vs " << off.second;
  EXPECT_EQ(fly("puma", "false", "lead_puma_off").first, 0);
  EXPECT_EQ(fly("puma", "true", "lead_puma_on").first, 3);
}

INSTANTIATE_TEST_SUITE_P(Shipped, PaperManeuver, ::testing::ValuesIn(kPaperManeuvers));

TEST(Cli, AnalyzePrintsPolesAndZeros) {
  const CommandRun text = run("analyze bo105", "analyze");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("finite transmission zeros"), std::string::npos);
  const CommandRun json = run("analyze '" + maneuver("side_step") + "' --json", "analyze_json");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const auto j = nlohmann::json::parse(json.output);
  EXPECT_EQ(j["outputs"], "R_N, R_E, R_D, psi");  // hover: the heading output set
  EXPECT_EQ(j["poles"].size(), 12u);
  EXPECT_FALSE(j["transmission_zeros"].empty());
}

TEST(Cli, UsageErrorExitsOne) {
  EXPECT_EQ(run("", "usage").exit_code, 1);
  EXPECT_EQ(run("'" + maneuver("hurdle_hop") + "' --method nonsense", "usage2").exit_code, 1);
}

TEST(Cli, InfeasibleManeuverExitsThreeAndKeepsPartialResults) {
  const fs::path file = fs::temp_directory_path() / "tss_cli_infeasible.yaml";
  std::ofstream(file) << "model: {builtin: bo105}\ntrajectory: {kind: hurdle_hop, height: 50, "
                         "hop_duration: 10, duration: 20}\n";
  const CommandRun r = run("'" + file.string() + "' --report report.json", "infeasible");
  ASSERT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("saturates at t ="), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("delta_C"), std::string::npos) << r.output;
  std::ifstream report_file(r.dir / "report.json");
  const auto report = nlohmann::json::parse(report_file);
  EXPECT_EQ(report["status"], "saturated");
  EXPECT_TRUE(report["saturated"].get<bool>());
  const double t_fail = report["failure_time_s"].get<double>();
  EXPECT_GT(t_fail, 1.0);
  const Csv csv = read_csv(r.dir / "tss_cli_infeasible.csv");
  EXPECT_NEAR(csv["t"].back(), t_fail, 1e-6);  // everything up to the failure, nothing after
}

// A `table` trajectory end to end: a straight 30 m/s flight with a smooth 10 m climb, given
// as rows every 0.5 s. It must start in trim (the table's slope at t = 0, not a hover) and
// track within a metre.
TEST(Cli, TableTrajectoryFliesEndToEnd) {
  const fs::path dir = fs::temp_directory_path() / "tss_cli_table_input";
  fs::create_directories(dir);
  {
    std::ofstream table(dir / "climb.csv");
    table << "t,R_N,R_E,R_D\n";
    for (int k = 0; k <= 60; ++k) {
      const double t = 0.5 * k, s = std::clamp((t - 5.0) / 20.0, 0.0, 1.0);
      const double climb = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);  // C2 smoothstep
      table << t << ',' << 30.0 * t << ",0," << -100.0 - 10.0 * climb << '\n';
    }
  }
  std::ofstream(dir / "climb.yaml") << "trajectory:\n  kind: table\n  file: climb.csv\n";
  const CommandRun r = run("'" + (dir / "climb.yaml").string() + "' --report report.json", "table");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream report_file(r.dir / "report.json");
  const auto report = nlohmann::json::parse(report_file);
  EXPECT_LT(report["max_position_error_m"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(report["duration_s"].get<double>(), 30.0);
  const Csv csv = read_csv(r.dir / "climb.csv");
  EXPECT_NEAR(csv["V"].front(), 30.0, 1e-6);  // trimmed at the table's initial speed
  EXPECT_NEAR(csv["R_D"].back(), -110.0, 0.5);
}

// The environment through the command: a trim in the steady air of a file's environment
// section, a run whose CSV carries the air it flew through, and a located error.
TEST(Cli, NumericOptionsOutOfRangeSayWhatIsWanted) {
  // CLI11's own checks printed "Value 0 not in range 0.000000 to 1.79...e308".
  const CommandRun zero = run("trim --model bo105 --duration 0", "range_duration");
  EXPECT_NE(zero.exit_code, 0);
  EXPECT_NE(zero.output.find("--duration: must be a number > 0, got 0"), std::string::npos)
      << zero.output;
  EXPECT_EQ(zero.output.find("179769"), std::string::npos) << zero.output;
  const CommandRun negative = run("hq bo105 --speed-kt -5", "range_speed");
  EXPECT_NE(negative.exit_code, 0);
  EXPECT_NE(negative.output.find("--speed-kt: must be a number >= 0, got -5"), std::string::npos)
      << negative.output;
  const CommandRun help = run("trim --help", "range_help");
  EXPECT_NE(help.output.find("ground speed, m/s (the airspeed in calm air"), std::string::npos)
      << help.output;
}

TEST(Cli, TrimAndRunInAnEnvironment) {
  const std::string examples = tss_test::data_dir() + "/../examples/environment/";
  const CommandRun calm = run("trim --model bo105_nonlinear --speed 0 --json", "env_trim_calm");
  const CommandRun high = run("trim --model bo105_nonlinear --speed 0 --json --environment '" +
                                  examples + "bob_up_hot_high.yaml'",
                              "env_trim_high");
  ASSERT_EQ(calm.exit_code, 0) << calm.output;
  ASSERT_EQ(high.exit_code, 0) << high.output;
  const auto c = nlohmann::json::parse(calm.output), h = nlohmann::json::parse(high.output);
  EXPECT_FALSE(c.contains("environment"));
  // At the origin, 4000 m ISA+20: the table's 0.819129 kg/m^3 at 262.15 K, at 282.15 K.
  EXPECT_NEAR(h["environment"]["density_ratio"].get<double>(), 0.819129 / 1.225 * 262.15 / 282.15,
              1e-6);
  EXPECT_GT(h["controls"]["delta_C"]["rad"].get<double>(),
            c["controls"]["delta_C"]["rad"].get<double>());
  EXPECT_GT(h["rotor"]["ground_effect_R_over_4z_squared"].get<double>(), 0.0);

  const CommandRun flown = run("'" + examples + "hurdle_hop_headwind.yaml' -o hop.csv", "env_run");
  ASSERT_EQ(flown.exit_code, 0) << flown.output;
  const Csv csv = read_csv(flown.dir / "hop.csv");
  ASSERT_TRUE(csv.columns.count("wind_N_mps")) << "no wind columns";
  for (double w : csv["wind_N_mps"]) EXPECT_NEAR(w, -5.144, 1e-12);

  const fs::path bad = fs::temp_directory_path() / "tss_cli_bad_environment.yaml";
  std::ofstream(bad) << "environment:\n  altitude_m: -3000\n";
  const CommandRun error =
      run("trim --model bo105_nonlinear --environment '" + bad.string() + "'", "env_bad");
  EXPECT_EQ(error.exit_code, 2);
  EXPECT_NE(error.output.find("tss_cli_bad_environment.yaml:2: environment.altitude_m"),
            std::string::npos)
      << error.output;
  // An environment the model refuses (the linear Bo-105 at altitude) is an error at the file's
  // section, by trim, analyze and hq alike: it said "environment:0:" (issue 39).
  const fs::path at_altitude = fs::temp_directory_path() / "tss_cli_high_environment.yaml";
  std::ofstream(at_altitude) << "name: high\nenvironment:\n  altitude_m: 1000\n";
  for (const std::string command : {"trim --model bo105", "analyze bo105", "hq bo105"}) {
    const CommandRun refused =
        run(command + " --environment '" + at_altitude.string() + "'", "env_high");
    EXPECT_EQ(refused.exit_code, 2) << command;
    EXPECT_NE(refused.output.find("tss_cli_high_environment.yaml:3: environment: a linear model"),
              std::string::npos)
        << command << ": " << refused.output;
  }
}

// Power through the command: a bob-up that runs out of power stops with exit 3 and says so in
// the report; its CSV carries the power beside what is available, and a model without power
// data keeps the columns it had.
TEST(Cli, RunStopsOnThePowerLimit) {
  const std::string examples = tss_test::data_dir() + "/../examples/environment/";
  const CommandRun r =
      run("'" + examples + "bob_up_power_limited.yaml' -o bob.csv --report r.json", "power_stop");
  ASSERT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("power limit reached"), std::string::npos) << r.output;
  std::ifstream report_file(r.dir / "r.json");
  const auto report = nlohmann::json::parse(report_file);
  EXPECT_EQ(report["saturated_limit"], "power");
  EXPECT_EQ(report["saturated_control"], "delta_C");
  EXPECT_LT(report["hq_metrics"]["power"]["smallest_power_margin"]["kW"].get<double>(), 0.0);
  const Csv csv = read_csv(r.dir / "bob.csv");
  ASSERT_TRUE(csv.columns.count("power_kW") && csv.columns.count("power_available_kW"));
  EXPECT_FALSE(csv.columns.count("torque_limit_kNm"));  // the shipped file has no torque limit
  EXPECT_GT(csv["power_kW"].back(), csv["power_available_kW"].back());
  EXPECT_NEAR(csv["t"].back(), report["failure_time_s"].get<double>(), 1e-9);

  const CommandRun lynx =
      run("'" + examples +
              "bob_up_power_limited.yaml' -o lynx.csv "
              "--set model.builtin=lynx_nonlinear --set environment.altitude_m=0",
          "power_none");
  ASSERT_EQ(lynx.exit_code, 0) << lynx.output;
  EXPECT_FALSE(read_csv(lynx.dir / "lynx.csv").columns.count("power_kW"));
}
