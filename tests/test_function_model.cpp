// The function model (tss/models/function): a model given as std::functions flies as the C++
// type it wraps (the example's 16-state lagged Bo-105 through the compiled 16-state solvers),
// and the function's failures, an exception or a NaN, wherever they happen (trim, the slow
// problem's SLSQP, LO's steps), end the run as `aborted` with the message; a maneuver flies a
// given model with its own model keys applied; trim and analysis reports say `aborted`.
#include <gtest/gtest.h>

#include <atomic>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "lagged_bo105.hpp"
#include "model_fixtures.hpp"
#include "tss/core/number_text.hpp"
#include "tss/core/units.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/run_output.hpp"
#include "tss/io/solve_maneuver.hpp"
#include "tss/io/trim_report.hpp"
#include "tss/models/compiled_models.hpp"
#include "tss/sim/forward_simulation.hpp"
#include "tss/trajectory/maneuvers.hpp"

using namespace tss;

namespace {

using Lagged = custom::ActuatorLagModel<model::LinearAeroModel>;

const trajectory::DesiredTrajectory& hop() { return test::paper_hurdle_hop(); }
const inverse::Constraint kZeroSideslip{core::ExtraCondition::kSideslip, 0.0};

model::LinearAeroModel bo105() { return test::bo105_60kt(); }
Lagged lagged_bo105() { return Lagged(bo105(), core::Control::Constant(0.05)); }

model::FunctionModel<16> function_of(const Lagged& m) {
  return model::FunctionModel<16>(
      "lagged as functions", m.limits(),
      [m](const auto& x, const auto& u) { return m.derivative(x, u); },
      [m](double speed_mps) { return m.initial_trim_guess(speed_mps); });
}

// The 12-state Bo-105 as functions that fail after `calls` derivatives: throw, or give NaN.
enum class Failure { kThrow, kNaN };
model::FunctionModel<12> failing_after(std::uint64_t calls, Failure how) {
  auto count = std::make_shared<std::atomic<std::uint64_t>>(0);
  const auto m = bo105();
  return model::FunctionModel<12>(
      "failing", m.limits(),
      [m, count, calls, how](const auto& x, const auto& u) {
        auto x_dot = m.derivative(x, u);
        if (++*count > calls) {
          if (how == Failure::kThrow) throw std::runtime_error("the user's model gave up");
          x_dot(core::kQ) = std::numeric_limits<double>::quiet_NaN();
        }
        return x_dot;
      },
      [m](double speed_mps) { return m.initial_trim_guess(speed_mps); });
}

// The 12-state Bo-105 with a vertical acceleration that grows with height, as a model reading
// its own altitude (JSBSim's) would have: -k R_D more upward acceleration, k = 0.01 1/s^2 (1 m/s^2
// at the hurdle-hop's 100 m).
model::FunctionModel<12> altitude_dependent_bo105() {
  const auto m = bo105();
  return model::FunctionModel<12>(
      "altitude-dependent", m.limits(),
      [m](const auto& x, const auto& u) {
        auto x_dot = m.derivative(x, u);
        x_dot(core::kVD) += 0.01 * x(core::kRD);
        return x_dot;
      },
      [m](double speed_mps) { return m.initial_trim_guess(speed_mps); });
}

// The 12-state Bo-105 failing once it is north of north_m: throws, or gives NaN.
model::FunctionModel<12> failing_beyond(double north_m, Failure how) {
  const auto m = bo105();
  return model::FunctionModel<12>(
      "failing beyond", m.limits(),
      [m, north_m, how](const auto& x, const auto& u) {
        auto x_dot = m.derivative(x, u);
        if (x(core::kRN) > north_m) {
          if (how == Failure::kThrow)
            throw std::runtime_error("no table beyond " + core::number_text(north_m) + " m");
          x_dot(core::kQ) = std::numeric_limits<double>::quiet_NaN();
        }
        return x_dot;
      },
      [m](double speed_mps) { return m.initial_trim_guess(speed_mps); });
}

}  // namespace

