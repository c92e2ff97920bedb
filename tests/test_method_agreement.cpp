// One answer per aircraft: the methods fly the same controls where each can, and the statuses
// say what happened. A planned sample of the course x model x method matrix (the linear models,
// whose derivative costs 0.2 us, so the work is bounded in evaluations, not time) and each
// finding of the issue that asked for it as a regression test:
//  - TSS's default predictor (the cubic Taylor expansion) flies the Puma's pirouette and bob-up
//    within limits, which the paper's helix could not (a dip in the cyclic where the course's
//    speed crossed its hover branch's 0.5 m/s);
//  - its controls and peak rates per control step are the integration method's on the
//    pirouette, and the RK4 predictor's (the exact slow prediction) everywhere tried;
//  - a run reaches the end of a course whose duration is not a whole number of slow intervals;
//  - a run that stopped early is never rated better than not met.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "test_paths.hpp"
#include "tss/core/units.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/mte_report.hpp"
#include "tss/io/solve_maneuver.hpp"

using namespace tss;

namespace {

struct Flown {
  io::Maneuver maneuver;
  io::FlownManeuver flown;
};

Flown fly(const std::string& kind, const std::string& model,
          std::vector<io::Override> overrides = {}) {
  overrides.insert(overrides.begin(), {"model.builtin", model});
  Flown f;
  f.maneuver = io::load_maneuver_file(
      tss_test::data_dir() + "/../examples/mte/" + kind + ".yaml", overrides);
  f.flown = io::solve_maneuver(f.maneuver);
  return f;
}

const sim::Trajectory& flight(const Flown& f) { return f.flown.result.flown; }

// The largest difference of control i between two flights over their common samples, rad.
double largest_difference(const Flown& a, const Flown& b, int i) {
  const auto &fa = flight(a), &fb = flight(b);
  double worst = 0.0;
  std::size_t j = 0;
  for (std::size_t k = 0; k < fa.size(); ++k) {
    while (j < fb.size() && fb.time_s[j] < fa.time_s[k] - 1e-9) ++j;
    if (j == fb.size()) break;
    if (std::abs(fb.time_s[j] - fa.time_s[k]) > 1e-9) continue;
    worst = std::max(worst, std::abs(fa.control[k](i) - fb.control[j](i)));
  }
  return worst;
}

// The peak rate of control i, rad/s: its change from one control step's start to the next
// over the step (a cyclic or pedal control, or any control of LO and the integration method),
// or between samples (the two-timescale collective, a spline).
double peak_rate(const Flown& f, int i) {
  const auto& r = f.flown.result;
  const auto& fl = flight(f);
  const bool continuous = i == core::kDeltaC && !r.controls_piecewise_constant;
  const double h = r.fast_step_s;
  double peak = 0.0;
  std::size_t last = 0;
  for (std::size_t k = 1; k < fl.size(); ++k) {
    const double t = fl.time_s[k];
    const bool at_step = std::abs(t / h - std::round(t / h)) < 1e-6;
    if (!continuous && !at_step) continue;
    peak = std::max(peak, std::abs(fl.control[k](i) - fl.control[last](i)) /
                              (fl.time_s[k] - fl.time_s[last]));
    last = k;
  }
  return peak;
}

}  // namespace

// On 4cfc282 (the helix predictor) the linear Puma's pirouette stopped at 3.06 s on delta_B's
// rate limit and its bob-up at 2.00 s on a diverged slow problem reported as delta_A's position.
TEST(MethodAgreement, TssFliesThePumasPirouetteAndBobUpWithinLimits) {
  for (const char* kind : {"ads33_pirouette", "ads33_vertical"}) {
    const Flown f = fly(kind, "puma");
    const auto& r = f.flown.result;
    ASSERT_TRUE(r.ok()) << kind << ": " << r.message;
    EXPECT_TRUE(r.metrics.within_limits) << kind;
    EXPECT_LT(r.metrics.max_position_error_m, 0.5) << kind;
    // Against the exact slow prediction (RK4 on the slow states): the same controls.
    const Flown exact = fly(kind, "puma", {{"solver.predictor", "rk4"}});
    ASSERT_TRUE(exact.flown.result.ok()) << exact.flown.result.message;
    for (int i = 0; i < core::kControlSize; ++i)
      EXPECT_LT(largest_difference(f, exact, i), core::deg_to_rad(0.05)) << kind << " " << i;
  }
}

