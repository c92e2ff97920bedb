#pragma once
// Where trim's Newton iteration starts: roll and pitch, the four controls, and the model's
// internal states (none for a 12-state model). Heading is set by the trim request.
#include <Eigen/Core>

#include "tss/core/state.hpp"

namespace tss::model {

template <int StateSize>
struct TrimGuess {
  static constexpr int kInternalSize = StateSize - core::kRigidBodyStateSize;
  double phi_rad = 0.0;
  double theta_rad = 0.0;
  core::Control controls = core::Control::Zero();
  Eigen::Matrix<double, kInternalSize, 1> internal =
      Eigen::Matrix<double, kInternalSize, 1>::Zero();
};

}  // namespace tss::model
