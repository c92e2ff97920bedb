// The JSBSim adapter (tss/models/jsbsim, built with TSS_WITH_JSBSIM) on JSBSim's AH-1S: the
// library's trim against the aircraft's own trim tables (Systems/steady_flight_data.xml, made
// by JSBSim itself with the rotor speed dictated, as the adapter holds it), a settled
// derivative that repeats, a settle that cannot converge said so, the name jsbsim:ah1s through
// the registry, a maneuver file and the command, and a short hop (0.5 m over 4 s) flown by TSS.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "tss/core/units.hpp"
#include "tss/inverse/initial_condition.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/model_registry.hpp"
#include "tss/io/solve_maneuver.hpp"
#include "tss/models/compiled_models.hpp"
#include "tss/model/linearize.hpp"
#include "tss/models/jsbsim/jsbsim_model.hpp"
#include "tss/sim/tracking_feedback.hpp"
#include "tss/trajectory/maneuvers.hpp"

using namespace tss;

namespace {

constexpr double kFootM = 0.3048;

model::jsbsim::JsbsimOptions ah1s() {
  model::jsbsim::JsbsimOptions o;
  o.root_dir = TSS_JSBSIM_DEFAULT_ROOT;
  return o;
}

// One loaded AH-1S for the tests that only call it.
const model::FunctionModel<12>& ah1s_model() {
  static const auto m = model::jsbsim::make_jsbsim_model(ah1s());
  return m;
}

model::TrimRequest level_at_kt(double kt) {
  model::TrimRequest r{.speed_mps = core::knots_to_mps(kt)};
  if (kt < 2.0) r.condition = core::ExtraCondition::kHeading;  // sideslip undefined at hover
  return r;
}

}  // namespace

TEST(Jsbsim, TheLibrarysTrimAt60ktIsAnEquilibriumOfTheEngine) {
  const auto t = model::trim(ah1s_model(), level_at_kt(60.0));
  ASSERT_EQ(t.status, core::SolverStatus::kConverged) << t.message;
  const auto x_dot = ah1s_model().derivative(t.state, t.control);
  for (int i = 0; i < 3; ++i) {  // the issue's bounds: 0.01 ft/s^2, 5e-3 rad/s^2
    EXPECT_LT(std::abs(x_dot(core::kVN + i)) / kFootM, 0.01) << core::kStateNames[i];
    EXPECT_LT(std::abs(x_dot(core::kP + i)), 5e-3) << core::kStateNames[3 + i];
  }
  EXPECT_LT(t.residual_norm, 1e-9);
  // Every pilot input inside its range.
  EXPECT_TRUE(ah1s_model().limits().contains(t.control)) << t.control.transpose();
}

