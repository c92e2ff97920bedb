// Power as model data and as a limit (models/helisim/power.hpp, inverse/power_limit.hpp):
// momentum theory's hover induced power, the lapse of the power available with the density,
// the Bo-105's power beside the flight test, the collective ceiling against an independent
// evaluation, and the bob-up that runs out of power in stop and hold mode.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include "model_fixtures.hpp"
#include "test_paths.hpp"
#include "tss/core/units.hpp"
#include "tss/environment/air_field.hpp"
#include "tss/inverse/power_limit.hpp"
#include "tss/io/helisim_file.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/solve_maneuver.hpp"
#include "tss/model/trim.hpp"
#include "tss/models/helisim/helisim_model.hpp"

using namespace tss;
using Bo105 = model::helisim::HelisimModel<model::helisim::InflowKind::kQuasiStatic>;

namespace {

model::TrimResult hover(const Bo105& m, const env::LocalAir* air = nullptr) {
  model::TrimRequest request{.speed_mps = 0.0, .condition = core::ExtraCondition::kHeading};
  if (air) request.air = *air;
  const auto t = model::trim(m, request);
  EXPECT_EQ(t.status, core::SolverStatus::kConverged) << t.message;
  return t;
}

env::LocalAir isa_air(double altitude_m, double offset_K) {
  env::LocalAir air;
  air.air = env::isa_air(altitude_m, offset_K);
  return air;
}

io::Maneuver example(const std::string& name, const std::vector<io::Override>& set = {}) {
  return io::load_maneuver_file(
      tss_test::data_dir() + "/../examples/environment/" + name + ".yaml", set);
}
io::FlownManeuver fly(const std::string& name, const std::vector<io::Override>& set = {}) {
  return io::solve_maneuver(example(name, set));
}

std::string shipped_text() {
  std::ifstream in(tss_test::data_dir() + "/models/bo105_nonlinear.yaml");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string load_error(const std::string& text) {
  try {
    io::parse_helisim(text, "power.yaml");
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

// In hover with uniform inflow the rotor's ideal induced power is momentum theory's
// T^{3/2} / sqrt(2 rho A), and the engines deliver the file's accounting of it.
TEST(Power, HoverInducedPowerIsMomentumTheorys) {
  const Bo105 m(test::configuration("bo105_nonlinear"));
  const auto t = hover(m);
  const auto e = m.evaluate(t.state, t.control);
  const auto& mr = m.configuration().main_rotor;
  const double rho = m.configuration().air_density_kgpm3;
  const double thrust = e.disc.C_T * rho * mr.disc_area_m2() * std::pow(mr.tip_speed_mps(), 2);
  // The hover's lambda_i0 carries the wake-skew term's small first harmonic only in forward
  // flight: in hover it is sqrt(C_T / 2) to the inflow solution's tolerance.
  EXPECT_NEAR(e.main_rotor_induced_power_W /
                  (std::pow(thrust, 1.5) / std::sqrt(2 * rho * mr.disc_area_m2())),
              1.0, 1e-6);
  const auto d = m.power_demand(t.state, t.control, nullptr);
  ASSERT_TRUE(d.has_value());
  const auto& p = *m.configuration().power;
  const double mast = e.main_rotor_power_W + 0.15 * e.main_rotor_induced_power_W;
  EXPECT_DOUBLE_EQ(p.induced_power_factor, 1.15);
  EXPECT_NEAR(d->main_rotor_power_W, mast, 1e-6);
  EXPECT_NEAR(d->engine_power_W, 1.12 * mast + 1.07 * e.tail_rotor_power_W, 1e-6);
  EXPECT_NEAR(d->main_rotor_torque_Nm, mast / mr.omega_radps, 1e-9);
}

// Power available: 626 kW at sea level times the density ratio, which ISA+20 at 4000 m takes
// from the standard table (0.819129 kg/m^3 at 262.15 K) by the gas law.
TEST(Power, AvailablePowerLapsesWithTheDensityRatio) {
  const Bo105 m(test::configuration("bo105_nonlinear"));
  EXPECT_NEAR(m.power_available(nullptr)->engine_power_W, 626e3, 1e-6);
  const env::LocalAir high = isa_air(4000.0, 20.0);
  const double sigma = 0.819129 / 1.225 * 262.15 / 282.15;
  EXPECT_NEAR(m.power_available(&high)->engine_power_W, 626e3 * sigma, 626e3 * 1e-6);
  EXPECT_TRUE(std::isinf(m.power_available(&high)->main_rotor_torque_Nm));  // none in the file
  // The linear tables and the Lynx and Puma files have no power: no columns, no limit.
  const Bo105 lynx(test::configuration("lynx_nonlinear"));
  EXPECT_FALSE(model::has_power(lynx));
  EXPECT_TRUE(model::has_power(m));
}

// The engines' power beside the flight test (Padfield Fig. 4.11, data/sources): within 15 %
// from hover to 69 kt, short beyond (80 % at 78 kt, 70 % at 99 kt: the parasite power the
// model lacks, docs/models.md). The ideal rotors alone were 61-92 %.
TEST(Power, Bo105EnginePowerBesideTheFlightTest) {
  const Bo105 m(test::configuration("bo105_nonlinear"));
  const double speed_kt[] = {4.021074,  6.340282,  8.185368,  11.677638, 20.415916,
                             21.690853, 26.500183, 33.045701, 45.874481, 58.919805,
                             68.735119, 77.856175, 99.220572};
  const double test_kW[] = {392.962773, 379.615747, 345.218656, 333.268293, 307.953787,
                            282.682927, 270.724861, 246.826701, 217.277706, 229.833119,
                            236.09157,  264.810441, 351.703894};
  for (int i = 0; i < 13; ++i) {
    model::TrimRequest request{.speed_mps = core::knots_to_mps(speed_kt[i])};
    const auto t = model::trim(m, request);
    ASSERT_EQ(t.status, core::SolverStatus::kConverged) << speed_kt[i];
    const double ratio =
        m.power_demand(t.state, t.control, nullptr)->engine_power_W / 1000.0 / test_kW[i];
    if (speed_kt[i] < 70.0) {
      EXPECT_NEAR(ratio, 1.0, 0.15) << speed_kt[i] << " kt";
    } else {
      EXPECT_LT(ratio, 0.85) << speed_kt[i] << " kt: now within 15 %? update the docs";
      EXPECT_GT(ratio, 0.65) << speed_kt[i] << " kt";
    }
  }
}

// The collective ceiling: at it the engines need exactly what is available (an independent
// evaluation of the model's power), a torque limit binds as torque, and a range that is all
// within the limits has no ceiling.
TEST(Power, CollectiveCeilingMeetsTheLimitExactly) {
  const env::LocalAir air = isa_air(2500.0, 20.0);
  const Bo105 m(test::configuration("bo105_nonlinear"));
  const auto t = hover(m, &air);
  const auto& lim = m.limits();
  const auto c = inverse::collective_ceiling(m, t.state, t.control, &air, lim.min(core::kDeltaC),
                                             lim.max(core::kDeltaC));
  ASSERT_TRUE(std::isfinite(c.value_rad));
  EXPECT_EQ(c.kind, inverse::LimitKind::kPower);
  EXPECT_GT(c.value_rad, t.control(core::kDeltaC));  // it can hover there
  EXPECT_LE(c.evaluations, 40);
  core::Control u = t.control;
  u(core::kDeltaC) = c.value_rad;
  const double available = m.power_available(&air)->engine_power_W;
  EXPECT_NEAR(m.power_demand(t.state, u, &air)->engine_power_W / available, 1.0, 1e-5);
  // At sea level (626 kW available) the same: the ceiling spends exactly the sea-level rating;
  // and a range within the limits has no ceiling.
  const auto sl = inverse::collective_ceiling(m, t.state, t.control, nullptr,
                                              lim.min(core::kDeltaC), lim.max(core::kDeltaC));
  u(core::kDeltaC) = sl.value_rad;
  EXPECT_NEAR(m.power_demand(t.state, u, nullptr)->engine_power_W / 626e3, 1.0, 1e-5);
  const auto none = inverse::collective_ceiling(m, t.state, t.control, nullptr,
                                                lim.min(core::kDeltaC), t.control(core::kDeltaC));
  EXPECT_TRUE(std::isinf(none.value_rad));

  // A transmission limit below the hover torque: the ceiling is the torque's.
  auto config = test::configuration("bo105_nonlinear");
  const double hover_torque = m.power_demand(t.state, t.control, &air)->main_rotor_torque_Nm;
  config.power->available->torque_limit_Nm = 0.9 * hover_torque;
  const Bo105 limited(config);
  const auto q = inverse::collective_ceiling(limited, t.state, t.control, &air,
                                             lim.min(core::kDeltaC), lim.max(core::kDeltaC));
  EXPECT_EQ(q.kind, inverse::LimitKind::kTorque);
  EXPECT_LT(q.value_rad, t.control(core::kDeltaC));
  u(core::kDeltaC) = q.value_rad;
  EXPECT_NEAR(limited.power_demand(t.state, u, &air)->main_rotor_torque_Nm / (0.9 * hover_torque),
              1.0, 1e-5);
}

// At 4000 m ISA+20 the model cannot even hover (463 kW needed, 389 available): the bob-up stops
// at its first sample with the margin; the trim still shows the collective it would need.
TEST(Power, HotAndHighBobUpStopsOnPowerAtTheStart) {
  const auto r = fly("bob_up_hot_high");
  EXPECT_EQ(r.result.status, core::SolverStatus::kSaturated);
  EXPECT_EQ(r.result.failed_limit, inverse::LimitKind::kPower);
  EXPECT_EQ(r.result.failed_control, core::kDeltaC);
  EXPECT_EQ(r.result.failure_time_s, 0.0);
  EXPECT_NE(r.result.message.find("margin -"), std::string::npos) << r.result.message;
  ASSERT_EQ(r.result.power.size(), r.result.flown.size());
  EXPECT_GT(r.result.power.engine_power_W[0], r.result.power.available_power_W[0]);
}

// At 2500 m ISA+20 the hover has 19 kW to spare and the climb needs more. stop: the run ends
// where the power runs out. hold: the collective is held at the power's ceiling, the climb
// given up and recovered at the top; arresting the bob-down needs more power than the hover,
// so the aircraft sinks below the final hover and is still climbing back at the end.
TEST(Power, BobUpRunsOutOfPowerInStopAndHoldMode) {
  const auto stop = fly("bob_up_power_limited");
  EXPECT_EQ(stop.result.status, core::SolverStatus::kSaturated);
  EXPECT_EQ(stop.result.failed_limit, inverse::LimitKind::kPower);
  EXPECT_GT(stop.result.failure_time_s, 1.0);  // during the climb, which starts at 1 s
  EXPECT_LT(stop.result.failure_time_s, 5.0);
  EXPECT_NEAR(stop.result.flown.time_s.back(), stop.result.failure_time_s, 1e-12);
  // Up to there the path is flown.
  EXPECT_LT(stop.result.metrics.max_position_error_m, 0.1);

  const io::Maneuver held = example("bob_up_power_limited", {{"solver.saturation", "hold"}});
  const auto hold = io::solve_maneuver(held);
  // The hold holds the power, but the bob-down runs out of it again and the helicopter sinks
  // through its final hover point: not back on the path by the end, so not ok (it was `ok` on
  // 4cfc282, 8.3 m off), the whole flight kept.
  ASSERT_EQ(hold.result.status, core::SolverStatus::kSaturated) << hold.result.message;
  EXPECT_NE(hold.result.message.find("hold: not back on the path by the end"), std::string::npos)
      << hold.result.message;
  EXPECT_GT(hold.result.metrics.final_position_error_m, 1.0);
  EXPECT_NEAR(hold.result.flown.time_s.back(), held.trajectory->duration_s(), 1e-9);
  EXPECT_EQ(hold.result.failed_control, core::kDeltaC);
  EXPECT_EQ(hold.result.failed_limit, inverse::LimitKind::kPower);
  ASSERT_FALSE(hold.result.saturations.empty());
  for (const auto& s : hold.result.saturations) {
    EXPECT_EQ(s.control, core::kDeltaC);
    EXPECT_EQ(s.kind, inverse::LimitKind::kPower);
  }
  const auto& first = hold.result.saturations.front();
  EXPECT_LT(first.start_s, 2.0);
  EXPECT_GT(first.max_error_during_m, 3.0);  // the climb given up...
  // ... and recovered at the top, before the bob-down starts at 10 s.
  const auto& f = hold.result.flown;
  double error_at_10s = NAN;
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (f.time_s[k] <= 10.0 + 1e-9) {
      const auto des = held.trajectory->at(f.time_s[k]);
      error_at_10s = (core::position_I(f.state[k]) - des.position).norm();
    }
  }
  EXPECT_LT(error_at_10s, 1.0);
  // Within the power limit throughout to the ceiling's approximation: it is set at each slow
  // interval's start and end velocity, and the flight between can ask a little more.
  double worst = 0.0;
  for (std::size_t k = 0; k < hold.result.power.size(); ++k)
    worst = std::max(
        worst, hold.result.power.engine_power_W[k] / hold.result.power.available_power_W[k] - 1.0);
  EXPECT_LT(worst, 0.01);
}

// A held limit holds, or the run says it did not. On 4cfc282 the paper's scheme in hold mode
// flew above the power available and ended ok, and the integration method's held collective
// banged between its stops while the helicopter sank 141 m, ok (2500 m ISA+20); at 4000 m no
// method can hover, and each says so.
TEST(Power, AHoldThatDoesNotHoldIsNotOk) {
  // LO holds the same way (Power.LoHoldsTheCollectiveAtThePowerCeiling); its held steps cost
  // 2.4 and 3.6 million derivative evaluations on these two courses, so it is left out here.
  const std::vector<std::vector<io::Override>> methods = {
      {{"solver.drift_correction", "false"}}, {{"solver.method", "integration"}}, {}};
  for (const char* file : {"bob_up_power_limited", "bob_up_hot_high"}) {
    for (const std::vector<io::Override>& method : methods) {
      std::vector<io::Override> o = method;
      o.push_back({"solver.saturation", "hold"});
      const io::Maneuver m = example(file, o);
      const auto r = io::solve_maneuver(m).result;
      const std::string label =
          std::string(file) + " " + (method.empty() ? "tss" : method[0].value_yaml);
      if (r.ok()) {
        // ok: within the power available (to the hold's 2 %) and back on the path at the end.
        EXPECT_LT(r.metrics.final_position_error_m, 1.0) << label;
        for (std::size_t k = 0; k < r.power.size(); ++k)
          ASSERT_LE(r.power.engine_power_W[k], 1.02 * r.power.available_power_W[k]) << label;
      } else {
        EXPECT_EQ(r.status, core::SolverStatus::kSaturated) << label << ": " << r.message;
        EXPECT_EQ(r.message.rfind("hold: ", 0), 0u) << label << ": " << r.message;
      }
    }
  }
}

// Bad power data: located errors naming the field; nothing is flown.
TEST(Power, BadPowerSectionsGiveLocatedErrors) {
  const std::string good = shipped_text();
  ASSERT_FALSE(good.empty());
  EXPECT_EQ(load_error(good), "(no error)");
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  const std::string no_tail =
      load_error(replaced("{main_rotor: 0.12, tail_rotor: 0.07}", "{main_rotor: 0.12}"));
  EXPECT_NE(no_tail.find("power.yaml:"), std::string::npos) << no_tail;
  EXPECT_NE(no_tail.find("power.transmission_loss.tail_rotor"), std::string::npos) << no_tail;
  const std::string kappa =
      load_error(replaced("induced_power_factor: 1.15", "induced_power_factor: 0.9"));
  EXPECT_NE(kappa.find("power.induced_power_factor: must be at least 1"), std::string::npos)
      << kappa;
  const std::string rating =
      load_error(replaced("sea_level_power_kW: 626.0", "sea_level_power_kW: -1"));
  EXPECT_NE(rating.find("power.available.sea_level_power_kW"), std::string::npos) << rating;
  const std::string unknown = load_error(
      replaced("density_ratio_exponent: 1.0", "density_ratio_exponent: 1.0\n    mtbf: 3"));
  EXPECT_NE(unknown.find("mtbf"), std::string::npos) << unknown;
}

// LO holds power too: each step's collective at most the ceiling at the step's start (the
// course shortened to the climb, a half-second hover and the descent: LO's held steps cost
// 1.3 million derivative evaluations here).
TEST(Power, LoHoldsTheCollectiveAtThePowerCeiling) {
  const auto lo = fly("bob_up_power_limited", {{"solver.saturation", "hold"},
                                               {"solver.method", "lo"},
                                               {"trajectory.hold", "0.5"},
                                               {"trajectory.settle", "0"}});
  // The course shortened to half a second of hover at the top leaves the descent 2.2 m behind
  // at the end: the hold held the power but did not come back, and says so.
  ASSERT_TRUE(lo.result.verification.ok) << lo.result.message;
  EXPECT_EQ(lo.result.status, core::SolverStatus::kSaturated) << lo.result.message;
  EXPECT_EQ(lo.result.message.rfind("hold: not back on the path by the end", 0), 0u)
      << lo.result.message;
  bool held_by_power = false;
  for (const auto& s : lo.result.saturations) {
    if (s.control == core::kDeltaC && s.kind == inverse::LimitKind::kPower) {
      EXPECT_EQ(s.problem, inverse::HoldingProblem::kStep);
      held_by_power = true;
    }
  }
  EXPECT_TRUE(held_by_power);
  double worst = 0.0;
  for (std::size_t k = 0; k < lo.result.power.size(); ++k)
    worst = std::max(
        worst, lo.result.power.engine_power_W[k] / lo.result.power.available_power_W[k] - 1.0);
  EXPECT_LT(worst, 0.01);
}
