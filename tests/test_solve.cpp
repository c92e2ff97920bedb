// The library's entry point inverse::solve: options are validated with messages that name
// the field, every failure is a result that is not ok (never an exception or a crash), and a
// verifying simulation that fails makes the result fail with the time.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "model_fixtures.hpp"
#include "tss/core/units.hpp"
#include "tss/models/compiled_models.hpp"
#include "tss/trajectory/maneuvers.hpp"

using namespace tss;

namespace {

const trajectory::DesiredTrajectory& hop() { return test::paper_hurdle_hop(); }
const inverse::Constraint kZeroSideslip{core::ExtraCondition::kSideslip, 0.0};

model::LinearAeroModel bo105() { return test::bo105_60kt(); }

struct InvalidOption {
  const char* name;   // test name
  const char* field;  // what the message must name
  std::function<void(inverse::SolveOptions&)> change;
};

const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<InvalidOption> invalid_options() {
  using inverse::Method;
  return {
      {"SlowStepZero", "tss.slow_step_s", [](auto& o) { o.tss.slow_step_s = 0.0; }},
      {"SlowStepNaN", "tss.slow_step_s", [](auto& o) { o.tss.slow_step_s = kNaN; }},
      {"SlowStepInfinite", "tss.slow_step_s", [](auto& o) { o.tss.slow_step_s = INFINITY; }},
      {"FastIntervalsZero", "tss.fast_intervals", [](auto& o) { o.tss.fast_intervals = 0; }},
      {"IntegrationStepNegative", "tss.integration_step_s",
       [](auto& o) { o.tss.integration_step_s = -1.0; }},
      {"IntegrationStepNotDividing", "tss.integration_step_s",
       [](auto& o) { o.tss.integration_step_s = 0.05; }},
      {"DriftBandwidthZero", "tss.drift_bandwidth_rad_s",
       [](auto& o) { o.tss.drift_bandwidth_rad_s = 0.0; }},
      {"FilterFrequencyNaN", "tss.attitude_filter_frequency_rad_s",
       [](auto& o) { o.tss.attitude_filter_frequency_rad_s = kNaN; }},
      {"FilterDampingZero", "tss.attitude_filter_damping",
       [](auto& o) { o.tss.attitude_filter_damping = 0.0; }},
      {"FastRateTimeNegative", "tss.fast_rate_time_s",
       [](auto& o) { o.tss.fast_rate_time_s = -0.1; }},
      {"PositionToleranceZero", "tss.position_tolerance_m",
       [](auto& o) { o.tss.position_tolerance_m = 0.0; }},
      {"ExtraToleranceNegative", "tss.extra_condition_tolerance_rad",
       [](auto& o) { o.tss.extra_condition_tolerance_rad = -1.0; }},
      {"AttitudeToleranceZero", "tss.attitude_tolerance_rad",
       [](auto& o) { o.tss.attitude_tolerance_rad = 0.0; }},
      {"MaxTiltBeyondVertical", "tss.max_tilt_rad", [](auto& o) { o.tss.max_tilt_rad = 2.0; }},
      {"HeadingChangeZero", "tss.max_heading_change_rad",
       [](auto& o) { o.tss.max_heading_change_rad = 0.0; }},
      {"SlowIterationsZero", "tss.max_slow_iterations",
       [](auto& o) { o.tss.max_slow_iterations = 0; }},
      {"NewtonIterationsZero", "tss.max_newton_iterations",
       [](auto& o) { o.tss.max_newton_iterations = 0; }},
      {"JacobianFixed", "tss.jacobian_update",
       [](auto& o) { o.tss.jacobian_update = numerics::JacobianUpdate::kFixed; }},
      {"LoDelayZero", "lo_delay_s",
       [](auto& o) {
         o.method = Method::kLo;
         o.lo_delay_s = 0.0;
       }},
      {"LoDelayNotAMultiple", "lo_delay_s",
       [](auto& o) {
         o.method = Method::kLo;
         o.lo_delay_s = 0.3;
       }},
      {"LoDelayShorterThanAStep", "lo_delay_s",
       [](auto& o) {
         o.method = Method::kLo;
         o.lo_delay_s = 1.0 / 32.0;
       }},
      {"LoNewtonIterationsZero", "lo_max_newton_iterations",
       [](auto& o) {
         o.method = Method::kIntegration;
         o.lo_max_newton_iterations = 0;
       }},
  };
}

class InvalidOptions : public ::testing::TestWithParam<InvalidOption> {};

}  // namespace

TEST_P(InvalidOptions, GiveAResultThatIsNotOkNamingTheField) {
  inverse::SolveOptions o;
  GetParam().change(o);
  std::string why;
  EXPECT_FALSE(o.is_valid(&why));
  const auto r = inverse::solve(bo105(), hop(), kZeroSideslip, o);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.status, core::SolverStatus::kInvalidInput);
  EXPECT_NE(r.message.find(GetParam().field), std::string::npos) << r.message;
  EXPECT_TRUE(r.flown.time_s.empty());
}

INSTANTIATE_TEST_SUITE_P(Fields, InvalidOptions, ::testing::ValuesIn(invalid_options()),
                         [](const auto& test) { return std::string(test.param.name); });

