#include "run_command.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>

#include "tss/inverse/initial_condition.hpp"
#include "tss/inverse/lo_solver.hpp"
#include "tss/inverse/metrics.hpp"
#include "tss/inverse/tss_solver.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/run_output.hpp"

namespace tss::app {

namespace {
enum ExitCode { kOk = 0, kUsage = 1, kInvalidInput = 2, kInverseFailed = 3 };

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
  std::string maneuver_path, csv_path, report_path, method;
  bool drift = false, no_drift = false, quiet = false;
  app.add_option("maneuver", maneuver_path, "maneuver YAML file")->required();
  app.add_option("-o,--output", csv_path, "CSV output (default: <stem>.csv)");
  app.add_option("--method", method, "tss | lo | integration (overrides solver.method)")
      ->check(CLI::IsMember({"tss", "lo", "integration"}));
  auto* d = app.add_flag("--drift-correction", drift,
                         "each slow interval starts from the simulated state");
  auto* nd = app.add_flag("--no-drift-correction", no_drift, "the paper's open-loop scheme");
  d->excludes(nd);
  app.add_option("--report", report_path, "write the JSON report");
  app.add_flag("-q,--quiet", quiet, "print nothing but errors");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kUsage;
  }

  io::Maneuver m;
  try {
    m = io::load_maneuver_file(maneuver_path);
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kInvalidInput;
  }
  if (method == "tss") m.method = io::Method::kTss;
  if (method == "lo") m.method = io::Method::kLo;
  if (method == "integration") m.method = io::Method::kIntegration;
  if (drift) m.tss.drift_correction = true;
  if (no_drift) m.tss.drift_correction = false;
  inverse::LoOptions lo;
  lo.step_s = m.tss.fast_step_s();
  lo.integration_step_s = m.tss.integration_step_s;
  lo.delay_s = m.method == io::Method::kIntegration ? lo.step_s : m.lo_delay_s;
  lo.verification_integrator = m.tss.verification_integrator;
  if (std::string why; m.method != io::Method::kTss && !lo.is_valid(&why)) {
    std::fprintf(stderr, "error: %s:0: solver: %s\n", maneuver_path.c_str(), why.c_str());
    return kInvalidInput;
  }
  if (csv_path.empty()) csv_path = m.csv_path.empty() ? m.stem + ".csv" : m.csv_path;

  const std::clock_t c0 = std::clock();
  const double trim_speed =
      m.trim_speed_mps >= 0.0 ? m.trim_speed_mps : m.trajectory->at(0.0).velocity.norm();
  model::LinearAeroModel model = [&] {
    try {
      return model::make_model(m.helicopter, trim_speed, m.selection);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "error: %s:0: model.trim_speed: %s\n", maneuver_path.c_str(), e.what());
      std::exit(kInvalidInput);
    }
  }();
  const model::TrimResult trim = inverse::initial_trim(model, *m.trajectory);
  if (trim.status != core::SolverStatus::kConverged) {
    std::fprintf(stderr, "error: %s: initial trim failed: %s\n", maneuver_path.c_str(),
                 trim.message.c_str());
    return kInverseFailed;
  }
  inverse::Constraint constraint = m.constraint;
  ProgressBar progress(!quiet && isatty(STDERR_FILENO));
  inverse::InverseResult result;
  try {
    if (m.method == io::Method::kTss) {
      inverse::TssSolver solver(model, *m.trajectory, constraint, m.tss);
      solver.set_progress(progress.callback());
      result = solver.solve(trim.state, trim.control);
    } else {
      inverse::LoSolver solver(model, *m.trajectory, constraint, lo);
      solver.set_progress(progress.callback());
      result = solver.solve(trim.state, trim.control);
    }
  } catch (const std::exception& e) {  // out of memory and the like: no result to write
    progress.finish();
    std::fprintf(stderr, "error: %s: inverse simulation aborted: %s\n", maneuver_path.c_str(),
                 e.what());
    return kInverseFailed;
  }
  progress.finish();
  const inverse::RunMetrics metrics =
      inverse::compute_metrics(result, *m.trajectory, model.limits(), m.tss.fast_step_s());
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;

  const io::RunDescription run{&m, &model, &result, &metrics, cpu};
  try {
    io::write_csv(csv_path, run);
    if (!report_path.empty()) io::write_report(report_path, run);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kInvalidInput;
  }
  if (!quiet) std::printf("%s\n  wrote %s\n", io::summary_line(run).c_str(), csv_path.c_str());
  if (!result.ok()) {
    std::fprintf(stderr,
                 "error: %s: inverse simulation failed: %s (results up to t = %.3f s written)\n",
                 maneuver_path.c_str(), result.message.c_str(), result.end_time_s);
    return kInverseFailed;
  }
  return kOk;
}

}  // namespace tss::app