// The pirouette's controls by TSS (default) and by the integration method (exact step-end
// matching, 2.4 times TSS's evaluations) on the Bo-105 and the Lynx: within 0.5 deg, peak rates
// per control step within 30 % or 1 deg/s. On 4cfc282 the Lynx's delta_B peaked at 3.6 deg/s
// against 0.65.
TEST(MethodAgreement, PirouetteControlsAreTheIntegrationMethods) {
  for (const char* model : {"bo105", "lynx"}) {
    const Flown tss = fly("ads33_pirouette", model);
    const Flown exact = fly("ads33_pirouette", model, {{"solver.method", "integration"}});
    ASSERT_TRUE(tss.flown.result.ok() && exact.flown.result.ok()) << model;
    for (int i = 0; i < core::kControlSize; ++i) {
      EXPECT_LT(largest_difference(tss, exact, i), core::deg_to_rad(0.5)) << model << " " << i;
      const double a = peak_rate(tss, i), b = peak_rate(exact, i);
      EXPECT_LT(std::abs(a - b), std::max(0.3 * b, core::deg_to_rad(1.0)))
          << model << " control " << i << ": " << core::rad_to_deg(a) << " against "
          << core::rad_to_deg(b) << " deg/s";
    }
    EXPECT_LT(static_cast<double>(tss.flown.result.stats.rhs_total()),
              0.6 * static_cast<double>(exact.flown.result.stats.rhs_total()));
  }
}

// The slalom lasts 29.6875 s: on 4cfc282 every method stopped at the last whole step (TSS at
// 29.50 s). The steps are now shortened by one factor to fit the course.
TEST(MethodAgreement, EveryMethodReachesTheEndOfTheCourse) {
  for (const char* method : {"tss", "lo", "integration"}) {
    const Flown f = fly("ads33_slalom", "bo105", {{"solver.method", method}});
    const auto& r = f.flown.result;
    ASSERT_TRUE(r.ok()) << method << ": " << r.message;
    const double T = f.maneuver.trajectory->duration_s();
    EXPECT_NEAR(r.end_time_s, T, 1e-9) << method;
    EXPECT_NEAR(flight(f).time_s.back(), T, 1e-9) << method;
    const double outer = std::string(method) == "tss" ? 4 * r.fast_step_s : r.fast_step_s;
    EXPECT_NEAR(T / outer, std::round(T / outer), 1e-9) << method;
    EXPECT_LE(r.fast_step_s, 0.0625) << method;
  }
  // A duration that is a whole number of intervals keeps its steps exactly.
  const Flown turn = fly("ads33_hovering_turn", "bo105");
  EXPECT_EQ(turn.flown.result.fast_step_s, 0.0625);
}

// The Puma's slalom stops on delta_A's rate limit at its entry (the file's attitude-filter lead,
// docs/mte.md): its few seconds of flight were rated "desired" overall on 4cfc282.
TEST(MethodAgreement, AFlightThatStoppedEarlyIsNotMet) {
  const Flown f = fly("ads33_slalom", "puma");
  const auto& r = f.flown.result;
  ASSERT_EQ(r.status, core::SolverStatus::kSaturated) << r.message;
  const io::RunDescription run{&f.maneuver, f.flown.model_name, &f.flown.limits, &r, 0.0};
  const auto a = io::assess_mte(run);
  ASSERT_TRUE(a.has_value());
  EXPECT_FALSE(a->flown_to_end);
  EXPECT_EQ(a->overall(), mte::Rating::kNotMet);
  EXPECT_FALSE(a->flies_course());
  const std::string page = io::mte_markdown(run);
  EXPECT_NE(page.find("Overall: not met. The flight did not reach the end"), std::string::npos)
      << page;
}

