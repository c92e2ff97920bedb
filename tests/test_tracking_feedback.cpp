// The closed-loop replay's tracking feedback (tss/sim/tracking_feedback.hpp): the errors are
// taken in the reference's heading frame with the heading wrapped, and the regulator it
// designs holds the linear Bo-105 at hover, unstable open loop, flown by an independent
// integrator with the control held over each step.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model_fixtures.hpp"
#include "tss/model/linearize.hpp"
#include "tss/model/trim.hpp"
#include "tss/sim/rk4.hpp"
#include "tss/sim/tracking_feedback.hpp"

using namespace tss;

namespace {
using State12 = core::StateVector<double, 12>;
constexpr double kDeg = std::numbers::pi / 180.0;
}  // namespace

TEST(TrackingFeedback, ErrorsAreTakenInTheReferencesHeadingFrameWithTheHeadingWrapped) {
  // A gain designed flying north: control 0 per metre of forward error, control 1 per metre
  // to the right, control 2 per radian of heading.
  sim::TrackingFeedback f;
  f.gain(0, core::kRN) = 1.0;
  f.gain(1, core::kRE) = 1.0;
  f.gain(2, core::kPsi) = 1.0;
  f.design_heading_rad = 0.0;
  // The reference flies east; the aircraft is 1 m behind it (west) and 0.5 m to its left
  // (north), its heading 2 deg short of the reference's, written one turn further on.
  State12 ref = State12::Zero(), x = State12::Zero();
  ref(core::kPsi) = 90.0 * kDeg;
  x(core::kPsi) = 90.0 * kDeg - 2.0 * kDeg + 2.0 * std::numbers::pi;  // wrapped another way
  x(core::kRE) = -1.0;
  x(core::kRN) = 0.5;
  const core::Control c = f.correction(x, ref);
  EXPECT_NEAR(c(0), 1.0, 1e-12);   // 1 m forward to make up
  EXPECT_NEAR(c(1), 0.5, 1e-12);   // 0.5 m to the right (south of a track east)
  EXPECT_NEAR(c(2), 2.0 * kDeg, 1e-12);  // 2 deg, not 2 deg - 360
  EXPECT_NEAR(c(3), 0.0, 1e-12);
}

TEST(TrackingFeedback, TheRegulatorHoldsTheBareBo105AtHover) {
  const auto m = model::make_model(test::helicopter("bo105"), 0.0);
  model::TrimRequest hover;
  hover.condition = core::ExtraCondition::kHeading;
  const auto t = model::trim(m, hover);
  ASSERT_EQ(t.status, core::SolverStatus::kConverged);
  const auto lin = model::linearize(m, t.state, t.control);
  const double dt = 1.0 / 120.0;
  const sim::TrackingFeedback f = sim::tracking_gain(lin.A, lin.B, m.limits(), 0.0, dt);
  // The linearisation flown 30 s by RK4 (4 substeps a step), the control held over each step,
  // from a 2 m, 1 m/s and 3 deg disturbance: open loop it diverges (the hover oscillation),
  // closed loop it comes back.
  State12 start = State12::Zero();
  start(core::kRN) = 2.0;
  start(core::kVE) = 1.0;
  start(core::kPhi) = 3.0 * kDeg;
  auto linear = [&](const State12& dx, const core::Control& du) -> State12 {
    return lin.A * dx + lin.B * du;
  };
  State12 open = start, closed = start;
  for (int k = 0; k < 3600; ++k) {
    const core::Control du = f.correction(closed, State12::Zero());
    closed = sim::rk4_steps(linear, 0.0, closed, du, dt / 4.0, 4);
    open = sim::rk4_steps(linear, 0.0, open, core::Control::Zero(), dt / 4.0, 4);
  }
  EXPECT_LT(core::position_I(closed).norm(), 0.02) << closed.transpose();
  EXPECT_GT(core::position_I(open).norm(), 10.0) << open.transpose();
}

TEST(TrackingFeedback, BadWeightsAreRefused) {
  sim::TrackingWeights w;
  w.attitude_rad = 0.0;
  std::string why;
  EXPECT_FALSE(w.is_valid(&why));
  EXPECT_NE(why.find("attitude_rad"), std::string::npos);
  EXPECT_THROW(sim::tracking_gain(Eigen::MatrixXd::Zero(12, 12), Eigen::MatrixXd::Zero(12, 4),
                                  model::ControlLimits{}, 0.0, 0.01, w),
               std::invalid_argument);
}
