// The models in the environment: the wind identities (a hover in a wind is flight through calm
// air, trim for trim on every shipped model), the hurdle-hop in a headwind, Cheeseman and
// Bennett's ground effect in the nonlinear main rotor, calm air unchanged, and the models that
// cannot fly an environment saying so.
#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "lagged_bo105.hpp"
#include "maneuver_text.hpp"
#include "model_fixtures.hpp"
#include "test_paths.hpp"
#include "tss/core/units.hpp"
#include "tss/inverse/solve.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/model_registry.hpp"
#include "tss/io/solve_maneuver.hpp"
#include "tss/trajectory/builtin_kinds.hpp"

using namespace tss;

namespace {

const char* const kAllModels[] = {"bo105",           "lynx",           "puma",
                                  "bo105_nonlinear", "lynx_nonlinear", "puma_nonlinear"};

env::LocalAir steady_wind(double speed_mps, double from_deg) {
  env::LocalAir air;
  air.wind_I_mps = env::horizontal_wind_I(speed_mps, core::deg_to_rad(from_deg));
  return air;
}

template <typename Model>
void expect_same_trim(const Model& m, const model::TrimRequest& in_wind,
                      const model::TrimRequest& in_calm, const char* name) {
  const auto a = model::trim(m, in_wind), b = model::trim(m, in_calm);
  ASSERT_EQ(a.status, core::SolverStatus::kConverged) << name << ": " << a.message;
  ASSERT_EQ(b.status, core::SolverStatus::kConverged) << name << ": " << b.message;
  for (int i = 0; i < core::kControlSize; ++i)
    EXPECT_NEAR(a.control(i), b.control(i), 1e-6) << name;
  for (int i : {core::kPhi, core::kTheta, core::kPsi})
    EXPECT_NEAR(a.state(i), b.state(i), 1e-6) << name << " " << core::kStateNames[i];
  EXPECT_NEAR(core::velocity_I(a.state).norm(), 0.0, 1e-12) << name;  // still over the point
}

}  // namespace

// A 10 m/s wind from ahead over a hover is 10 m/s forward flight in calm air; a wind from the
// right is sideways flight to the right (heading held north in both).
TEST(EnvironmentFlights, HoverInASteadyWindTrimsAsFlightThroughCalmAir) {
  for (const char* name : kAllModels) {
    const io::AnyModel any = io::make_any_model(io::load_builtin_source(name), 10.0);
    std::visit(
        [&](const auto& m) {
          model::TrimRequest headwind{.speed_mps = 0.0, .air = steady_wind(10.0, 0.0)};
          model::TrimRequest forward{.speed_mps = 10.0, .track_rad = 0.0};
          expect_same_trim(m, headwind, forward, name);
          model::TrimRequest from_right{.speed_mps = 0.0,
                                        .condition = core::ExtraCondition::kHeading,
                                        .air = steady_wind(10.0, 90.0)};
          model::TrimRequest sideways{.speed_mps = 10.0,
                                      .track_rad = M_PI / 2,
                                      .condition = core::ExtraCondition::kHeading};
          expect_same_trim(m, from_right, sideways, name);
        },
        any);
  }
}

// The paper's hurdle-hop with a 10 kt wind on the nose flies its ground path as closely as in
// calm air: the wind moves the trim (less airspeed), not the path.
TEST(EnvironmentFlights, HurdleHopInATenKnotHeadwindFliesItsGroundPath) {
  for (const char* file : {"hurdle_hop.yaml", "hurdle_hop_bo105_nonlinear.yaml"}) {
    const io::Maneuver m = io::load_maneuver_file(
        tss_test::data_dir() + "/maneuvers/" + file,
        {{"environment.wind.speed_mps", std::to_string(core::knots_to_mps(10.0))},
         {"environment.wind.from_deg", "0"}});
    const io::FlownManeuver flown = io::solve_maneuver(m);
    ASSERT_TRUE(flown.result.ok()) << file << ": " << flown.result.message;
    EXPECT_LT(flown.result.metrics.max_position_error_m, 0.5) << file;
    // The trim is at the airspeed, not the ground speed: its pitch differs from calm air's.
    const io::FlownManeuver calm =
        io::solve_maneuver(io::load_maneuver_file(tss_test::data_dir() + "/maneuvers/" + file));
    EXPECT_GT(std::abs(flown.result.initial_trim.state(core::kTheta) -
                       calm.result.initial_trim.state(core::kTheta)),
              1e-4)
        << file;
  }
}

