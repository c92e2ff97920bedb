// Inverse simulation on the nonlinear model: every shipped paper maneuver on the nonlinear
// Bo-105 through the library's entry point, with the flight's own figures of merit, and the
// shipped nonlinear maneuver files through the command.
#include <gtest/gtest.h>

#include "model_fixtures.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/solve_maneuver.hpp"
#include "tss/models/compiled_models.hpp"

using namespace tss;

namespace {

const char* const kPaperManeuvers[] = {"hurdle_hop",    "slalom_sideslip", "slalom_heading",
                                       "side_step",     "turn_left_40s",   "turn_right_40s",
                                       "turn_left_20s", "turn_right_20s"};

io::Maneuver on_nonlinear_bo105(const std::string& name) {
  io::Maneuver m = io::load_maneuver_file(io::data_directory() + "/maneuvers/" + name + ".yaml");
  m.model = io::load_builtin_source("bo105_nonlinear");
  return m;
}

inverse::InverseResult fly(const io::Maneuver& m) { return io::solve_maneuver(m).result; }

}  // namespace

class NonlinearManeuver : public ::testing::TestWithParam<const char*> {};

TEST_P(NonlinearManeuver, DriftCorrectedWithinOneMetreInLimitsAndSettled) {
  const io::Maneuver m = on_nonlinear_bo105(GetParam());
  ASSERT_TRUE(std::holds_alternative<io::NonlinearModel>(io::make_any_model(m)));
  const auto r = fly(m);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_LT(r.metrics.max_position_error_m, 1.0);
  EXPECT_TRUE(r.metrics.within_limits);
  EXPECT_LT(r.metrics.final_rates_deg_s.maxCoeff(), 1.0);
}

TEST_P(NonlinearManeuver, PaperSchemeAndLocalOptimizationRun) {
  io::Maneuver m = on_nonlinear_bo105(GetParam());
  m.solver.tss.drift_correction = false;
  const auto paper = fly(m);
  EXPECT_TRUE(paper.verification.ok) << paper.message;  // flown to the end, status reported
  m.solver.method = inverse::Method::kLo;
  const auto lo = fly(m);
  ASSERT_TRUE(lo.ok()) << lo.message;
  EXPECT_LT(lo.metrics.max_position_error_m, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Shipped, NonlinearManeuver, ::testing::ValuesIn(kPaperManeuvers));

TEST(NonlinearManeuver, DynamicInflowFliesTheHurdleHop) {
  io::Maneuver m = on_nonlinear_bo105("hurdle_hop");
  std::get<io::HelisimFile>(m.model.description).inflow = model::helisim::InflowKind::kDynamic;
  ASSERT_TRUE(std::holds_alternative<io::NonlinearDynamicInflowModel>(io::make_any_model(m)));
  const auto r = fly(m);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_LT(r.metrics.max_position_error_m, 1.0);
  EXPECT_EQ(r.flown.internal_size, 1);  // the inflow state rides along in the flight
}

#include "tss/inverse/quasi_steady.hpp"

TEST(NonlinearSlowProblem, QuasiSteadyFastControlsZeroTheMomentsOfTheNonlinearModel) {
  // Paper eq. 10 on the nonlinear model: Newton on its own moments, from the trim's fast
  // controls, far from the trim (30 deg of bank, 5 deg more pitch, 2 deg more collective).
  const io::NonlinearModel m(test::configuration("bo105_nonlinear"));
  const auto t = model::trim(m, model::TrimRequest{.speed_mps = 30.87});
  sim::CountedDynamics<io::NonlinearModel> f(m);
  inverse::QuasiSteadyBalance<io::NonlinearModel> balance(f, t.state, t.control, false);
  inverse::SlowControl z;
  z << t.control(core::kDeltaC) + core::deg_to_rad(2.0), core::deg_to_rad(30.0),
      t.state(core::kTheta) + core::deg_to_rad(5.0), 0.0;
  const core::Vector3<double> p = core::position_I(t.state), v = core::velocity_I(t.state);
  balance.prepare(p, v, z);
  const auto q = balance.solve(p, v, z);
  core::State x = core::State::Zero();
  core::velocity_I(x) = v;
  x(core::kPhi) = z(1);
  x(core::kTheta) = z(2);
  const core::State xdot = m.derivative(
      x, inverse::QuasiSteadyBalance<io::NonlinearModel>::control_of(z, q.fast_controls));
  EXPECT_LT(core::rates_B(xdot).norm(), 1e-10) << core::rates_B(xdot).transpose();
  EXPECT_LT((core::velocity_I(xdot) - q.acceleration_I).norm(), 1e-12);
  // The linear special case (eq. 20) would be off: the balance moved the cyclic by degrees.
  EXPECT_GT((q.fast_controls - core::Vector3<double>(t.control(0), t.control(1), t.control(3)))
                .cwiseAbs()
                .maxCoeff(),
            core::deg_to_rad(0.5));
}