TEST(Jsbsim, RepeatedCallsGiveTheSameDerivativeInAnyOrder) {
  const auto t = model::trim(ah1s_model(), level_at_kt(60.0));
  ASSERT_EQ(t.status, core::SolverStatus::kConverged);
  const auto first = ah1s_model().derivative(t.state, t.control);
  core::StateVector<double, 12> other = t.state;
  other(core::kQ) = 0.2;  // a pitching state in between: its hidden states differ
  const auto between = ah1s_model().derivative(other, t.control + core::Control::Constant(0.1));
  const auto again = ah1s_model().derivative(t.state, t.control);
  EXPECT_GT((between - first).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT((again - first).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(Jsbsim, TrimMatchesTheAircraftsOwnTrimTables) {
  // The tables were made by JSBSim (2012) for this aircraft at its default atmosphere with the
  // rotor speed dictated; the library trims the same engine. Tolerance 1e-3 rad (0.06 deg) on
  // attitude and on each rotor input: measured at most 3e-4 (docs/jsbsim.md), the rest is the
  // tables' own interpolation and the JSBSim version they were made with.
  for (const double kt : {0.0, 20.0, 40.0, 60.0, 80.0, 100.0, 120.0, 140.0}) {
    const auto table = model::jsbsim::table_trim(ah1s(), kt);
    ASSERT_TRUE(table.available);
    const auto t = model::trim(ah1s_model(), level_at_kt(kt));
    ASSERT_EQ(t.status, core::SolverStatus::kConverged) << kt << " kt: " << t.message;
    EXPECT_NEAR(t.state(core::kPhi), table.phi_rad, 1e-3) << kt << " kt";
    EXPECT_NEAR(t.state(core::kTheta), table.theta_rad, 1e-3) << kt << " kt";
    const auto rotor = model::jsbsim::rotor_controls_rad(ah1s(), t.state, t.control);
    for (int i = 0; i < core::kControlSize; ++i)
      EXPECT_NEAR(rotor(i), table.rotor_controls_rad(i), 1e-3) << kt << " kt, input " << i;
  }
}

TEST(Jsbsim, ASettleThatDoesNotConvergeIsAnAbortedRunWithTheReason) {
  auto o = ah1s();
  o.max_settle_runs = 3;  // the hidden states need about 90 runs at 1/30 s
  const auto impatient = model::jsbsim::make_jsbsim_model(o);
  const auto converged = model::trim(ah1s_model(), level_at_kt(60.0));
  try {
    impatient.derivative(converged.state, converged.control);
    FAIL() << "an unsettled derivative was returned";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("did not settle in 3 runs"), std::string::npos)
        << e.what();
  }
  // And a solve with it ends aborted, saying so.
  const auto hop = trajectory::make_trajectory(trajectory::HurdleHop{});
  const auto r = inverse::solve(impatient, *hop, {core::ExtraCondition::kSideslip, 0.0}, {});
  EXPECT_EQ(r.status, core::SolverStatus::kAborted);
  EXPECT_NE(r.message.find("did not settle"), std::string::npos) << r.message;
}

TEST(Jsbsim, TheNameJsbsimAh1sFliesAShortHurdleHopByTss) {
  ASSERT_TRUE(io::is_builtin_model("jsbsim:ah1s"));
  EXPECT_FALSE(io::is_builtin_model("jsbsim:no_such_aircraft"));
  const std::string text = R"(name: short hop on the AH-1S
model: {builtin: "jsbsim:ah1s"}
trajectory: {kind: hurdle_hop, speed: 30.87, height: 0.5, start: 1, hop_duration: 4, duration: 6}
constraint: {sideslip_deg: 0}
)";
  const io::Maneuver m = io::parse_maneuver(text, "short_hop.yaml", ".", {});
  EXPECT_EQ(m.model.name(), "JSBSim ah1s");
  const io::FlownManeuver flown = io::solve_maneuver(m);
  ASSERT_TRUE(flown.result.ok()) << flown.result.message;
  EXPECT_LT(flown.result.metrics.max_position_error_m, 1.0);
  for (const auto& u : flown.result.flown.control) EXPECT_TRUE(flown.limits.contains(u));

  try {
    io::parse_maneuver(R"(model: {builtin: "jsbsim:no_such_aircraft"}
trajectory: {kind: hurdle_hop}
)",
                       "bad.yaml", ".", {});
    FAIL() << "an unknown JSBSim aircraft was accepted";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(e.message().find("no aircraft/no_such_aircraft under"), std::string::npos)
        << e.message();
  }
}

TEST(Jsbsim, TheCommandTrimsJsbsimAh1s) {
  const std::string command =
      std::string(TSS_INVERSE_EXE) + " trim --model jsbsim:ah1s --speed 30.87 --json 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  ASSERT_TRUE(pipe);
  std::string out;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe.get())) out += buffer;
  EXPECT_EQ(out.rfind("{", 0), 0u) << out;  // JSON alone: JSBSim's banner kept quiet
  EXPECT_NE(out.find("\"model\": \"JSBSim ah1s\""), std::string::npos) << out;
  EXPECT_NE(out.find("\"status\": \"converged\""), std::string::npos) << out;
  // The pilot's inputs are normalised, not angles: labelled so, with no "rad" or "deg".
  EXPECT_NE(out.find("\"control_unit\": \"normalised\""), std::string::npos) << out;
  EXPECT_EQ(out.find("\"deg\""), std::string::npos) << out;
  EXPECT_EQ(out.find("\"rad\""), std::string::npos) << out;
}

TEST(Jsbsim, AManeuverOnTheAh1sStartsFromAnEquilibriumAtItsStartsAltitude) {
  // The hurdle-hop starts 100 m above the origin (1000 ft): JSBSim's air is thinner there, so a
  // trim at the origin moved up is not an equilibrium (w-dot +0.31 ft/s^2 before the trim was
  // made at the path's start).
  const auto hop = trajectory::make_trajectory(trajectory::HurdleHop{});
  const auto trim =
      inverse::initial_trim(ah1s_model(), *hop, {core::ExtraCondition::kSideslip, 0.0});
  ASSERT_EQ(trim.status, core::SolverStatus::kConverged) << trim.message;
  EXPECT_NEAR(trim.state(core::kRD), -100.0, 1e-12);
  const auto x_dot = ah1s_model().derivative(trim.state, trim.control);
  EXPECT_LT(core::velocity_I(x_dot).cwiseAbs().maxCoeff(), 1e-8) << x_dot.transpose();
  EXPECT_LT(core::rates_B(x_dot).cwiseAbs().maxCoeff(), 1e-8) << x_dot.transpose();
  const auto at_origin = model::trim(ah1s_model(), level_at_kt(hop->at(0.0).velocity.norm() /
                                                               core::knots_to_mps(1.0)));
  EXPECT_GT(trim.control(core::kDeltaC) - at_origin.control(core::kDeltaC), 1e-3)
      << "more collective in thinner air";
  // The old start, the origin's trim moved up, is off equilibrium: what the test tells apart.
  auto moved = at_origin.state;
  core::position_I(moved) = core::position_I(trim.state);
  EXPECT_GT(std::abs(ah1s_model().derivative(moved, at_origin.control)(core::kVD)), 0.05);
}

