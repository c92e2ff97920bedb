// The box-constrained least squares of solver.saturation: hold, against brute force and the
// Karush-Kuhn-Tucker conditions.
#include <gtest/gtest.h>

#include <random>

#include "tss/numerics/box_least_squares.hpp"

using namespace tss;

namespace {

// KKT of min 1/2 |J d + r|^2 on lo <= d <= hi at d: the gradient g = J^T (J d + r) vanishes in
// the free components, points out of the box (g >= 0 at a lower bound, g <= 0 at an upper).
template <int M, int N>
void expect_kkt(const Eigen::Matrix<double, M, N>& J, const Eigen::Matrix<double, M, 1>& r,
                const Eigen::Matrix<double, N, 1>& lo, const Eigen::Matrix<double, N, 1>& hi,
                const Eigen::Matrix<double, N, 1>& d, double tolerance) {
  const Eigen::Matrix<double, N, 1> g = J.transpose() * (J * d + r);
  for (int i = 0; i < N; ++i) {
    ASSERT_GE(d(i), lo(i) - 1e-12);
    ASSERT_LE(d(i), hi(i) + 1e-12);
    const bool at_lower = d(i) <= lo(i) + 1e-10, at_upper = d(i) >= hi(i) - 1e-10;
    if (at_lower && at_upper) continue;  // a box of zero width
    if (at_lower) {
      EXPECT_GE(g(i), -tolerance) << "component " << i;
    } else if (at_upper) {
      EXPECT_LE(g(i), tolerance) << "component " << i;
    } else {
      EXPECT_NEAR(g(i), 0.0, tolerance) << "component " << i;
    }
  }
}

}  // namespace

TEST(BoxLeastSquares, RandomProblemsMeetTheKktConditions) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> width(0.0, 2.0);
  for (int k = 0; k < 500; ++k) {
    Eigen::Matrix<double, 4, 4> J;
    Eigen::Matrix<double, 4, 1> r, lo, hi;
    for (int i = 0; i < 16; ++i) J.data()[i] = normal(rng);
    for (int i = 0; i < 4; ++i) {
      r(i) = 3.0 * normal(rng);
      lo(i) = -width(rng);
      hi(i) = width(rng);
    }
    const auto d = numerics::box_linear_least_squares<4, 4>(J, r, lo, hi);
    expect_kkt<4, 4>(J, r, lo, hi, d, 1e-8 * (1.0 + J.norm() * r.norm()));
  }
}

TEST(BoxLeastSquares, RankDeficientAndOverdeterminedProblemsMeetTheKktConditions) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 200; ++k) {
    Eigen::Matrix<double, 3, 3> J;
    for (int i = 0; i < 9; ++i) J.data()[i] = normal(rng);
    J.col(2) = J.col(0) - 0.5 * J.col(1);  // rank 2
    const Eigen::Vector3d r(normal(rng), normal(rng), normal(rng));
    const Eigen::Vector3d lo(-0.3, -1.0, -0.2), hi(0.4, 0.1, 0.5);
    expect_kkt<3, 3>(J, r, lo, hi, numerics::box_linear_least_squares<3, 3>(J, r, lo, hi), 1e-8);
  }
  for (int k = 0; k < 200; ++k) {
    Eigen::Matrix<double, 4, 2> J;  // more conditions than unknowns
    for (int i = 0; i < 8; ++i) J.data()[i] = normal(rng);
    const Eigen::Vector4d r(normal(rng), normal(rng), normal(rng), normal(rng));
    const Eigen::Vector2d lo(-0.2, -0.5), hi(0.3, 0.05);
    expect_kkt<4, 2>(J, r, lo, hi, numerics::box_linear_least_squares<4, 2>(J, r, lo, hi), 1e-8);
  }
}

