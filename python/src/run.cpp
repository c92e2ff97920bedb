#include "run.hpp"

#include <time.h>

#include <algorithm>
#include <stdexcept>

#include "interrupt.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/solve_maneuver.hpp"
#include "tss/models/function/plugin.hpp"

namespace tss::python {

namespace {
// CPU time of the calling thread: with solves on several threads, the process clock would
// count them all.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
// In the Run's place of a flown Python model: its name and limits, and a derivative that says
// it was let go. The Run (a Result's) would otherwise hold the Python model, which may hold its
// Results, in a cycle Python's garbage collector cannot see (nothing after the solve calls it).
io::ModelSource released(const std::string& name, const model::ControlLimits& limits) {
  using State = core::StateVector<double, core::kRigidBodyStateSize>;
  model::FunctionModel<core::kRigidBodyStateSize> stand_in(
      name, limits, [name](const State&, const core::Control&) -> State {
        throw std::logic_error("model " + name + " was let go after its solve");
      });
  return io::ModelSource{io::FunctionModelSource{std::move(stand_in)}};
}
}  // namespace

io::Maneuver parse_or_throw(const std::string& yaml_text, const std::string& file_label,
                            const std::string& base_directory,
                            const std::vector<io::Override>& overrides,
                            const io::ModelSource* given_model) {
  try {
    return io::parse_maneuver(yaml_text, file_label, base_directory, overrides, given_model);
  } catch (const io::InputError& e) {
    throw std::invalid_argument(std::string("error: ") + e.what());
  }
}

Run solve_maneuver(const std::string& yaml_text, const std::string& file_label,
                   const std::string& base_directory, const std::vector<io::Override>& overrides,
                   const io::ModelSource* given_model,
                   const inverse::ProgressCallback& on_progress) {
  Run run;
  run.maneuver = parse_or_throw(yaml_text, file_label, base_directory, overrides, given_model);
  // A stop requested elsewhere (interrupt.hpp) ends this solve too, at its next slow interval
  // or step, whatever its model.
  run.maneuver.solver.progress = [on_progress](double t_s, double duration_s) {
    throw_if_interrupted();
    if (on_progress) on_progress(t_s, duration_s);
  };
  const double t0 = thread_cpu_seconds();
  io::FlownManeuver flown = io::solve_maneuver(run.maneuver);
  run.model_name = std::move(flown.model_name);
  run.limits = flown.limits;
  run.result = std::move(flown.result);
  run.cpu_seconds = thread_cpu_seconds() - t0;
  if (given_model) run.maneuver.model = released(run.model_name, run.limits);
  const auto status = run.result.status;
  if (status == core::SolverStatus::kInvalidInput) {
    throw std::invalid_argument("error: " + file_label + ": " + run.result.message);
  }
  return run;
}

double smallest_control_margin(const Run& run) {
  double margin = 0.5;
  for (const core::Control& u : run.result.flown.control) {
    for (int i = 0; i < core::kControlSize; ++i) {
      const double f = run.limits.fraction(i, u(i));  // -1..1, delta_C 0..1
      const double unit = i == core::kDeltaC ? f : 0.5 * (f + 1.0);
      margin = std::min({margin, unit, 1.0 - unit});
    }
  }
  return margin;
}

}  // namespace tss::python