TEST(Jsbsim, AReplaysLagsRunAtTheReplaysStep) {
  // A collective step of 0.1 (pilot input) from the 60 kt trim, replayed at 1/120 s. At the
  // rotor it passes the file's lag filter (Systems/rotor_control.xml,
  // fcs/collective-ctrl-rad-lag: C1 = 10 1/s, after the gain 0.22 rad per unit input), which
  // JSBSim steps in Tustin's form y_k = ca (x_k + x_(k-1)) + cb y_(k-1), ca = dt C1 / (2 + dt C1),
  // cb = (2 - dt C1) / (2 + dt C1): after n steps a unit step has reached 1 - (1 - ca) cb^(n-1)
  // (19 % after 0.025 s). An aircraft loaded at the settle loop's 1/30 s and stepped at 1/120 s
  // reaches 56 % there: its coefficients are those of 1/30 s.
  const auto t = model::trim(ah1s_model(), level_at_kt(60.0));
  ASSERT_EQ(t.status, core::SolverStatus::kConverged);
  const double dt = 1.0 / 120.0, c1 = 10.0, gain_rad = 0.22, step = 0.1;
  core::Control stepped = t.control;
  stepped(core::kDeltaC) += step;
  const auto replay = model::jsbsim::replay(
      ah1s(), t.state, [&](double time_s) { return time_s < 0.5 * dt ? t.control : stepped; },
      13.0 * dt, dt);
  const double ca = dt * c1 / (2.0 + dt * c1), cb = (2.0 - dt * c1) / (2.0 + dt * c1);
  const double before = replay.rotor_controls_rad[0](core::kDeltaC);
  ASSERT_GE(replay.rotor_controls_rad.size(), 14u);
  for (int n = 2; n <= 13; ++n) {  // the step is applied from the second step on (t >= dt)
    const double reached =
        (replay.rotor_controls_rad[static_cast<std::size_t>(n)](core::kDeltaC) - before) /
        (gain_rad * step);
    const int k = n - 1;  // steps taken with the new input
    EXPECT_NEAR(reached, 1.0 - (1.0 - ca) * std::pow(cb, k - 1), 1e-6) << "after " << k << " steps";
  }
  EXPECT_NEAR((replay.rotor_controls_rad[4](core::kDeltaC) - before) / (gain_rad * step), 0.1875,
              1e-3);
}

TEST(Jsbsim, PilotInputsMapLinearlyOntoTheRotorInputsOfTheAircraftFile) {
  // rotor_control.xml's gains and biases, unshaped (JsbsimOptions::unshaped_inputs): collective
  // 0.22 x + 0.14 rad, longitudinal 0.125 x + 0.02 rad. With the file's joystick shaping on,
  // x = 0.25 would give 0.22 * 0.367 + 0.14 (its S-profile) and 0.125 * 0.125 + 0.02
  // (sgn(x)|x|^1.5): the assertions tell the two apart.
  const auto t = model::trim(ah1s_model(), level_at_kt(60.0));
  ASSERT_EQ(t.status, core::SolverStatus::kConverged);
  for (const double x : {0.0, 0.25, 1.0}) {
    core::Control u = t.control;
    u(core::kDeltaC) = x;
    u(core::kDeltaB) = x;
    const auto rotor = model::jsbsim::rotor_controls_rad(ah1s(), t.state, u);
    EXPECT_NEAR(rotor(2), 0.22 * x + 0.14, 1e-9) << "collective at " << x;
    EXPECT_NEAR(rotor(1), 0.125 * x + 0.02, 1e-9) << "longitudinal at " << x;
  }
  // The collective's range is 0..1: the model's limits, the rotor's 0.14..0.36 rad.
  EXPECT_EQ(ah1s_model().limits().min(core::kDeltaC), 0.0);
  EXPECT_EQ(ah1s_model().limits().max(core::kDeltaC), 1.0);
}

