// The HQ metrics (mte/hq_metrics.hpp) on synthetic time histories whose answers are known by
// hand: a smooth roll step (peak rate (3 pi / 4) A / T over the change A), a roll reversal, a
// linear control ramp (quickness 1 / duration), a control near a stop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tss/core/units.hpp"
#include "tss/mte/hq_metrics.hpp"
#include "tss/trajectory/scalar_function.hpp"

using namespace tss;

namespace {

using S = trajectory::SmoothTransition;

model::ControlLimits unit_limits() {
  model::ControlLimits lim;
  lim.min = core::Control::Constant(0.0);
  lim.max = core::Control::Constant(1.0);
  return lim;
}

// Samples every dt over [0, T]; phi(t) and p = phi' from `roll`, controls at mid travel.
sim::Trajectory history(double T, double dt, const trajectory::ScalarFunction& roll) {
  sim::Trajectory f;
  for (int k = 0; k * dt <= T + 1e-12; ++k) {
    const double t = k * dt;
    core::State x = core::State::Zero();
    const auto r = roll.eval(t);
    x(core::kPhi) = r.value;
    x(core::kP) = r.d1;  // theta = 0: p is the roll angle's rate
    f.push_back(t, x, core::Control::Constant(0.5));
  }
  return f;
}

}  // namespace

TEST(AttitudeQuickness, SmoothRollStepIsThreeQuarterPiOverItsTime) {
  const double A = core::deg_to_rad(30), T = 2.0;
  const S roll(0.0, A, 1.0, T, S::Shape::kStep);
  const auto m = mte::hq_metrics(history(5.0, 0.01, roll), unit_limits());
  ASSERT_EQ(m.attitude[0].size(), 1u);
  const auto& q = m.attitude[0][0];
  EXPECT_NEAR(q.change, A, 1e-9);
  EXPECT_NEAR(q.peak_rate, 0.75 * std::numbers::pi * A / T, 1e-9);  // at the midpoint sample
  EXPECT_NEAR(q.quickness_1_s(), 0.75 * std::numbers::pi / T, 1e-9);
  EXPECT_NEAR(q.start_s, 1.0, 0.011);
  EXPECT_NEAR(q.end_s, 3.0, 0.011);
  EXPECT_TRUE(m.attitude[1].empty());
  EXPECT_TRUE(m.attitude[2].empty());
}

// Up 20 deg in 2 s, then down 30 deg in 1 s: two changes, each its own quickness.
TEST(AttitudeQuickness, AReversalStartsANewChange) {
  struct Doublet final : trajectory::ScalarFunction {
    S up{0.0, core::deg_to_rad(20), 0.5, 2.0, S::Shape::kStep};
    S down{0.0, core::deg_to_rad(-30), 3.0, 1.0, S::Shape::kStep};
    trajectory::Derivatives3 eval(double t) const override {
      const auto a = up.eval(t), b = down.eval(t);
      return {a.value + b.value, a.d1 + b.d1, a.d2 + b.d2, a.d3 + b.d3};
    }
  } roll;
  const auto m = mte::hq_metrics(history(5.0, 0.01, roll), unit_limits());
  ASSERT_EQ(m.attitude[0].size(), 2u);
  EXPECT_NEAR(m.attitude[0][0].change, core::deg_to_rad(20), 1e-9);
  EXPECT_NEAR(m.attitude[0][0].quickness_1_s(), 0.75 * std::numbers::pi / 2.0, 1e-9);
  EXPECT_NEAR(m.attitude[0][1].change, core::deg_to_rad(-30), 1e-9);
  EXPECT_NEAR(m.attitude[0][1].quickness_1_s(), 0.75 * std::numbers::pi / 1.0, 1e-9);
}

TEST(AttitudeQuickness, RippleBelowTheHysteresisDoesNotCutAChange) {
  const double A = core::deg_to_rad(10);
  struct Rippled final : trajectory::ScalarFunction {
    S step{0.0, core::deg_to_rad(10), 1.0, 2.0, S::Shape::kStep};
    trajectory::Derivatives3 eval(double t) const override {
      auto d = step.eval(t);
      const double a = core::deg_to_rad(0.02), w = 40.0;  // 0.02 deg at 6 Hz
      d.value += a * std::sin(w * t);
      d.d1 += a * w * std::cos(w * t);
      return d;
    }
  } roll;
  const auto m = mte::hq_metrics(history(4.0, 0.005, roll), unit_limits());
  ASSERT_EQ(m.attitude[0].size(), 1u);
  EXPECT_NEAR(m.attitude[0][0].change, A, core::deg_to_rad(0.05));
}

