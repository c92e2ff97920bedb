#pragma once
// Reading helicopter model files (data/models/*.yaml). Throws io::InputError naming the file,
// line and field of the first problem.
#include <string>
#include <vector>

#include "tss/io/helisim_file.hpp"
#include "tss/models/linear_aero/helicopter.hpp"

namespace tss::io {

model::Helicopter load_model_file(const std::string& path);
model::Helicopter parse_model(const std::string& yaml_text, const std::string& file_label);

// True when the file is a model file (it has flight_conditions), not a maneuver.
bool is_model_file(const std::string& path);

// Shipped models by kind (the names are the registry's, model_registry.hpp).
model::Helicopter load_builtin_model(const std::string& name);  // linear tables only
HelisimFile load_builtin_helisim(const std::string& name);      // nonlinear only
// Directory holding models/ and maneuvers/: the one set by set_data_directory, else
// $TSS_DATA_DIR, else share/tss_inverse beside the running executable's directory (an
// installed prefix/bin, or the build tree), else the install prefix's share/tss_inverse.
std::string data_directory();
void set_data_directory(const std::string& directory);

}  // namespace tss::io
