#pragma once
// Reading Helisim-level nonlinear model files (data/models/*_nonlinear.yaml; the format is
// documented in docs/maneuver-format.md). Throws io::InputError naming the file, line and
// field of the first problem.
#include <string>

#include "tss/models/helisim/configuration.hpp"

namespace tss::io {

struct HelisimFile {
  model::helisim::Configuration configuration;
  model::helisim::InflowKind inflow = model::helisim::InflowKind::kQuasiStatic;
};

HelisimFile load_helisim_file(const std::string& path);
HelisimFile parse_helisim(const std::string& yaml_text, const std::string& file_label);

// True when the file is a nonlinear model file (its top level says `model: helisim`).
bool is_helisim_file(const std::string& path);

}  // namespace tss::io
