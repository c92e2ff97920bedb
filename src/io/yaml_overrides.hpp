#pragma once
// Setting a dotted key ("trajectory.height") of a YAML document to a value given as YAML text:
// the overrides of the Python package and of sweeps, applied to the parsed file so that every
// other field keeps its line for error messages.
#include <yaml-cpp/yaml.h>

#include <string>

namespace tss::io::detail {

// Replaces (or adds) the field `dotted_key` of `root` with the YAML value `value_yaml`,
// creating the mappings on its path. Throws std::invalid_argument with a sentence saying
// what is wrong (an empty key part, a path through a value that is not a mapping, a value
// that is not YAML).
void set_dotted_key(YAML::Node root, const std::string& dotted_key, const std::string& value_yaml);

}  // namespace tss::io::detail