// At the same thrust the induced velocity is k_G = 1 - (R / 4z)^2 times that out of ground
// effect: in hover the momentum inflow obeys lambda_i0^2 = k_G^2 C_T / 2 at the hub height z.
TEST(EnvironmentFlights, NonlinearRotorInflowInGroundEffectIsCheesemanAndBennetts) {
  for (const char* name : test::kNonlinearHelicopters) {
    const model::helisim::HelisimModel<> m(test::configuration(name));
    const auto& mr = m.configuration().main_rotor;
    core::State x = core::State::Zero();
    core::Control u = m.initial_trim_guess(0.0).controls;
    for (double z_over_R : {0.5, 1.0, 2.0}) {
      env::LocalAir air;
      air.height_above_ground_m = z_over_R * mr.radius_m + mr.hub_position_B_m(2);  // hub at z
      const auto e = m.evaluate(x, u, &air);
      const double k_G = 1.0 - 1.0 / (16.0 * z_over_R * z_over_R);
      EXPECT_NEAR(e.ground_effect_coefficient, 1.0 / (16.0 * z_over_R * z_over_R), 1e-12) << name;
      EXPECT_NEAR(e.disc.lambda_i0 * e.disc.lambda_i0, k_G * k_G * e.disc.C_T / 2.0,
                  1e-12 * e.disc.C_T)
          << name << " z/R " << z_over_R;
    }
    // Without a ground (the default air: far below) and with ground effect off the model is
    // the calm-air model, bit for bit; three diameters up the effect is below 0.2 %.
    EXPECT_EQ(m.derivative(x, u, env::LocalAir{}), m.derivative(x, u)) << name;
    env::LocalAir high;
    high.height_above_ground_m = 6.0 * mr.radius_m + mr.hub_position_B_m(2);
    const double lambda_high = m.evaluate(x, u, &high).disc.lambda_i0;
    EXPECT_NEAR(lambda_high / m.evaluate(x, u).disc.lambda_i0, 1.0, 2e-3) << name;
    env::LocalAir off;
    off.height_above_ground_m = 0.5 * mr.radius_m;
    off.ground_effect = false;
    EXPECT_EQ(m.derivative(x, u, off), m.derivative(x, u)) << name;
  }
}

// Trimmed hover power in ground effect against out of it, at z/R = 1: below it, by less than
// the induced power's share (profile power does not change).
TEST(EnvironmentFlights, HoverPowerDropsInGroundEffect) {
  const model::helisim::HelisimModel<> m(test::configuration("bo105_nonlinear"));
  const auto& mr = m.configuration().main_rotor;
  model::TrimRequest oge{.speed_mps = 0.0};
  model::TrimRequest ige = oge;
  env::LocalAir air;
  air.height_above_ground_m = mr.radius_m + mr.hub_position_B_m(2);
  ige.air = air;
  const auto a = model::trim(m, oge), b = model::trim(m, ige);
  ASSERT_EQ(a.status, core::SolverStatus::kConverged);
  ASSERT_EQ(b.status, core::SolverStatus::kConverged);
  const auto pa = m.evaluate(a.state, a.control), pb = m.evaluate(b.state, b.control, &air);
  const double ratio = pb.main_rotor_power_W / pa.main_rotor_power_W;
  EXPECT_LT(ratio, 1.0);
  EXPECT_GT(ratio, 1.0 - 1.0 / 16.0 - 1e-3);  // no more than the induced power's 1/16
  EXPECT_LT(b.control(core::kDeltaC), a.control(core::kDeltaC));  // less collective
}

// Sea-level tables cannot fly at altitude, nor a model that does not see the environment in
// any wind: the solve says so instead of flying calm air.
TEST(EnvironmentFlights, ModelsThatCannotFlyAnEnvironmentSaySo) {
  const auto& hurdle_hop = *trajectory::find_builtin_kind("hurdle_hop");
  const auto desired = hurdle_hop.build(hurdle_hop.defaults());
  inverse::SolveOptions options;
  options.environment.atmosphere.altitude_m = 2000.0;
  const auto linear = model::make_model(test::helicopter("bo105"), 30.87);
  const auto r = inverse::solve(linear, *desired, inverse::Constraint{}, options);
  EXPECT_EQ(r.status, core::SolverStatus::kInvalidInput);
  EXPECT_NE(r.message.find("sea-level"), std::string::npos) << r.message;

  options.environment = {};
  options.environment.wind.steady.speed_mps = 5.0;
  const custom::ActuatorLagModel lagged(linear, core::Control::Constant(0.05));
  const auto c = inverse::solve(lagged, *desired, inverse::Constraint{}, options);
  EXPECT_EQ(c.status, core::SolverStatus::kInvalidInput);
  EXPECT_NE(c.message.find("does not see the environment"), std::string::npos) << c.message;
  // In calm ISA sea-level air it flies as it always did.
  options.environment = {};
  EXPECT_TRUE(inverse::solve(lagged, *desired, inverse::Constraint{}, options).ok());
}

