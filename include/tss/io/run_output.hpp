#pragma once
// Writing a run: the CSV of the contract (one row per forward-simulation sample) and the
// JSON report (docs/maneuver-format.md).
#include <string>

#include "tss/inverse/result.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/model/control_limits.hpp"

namespace tss::io {

struct RunDescription {
  const Maneuver* maneuver;
  std::string model_name;
  const model::ControlLimits* limits;  // of the model flown: the CSV's fraction columns
  const inverse::InverseResult* result;
  double cpu_seconds_total;  // everything the command spent on the solve
};

// Throw std::runtime_error when the file cannot be written.
void write_csv(const std::string& path, const RunDescription& run);
void write_report(const std::string& path, const RunDescription& run);
std::string summary_line(const RunDescription& run);

}  // namespace tss::io
