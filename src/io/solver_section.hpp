#pragma once
// A maneuver's `solver:` section -> inverse::SolveOptions. This layer only maps keys to fields
// (checking that each value is a number, a flag or one of the words) and adds the line; every
// rule on the values is SolveOptions::problem's, reported at the key it maps back to.
#include <yaml-cpp/yaml.h>

#include <string>

#include "tss/inverse/solve_options.hpp"
#include "yaml_fields.hpp"

namespace tss::io::detail {

// Fills `options` from the section (an undefined node: nothing to fill).
void read_solver_section(const FieldReader& r, const YAML::Node& section,
                         inverse::SolveOptions& options);

// SolveOptions::problem(duration_s) as an InputError at the key it names (the section, or
// `root` without one, when the key is not in the file).
void check_solver_options(const FieldReader& r, const YAML::Node& root,
                          const inverse::SolveOptions& options, double duration_s);

}  // namespace tss::io::detail
