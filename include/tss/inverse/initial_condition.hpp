#pragma once
// The contract's start: trimmed straight and level flight at the trajectory's initial speed
// and position, heading along the initial velocity (north at hover), zero sideslip.
#include <cmath>

#include "tss/model/model_concept.hpp"
#include "tss/model/trim.hpp"
#include "tss/trajectory/desired_trajectory.hpp"

namespace tss::inverse {

template <model::RotorcraftModel Model>
model::BasicTrimResult<Model::kStateSize> initial_trim(
    const Model& model, const trajectory::DesiredTrajectory& desired) {
  const auto p0 = desired.at(0.0);
  model::TrimRequest req;
  req.speed_mps = p0.velocity.norm();
  req.track_rad = req.speed_mps > 1e-6 ? std::atan2(p0.velocity(1), p0.velocity(0)) : 0.0;
  req.heading_rad = 0.0;
  auto trim = model::trim(model, req);
  core::position_I(trim.state) = p0.position;
  return trim;
}

}  // namespace tss::inverse
