#pragma once
// Reading helicopter model files (data/models/*.yaml). Throws io::InputError naming the file,
// line and field of the first problem.
#include <string>
#include <vector>

#include "tss/model/helicopter.hpp"

namespace tss::io {

model::Helicopter load_model_file(const std::string& path);
model::Helicopter parse_model(const std::string& yaml_text, const std::string& file_label);

// True when the file is a model file (it has flight_conditions), not a maneuver.
bool is_model_file(const std::string& path);

// Shipped models by name ("bo105", "lynx", "puma").
std::vector<std::string> builtin_model_names();
model::Helicopter load_builtin_model(const std::string& name);
// Directory holding models/ and maneuvers/: $TSS_DATA_DIR, else the source tree's data/,
// else the installed share/tss_inverse.
std::string data_directory();

}  // namespace tss::io
