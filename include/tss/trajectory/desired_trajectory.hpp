#pragma once
// The desired c.g. trajectory R_des(t) (north-east-down, m) and its first three derivatives.
#include <memory>
#include <string>

#include "tss/core/state.hpp"

namespace tss::trajectory {

struct TrajectoryPoint {
  core::Vector3<double> position = core::Vector3<double>::Zero();      // m
  core::Vector3<double> velocity = core::Vector3<double>::Zero();      // m/s
  core::Vector3<double> acceleration = core::Vector3<double>::Zero();  // m/s^2
  core::Vector3<double> jerk = core::Vector3<double>::Zero();          // m/s^3
};

class DesiredTrajectory {
 public:
  virtual ~DesiredTrajectory() = default;
  virtual TrajectoryPoint at(double t_s) const = 0;
  virtual double duration_s() const = 0;
};
using DesiredTrajectoryPtr = std::shared_ptr<const DesiredTrajectory>;

}  // namespace tss::trajectory
