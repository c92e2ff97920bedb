#pragma once
// Writing a run: the CSV of the contract (one row per forward-simulation sample) and the
// JSON report (docs/maneuver-format.md).
#include <ostream>
#include <string>
#include <vector>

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

// The CSV's columns and values (full precision), one row per forward-simulation sample.
struct RunTable {
  std::vector<std::string> columns;
  std::vector<int> digits;     // decimals the CSV writes each column with
  std::vector<double> values;  // row-major, rows() x columns.size()
  std::size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
};
RunTable run_table(const RunDescription& run);
void write_csv(std::ostream& out, const RunTable& table);
std::string report_json(const RunDescription& run);  // the JSON report, as written

// Whether the run has rows to write: not for invalid input, a failed trim or a run aborted
// before its first sample, where nothing was flown (the command then writes no CSV and no
// report); an aborted run with a flight is written up to the failure.
inline bool was_flown(const inverse::InverseResult& r) {
  if (r.status == core::SolverStatus::kInvalidInput || r.status == core::SolverStatus::kTrimFailed)
    return false;
  // Aborted: in the trim or before the first sample nothing was flown; later, up to the failure.
  return r.status != core::SolverStatus::kAborted || !r.flown.time_s.empty();
}

// Throw std::runtime_error when the file cannot be written.
void write_csv(const std::string& path, const RunDescription& run);
void write_report(const std::string& path, const RunDescription& run);
std::string summary_line(const RunDescription& run);

}  // namespace tss::io
