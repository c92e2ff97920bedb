#pragma once
// One inverse simulation as the Python package holds it: the parsed maneuver, the model's name
// and limits, the result and its CPU time, so that the CSV, the report and the arrays are made
// from it on demand by the same code the command uses.
#include <string>
#include <vector>

#include "tss/inverse/result.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/run_output.hpp"
#include "tss/model/control_limits.hpp"

namespace tss::python {

struct Run {
  io::Maneuver maneuver;
  std::string model_name;
  model::ControlLimits limits;
  inverse::InverseResult result;
  double cpu_seconds = 0.0;  // of the solving thread: parse excluded, as in the command

  io::RunDescription description() const {
    return {&maneuver, model_name, &limits, &result, cpu_seconds};
  }
};

// Parses (with overrides) and solves, as the command does. Throws std::invalid_argument
// ("error: FILE:LINE: ...", the command's words) for bad input.
// given_model: a model to fly instead of the maneuver's (a Python model), or nullptr.
// on_progress: called with (flown s, duration s) as the solve advances (or empty).
Run solve_maneuver(const std::string& yaml_text, const std::string& file_label,
                   const std::string& base_directory, const std::vector<io::Override>& overrides,
                   const io::ModelSource* given_model = nullptr,
                   const inverse::ProgressCallback& on_progress = {});

// Parses (with overrides) without solving: the same std::invalid_argument as solve_maneuver.
io::Maneuver parse_or_throw(const std::string& yaml_text, const std::string& file_label,
                            const std::string& base_directory,
                            const std::vector<io::Override>& overrides,
                            const io::ModelSource* given_model = nullptr);

// The smallest distance of any flown control from its nearest position limit, as a fraction
// of the control's full range (0: on a limit; 0.5: mid-range), over every flown sample.
double smallest_control_margin(const Run& run);

}  // namespace tss::python
