// A maneuver on a JSBSim aircraft by inverse simulation, then its controls replayed through
// JSBSim's own time stepping (not the settle-loop derivative): how far that flight stays on
// the path, open loop (the measure of model agreement) and closed loop (the controls as
// feed-forward plus the tracking feedback of tss/sim/tracking_feedback.hpp about the inverse
// simulation's flight). docs/jsbsim.md's numbers:
//   build/release/tests/tss_jsbsim_fly_and_replay MANEUVER.yaml [KEY=VALUE ...]
//       [--properties=NAME,NAME,...] [--tracking=P,V,A,R,C]
// (overrides as the command's --set: solver.method=lo, solver.lo_solver=slsqp, ...).
// --properties: JSBSim's properties along the flown path, settled, every 0.25 s (what the
// aircraft's own functions make of the flight: docs/jsbsim.md's look at the hurdle-hop).
// --tracking: the feedback's Bryson weights (sim::TrackingWeights: position m, velocity m/s,
// attitude rad, rate rad/s, control fraction of the range); the defaults without it.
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
#include "tss/model/linearize.hpp"
#include "tss/models/compiled_models.hpp"
#include "tss/models/jsbsim/jsbsim_model.hpp"
#include "tss/sim/tracking_feedback.hpp"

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
// The flown state at t, linear between the flown samples (held after the last).
core::StateVector<double, 12> flown_state_at(const sim::Trajectory& f, double t) {
  const auto k = static_cast<std::size_t>(
      std::upper_bound(f.time_s.begin(), f.time_s.end(), t) - f.time_s.begin());
  if (k == 0) return f.state.front().head<12>();
  if (k >= f.time_s.size()) return f.state.back().head<12>();
  const double w = (t - f.time_s[k - 1]) / (f.time_s[k] - f.time_s[k - 1]);
  return ((1.0 - w) * f.state[k - 1] + w * f.state[k]).head<12>();
}

// The replay's largest distance from the desired path (and when) and from the flown states.
struct ReplayDistance {
  double from_path_m = 0.0, at_s = 0.0, from_flown_m = 0.0, final_m = 0.0;
};
ReplayDistance distance_of(const model::jsbsim::Replay& replay, const sim::Trajectory& f,
                           const trajectory::DesiredTrajectory& path) {
  ReplayDistance d;
  for (std::size_t k = 0; k < replay.time_s.size(); ++k) {
    const double t = f.time_s.front() + replay.time_s[k];
    const double e = (replay.position_NED_m[k] - path.at(t).position).norm();
    if (e > d.from_path_m) {
      d.from_path_m = e;
      d.at_s = t;
    }
    d.from_flown_m = std::max(
        d.from_flown_m, (replay.position_NED_m[k] - core::position_I(flown_state_at(f, t))).norm());
  }
  d.final_m = (replay.position_NED_m.back() - path.at(f.time_s.back()).position).norm();
  return d;
}

// The largest excursion of the replay's pilot inputs beyond the model's limits (0: within).
double largest_excess(const model::jsbsim::Replay& replay, const model::ControlLimits& limits) {
  double excess = 0.0;
  for (const auto& u : replay.pilot_inputs)
    excess = std::max({excess, (u - limits.max).maxCoeff(), (limits.min - u).maxCoeff()});
  return excess;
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
  sim::TrackingWeights weights;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--properties=", 0) == 0) {
      std::stringstream list(a.substr(std::string("--properties=").size()));
      for (std::string name; std::getline(list, name, ',');) properties.push_back(name);
      continue;
    }
    if (a.rfind("--tracking=", 0) == 0) {
      std::vector<double> w;
      std::stringstream list(a.substr(std::string("--tracking=").size()));
      for (std::string v; std::getline(list, v, ',');) w.push_back(std::atof(v.c_str()));
      if (w.size() != 5) {
        std::fprintf(stderr, "--tracking=P,V,A,R,C: five numbers\n");
        return 2;
      }
      weights = {w[0], w[1], w[2], w[3], w[4]};
      if (std::string why; !weights.is_valid(&why)) {
        std::fprintf(stderr, "--tracking: %s\n", why.c_str());
        return 2;
      }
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
    const auto& trim = r.initial_trim;
    std::printf("initial trim at the path's start (R_D %.2f m): delta_A %.6f, delta_B %.6f, "
                "delta_C %.6f, delta_P %.6f (%s)\n",
                trim.state(core::kRD), trim.control(0), trim.control(1), trim.control(2),
                trim.control(3), model::to_string(flown.limits.unit));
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
    const double duration = f.time_s.back() - f.time_s.front(), step = 1.0 / 120.0;
    const auto open = model::jsbsim::replay(options, f.state.front(), controls, duration, step);
    const ReplayDistance d = distance_of(open, f, *m.trajectory);
    std::printf(
        "replay through JSBSim's own steps (1/120 s): largest distance from the desired path %.3f "
        "m (at %.2f s), from the inverse simulation's own flight %.3f m; final %.3f m from the "
        "path\n",
        d.from_path_m, d.at_s, d.from_flown_m, d.final_m);

    // Closed loop: the regulator of the linearisation about the start, at the replay's step.
    const auto aircraft = model::jsbsim::make_jsbsim_model(options);
    const core::StateVector<double, 12> x0 = f.state.front().head<12>();
    const auto linear = model::linearize(aircraft, x0, f.control.front(), 1e-6);
    const sim::TrackingFeedback feedback =
        sim::tracking_gain(linear.A, linear.B, flown.limits, x0(core::kPsi), step, weights);
    const auto closed = model::jsbsim::replay(
        options, f.state.front(),
        model::jsbsim::StateFeedbackControls(
            [&](double t, const core::StateVector<double, 12>& x) {
              const double t_flown = f.time_s.front() + t;
              return core::Control(controls(t_flown) +
                                   feedback.correction(x, flown_state_at(f, t_flown)));
            }),
        duration, step);
    const ReplayDistance c = distance_of(closed, f, *m.trajectory);
    std::printf(
        "closed-loop replay (tracking weights %g m, %g m/s, %g rad, %g rad/s, %g of the range): "
        "largest distance from the desired path %.3f m (at %.2f s), from the inverse "
        "simulation's own flight %.3f m; final %.3f m; pilot inputs beyond their limits by at "
        "most %.4f\n",
        weights.position_m, weights.velocity_mps, weights.attitude_rad, weights.rate_rad_s,
        weights.control_fraction, c.from_path_m, c.at_s, c.from_flown_m, c.final_m,
        largest_excess(closed, flown.limits));
    return r.ok() ? 0 : 1;
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
