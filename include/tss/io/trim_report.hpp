#pragma once
// The trim and the trim analysis of a model as JSON text: what `tss_inverse trim --json` and
// `tss_inverse analyze --json` print and what the Python package's trim() and analyze()
// return, from one implementation.
#include <string>

#include "tss/io/model_registry.hpp"

namespace tss::io {

// A built-in name, else a model file. Throws InputError.
ModelSource load_named_model(const std::string& name_or_file);

struct JsonReport {
  std::string json;
  bool converged = false;  // the trim converged
};

// Level-flight trim at speed_mps (heading, not sideslip, below 1 m/s): attitude, controls and
// their fractions of range, poles, and what the model adds (a nonlinear rotor's power, inflow,
// flapping).
JsonReport trim_report(const ModelSource& source, double speed_mps,
                       model::ConditionSelection selection = model::ConditionSelection::kNearest);

// Poles and transmission zeros at trim of a model (built-in name or file) or of a maneuver's
// model (at its initial speed and, with a heading constraint, heading outputs); speed_mps < 0:
// that default (60 kt for a model).
JsonReport analysis_report(const std::string& model_or_maneuver, double speed_mps, bool heading);

}  // namespace tss::io