// delta_A held at mid travel, ramped linearly from 0.5 to 0.7 of travel over [1, 2] s, held,
// then delta_P pushed to 0.95 of travel at t = 3 s.
TEST(ControlQuickness, LinearRampAndMargin) {
  sim::Trajectory f;
  const double dt = 0.01;
  for (int k = 0; k <= 400; ++k) {
    const double t = k * dt;
    core::Control u = core::Control::Constant(0.5);
    u(core::kDeltaA) = 0.5 + 0.2 * std::clamp(t - 1.0, 0.0, 1.0);
    if (std::abs(t - 3.0) < 1e-9) u(core::kDeltaP) = 0.95;
    f.push_back(t, core::State::Zero().eval(), u);
  }
  model::ControlLimits lim = unit_limits();
  lim.max(core::kDeltaA) = 2.0;  // travel 2: the ramp is 0.1 of travel, at 0.1 of travel/s
  const auto m = mte::hq_metrics(f, lim);
  ASSERT_EQ(m.control[core::kDeltaA].size(), 1u);
  const auto& q = m.control[core::kDeltaA][0];
  EXPECT_NEAR(q.change, 0.1, 1e-12);
  EXPECT_NEAR(q.peak_rate, 0.1, 1e-9);
  EXPECT_NEAR(q.quickness_1_s(), 1.0, 1e-9);
  // RMS rate over the 4 s: sqrt(0.1^2 * 1 s / 4 s) = 0.05.
  EXPECT_NEAR(m.rms_rate[core::kDeltaA], 0.05, 1e-9);
  // delta_A's margin: 0.25 of travel to the lower stop at the start (0.5 of a travel of 2).
  EXPECT_NEAR(m.margin[core::kDeltaA].smallest, 0.25, 1e-12);
  EXPECT_FALSE(m.margin[core::kDeltaA].at_upper);
  const auto& p = m.margin[core::kDeltaP];
  EXPECT_NEAR(p.smallest, 0.05, 1e-12);
  EXPECT_NEAR(p.time_s, 3.0, 1e-12);
  EXPECT_TRUE(p.at_upper);
  EXPECT_FALSE(p.meets_rule);
  EXPECT_TRUE(m.margin[core::kDeltaC].meets_rule);
  EXPECT_NEAR(m.margin[core::kDeltaC].smallest, 0.5, 1e-12);
}

// A control held over 0.0625 s control steps and sampled every 0.03125 s (as a flown run is):
// delta_A moves 0.01 of travel per step for 16 steps from t = 1 s. Its rate is the change per
// control step, 0.16 of travel per s; measured between samples it would be twice that.
TEST(ControlQuickness, RatesArePerControlStepNotPerSample) {
  const double h = 0.0625, sample = h / 2;
  sim::Trajectory f;
  for (int k = 0; k * sample <= 4.0 + 1e-12; ++k) {
    const double t = k * sample;
    const int step = static_cast<int>(std::floor(t / h + 1e-9));
    const int moved = std::clamp(step - 16, 0, 16);  // steps since t = 1 s
    core::Control u = core::Control::Constant(0.5);
    u(core::kDeltaA) = 0.3 + 0.01 * moved;
    f.push_back(t, core::State::Zero().eval(), u);
  }
  mte::ControlSteps steps;
  steps.fill(h);
  const auto m = mte::hq_metrics(f, unit_limits(), {}, steps);
  ASSERT_EQ(m.control[core::kDeltaA].size(), 1u);
  const auto& q = m.control[core::kDeltaA][0];
  EXPECT_NEAR(q.change, 0.16, 1e-12);
  EXPECT_NEAR(q.peak_rate, 0.16, 1e-9);
  EXPECT_NEAR(q.quickness_1_s(), 1.0, 1e-9);
  EXPECT_NEAR(q.start_s, 1.0, 1e-12);
  EXPECT_NEAR(q.end_s, 2.0, 1e-12);
  // RMS over the 4 s: 16 steps at 0.16 per s for h each: sqrt(0.16^2 * 1 s / 4 s) = 0.08.
  EXPECT_NEAR(m.rms_rate[core::kDeltaA], 0.08, 1e-9);
  // Sample by sample (no control step given), the same history reads twice as fast.
  const auto per_sample = mte::hq_metrics(f, unit_limits());
  EXPECT_NEAR(per_sample.control[core::kDeltaA][0].peak_rate, 0.32, 1e-9);
}

TEST(HqOptions, NamesTheBadField) {
  mte::HqOptions o;
  EXPECT_EQ(o.problem(), "");
  o.margin_rule = 0.6;
  EXPECT_NE(o.problem().find("margin_rule"), std::string::npos);
}
