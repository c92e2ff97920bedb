// A maneuver on a JSBSim aircraft by inverse simulation, then its controls replayed through
// JSBSim's own time stepping (not the settle-loop derivative): how far that flight stays on
// the path. docs/jsbsim.md's numbers:
//   build/release/tests/tss_jsbsim_fly_and_replay MANEUVER.yaml [KEY=VALUE ...]
//       [--properties=NAME,NAME,...]
// (overrides as the command's --set: solver.method=lo, solver.lo_solver=slsqp, ...).
// --properties: JSBSim's properties along the flown path, settled, every 0.25 s (what the
// aircraft's own functions make of the flight: docs/jsbsim.md's look at the hurdle-hop).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

#include "tool_arguments.hpp"
#include "tss/inverse/summary.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/run_output.hpp"
#include "tss/io/solve_maneuver.hpp"
#include "tss/models/jsbsim/jsbsim_model.hpp"

using namespace tss;

namespace {
// The properties at the flown points every 0.25 s, one row each.
void print_properties(const model::jsbsim::JsbsimOptions& options, const sim::Trajectory& f,
                      const std::vector<std::string>& names) {
  std::vector<model::jsbsim::StateAndControls> points;
  std::vector<double> times;
  for (std::size_t k = 0; k < f.time_s.size(); ++k) {
    const double quarters = f.time_s[k] / 0.25;
    if (std::abs(quarters - std::round(quarters)) > 1e-9) continue;
    points.push_back({f.state[k], f.control[k]});
    times.push_back(f.time_s[k]);
  }
  const auto values = model::jsbsim::settled_properties(options, points, names);
  std::printf("t_s");
  for (const auto& n : names) std::printf(" %s", n.c_str());
  std::printf("\n");
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::printf("%.2f", times[k]);
    for (double v : values[k]) std::printf(" %.6g", v);
    std::printf("\n");
  }
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s MANEUVER.yaml [KEY=VALUE ...] [--properties=A,B,...]\n",
                 argv[0]);
    return 2;
  }
  std::vector<io::Override> overrides;
  std::vector<std::string> properties;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--properties=", 0) == 0) {
      std::stringstream list(a.substr(std::string("--properties=").size()));
      for (std::string name; std::getline(list, name, ',');) properties.push_back(name);
      continue;
    }
    const auto o = jsbsim_tools::override_of(a);
    if (!o) return 2;
    overrides.push_back(*o);
  }
  try {
    const io::Maneuver m = io::load_maneuver_file(argv[1], overrides);
    const std::clock_t start = std::clock();
    const io::FlownManeuver flown = io::solve_maneuver(m);
    const double cpu_s = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    const auto& r = flown.result;
    std::printf("%s\n", inverse::summary_line(r, m.name, flown.model_name, cpu_s).c_str());
    if (!r.ok()) std::printf("%s\n", r.message.c_str());
    if (!io::was_flown(r)) return 1;
    // The replay: JSBSim's own steps of 1/120 s, the flown controls held as the solver held them.
    const auto& f = r.flown;
    auto controls = [&](double t) {
      const auto k = static_cast<std::size_t>(
          std::upper_bound(f.time_s.begin(), f.time_s.end(), t + 1e-9) - f.time_s.begin());
      return f.control[k == 0 ? 0 : k - 1];
    };
    model::jsbsim::JsbsimOptions options;
    options.root_dir = TSS_JSBSIM_DEFAULT_ROOT;
    options.aircraft = flown.model_name.substr(std::string("JSBSim ").size());
    if (!properties.empty()) print_properties(options, f, properties);
    const double duration = f.time_s.back() - f.time_s.front();
    const auto replay =
        model::jsbsim::replay(options, f.state.front(), controls, duration, 1.0 / 120.0);
    double from_path = 0.0, from_flown = 0.0, at = 0.0;
    for (std::size_t k = 0; k < replay.time_s.size(); ++k) {
      const double t = f.time_s.front() + replay.time_s[k];
      const double e = (replay.position_NED_m[k] - m.trajectory->at(t).position).norm();
      if (e > from_path) {
        from_path = e;
        at = t;
      }
      const auto j = static_cast<std::size_t>(
          std::lower_bound(f.time_s.begin(), f.time_s.end(), t - 1e-9) - f.time_s.begin());
      if (j < f.time_s.size() && std::abs(f.time_s[j] - t) < 1e-9)
        from_flown =
            std::max(from_flown, (replay.position_NED_m[k] - core::position_I(f.state[j])).norm());
    }
    std::printf(
        "replay through JSBSim's own steps (1/120 s): largest distance from the desired path %.3f "
        "m "
        "(at %.2f s), from the inverse simulation's own flight %.3f m; final %.3f m from the "
        "path\n",
        from_path, at, from_flown,
        (replay.position_NED_m.back() - m.trajectory->at(f.time_s.back()).position).norm());
    return r.ok() ? 0 : 1;
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
