#pragma once
// The control_limits_deg and control_rate_limits_deg_s sections shared by the linear and the
// nonlinear model files.
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "tss/core/units.hpp"
#include "tss/model/control_limits.hpp"
#include "yaml_fields.hpp"

namespace tss::io::detail {

// Native control names in model files, in role order (delta_A, delta_B, delta_C, delta_P).
inline constexpr const char* kNativeControlNameOfRole[core::kControlSize] = {
    "theta_1c", "theta_1s", "theta_0", "theta_0tr"};

inline model::ControlLimits control_limits(const detail::FieldReader& r, const YAML::Node& node) {
  const std::string field = "control_limits_deg";
  if (!node.IsMap()) r.fail(node, field + ": expected a mapping");
  r.reject_unknown_keys(node, {"theta_0", "theta_1s", "theta_1c", "theta_0tr"}, field);
  model::ControlLimits limits;
  for (int role = 0; role < core::kControlSize; ++role) {
    const std::string key = field + "." + kNativeControlNameOfRole[role];
    const YAML::Node range = r.require(node, kNativeControlNameOfRole[role], key);
    if (!range.IsSequence() || range.size() != 2) r.fail(range, key + ": expected [min, max]");
    limits.min(role) = core::deg_to_rad(r.number(range[0], key + "[min]"));
    limits.max(role) = core::deg_to_rad(r.number(range[1], key + "[max]"));
    if (!(limits.min(role) < limits.max(role))) {
      r.fail(range, key + ": min (" + range[0].Scalar() + ") must be below max (" +
                        range[1].Scalar() + ")");
    }
  }
  return limits;
}

// The optional control_rate_limits_deg_s section: the largest |d/dt| of each control (deg/s);
// a control it leaves out has no rate limit.
inline void control_rate_limits(const detail::FieldReader& r, const YAML::Node& node,
                                model::ControlLimits& limits, const std::string& prefix = "") {
  const std::string field = prefix + "control_rate_limits_deg_s";
  if (!node.IsMap()) r.fail(node, field + ": expected a mapping");
  if (limits.unit != model::ControlUnit::kRadian)  // deg/s of a simulator's pilot inputs
    r.fail(node, field + ": the model's controls are " + model::to_string(limits.unit) +
                     " inputs, not angles: no rate in deg/s applies to them");
  r.reject_unknown_keys(node, {"theta_0", "theta_1s", "theta_1c", "theta_0tr"}, field);
  for (int role = 0; role < core::kControlSize; ++role) {
    const char* name = kNativeControlNameOfRole[role];
    if (!node[name]) continue;
    const std::string key = field + "." + name;
    const double rate = r.number(node[name], key);
    if (!(rate > 0.0) || !std::isfinite(rate))
      r.fail(node[name], key + ": must be positive and finite, got " + node[name].Scalar());
    limits.rate_per_s(role) = core::deg_to_rad(rate);
  }
}

// control_limits_deg and, when the file has it, control_rate_limits_deg_s of a model file.
inline model::ControlLimits model_control_limits(const detail::FieldReader& r,
                                                 const YAML::Node& root) {
  model::ControlLimits limits =
      control_limits(r, r.require(root, "control_limits_deg", "control_limits_deg"));
  if (root["control_rate_limits_deg_s"])
    control_rate_limits(r, root["control_rate_limits_deg_s"], limits);
  return limits;
}

}  // namespace tss::io::detail
