#pragma once
// The contract's start: trimmed straight and level flight at the trajectory's initial speed
// and position, heading along the initial velocity (north at hover), zero sideslip; or the
// constraint's heading at t = 0 when the maneuver holds a heading.
#include <cmath>

#include "tss/environment/air_field.hpp"
#include "tss/inverse/options.hpp"
#include "tss/model/model_concept.hpp"
#include "tss/model/trim.hpp"
#include "tss/trajectory/desired_trajectory.hpp"

namespace tss::inverse {

// With a heading constraint the trim holds the constraint's heading at t = 0 (a course flown
// with the nose off its track, as the ADS-33 hover's 45 degrees), else zero sideslip.
template <model::RotorcraftModel Model>
model::BasicTrimResult<Model::kStateSize> initial_trim(const Model& model,
                                                       const trajectory::DesiredTrajectory& desired,
                                                       const Constraint& constraint,
                                                       const env::AirField* air = nullptr) {
  const auto p0 = desired.at(0.0);
  model::TrimRequest req;
  req.position_NED_m = p0.position;  // an equilibrium where the path starts, not at the origin
  if (air) req.air = air->at(0.0, p0.position);
  req.speed_mps = p0.velocity.norm();
  req.track_rad = req.speed_mps > 1e-6 ? std::atan2(p0.velocity(1), p0.velocity(0)) : 0.0;
  req.heading_rad = 0.0;
  if (constraint.kind == ExtraCondition::kHeading) {
    req.condition = ExtraCondition::kHeading;
    req.heading_rad = constraint.target_rad(0.0);
  }
  return model::trim(model, req);
}

// Zero sideslip (or the heading north at hover).
template <model::RotorcraftModel Model>
model::BasicTrimResult<Model::kStateSize> initial_trim(
    const Model& model, const trajectory::DesiredTrajectory& desired) {
  return initial_trim(model, desired, Constraint{});
}

}  // namespace tss::inverse
