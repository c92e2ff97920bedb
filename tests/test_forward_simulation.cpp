// Forward simulation: RK4 and CVODE agree, the counter counts, control histories hold.
#include <gtest/gtest.h>

#include "model_fixtures.hpp"
#include "tss/core/units.hpp"
#include "tss/model/trim.hpp"
#include "tss/models/linear_aero/helicopter.hpp"
#include "tss/sim/forward_simulation.hpp"

using namespace tss;

namespace {

struct Doublet {  // longitudinal-cyclic doublet of +-1 deg about trim, 1-2 s and 2-3 s
  core::Control trim;
  core::Control operator()(double t) const {
    core::Control u = trim;
    if (t >= 1.0 && t < 2.0) u(core::kDeltaB) += core::deg_to_rad(1.0);
    if (t >= 2.0 && t < 3.0) u(core::kDeltaB) -= core::deg_to_rad(1.0);
    return u;
  }
};

double max_position_difference(const sim::Trajectory& a, const sim::Trajectory& b, int stride) {
  double worst = 0.0;
  for (std::size_t k = 0; k * stride < a.state.size(); ++k) {
    const std::size_t ka = k * stride,
                      kb = k * stride * (b.state.size() - 1) / (a.state.size() - 1);
    worst = std::max(worst, (core::position_I(a.state[ka]) - core::position_I(b.state[kb])).norm());
  }
  return worst;
}

}  // namespace

TEST(ForwardSimulation, Rk4AndCvodeAgreeOnADoublet) {
  const auto m = model::make_model(test::helicopter("bo105"), 30.87);
  model::TrimRequest req;
  req.speed_mps = 30.87;
  const auto trimmed = model::trim(m, req);
  ASSERT_EQ(trimmed.status, core::SolverStatus::kConverged);
  const Doublet u{trimmed.control};
  sim::SimulationOptions cvode_options;
  cvode_options.integrator = sim::Integrator::kCvode;
  cvode_options.step_s = 1.0 / 128.0;
  const auto cvode = sim::simulate(m, trimmed.state, u, 0.0, 20.0, cvode_options);
  ASSERT_TRUE(cvode.ok) << cvode.message;

  sim::SimulationOptions rk4_options;
  rk4_options.step_s = 1.0 / 32.0;
  const auto rk4 = sim::simulate(m, trimmed.state, u, 0.0, 20.0, rk4_options);
  rk4_options.step_s = 1.0 / 64.0;
  const auto rk4_fine = sim::simulate(m, trimmed.state, u, 0.0, 20.0, rk4_options);
  ASSERT_TRUE(rk4.ok && rk4_fine.ok);

  // The doublet really moves the aircraft (tens of metres off the trim path)...
  EXPECT_GT((core::position_I(rk4.state.back()) - core::position_I(trimmed.state) -
             20.0 * core::velocity_I(trimmed.state))
                .norm(),
            5.0);
  // ...and the two integrators agree, RK4 converging on CVODE at 4th order.
  const double e32 = max_position_difference(rk4, cvode, 1);
  const double e64 = max_position_difference(rk4_fine, cvode, 2);
  EXPECT_LT(e32, 1e-3) << "RK4 at 1/32 s vs CVODE, m";
  EXPECT_GT(e32 / e64, 10.0) << e32 << " vs " << e64;
}

TEST(ForwardSimulation, Rk4CountsFourEvaluationsPerStep) {
  const auto m = model::make_model(test::helicopter("puma"), 0.0);
  const auto run = sim::simulate(m, model::reference_state(m.reference()),
                                 sim::ConstantControl{m.reference().controls}, 0.0, 30.0);
  EXPECT_EQ(run.time_s.size(), 30u * 32u + 1u);
  EXPECT_EQ(run.rhs_evaluations, 4u * 30u * 32u);
}

TEST(ForwardSimulation, PiecewiseConstantControlHoldsEachSegment) {
  core::Control a = core::Control::Constant(1.0), b = core::Control::Constant(2.0);
  sim::PiecewiseConstantControl u({0.0, 0.5}, {a, b});
  EXPECT_EQ(u(-1.0), a);
  EXPECT_EQ(u(0.25), a);
  EXPECT_EQ(u(0.5), b);
  EXPECT_EQ(u(10.0), b);
}

TEST(ForwardSimulation, NonFiniteStateStopsTheRunWithAMessage) {
  const auto m = model::make_model(test::helicopter("bo105"), 0.0);
  core::State x = model::reference_state(m.reference());
  x(core::kQ) = std::numeric_limits<double>::quiet_NaN();
  const auto run = sim::simulate(m, x, sim::ConstantControl{m.reference().controls}, 0.0, 1.0);
  EXPECT_FALSE(run.ok);
  EXPECT_NE(run.message.find("non-finite"), std::string::npos);
}
