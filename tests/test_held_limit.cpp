// The one classification of a held control (inverse/saturation.hpp: classify_held) that the
// fast problem, the held slow problem and LO's steps share: which side, which limit, how far
// the demand went past it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tss/inverse/saturation.hpp"

namespace {

using tss::inverse::classify_held;
using tss::inverse::LimitKind;
using tss::numerics::Bound;
namespace core = tss::core;

// One control with range [-1, 1] and a rate limit of 2 per s; steps of 0.1 s: a step's box
// reaches 0.2 from the previous control.
tss::model::ControlLimits limits() {
  tss::model::ControlLimits lim;
  lim.min.setConstant(-1.0);
  lim.max.setConstant(1.0);
  lim.rate_per_s.setConstant(2.0);
  return lim;
}
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(HeldLimit, ASideThatIsTheRangeIsThePositionLimitElseTheRateLimit) {
  const auto lim = limits();
  // From 0.9 the box is [0.7, 1.0]: its upper side is the range, its lower side the rate.
  const auto box = tss::inverse::step_box(lim, core::Control::Constant(0.9), 0.1);
  ASSERT_DOUBLE_EQ(box.hi(0), 1.0);
  ASSERT_NEAR(box.lo(0), 0.7, 1e-15);
  const auto up = classify_held(lim, 0, Bound::kUpper, box.lo(0), box.hi(0), 0.9, 1.3, 0.1);
  EXPECT_EQ(up.kind, LimitKind::kPosition);
  EXPECT_NEAR(up.excess, 0.3, 1e-12);  // 1.3 past the range's 1.0
  const auto down = classify_held(lim, 0, Bound::kLower, box.lo(0), box.hi(0), 0.9, 0.4, 0.1);
  EXPECT_EQ(down.kind, LimitKind::kRate);
  EXPECT_NEAR(down.excess, 3.0, 1e-12);  // |0.4 - 0.9| / 0.1 = 5 per s against 2
}

TEST(HeldLimit, ADemandBeyondTheBoxIsHeldEvenWhereTheBoxSolutionIsInside) {
  const auto lim = limits();
  const auto h = classify_held(lim, 0, Bound::kFree, -0.2, 0.2, 0.0, 0.5, 0.1);
  EXPECT_TRUE(h.held());
  EXPECT_EQ(h.side, Bound::kUpper);
  EXPECT_EQ(h.kind, LimitKind::kRate);
  const auto inside = classify_held(lim, 0, Bound::kFree, -0.2, 0.2, 0.0, 0.1, 0.1);
  EXPECT_FALSE(inside.held());
}

TEST(HeldLimit, WithoutAnUnconstrainedSolutionTheExcessIsUnknown) {
  const auto lim = limits();
  const auto h = classify_held(lim, 0, Bound::kLower, -1.0, 0.2, 0.0, kNaN, 0.1);
  EXPECT_TRUE(h.held());
  EXPECT_EQ(h.kind, LimitKind::kPosition);
  EXPECT_TRUE(std::isnan(h.excess));
  EXPECT_FALSE(classify_held(lim, 0, Bound::kFree, -1.0, 0.2, 0.0, kNaN, 0.1).held());
}

}  // namespace
