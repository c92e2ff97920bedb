#pragma once
// The Jacobians of the slow problem's conditions with respect to z = (delta_C, phi, theta,
// psi): 4 equalities (position at the end of the interval, extra condition) and 6
// inequalities (u_F_bar within its limits). Either by forward differences at a point, or kept
// current by Broyden's secant update from the points SLSQP evaluates: the Jacobians change
// only along each step, just enough to reproduce the observed change of the conditions. They
// survive from one interval to the next, where the problem changes little.
#include <Eigen/Core>
#include <cmath>

#include "tss/inverse/command_spline.hpp"
#include "tss/numerics/finite_difference.hpp"

namespace tss::inverse {

// The conditions at one point.
struct SlowConditionValues {
  SlowControl z = SlowControl::Constant(NAN);
  Eigen::Matrix<double, 4, 1> equalities = Eigen::Matrix<double, 4, 1>::Zero();
  Eigen::Matrix<double, 6, 1> inequalities = Eigen::Matrix<double, 6, 1>::Zero();
};

class SlowJacobians {
 public:
  Eigen::Matrix<double, 4, 4> equality = Eigen::Matrix<double, 4, 4>::Zero();
  Eigen::Matrix<double, 6, 4> inequality = Eigen::Matrix<double, 6, 4>::Zero();
  bool valid = false;  // holds a finite-difference Jacobian (of this or an earlier interval)

  // Forward differences at `at`: conditions(z) -> SlowConditionValues, with the slow problem's
  // step (kDifferenceStep: relative, as the unknowns differ in size: the collective in its
  // native unit, the angles in rad).
  static constexpr numerics::DifferenceStep kDifferenceStep{1e-7,
                                                            numerics::DifferenceStep::kRelative};
  template <typename Conditions>
  void compute(Conditions&& conditions, const SlowConditionValues& at) {
    using Stacked = Eigen::Matrix<double, 10, 1>;  // (equalities, inequalities)
    const auto stacked = [&](const SlowControl& z) {
      const SlowConditionValues p = conditions(z);
      Stacked v;
      v << p.equalities, p.inequalities;
      return v;
    };
    Stacked at_values;
    at_values << at.equalities, at.inequalities;
    const Eigen::Matrix<double, 10, 4> J =
        numerics::difference_jacobian<10, 4>(stacked, at.z, at_values, kDifferenceStep);
    equality = J.topRows<4>();
    inequality = J.bottomRows<6>();
    valid = true;
  }

  // No secant pair across a restart or a new interval.
  void forget_previous_point() { previous_.z.setConstant(NAN); }

  // Broyden's update from the previously evaluated point to this one.
  void secant_update(const SlowConditionValues& e) {
    if (previous_.z.allFinite()) {
      const SlowControl dz = e.z - previous_.z;
      const double dz2 = dz.squaredNorm();
      if (dz2 > 1e-28) {
        equality += (e.equalities - previous_.equalities - equality * dz) * dz.transpose() / dz2;
        inequality +=
            (e.inequalities - previous_.inequalities - inequality * dz) * dz.transpose() / dz2;
      }
    }
    previous_ = e;
  }

 private:
  SlowConditionValues previous_;
};

}  // namespace tss::inverse