TEST(Jsbsim, ThePapersHurdleHopStopsAtTheCollectivesLowerStop) {
  // docs/jsbsim.md: the 40 m hop's push-over asks for 0.65 g at about 14 s; the AH-1S's
  // collective reaches its lowest pitch (0.14 rad) first. Before that the path is followed.
  const io::Maneuver m =
      io::load_maneuver_file(std::string(TSS_SOURCE_DIR) + "/examples/jsbsim/hurdle_hop_ah1s.yaml");
  const io::FlownManeuver flown = io::solve_maneuver(m);
  const auto& r = flown.result;
  ASSERT_EQ(r.status, core::SolverStatus::kSaturated) << r.message;
  EXPECT_EQ(r.failed_control, core::kDeltaC);
  EXPECT_EQ(r.failed_limit, inverse::LimitKind::kPosition);
  EXPECT_GT(r.failure_time_s, 13.0);
  EXPECT_LT(r.failure_time_s, 15.0);
  EXPECT_LT(r.flown.control.back()(core::kDeltaC), 0.05);  // at the lower stop, not the upper
  EXPECT_LT(r.metrics.max_position_error_m, 1.0);
  for (const auto& u : r.flown.control) EXPECT_TRUE(flown.limits.contains(u));
}

TEST(Jsbsim, AReplayOfTheTrimFliesStraightOnInAnyDirection) {
  // The 60 kt trim turned to fly south-west, its controls held for 3 s through JSBSim's own
  // steps: the replay's north-east-down positions go along the velocity (west and south are
  // negative: the replay's positions keep their sign).
  const auto t = model::trim(ah1s_model(), level_at_kt(60.0));
  ASSERT_EQ(t.status, core::SolverStatus::kConverged);
  auto x0 = t.state;
  const double heading = -0.75 * std::numbers::pi;  // south-west
  const double speed = std::hypot(t.state(core::kVN), t.state(core::kVE));
  x0(core::kPsi) += heading - std::atan2(t.state(core::kVE), t.state(core::kVN));
  x0(core::kVN) = speed * std::cos(heading);
  x0(core::kVE) = speed * std::sin(heading);
  const auto replay = model::jsbsim::replay(
      ah1s(), x0, [&](double) { return t.control; }, 3.0, 1.0 / 120.0);
  const core::Vector3<double> expected =
      core::position_I(x0) +
      3.0 * core::Vector3<double>(x0(core::kVN), x0(core::kVE), x0(core::kVD));
  EXPECT_LT((replay.position_NED_m.back() - expected).norm(), 0.5)
      << replay.position_NED_m.back().transpose() << " expected " << expected.transpose();
}

TEST(Jsbsim, AClosedLoopReplayHoldsTheReferenceAgainstAWrongFeedForward) {
  // The 60 kt trim flown 10 s by JSBSim's own steps with its collective 0.02 too high (a
  // feed-forward from a model that is not quite the simulator): open loop the aircraft climbs
  // away from the straight line; with the tracking feedback about that line it stays on it.
  const auto t = model::trim(ah1s_model(), level_at_kt(60.0));
  ASSERT_EQ(t.status, core::SolverStatus::kConverged);
  const double dt = 1.0 / 120.0, duration = 10.0;
  core::Control biased = t.control;
  biased(core::kDeltaC) += 0.02;
  auto reference = [&](double time_s) {
    core::StateVector<double, 12> x = t.state;
    core::position_I(x) += time_s * core::velocity_I(t.state);
    return x;
  };
  const auto lin = model::linearize(ah1s_model(), t.state, t.control, 1e-6);
  const sim::TrackingFeedback feedback =
      sim::tracking_gain(lin.A, lin.B, ah1s_model().limits(), t.state(core::kPsi), dt);
  const auto open = model::jsbsim::replay(
      ah1s(), t.state, [&](double) { return biased; }, duration, dt);
  const auto closed = model::jsbsim::replay(
      ah1s(), t.state,
      model::jsbsim::StateFeedbackControls(
          [&](double time_s, const core::StateVector<double, 12>& x) {
            return core::Control(biased + feedback.correction(x, reference(time_s)));
          }),
      duration, dt);
  const double open_end =
      (open.position_NED_m.back() - core::position_I(reference(duration))).norm();
  double closed_largest = 0.0;
  for (std::size_t k = 0; k < closed.time_s.size(); ++k)
    closed_largest = std::max(
        closed_largest,
        (closed.position_NED_m[k] - core::position_I(reference(closed.time_s[k]))).norm());
  EXPECT_GT(open_end, 5.0);  // measured 22.2 m
  EXPECT_LT(closed_largest, 0.5);  // measured 0.20 m
  // The feedback takes the collective back by about the bias (the trim's own holds the line).
  EXPECT_NEAR(closed.pilot_inputs.back()(core::kDeltaC), t.control(core::kDeltaC), 0.005);
}
