#pragma once
// The air a report trims a model in (trim_report.cpp, hq_report.cpp): the environment's steady
// air at the origin, and the airspeed a linear model's table is chosen at.
#include <optional>
#include <string>

#include "tss/environment/air_field.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/trim_report.hpp"
#include "tss/model/environment_support.hpp"

namespace tss::io::detail {

// The steady air of the environment at the origin, or none in calm ISA sea-level air; a model
// that cannot fly the environment is an InputError (kUnlocatedEnvironment, line 0).
template <typename Model>
std::optional<env::LocalAir> trim_air(const Model& m, const env::Environment& e) {
  if (e.is_calm_standard()) return std::nullopt;
  if (const auto problem = model::environment_problem(m, e))
    throw InputError(kUnlocatedEnvironment, 0,
                     "environment: " + *problem + " (model " + m.name() + ")");
  return env::steady_air_at(e, core::Vector3<double>::Zero());
}

// A linear model's table is chosen at the airspeed: the ground speed less the steady wind.
inline double table_speed_mps(double speed_mps, const env::Environment& e) {
  return e.airspeed_mps(core::Vector3<double>(speed_mps, 0.0, 0.0), 0.0);
}

}  // namespace tss::io::detail
