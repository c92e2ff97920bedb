#pragma once
// Writing a run: the CSV of the contract (one row per forward-simulation sample) and the
// JSON report.
#include <string>

#include "tss/inverse/metrics.hpp"
#include "tss/io/maneuver_file.hpp"

namespace tss::io {

struct RunDescription {
  const Maneuver* maneuver;
  const model::LinearAeroModel* model;
  const inverse::InverseResult* result;
  const inverse::RunMetrics* metrics;
  double cpu_seconds_total;  // everything the command spent on the solve
};

// Throw std::runtime_error when the file cannot be written.
void write_csv(const std::string& path, const RunDescription& run);
void write_report(const std::string& path, const RunDescription& run);
std::string summary_line(const RunDescription& run);

}  // namespace tss::io
