// The solvers' sizes of the exact box-constrained linear least squares, compiled once.
#include "tss/numerics/box_least_squares.hpp"

namespace tss::numerics {

Eigen::Vector3d box_linear_least_squares(const Eigen::Matrix3d& J, const Eigen::Vector3d& r,
                                         const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return box_linear_least_squares_any<3, 3>(J, r, lo, hi);
}

Eigen::Vector4d box_linear_least_squares(const Eigen::Matrix4d& J, const Eigen::Vector4d& r,
                                         const Eigen::Vector4d& lo, const Eigen::Vector4d& hi) {
  return box_linear_least_squares_any<4, 4>(J, r, lo, hi);
}

}  // namespace tss::numerics