// Located errors for the environment section; nothing is flown.
TEST(EnvironmentFlights, BadEnvironmentInputIsALocatedError) {
  const std::string base = test::kValidManeuver;
  auto error_of = [&](const std::string& section) { return test::parse_error_of(base + section); };
  EXPECT_NE(error_of("environment:\n  altitude_m: -3000\n").find("m.yaml:13"), std::string::npos);
  EXPECT_NE(error_of("environment:\n  altitude_m: -3000\n").find("altitude_m"), std::string::npos);
  EXPECT_NE(error_of("environment:\n  wind:\n    speed_mps: 5\n    from_deg: north-ish\n")
                .find("m.yaml:15: environment.wind.from_deg: expected a number, got 'north-ish'"),
            std::string::npos)
      << error_of("environment:\n  wind:\n    speed_mps: 5\n    from_deg: north-ish\n");
  const std::string gust =
      "environment:\n  wind:\n    gusts:\n      - {amplitude_mps: 3, duration_s: 0, from_deg: 0}\n";
  EXPECT_NE(
      error_of(gust).find("m.yaml:15: environment.wind.gusts[0].duration_s: must be positive"),
      std::string::npos)
      << error_of(gust);
  const std::string turbulence =
      "environment:\n  ground_altitude_m: -50\n  wind:\n    turbulence:\n      wind_20ft_mps: -2\n";
  EXPECT_NE(error_of(turbulence).find("m.yaml:16: environment.wind.turbulence.wind_20ft_mps"),
            std::string::npos)
      << error_of(turbulence);
  // The linear model refuses altitude at the section.
  EXPECT_NE(
      error_of("environment:\n  altitude_m: 1000\n").find("m.yaml:13: environment: a linear model"),
      std::string::npos)
      << error_of("environment:\n  altitude_m: 1000\n");
}

namespace {
io::FlownManeuver fly_example(const std::string& name, const std::vector<io::Override>& set = {}) {
  return io::solve_maneuver(io::load_maneuver_file(
      tss_test::data_dir() + "/../examples/environment/" + name + ".yaml", set));
}
}  // namespace

// Turbulence from a seed: the same seed flies the same run, bit for bit; another seed another.
TEST(EnvironmentFlights, SeededTurbulenceGivesTheSameRunEveryTime) {
  const auto a = fly_example("hover_in_gusty_wind"), b = fly_example("hover_in_gusty_wind");
  const auto c = fly_example("hover_in_gusty_wind", {{"environment.wind.turbulence.seed", "2"}});
  ASSERT_TRUE(a.result.ok()) << a.result.message;
  ASSERT_TRUE(c.result.ok()) << c.result.message;
  ASSERT_EQ(a.result.flown.state.size(), b.result.flown.state.size());
  bool differs = false;
  for (std::size_t k = 0; k < a.result.flown.state.size(); ++k) {
    ASSERT_EQ(a.result.flown.state[k], b.result.flown.state[k]) << k;
    differs = differs || a.result.flown.state[k] != c.result.flown.state[k];
  }
  EXPECT_TRUE(differs);
  EXPECT_LT(a.result.metrics.max_position_error_m, 0.5);
}

// Hot and high the same bob-up needs more collective: at 4000 m ISA+20 (density ratio 0.62)
// than at sea level, at its trim; the hot and high run then stops on power at once (the
// engines cannot hover it there: test_power.cpp).
TEST(EnvironmentFlights, BobUpHotAndHighNeedsMoreCollective) {
  const auto high = fly_example("bob_up_hot_high");
  const auto sea_level = fly_example("bob_up_hot_high", {{"environment.altitude_m", "0"},
                                                         {"environment.temperature_offset_K", "0"},
                                                         {"environment.ground_altitude_m", "0"}});
  // (At sea level the bob-up asks for 629 kW at 2.1 s, over the 626 kW available: it stops too.)
  EXPECT_GT(sea_level.result.failure_time_s, 2.0) << sea_level.result.message;
  EXPECT_GT(high.result.initial_trim.control(core::kDeltaC),
            sea_level.result.initial_trim.control(core::kDeltaC) + core::deg_to_rad(1.0));
  EXPECT_EQ(high.result.failed_limit, inverse::LimitKind::kPower);
}
