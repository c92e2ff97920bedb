#pragma once
// The helicopter a subcommand names: a built-in (linear or nonlinear) or a model file.
#include <algorithm>
#include <string>

#include "tss/analysis/compiled_models.hpp"  // trim and analysis compiled once
#include "tss/io/any_model.hpp"
#include "tss/io/model_file.hpp"

namespace tss::app {

inline bool is_builtin_name(const std::string& name) {
  const auto names = io::builtin_model_names();
  return std::find(names.begin(), names.end(), name) == names.end() ? false : true;
}

// Throws io::InputError for an unknown name or a bad file.
inline io::ModelSource load_model_argument(const std::string& name_or_file) {
  if (is_builtin_name(name_or_file)) return io::load_builtin_source(name_or_file);
  return io::load_model_source_file(name_or_file);
}

}  // namespace tss::app
