#pragma once
// The trim and the trim analysis of a model as JSON text: what `tss_inverse trim --json` and
// `tss_inverse analyze --json` print and what the Python package's trim() and analyze()
// return, from one implementation.
#include <string>

#include "tss/environment/environment.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/model_registry.hpp"

namespace tss::io {

// A built-in name, else a model file. Throws InputError.
ModelSource load_named_model(const std::string& name_or_file);

struct JsonReport {
  std::string json;
  bool converged = false;  // the trim converged
};

// Level-flight trim at speed_mps over the ground (heading, not sideslip, below 1 m/s of
// airspeed): attitude, controls and their fractions of range, poles, and what the model adds
// (a nonlinear rotor's power, inflow, flapping). In an environment the trim is at the origin in
// its steady air (atmosphere, sheared steady wind, ground; no gusts or turbulence), and the
// report gains an `environment` entry; a model that cannot fly it is an InputError. A model
// whose derivative throws (a function model's failure) gives status "aborted" and a
// "message", as does the analysis's trim.
JsonReport trim_report(const ModelSource& source, double speed_mps,
                       model::ConditionSelection selection = model::ConditionSelection::kNearest,
                       const env::Environment& environment = {});

// Poles and transmission zeros at trim of a model (built-in name or file) or of a maneuver's
// model (at its initial speed and, with a heading constraint, heading outputs); speed_mps < 0:
// that default (60 kt for a model).
// A maneuver's own environment section, or `environment` when given (not calm), is the air.
JsonReport analysis_report(const std::string& model_or_maneuver, double speed_mps, bool heading,
                           const env::Environment& environment = {});
// The same of a model already built (a function model, say); speed_mps < 0: 60 kt.
JsonReport analysis_report(const ModelSource& source, double speed_mps, bool heading,
                           const env::Environment& environment = {});

// The `environment:` section of a YAML file (a maneuver file, or a file with only that
// section), checked as a maneuver's is: InputError at the key.
env::Environment load_environment_file(const std::string& path);
env::Environment parse_environment(const std::string& yaml_text, const std::string& file_label);

// The same with where the section is (the file and its line), for errors about it.
struct EnvironmentFile {
  env::Environment environment;
  std::string path;
  int line = 1;
};
EnvironmentFile read_environment_file(const std::string& path);

// The reports above are given an environment without its file: a model that cannot fly it is
// an InputError at this label and line 0. located_at_file re-throws such an error at the file's
// section (`tss_inverse trim --environment F`: "F:LINE: environment: ...").
inline constexpr const char* kUnlocatedEnvironment = "environment";
template <typename Report>
auto located_at_file(const EnvironmentFile* file, Report&& report) {
  try {
    return report();
  } catch (const InputError& e) {
    if (!file || e.file() != kUnlocatedEnvironment || e.line() != 0) throw;
    throw InputError(file->path, file->line, e.message());
  }
}

}  // namespace tss::io
