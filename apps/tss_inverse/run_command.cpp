#include "run_command.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "exit_codes.hpp"
#include "set_option.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/mte_report.hpp"
#include "tss/io/run_output.hpp"
#include "tss/io/solve_maneuver.hpp"

namespace tss::app {

namespace {

// A progress bar on stderr for runs longer than a second, on a terminal only.
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled)
      : enabled_(enabled), start_(std::chrono::steady_clock::now()) {}
  inverse::ProgressCallback callback() {
    if (!enabled_) return {};
    return [this](double t, double total) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      if (elapsed < 1.0 || (elapsed - last_drawn_s_ < 0.1 && t < total)) return;
      last_drawn_s_ = elapsed;
      const int width = 30, done = static_cast<int>(width * std::min(1.0, t / total));
      std::fprintf(stderr, "\r[%s%s] t = %6.2f / %.2f s, %.1f s elapsed",
                   std::string(done, '#').c_str(), std::string(width - done, ' ').c_str(), t, total,
                   elapsed);
      drawn_ = true;
    };
  }
  void finish() {
    if (drawn_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  bool drawn_ = false;
  double last_drawn_s_ = 0.0;
  std::chrono::steady_clock::time_point start_;
};
}  // namespace

int run_command(int argc, char** argv) {
  CLI::App app{"Inverse simulation of a rotorcraft maneuver", "tss_inverse"};
  std::string maneuver_path, csv_path, report_path;
  bool quiet = false;
  // Each flag is an override of the file's key (io::Override, as Python's keyword overrides):
  // its value is checked as if the file said it, and an error names it.
  std::vector<io::Override> overrides;
  auto override_option = [&](const char* flag, const char* key, const char* help) {
    return app.add_option_function<std::string>(
        flag,
        [&overrides, key](const std::string& v) {
          overrides.push_back({key, v});
        },
        help);
  };
  app.add_option("maneuver", maneuver_path, "maneuver YAML file")->required();
  app.add_option("-o,--output", csv_path, "CSV output (default: <stem>.csv)");
  override_option("--method", "solver.method", "tss | lo | integration (overrides solver.method)")
      ->check(CLI::IsMember({"tss", "lo", "integration"}));
  override_option(
      "--lo-solver", "solver.lo_solver",
      "newton | slsqp: how lo and integration solve each step (overrides solver.lo_solver)")
      ->check(CLI::IsMember({"newton", "slsqp"}));
  auto* d = app.add_flag_callback(
      "--drift-correction",
      [&] {
        overrides.push_back({"solver.drift_correction", "true"});
      },
      "each slow interval starts from the simulated state");
  auto* nd = app.add_flag_callback(
      "--no-drift-correction",
      [&] {
        overrides.push_back({"solver.drift_correction", "false"});
      },
      "the paper's open-loop scheme");
  d->excludes(nd);
  override_option("--saturation", "solver.saturation",
                  "stop | hold: a control at its position or rate limit ends the run, or is "
                  "held there (overrides solver.saturation)")
      ->check(CLI::IsMember({"stop", "hold"}));
  override_option("--slow-step", "solver.slow_step", "Delta_t, s (overrides solver.slow_step)");
  override_option("--fast-intervals", "solver.fast_intervals",
                  "N = Delta_t / delta_t (overrides solver.fast_intervals)");
  add_set_option(app, overrides);
  app.add_option("--report", report_path, "write the JSON report");
  app.add_flag("-q,--quiet", quiet, "print nothing but errors");
  bool mte_report = false;
  app.add_flag("--mte-report", mte_report,
               "print the MTE assessment and HQ metrics as Markdown (docs/mte.md)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kUsage;
  }

  io::Maneuver m;
  try {
    m = io::load_maneuver_file(maneuver_path, overrides);
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kInvalidInput;
  }
  if (csv_path.empty()) csv_path = m.csv_path.empty() ? m.stem + ".csv" : m.csv_path;

  const std::clock_t c0 = std::clock();
  ProgressBar progress(!quiet && isatty(STDERR_FILENO));
  m.solver.progress = progress.callback();
  const io::FlownManeuver flown = io::solve_maneuver(m);
  const inverse::InverseResult& result = flown.result;
  progress.finish();
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  if (!io::was_flown(result)) {  // nothing to write
    std::fprintf(stderr, "error: %s: %s\n", maneuver_path.c_str(), result.message.c_str());
    return result.status == core::SolverStatus::kInvalidInput ? kInvalidInput : kInverseFailed;
  }

  const io::RunDescription run{&m, flown.model_name, &flown.limits, &result, cpu};
  try {
    io::write_csv(csv_path, run);
    if (!report_path.empty()) io::write_report(report_path, run);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kInvalidInput;
  }
  if (!quiet) std::printf("%s\n  wrote %s\n", io::summary_line(run).c_str(), csv_path.c_str());
  if (mte_report) std::printf("\n%s", io::mte_markdown(run).c_str());
  if (!result.ok()) {
    std::fprintf(stderr,
                 "error: %s: inverse simulation failed: %s (results up to t = %.3f s written)\n",
                 maneuver_path.c_str(), result.message.c_str(), result.end_time_s);
    return kInverseFailed;
  }
  return kOk;
}

}  // namespace tss::app
