#pragma once
// A `response_type:` section read where it stands (its own file, or a maneuver file's).
#include <yaml-cpp/yaml.h>

#include "tss/io/response_type_file.hpp"
#include "yaml_fields.hpp"

namespace tss::io::detail {

ResponseTypeSection read_response_type_section(const FieldReader& r, const YAML::Node& section);

}  // namespace tss::io::detail
