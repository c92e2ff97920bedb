#pragma once
// `tss_inverse hq MODEL --report-dir DIR`: the HQ report page (Markdown, HTML, PNG figures) is
// drawn by the Python package (tss_inverse/hq_report.py, matplotlib), which computes its numbers
// with this same library; the command runs it with the interpreter in TSS_PYTHON, else the
// python3 on PATH, and says how to get it when that interpreter has no tss_inverse package.
#include <optional>
#include <string>

namespace tss::app {

struct HqReportRequest {
  std::string model, report_dir, response_type_file, boundaries_file;
  std::optional<double> speed_kt, equivalent_delay_s;
  bool sweep = true;
};

// The report's exit code: 0 written, 2 bad input or no Python package.
int hq_report_page(const HqReportRequest& request);

}  // namespace tss::app
