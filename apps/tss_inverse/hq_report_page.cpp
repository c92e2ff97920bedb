#include "hq_report_page.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "exit_codes.hpp"

namespace tss::app {

namespace {

// One shell word (single quotes; a quote inside as '\'').
std::string quoted(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

int exit_status(int system_result) {
  if (system_result == -1) return kInvalidInput;
  // std::system returns the shell's wait status.
  return (system_result & 0x7f) == 0 ? (system_result >> 8) & 0xff : kInvalidInput;
}

}  // namespace

int hq_report_page(const HqReportRequest& r) {
  const char* chosen = std::getenv("TSS_PYTHON");
  const std::string python = chosen && *chosen ? chosen : "python3";
  if (exit_status(std::system((quoted(python) + " -c 'import tss_inverse.hq_report' "
                                                 ">/dev/null 2>&1")
                                  .c_str())) != 0) {
    std::fprintf(stderr,
                 "error: --report-dir: the HQ report is drawn by the Python package tss_inverse "
                 "(with matplotlib), which %s cannot import: install it (scripts/setup makes "
                 ".venv) and set TSS_PYTHON=.venv/bin/python\n",
                 python.c_str());
    return kInvalidInput;
  }
  std::vector<std::string> words = {python, "-m", "tss_inverse", "hq-report", r.model,
                                    "--report-dir", r.report_dir};
  if (r.speed_kt) words.insert(words.end(), {"--speed-kt", number(*r.speed_kt)});
  if (!r.response_type_file.empty())
    words.insert(words.end(), {"--response-type", r.response_type_file});
  if (r.equivalent_delay_s)
    words.insert(words.end(), {"--equivalent-delay", number(*r.equivalent_delay_s)});
  if (!r.boundaries_file.empty()) words.insert(words.end(), {"--boundaries", r.boundaries_file});
  if (!r.sweep) words.push_back("--no-sweep");
  std::string command;
  for (const std::string& w : words) command += (command.empty() ? "" : " ") + quoted(w);
  std::fflush(stdout);
  return exit_status(std::system(command.c_str()));
}

}  // namespace tss::app
