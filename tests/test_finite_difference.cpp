// The one finite-difference Jacobian (numerics/finite_difference.hpp) against analytic
// derivatives: forward errors O(h), central O(h^2), the relative step scaled by |x|, and the
// box-respecting forward step.
#include <gtest/gtest.h>

#include <cmath>

#include "tss/numerics/finite_difference.hpp"

namespace {

using tss::numerics::difference_jacobian;
using tss::numerics::DifferenceStep;
using tss::numerics::FiniteDifference;
using Vector2 = Eigen::Matrix<double, 2, 1>;
using Vector3 = Eigen::Matrix<double, 3, 1>;

// f(x) = (x0^2 x1, sin x1, exp(x0)): its Jacobian is known.
Vector3 f(const Vector2& x) { return {x(0) * x(0) * x(1), std::sin(x(1)), std::exp(x(0))}; }
Eigen::Matrix<double, 3, 2> exact(const Vector2& x) {
  Eigen::Matrix<double, 3, 2> J;
  J << 2.0 * x(0) * x(1), x(0) * x(0), 0.0, std::cos(x(1)), std::exp(x(0)), 0.0;
  return J;
}

TEST(FiniteDifference, ForwardIsFirstOrderAndCentralSecondOrder) {
  const Vector2 x(0.7, -1.3);
  const DifferenceStep forward{1e-4},
      central{1e-4, DifferenceStep::kAbsolute, FiniteDifference::kCentral};
  const double e_forward = (difference_jacobian<3, 2>(f, x, f(x), forward) - exact(x)).norm();
  const double e_central = (difference_jacobian<3, 2>(f, x, f(x), central) - exact(x)).norm();
  // Truncation: about h |f''| / 2 forward, h^2 |f'''| / 6 central.
  EXPECT_GT(e_forward, 1e-6);
  EXPECT_LT(e_forward, 1e-3);
  EXPECT_LT(e_central, 1e-7);
}

TEST(FiniteDifference, TheRelativeStepGrowsWithTheUnknown) {
  const DifferenceStep relative{1e-7, DifferenceStep::kRelative};
  EXPECT_DOUBLE_EQ(relative.at(0.0), 1e-7);
  EXPECT_DOUBLE_EQ(relative.at(-99.0), 1e-5);
  EXPECT_DOUBLE_EQ(DifferenceStep{1e-7}.at(-99.0), 1e-7);
  // A large unknown with an absolute step of 1e-7 loses the derivative to round-off; the
  // relative step keeps it.
  const auto g = [](const Eigen::Matrix<double, 1, 1>& x) {
    return Eigen::Matrix<double, 1, 1>(x(0) * x(0));
  };
  const Eigen::Matrix<double, 1, 1> x(1e8);
  const double rel = difference_jacobian<1, 1>(g, x, g(x), relative)(0, 0);
  EXPECT_NEAR(rel, 2e8, 2e8 * 1e-6);
}

TEST(FiniteDifference, AForwardStepThatWouldLeaveTheBoxIsTakenBackwards) {
  const Vector2 x(1.0, 0.5), upper(1.0, 10.0);  // x0 on its upper bound
  int beyond = 0;
  const auto counted = [&](const Vector2& p) {
    if ((p.array() > upper.array()).any()) ++beyond;
    return f(p);
  };
  const auto J = difference_jacobian<3, 2>(counted, x, f(x), DifferenceStep{1e-6}, &upper);
  EXPECT_EQ(beyond, 0);
  EXPECT_LT((J - exact(x)).norm(), 1e-5);
}

TEST(FiniteDifference, DynamicSizesAreSizedFromTheArguments) {
  Eigen::VectorXd x(3);
  x << 1.0, 2.0, 3.0;
  const auto sum_sq = [](const Eigen::VectorXd& p) {
    return Eigen::Matrix<double, 1, 1>(p.squaredNorm());
  };
  const DifferenceStep central{1e-5, DifferenceStep::kAbsolute, FiniteDifference::kCentral};
  const Eigen::Matrix<double, 1, Eigen::Dynamic> J = difference_jacobian<1, Eigen::Dynamic>(
      sum_sq, x, Eigen::Matrix<double, 1, 1>::Zero(), central);
  ASSERT_EQ(J.cols(), 3);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(J(0, j), 2.0 * x(j), 1e-8);
}

}  // namespace
