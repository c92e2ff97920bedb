#pragma once
// A maneuver's `environment:` section -> env::Environment (docs/maneuver-format.md): this layer
// reads the keys (numbers, words, flags, the list of gusts) and adds the line; every rule on
// the values is env::Environment::problem's, reported at the key its field path names.
#include <yaml-cpp/yaml.h>

#include "tss/environment/environment.hpp"
#include "tss/trajectory/desired_trajectory.hpp"
#include "yaml_fields.hpp"

namespace tss::io::detail {

// Fills `environment` from the section (an undefined node: calm ISA sea-level air) and checks
// it; an InputError at the offending key otherwise.
void read_environment_section(const FieldReader& r, const YAML::Node& section,
                              env::Environment& environment);

// The rules over the whole flight, once the path is known: the desired path's c.g. never under
// the ground (the first time it is, and how far), and what the turbulence takes from the path
// (its height above the ground, its mean airspeed) within the model's range. An InputError at
// the key that makes them fail.
void check_environment_along_path(const FieldReader& r, const YAML::Node& section,
                                  const env::Environment& environment,
                                  const trajectory::DesiredTrajectory& desired);

}  // namespace tss::io::detail
