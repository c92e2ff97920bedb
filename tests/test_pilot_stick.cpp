// The pilot's stick through the response types' command models (hq/pilot_stick.hpp): fed
// forward through an ACAH command model written here, the stick of a flown side-step gives back
// the flown roll attitude; each command model's inverse against its closed form; the delay is
// a lead; the maneuver file's response_type section and its errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "maneuver_text.hpp"
#include "test_paths.hpp"
#include "tss/hq/pilot_stick.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/run_output.hpp"
#include "tss/io/solve_maneuver.hpp"

using namespace tss;

namespace {

// A column of a run's table (full precision).
std::vector<double> column(const io::RunTable& table, const std::string& name) {
  std::size_t j = 0;
  while (j < table.columns.size() && table.columns[j] != name) ++j;
  EXPECT_LT(j, table.columns.size()) << "no column " << name;
  std::vector<double> values;
  for (std::size_t k = 0; j < table.columns.size() && k < table.rows(); ++k)
    values.push_back(table.values[k * table.columns.size() + j]);
  return values;
}

// Four-point Lagrange interpolation of equally spaced samples y at t (the test's own, not the
// library's spline).
double lagrange(const std::vector<double>& y, double t0, double h, double t) {
  const double u = (t - t0) / h;
  const auto n = static_cast<long>(y.size());
  long k = std::clamp(static_cast<long>(std::floor(u)) - 1, 0L, n - 4);
  double sum = 0.0;
  for (long i = k; i < k + 4; ++i) {
    double w = 1.0;
    for (long j = k; j < k + 4; ++j)
      if (j != i) w *= (u - double(j)) / double(i - j);
    sum += w * y[static_cast<std::size_t>(i)];
  }
  return sum;
}

hq::FlownResponse samples(double T, int n) {
  hq::FlownResponse f;
  for (int k = 0; k <= n; ++k) {
    f.time_s.push_back(T * k / n);
    for (auto* v : {&f.phi_rad, &f.theta_rad, &f.psi_rad, &f.height_m, &f.forward_speed_mps,
                    &f.lateral_speed_mps})
      v->push_back(0.0);
  }
  return f;
}

}  // namespace

TEST(PilotStick, AnAcahSticksFedForwardThroughTheCommandModelGivesBackTheFlownRoll) {
  // The paper's side-step on the Bo-105 (roll to about 20 deg and back), ACAH in roll, samples
  // every 1/256 s (the Lagrange interpolation below is then far below 1e-6).
  const double w = 3.0, zeta = 0.75, K = 0.4;
  const io::Maneuver m = io::load_maneuver_file(
      tss_test::data_dir() + "/maneuvers/side_step.yaml",
      {{"response_type.roll",
        "{type: attitude, natural_frequency_rad_s: 3, damping: 0.75, attitude_per_stick_rad: 0.4}"},
       {"solver.integration_step", "0.00390625"}});
  const io::FlownManeuver flown = io::solve_maneuver(m);
  ASSERT_TRUE(flown.result.ok()) << flown.result.message;
  const io::RunDescription run{&m, flown.model_name, &flown.limits, &flown.result, 0.0};
  const io::RunTable table = io::run_table(run);
  const std::vector<double> t = column(table, "t"), stick = column(table, "stick_lateral");
  std::vector<double> phi = column(table, "phi_deg");
  for (double& v : phi) v *= std::numbers::pi / 180.0;
  ASSERT_GT(t.size(), 1000u);
  const double h = t[1] - t[0];
  // The command model, x'' + 2 zeta w x' + w^2 x = K w^2 stick with x = phi - phi_0, by RK4 at
  // the sample spacing from the trim (at rest).
  auto accel = [&](double time, double x, double v) {
    return w * w * (K * lagrange(stick, t[0], h, time) - x) - 2.0 * zeta * w * v;
  };
  double x = 0.0, v = 0.0, largest = 0.0, peak_phi = 0.0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double tk = t[k];
    const double k1x = v, k1v = accel(tk, x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(tk + 0.5 * h, x + 0.5 * h * k1x, k2x);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(tk + 0.5 * h, x + 0.5 * h * k2x, k3x);
    const double k4x = v + h * k3v, k4v = accel(tk + h, x + h * k3x, k4x);
    x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    largest = std::max(largest, std::abs(x - (phi[k + 1] - phi[0])));
    peak_phi = std::max(peak_phi, std::abs(phi[k + 1] - phi[0]));
  }
  EXPECT_GT(peak_phi, 0.02);  // a real roll manoeuvre (rad)
  EXPECT_LT(largest, 1e-6);   // the flown roll attitude given back
  // The report says which command model and how far the stick went.
  const std::string report = io::report_json(run);
  EXPECT_NE(report.find("\"command_model\": \"attitude (ACAH)\""), std::string::npos);
  EXPECT_NE(report.find("\"stick_lateral\""), std::string::npos);
}