namespace {

// A 20 m move north in 10 s from a hover at 100 m, the nose held at 45 deg, in a steady wind
// (speed, from where) or, with `drift`, in calm air along the same path plus the drift the
// wind would give it: the same flight through the air.
std::string exact(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string move_text(const std::string& model, double wind_mps, bool drift) {
  const double w = wind_mps / std::sqrt(2.0);  // the wind from 45 deg blows toward south-west
  const std::string move =
      "(t < 1 ? 0 : (t > 11 ? 20 : 20*((t-1)/10 - sin(2*pi*(t-1)/10)/(2*pi))))";
  const std::string d = drift ? exact(w) + "*t" : "0";
  std::string text = "model: {builtin: " + model +
                     "}\ntrajectory:\n  kind: expression\n  duration: 12\n  north: \"" + move +
                     " + " + d + "\"\n  east: \"" + d +
                     "\"\n  down: \"-100\"\nconstraint: {heading_deg: 45}\n";
  if (!drift) text += "environment:\n  wind: {speed_mps: " + exact(wind_mps) +
                      ", from_deg: 45}\n";
  return text;
}

io::FlownManeuver fly_text(const std::string& text) {
  return io::solve_maneuver(io::parse_maneuver(text, "move.yaml", ".", {}));
}

double largest_control_difference(const io::FlownManeuver& a, const io::FlownManeuver& b) {
  const auto &fa = a.result.flown, &fb = b.result.flown;
  EXPECT_EQ(fa.size(), fb.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < std::min(fa.size(), fb.size()); ++k)
    worst = std::max(worst, (fa.control[k] - fb.control[k]).cwiseAbs().maxCoeff());
  return worst;
}

}  // namespace

// The same flight through the air is the same flight: with the Taylor predictor (Galilean) the
// controls in a 10 m/s wind from 45 deg equal the calm twin's to roundoff. With the helix
// (ground axes: 4cfc282's default) the same pair differs by 5.6e-4 rad (linear Bo-105), and on
// 4cfc282 the wind's ISA at 100 m against the calm run's sea-level air added about 1e-3 rad of
// collective on the nonlinear one.
TEST(OneAir, AManeuverInASteadyWindIsItsCalmTwin) {
  for (const char* model : {"bo105", "bo105_nonlinear"}) {
    const auto wind = fly_text(move_text(model, 10.0, false));
    const auto twin = fly_text(move_text(model, 10.0, true));
    ASSERT_TRUE(wind.result.ok() && twin.result.ok()) << wind.result.message << twin.result.message;
    EXPECT_LT(largest_control_difference(wind, twin), 1e-6) << model;
  }
}

// Calm air is the limit of a vanishing wind: a model that flies the atmosphere flies ISA at its
// height in both (on 4cfc282 any environment key switched from sea-level air to ISA at the
// flight's height, a step of about 1e-3 rad of collective at 100 m however small the wind).
TEST(OneAir, CalmAirIsTheLimitOfAVanishingWind) {
  const auto calm = fly_text(move_text("bo105_nonlinear", 0.0, true));
  const auto small = fly_text(move_text("bo105_nonlinear", 1e-3, false));
  const auto larger = fly_text(move_text("bo105_nonlinear", 1e-2, false));
  ASSERT_TRUE(calm.result.ok() && small.result.ok() && larger.result.ok());
  const double d_small = largest_control_difference(calm, small);
  const double d_larger = largest_control_difference(calm, larger);
  EXPECT_LT(d_small, 1e-5);
  // Linear in the wind: no step at zero.
  EXPECT_LT(d_small, 0.2 * d_larger) << d_small << " " << d_larger;
}

// Divergence is divergence: with the paper's helix the Puma's bob-up slow problem diverges at
// 2.0 s. On 4cfc282 that was reported as a saturation of delta_A's position, quoting a need of
// 1.67e170 from the diverged estimate; it is now a slow problem that did not converge, with its
// interval and residual, and no need quoted.
TEST(MethodAgreement, ADivergedSlowProblemIsNotASaturation) {
  for (const char* model : {"puma", "puma_nonlinear"}) {
    const Flown f = fly("ads33_vertical", model, {{"solver.predictor", "helix"}});
    const auto& r = f.flown.result;
    ASSERT_FALSE(r.ok()) << model;
    EXPECT_NE(r.status, core::SolverStatus::kSaturated) << model << ": " << r.message;
    EXPECT_LT(r.failed_control, 0) << model;
    EXPECT_NE(r.message.find("slow problem did not converge at t = 2.000000 s (interval to "
                             "2.250000 s): position residual"),
              std::string::npos)
        << model << ": " << r.message;
    EXPECT_EQ(r.message.find("needs"), std::string::npos) << model << ": " << r.message;
  }
}