TEST(BoxLeastSquares, NoPointOfAFineGridDoesBetter) {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 5; ++k) {
    Eigen::Matrix3d J;
    for (int i = 0; i < 9; ++i) J.data()[i] = normal(rng);
    const Eigen::Vector3d r(2.0 * normal(rng), 2.0 * normal(rng), 2.0 * normal(rng));
    const Eigen::Vector3d lo(-0.5, -0.25, -1.0), hi(0.5, 0.75, 0.1);
    const Eigen::Vector3d d = numerics::box_linear_least_squares<3, 3>(J, r, lo, hi);
    const double best = (J * d + r).squaredNorm();
    const int n = 60;
    double grid_min = INFINITY;
    for (int a = 0; a <= n; ++a)
      for (int b = 0; b <= n; ++b)
        for (int c = 0; c <= n; ++c) {
          const Eigen::Vector3d p = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(a, b, c) / n);
          grid_min = std::min(grid_min, (J * p + r).squaredNorm());
        }
    EXPECT_LE(best, grid_min + 1e-12) << "case " << k;
    EXPECT_GE(best, grid_min - 0.05 * (1.0 + grid_min)) << "the grid is fine enough to come close";
  }
}

TEST(BoxLeastSquares, AnInteriorMinimumIsTheUnconstrainedSolution) {
  const Eigen::Matrix3d J = Eigen::Vector3d(1.0, 2.0, 4.0).asDiagonal();
  const Eigen::Vector3d r(0.1, -0.2, 0.4);
  const Eigen::Vector3d d = numerics::box_linear_least_squares<3, 3>(
      J, r, Eigen::Vector3d::Constant(-1.0), Eigen::Vector3d::Constant(1.0));
  EXPECT_NEAR(d(0), -0.1, 1e-14);
  EXPECT_NEAR(d(1), 0.1, 1e-14);
  EXPECT_NEAR(d(2), -0.1, 1e-14);
}

TEST(BoxGaussNewton, RosenbrockInABoxEndsOnTheBoundWithTheAnalyticSolution) {
  // r = (10 (x2 - x1^2), 1 - x1): the unconstrained minimum (1, 1) lies outside x1 <= 0.5;
  // on the bound x1 = 0.5 the best x2 is 0.25, and the gradient pushes x1 outward.
  auto residual = [](const Eigen::Vector2d& x, bool) {
    return Eigen::Vector2d(10.0 * (x(1) - x(0) * x(0)), 1.0 - x(0));
  };
  numerics::BoxGaussNewtonSettings settings;
  settings.max_iterations = 100;
  const auto out = numerics::solve_box_gauss_newton<2, 2>(residual, Eigen::Vector2d(-1.0, 1.0),
                                                          Eigen::Vector2d(-2.0, -2.0),
                                                          Eigen::Vector2d(0.5, 2.0), settings);
  EXPECT_TRUE(out.stationary);
  EXPECT_FALSE(out.residual_met);
  EXPECT_NEAR(out.x(0), 0.5, 1e-12);
  EXPECT_NEAR(out.x(1), 0.25, 1e-8);
  EXPECT_EQ(out.bounds[0], numerics::Bound::kUpper);
  EXPECT_EQ(out.bounds[1], numerics::Bound::kFree);
}

TEST(BoxGaussNewton, AReachableRootIsFoundAsWithoutBounds) {
  auto residual = [](const Eigen::Vector2d& x, bool) {
    return Eigen::Vector2d(x(0) * x(0) + x(1) - 1.0, x(0) - x(1));
  };
  numerics::BoxGaussNewtonSettings settings;
  const auto out = numerics::solve_box_gauss_newton<2, 2>(residual, Eigen::Vector2d(1.0, 1.0),
                                                          Eigen::Vector2d::Zero(),
                                                          Eigen::Vector2d::Ones(), settings);
  EXPECT_TRUE(out.residual_met);
  const double root = 0.5 * (std::sqrt(5.0) - 1.0);
  EXPECT_NEAR(out.x(0), root, 1e-9);
  EXPECT_NEAR(out.x(1), root, 1e-9);
}

TEST(BoxGaussNewton, TheLastUnprobedEvaluationIsAtTheReturnedPoint) {
  Eigen::Vector2d last = Eigen::Vector2d::Constant(NAN);
  auto residual = [&](const Eigen::Vector2d& x, bool probe) {
    if (!probe) last = x;
    return Eigen::Vector2d(3.0 * x(0) - 5.0, x(1) + 2.0);
  };
  numerics::BoxGaussNewtonSettings settings;
  const auto out = numerics::solve_box_gauss_newton<2, 2>(residual, Eigen::Vector2d::Zero(),
                                                          Eigen::Vector2d::Constant(-1.0),
                                                          Eigen::Vector2d::Constant(1.0), settings);
  EXPECT_EQ(last, out.x);
  EXPECT_EQ(out.x, Eigen::Vector2d(1.0, -1.0));
}