TEST(FunctionModel, TheInitialTrimIsAnEquilibriumWhereThePathStarts) {
  // The hurdle-hop starts 100 m above the origin: trimmed at the origin and moved there, this
  // model's start accelerates at 1 m/s^2 (as JSBSim's AH-1S did, w-dot 0.31 ft/s^2).
  const auto m = altitude_dependent_bo105();
  const auto trim = inverse::initial_trim(m, hop(), kZeroSideslip);
  ASSERT_EQ(trim.status, core::SolverStatus::kConverged) << trim.message;
  EXPECT_NEAR(trim.state(core::kRD), -100.0, 1e-12);
  const auto x_dot = m.derivative(trim.state, trim.control);
  EXPECT_LT(core::velocity_I(x_dot).cwiseAbs().maxCoeff(), 1e-9) << x_dot.transpose();
  EXPECT_LT(core::rates_B(x_dot).cwiseAbs().maxCoeff(), 1e-9) << x_dot.transpose();
  // The collective differs from the origin's trim: the test sees the altitude.
  const auto at_origin = model::trim(m, {.speed_mps = 30.0});
  EXPECT_GT(std::abs(trim.control(core::kDeltaC) - at_origin.control(core::kDeltaC)), 1e-3);
  // The old start, the origin's trim moved up, accelerates at 1 m/s^2.
  auto moved = at_origin.state;
  core::position_I(moved) = core::position_I(trim.state);
  EXPECT_NEAR(m.derivative(moved, at_origin.control)(core::kVD), -1.0, 1e-6);
  // The solve starts from that equilibrium.
  const auto solved = inverse::solve(m, hop(), kZeroSideslip, {});
  EXPECT_LT((solved.initial_trim.state - trim.state).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(FunctionModel, FliesAsTheTypeItWraps) {
  // Through the 16-state compiled solvers (the example's actuators are the model's own states).
  const Lagged typed = lagged_bo105();
  const auto direct = inverse::solve(typed, hop(), kZeroSideslip, {});
  const auto through_functions = inverse::solve(function_of(typed), hop(), kZeroSideslip, {});
  ASSERT_TRUE(direct.ok()) << direct.message;
  ASSERT_TRUE(through_functions.ok()) << through_functions.message;
  ASSERT_EQ(through_functions.flown.state.size(), direct.flown.state.size());
  EXPECT_EQ(through_functions.flown.internal_size, 4);
  for (std::size_t k = 0; k < direct.flown.state.size(); ++k) {
    EXPECT_LT((through_functions.flown.state[k] - direct.flown.state[k]).cwiseAbs().maxCoeff(),
              1e-12);
    EXPECT_LT((through_functions.flown.control[k] - direct.flown.control[k]).cwiseAbs().maxCoeff(),
              1e-12);
  }
  EXPECT_EQ(through_functions.stats.rhs_total(), direct.stats.rhs_total());
}

TEST(FunctionModel, GivenTheAirItFliesAWindAsTheModelItWraps) {
  const auto m = bo105();
  const model::FunctionModel<12> calm_only(
      "calm", m.limits(), [m](const auto& x, const auto& u) { return m.derivative(x, u); },
      [m](double speed_mps) { return m.initial_trim_guess(speed_mps); });
  const model::FunctionModel<12> seeing(
      "in air", m.limits(), [m](const auto& x, const auto& u) { return m.derivative(x, u); },
      [m](double speed_mps) { return m.initial_trim_guess(speed_mps); },
      [m](const auto& x, const auto& u, const env::LocalAir& air) {
        return m.derivative(x, u, air);
      });
  inverse::SolveOptions options;
  options.environment.wind.steady.speed_mps = 5.0;
  options.environment.wind.steady.from_rad = core::deg_to_rad(45.0);
  EXPECT_TRUE(calm_only.environment_problem(options.environment).has_value());
  EXPECT_FALSE(seeing.environment_problem(options.environment).has_value());
  const auto refused = inverse::solve(calm_only, hop(), kZeroSideslip, options);
  EXPECT_EQ(refused.status, core::SolverStatus::kInvalidInput);
  // The same arithmetic as the typed model's own derivative(x, u, air): the same flight.
  const auto typed = inverse::solve(m, hop(), kZeroSideslip, options);
  const auto functions = inverse::solve(seeing, hop(), kZeroSideslip, options);
  ASSERT_TRUE(typed.ok()) << typed.message;
  ASSERT_TRUE(functions.ok()) << functions.message;
  ASSERT_EQ(functions.flown.control.size(), typed.flown.control.size());
  for (std::size_t k = 0; k < typed.flown.control.size(); ++k)
    EXPECT_LT((functions.flown.control[k] - typed.flown.control[k]).cwiseAbs().maxCoeff(), 1e-12);
  // And the wind is in it: the calm flight's lateral cyclic is another.
  const auto calm = inverse::solve(seeing, hop(), kZeroSideslip, {});
  double largest = 0.0;
  for (std::size_t k = 0; k < calm.flown.control.size() && k < typed.flown.control.size(); ++k)
    largest = std::max(largest, std::abs(calm.flown.control[k](core::kDeltaA) -
                                         typed.flown.control[k](core::kDeltaA)));
  EXPECT_GT(largest, 1e-3);
}

TEST(FunctionModel, AFailureAnywhereIsAnAbortedRunWithTheMessage) {
  // 10 calls: in the initial trim; 5000: in the TSS slow problem (inside NLopt's SLSQP) or in
  // LO's steps.
  using Step = inverse::LoOptions::StepSolver;
  const std::pair<inverse::Method, Step> methods[] = {{inverse::Method::kTss, Step::kNewton},
                                                      {inverse::Method::kLo, Step::kNewton},
                                                      {inverse::Method::kLo, Step::kSlsqp}};
  for (const auto& [method, step] : methods) {
    for (const std::uint64_t calls : {std::uint64_t{10}, std::uint64_t{5000}}) {
      inverse::SolveOptions options;
      options.method = method;
      options.lo_solver = step;
      const auto thrown =
          inverse::solve(failing_after(calls, Failure::kThrow), hop(), kZeroSideslip, options);
      EXPECT_EQ(thrown.status, core::SolverStatus::kAborted) << thrown.message;
      EXPECT_NE(thrown.message.find("the user's model gave up"), std::string::npos)
          << thrown.message;
      const auto nan =
          inverse::solve(failing_after(calls, Failure::kNaN), hop(), kZeroSideslip, options);
      EXPECT_EQ(nan.status, core::SolverStatus::kAborted) << nan.message;
      EXPECT_NE(nan.message.find("model failing: derivative not finite: d/dt q = nan"),
                std::string::npos)
          << nan.message;
    }
  }
}

TEST(FunctionModel, AFailureMidFlightKeepsTheFlightUpToIt) {
  // The model fails beyond 500 m north (about 16.8 s into the 30 m/s hurdle-hop, whose path
  // climbs), as a model whose table ends there: the result is aborted about then, says it, and
  // keeps (and writes) the flight to there, the whole run's own up to its last slow interval
  // (the paper's scheme ends its command level there), by every method and scheme; the
  // verifying flight's RK4 and CVODE keep theirs too.
  using Step = inverse::LoOptions::StepSolver;
  struct Case {
    inverse::Method method;
    Step step;
    bool drift_correction;
  };
  const Case cases[] = {{inverse::Method::kTss, Step::kNewton, true},
                        {inverse::Method::kTss, Step::kNewton, false},
                        {inverse::Method::kLo, Step::kNewton, true}};
  for (const auto& c : cases) {
    for (const Failure how : {Failure::kThrow, Failure::kNaN}) {
      inverse::SolveOptions options;
      options.method = c.method;
      options.lo_solver = c.step;
      options.tss.drift_correction = c.drift_correction;
      const auto whole = inverse::solve(failing_beyond(1e9, how), hop(), kZeroSideslip, options);
      ASSERT_TRUE(whole.ok()) << whole.message;
      const auto r = inverse::solve(failing_beyond(500.0, how), hop(), kZeroSideslip, options);
      SCOPED_TRACE(r.message);
      EXPECT_EQ(r.status, core::SolverStatus::kAborted);
      EXPECT_NE(r.message.find("inverse simulation aborted at t = "), std::string::npos);
      EXPECT_NE(r.message.find(how == Failure::kThrow ? "beyond 500 m" : "not finite"),
                std::string::npos);
      EXPECT_GT(r.failure_time_s, 12.0);
      EXPECT_LT(r.failure_time_s, 17.5);
      EXPECT_DOUBLE_EQ(r.end_time_s, r.failure_time_s);
      ASSERT_GT(r.flown.time_s.size(), 10u);
      EXPECT_LE(r.flown.time_s.back(), r.failure_time_s + 1e-9);
      EXPECT_LT(r.flown.state.back()(core::kRN), 501.0);
      EXPECT_TRUE(io::was_flown(r));
      // The flight up to a second before is the whole run's.
      std::size_t k = 0;
      while (r.flown.time_s[k + 1] < r.failure_time_s - 1.0) ++k;
      EXPECT_LT((r.flown.state[k] - whole.flown.state[k]).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
  // The verifying flight alone: a failure inside RK4's and CVODE's steps ends the flight there.
  for (const sim::Integrator integrator : {sim::Integrator::kRk4, sim::Integrator::kCvode}) {
    sim::SimulationOptions o;
    o.integrator = integrator;
    o.step_s = 0.01;
    const auto t = model::trim(bo105(), {.speed_mps = 30.0});
    const auto flight = sim::simulate(failing_beyond(150.0, Failure::kThrow), t.state,
                                      sim::ConstantControl{t.control}, 0.0, 10.0, o);
    EXPECT_FALSE(flight.ok);
    EXPECT_NE(flight.message.find("beyond 150 m"), std::string::npos) << flight.message;
    EXPECT_GT(flight.time_s.back(), 4.0);  // 150 m at 30 m/s: 5 s
    EXPECT_LT(flight.time_s.back(), 5.1);
  }
}

TEST(FunctionModel, AManeuverFliesTheGivenModelWithItsOwnModelKeys) {
  const std::string text = R"(model:
  builtin: lynx
  control_rate_limits_deg_s: {theta_1s: 30}  # delta_B
trajectory: {kind: hurdle_hop}
)";
  const io::ModelSource given{io::FunctionModelSource{function_of(lagged_bo105())}};
  io::Maneuver m = io::parse_maneuver(text, "given.yaml", ".", {}, &given);
  EXPECT_EQ(m.model.name(), "lagged as functions");  // not the file's lynx
  EXPECT_DOUBLE_EQ(m.model.limits().rate_per_s(core::kDeltaB), core::deg_to_rad(30.0));
  const io::FlownManeuver flown = io::solve_maneuver(m);
  EXPECT_EQ(flown.model_name, "lagged as functions");
  EXPECT_TRUE(flown.result.ok()) << flown.result.message;

  // The environment is checked against the given model: a function sees no wind.
  const std::string windy = text + "environment: {wind: {speed_mps: 5, from_deg: 0}}\n";
  try {
    io::parse_maneuver(windy, "given.yaml", ".", {}, &given);
    FAIL() << "a function model in wind was accepted";
  } catch (const io::InputError& e) {
    EXPECT_NE(e.message().find("does not see the environment"), std::string::npos) << e.message();
    EXPECT_EQ(e.line(), 5);
  }
}

TEST(FunctionModel, TrimAndAnalysisReportsSayAborted) {
  const io::ModelSource failing{io::FunctionModelSource{failing_after(3, Failure::kThrow)}};
  const auto trim = io::trim_report(failing, core::knots_to_mps(60.0));
  EXPECT_FALSE(trim.converged);
  const auto t = nlohmann::json::parse(trim.json);
  EXPECT_EQ(t["status"], "aborted");
  EXPECT_NE(t["message"].get<std::string>().find("gave up"), std::string::npos);
  const auto analysis = io::analysis_report(failing, -1.0, false);
  EXPECT_FALSE(analysis.converged);
  EXPECT_EQ(nlohmann::json::parse(analysis.json)["trim"]["status"], "aborted");

  // And a working one trims as its type does.
  const io::ModelSource working{io::FunctionModelSource{function_of(lagged_bo105())}};
  const auto good = nlohmann::json::parse(io::trim_report(working, core::knots_to_mps(60.0)).json);
  const auto typed = model::trim(lagged_bo105(), {.speed_mps = core::knots_to_mps(60.0)});
  EXPECT_EQ(good["status"], "converged");
  EXPECT_NEAR(good["attitude_deg"]["theta"].get<double>(),
              core::rad_to_deg(typed.state(core::kTheta)), 1e-9);
}

TEST(FunctionModel, AJsbsimNameWithoutTheAdapterSaysSo) {
  if (io::is_builtin_model("jsbsim:ah1s")) GTEST_SKIP() << "built with the JSBSim adapter";
  try {
    io::parse_maneuver("model: {builtin: \"jsbsim:ah1s\"}\ntrajectory: {kind: hurdle_hop}\n",
                       "jsbsim.yaml", ".", {});
    FAIL() << "jsbsim:ah1s accepted without the adapter";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(e.message().find("model.builtin: 'jsbsim:ah1s' is a JSBSim aircraft: this build has "
                               "no JSBSim adapter"),
              std::string::npos)
        << e.message();
  }
  EXPECT_THROW(io::load_named_model("jsbsim:ah1s"), io::InputError);
}