TEST(Solve, DefaultOptionsAreValidAndFlyTheHop) {
  inverse::SolveOptions o;
  std::string why;
  EXPECT_TRUE(o.is_valid(&why)) << why;
  const auto r = inverse::solve(bo105(), hop(), kZeroSideslip, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.verification.ok);
  EXPECT_EQ(r.initial_trim.status, core::SolverStatus::kConverged);
  EXPECT_NEAR(r.end_time_s, 30.0, 1e-9);
  EXPECT_LT(r.metrics.max_position_error_m, 1.0);
}

TEST(Solve, NonFiniteConstraintAndEmptyTrajectoryAreRejected) {
  const auto nan_constraint = inverse::Constraint{core::ExtraCondition::kSideslip, kNaN};
  const auto a = inverse::solve(bo105(), hop(), nan_constraint, {});
  EXPECT_EQ(a.status, core::SolverStatus::kInvalidInput);
  EXPECT_NE(a.message.find("constraint"), std::string::npos) << a.message;
  trajectory::HurdleHop zero;
  zero.duration_s = 0.0;
  const auto b = inverse::solve(bo105(), *trajectory::make_trajectory(zero), kZeroSideslip, {});
  EXPECT_EQ(b.status, core::SolverStatus::kInvalidInput);
  EXPECT_NE(b.message.find("duration"), std::string::npos) << b.message;
}

namespace {

// The Bo-105 whose derivative becomes NaN (or throws) after a given number of evaluations:
// the solve spends a known number, so the failure can be placed inside the verifying
// simulation, which comes last.
class FailingAfter {
 public:
  static constexpr int kStateSize = 12;
  enum class How { kReturnNaN, kThrow };
  FailingAfter(model::LinearAeroModel base, std::uint64_t evaluations, How how)
      : base_(std::move(base)),
        left_(std::make_shared<std::atomic<std::uint64_t>>(evaluations)),
        how_(how) {}
  core::State derivative(const core::State& x, const core::Control& u) const {
    if (left_->load() == 0) {
      if (how_ == How::kThrow) throw std::runtime_error("model failure");
      return core::State::Constant(std::numeric_limits<double>::quiet_NaN());
    }
    --*left_;
    return base_.derivative(x, u);
  }
  const model::ControlLimits& limits() const { return base_.limits(); }
  std::uint64_t remaining() const { return left_->load(); }
  model::TrimGuess<12> initial_trim_guess(double v) const { return base_.initial_trim_guess(v); }

 private:
  model::LinearAeroModel base_;
  std::shared_ptr<std::atomic<std::uint64_t>> left_;
  How how_;
};

}  // namespace

TEST(Solve, AVerificationThatFailsMakesTheResultFailWithItsTime) {
  constexpr std::uint64_t kPlenty = 1'000'000'000;
  // The verification flown on its own after the solve (not the fast problem's flight kept).
  inverse::SolveOptions independent;
  independent.tss.reuse_fast_flight = false;
  const FailingAfter counting(bo105(), kPlenty, FailingAfter::How::kReturnNaN);
  const auto reference = inverse::solve(counting, hop(), kZeroSideslip, independent);
  ASSERT_TRUE(reference.ok()) << reference.message;
  const std::uint64_t used = kPlenty - counting.remaining();
  const std::uint64_t before_verification = used - reference.stats.verification.rhs_evaluations;
  // RK4 spends 4 evaluations a step of 1/32 s: 320 good steps reach t = 10 s, and the next
  // step's state is NaN.
  const FailingAfter failing(bo105(), before_verification + 4 * 320, FailingAfter::How::kReturnNaN);
  const auto r = inverse::solve(failing, hop(), kZeroSideslip, independent);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.status, core::SolverStatus::kVerificationFailed);
  EXPECT_FALSE(r.verification.ok);
  EXPECT_NE(r.message.find("t = 10.03125"), std::string::npos) << r.message;
  ASSERT_FALSE(r.flown.time_s.empty());
  EXPECT_NEAR(r.flown.time_s.back(), 10.0, 1e-12);
  EXPECT_NEAR(r.failure_time_s, 10.0, 1e-12);
  // The same failure through CVODE: not ok, with CVODE's message and a time.
  inverse::SolveOptions cvode;
  cvode.tss.verification_integrator = sim::Integrator::kCvode;
  const FailingAfter failing_cvode(bo105(), before_verification + 2000,
                                   FailingAfter::How::kReturnNaN);
  const auto c = inverse::solve(failing_cvode, hop(), kZeroSideslip, cvode);
  EXPECT_FALSE(c.ok());
  EXPECT_EQ(c.status, core::SolverStatus::kVerificationFailed) << c.message;
  EXPECT_NE(c.message.find("t = "), std::string::npos) << c.message;
}

TEST(Solve, AModelThatThrowsGivesAnAbortedResultNotAnException) {
  for (std::uint64_t budget : {std::uint64_t{10}, std::uint64_t{5000}}) {  // in trim, in the solve
    const FailingAfter throwing(bo105(), budget, FailingAfter::How::kThrow);
    inverse::InverseResult r;
    EXPECT_NO_THROW(r = inverse::solve(throwing, hop(), kZeroSideslip, {}));
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.status, core::SolverStatus::kAborted) << r.message;
    EXPECT_NE(r.message.find("model failure"), std::string::npos) << r.message;
  }
}