TEST(PilotStick, EachCommandModelsInverseIsItsClosedForm) {
  // Signals with zero second derivative at both ends (the natural spline's ends): the spline's
  // derivatives are then those of the signal to O(h^2).
  const double T = 4.0, a = 0.3, om = std::numbers::pi / T;
  hq::FlownResponse f = samples(T, 4000);
  for (std::size_t k = 0; k < f.time_s.size(); ++k) {
    const double s = std::sin(om * f.time_s[k]);
    f.theta_rad[k] = a * s;
    f.psi_rad[k] = 3.0 + a * s;  // heading from 3 rad (wraps past pi: unwrapped)
    f.height_m[k] = 10.0 + a * s;
    f.forward_speed_mps[k] = 2.0 + a * s;
  }
  hq::ResponseTypes types;
  types.pitch = hq::RateCommand{0.3, 0.5};
  types.yaw = hq::RateCommand{0.2, 0.8};
  types.heave = hq::VerticalRateCommand{2.5, 4.0};
  types.longitudinal = hq::TranslationalRateCommand{3.0, 5.0};
  types.pitch.reset();  // an axis is an attitude command or a TRC, not both
  const hq::PilotStick stick = hq::pilot_stick(types, 0.0, f);
  ASSERT_EQ(stick.axes.size(), 3u);
  EXPECT_EQ(stick.axes[0].column, "stick_longitudinal");
  EXPECT_EQ(stick.axes[1].column, "pedals");
  EXPECT_EQ(stick.axes[2].column, "stick_collective");
  for (std::size_t k = 100; k + 100 < f.time_s.size(); k += 97) {
    const double t = f.time_s[k], s = a * std::sin(om * t), d1 = a * om * std::cos(om * t);
    const double d2 = -om * om * s;
    EXPECT_NEAR(stick.axes[0].position[k], (3.0 * d1 + s) / 5.0, 1e-6) << t;       // TRC
    EXPECT_NEAR(stick.axes[1].position[k], (0.2 * d2 + d1) / 0.8, 1e-5) << t;      // yaw rate
    EXPECT_NEAR(stick.axes[2].position[k], (2.5 * d2 + d1) / 4.0, 1e-5) << t;      // climb rate
  }
  // ACAH on the same signal in pitch.
  types = {};
  types.pitch = hq::AttitudeCommand{2.0, 0.9, 0.25};
  const hq::PilotStick acah = hq::pilot_stick(types, 0.0, f);
  for (std::size_t k = 100; k + 100 < f.time_s.size(); k += 97) {
    const double t = f.time_s[k], s = a * std::sin(om * t), d1 = a * om * std::cos(om * t);
    EXPECT_NEAR(acah.axes[0].position[k], (-om * om * s + 2 * 0.9 * 2 * d1 + 4 * s) / (0.25 * 4),
                1e-5)
        << t;
  }
}

TEST(PilotStick, TheEquivalentDelayIsALead) {
  hq::FlownResponse f = samples(6.0, 600);
  for (std::size_t k = 0; k < f.time_s.size(); ++k)
    f.phi_rad[k] = 0.2 * std::sin(0.5 * std::numbers::pi * f.time_s[k] / 6.0);
  hq::ResponseTypes types;
  types.roll = hq::AttitudeCommand{};
  const auto now = hq::pilot_stick(types, 0.0, f).axes[0].position;
  const auto led = hq::pilot_stick(types, 0.1, f).axes[0].position;  // 10 samples
  for (std::size_t k = 0; k + 10 < now.size(); ++k) EXPECT_NEAR(led[k], now[k + 10], 1e-12);
  EXPECT_NEAR(led.back(), now.back(), 1e-12);  // held at the end
}

TEST(PilotStick, TheManeuversResponseTypeSectionIsLocated) {
  const std::string base = test::kValidManeuver;
  EXPECT_NE(test::parse_error_of(base + "response_type:\n  roll: {type: translational_rate}\n")
                .find("m.yaml:13: missing required field 'response_type.roll.time_constant_s'"),
            std::string::npos)
      << test::parse_error_of(base + "response_type:\n  roll: {type: translational_rate}\n");
  EXPECT_NE(test::parse_error_of(base + "response_type:\n  heave: {type: attitude}\n")
                .find("response_type.heave.type: expected rate"),
            std::string::npos);
  EXPECT_NE(test::parse_error_of(base + "response_type:\n  pitch: {type: fly_by_wire}\n")
                .find("expected rate, attitude or translational_rate, got 'fly_by_wire'"),
            std::string::npos);
  // Without the section the CSV has no stick columns.
  const io::Maneuver plain = io::parse_maneuver(base, "m.yaml", ".");
  EXPECT_FALSE(plain.response_type.has_value());
}
