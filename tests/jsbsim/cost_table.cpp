// The paper's cost comparison on a JSBSim aircraft, in one run: TSS (the maneuver's solver
// section), LO with Newton steps and LO as published (SLSQP with fresh differences at every
// step), in derivative evaluations and CPU seconds. LO as published costs about a hundred
// times TSS, which on JSBSim is many minutes for a 30 s maneuver: it is flown over the first
// SHORT_S seconds and extrapolated to the whole maneuver by its cost per maneuver second. LO
// (Newton) is flown both ways, so that the table shows how far such an extrapolation is off.
// docs/jsbsim.md's table:
//   build/release/tests/tss_jsbsim_cost_table MANEUVER.yaml SHORT_S [KEY=VALUE ...]
#include <cstdio>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "tool_arguments.hpp"
#include "tss/core/solver_status.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/run_output.hpp"
#include "tss/io/solve_maneuver.hpp"
#include "tss/trajectory/desired_trajectory.hpp"

using namespace tss;

namespace {

struct Row {
  std::string method;
  double span_s = 0.0;
  std::string outcome;
  double end_s = 0.0;  // where the run ended
  unsigned long long derivatives = 0;
  double cpu_s = 0.0;
};

// The first span_s seconds of a maneuver's path (its points beyond stay as they are, for LO's
// look-ahead): the maneuver flown up to span_s.
class FirstSeconds final : public trajectory::DesiredTrajectory {
 public:
  FirstSeconds(trajectory::DesiredTrajectoryPtr whole, double span_s)
      : whole_(std::move(whole)), span_s_(span_s) {}
  trajectory::TrajectoryPoint at(double t_s) const override { return whole_->at(t_s); }
  double duration_s() const override { return span_s_; }

 private:
  trajectory::DesiredTrajectoryPtr whole_;
  double span_s_;
};

Row fly(const std::string& file, const std::vector<io::Override>& overrides,
        const std::string& method, double span_s) {
  io::Maneuver m = io::load_maneuver_file(file, overrides);
  if (span_s < m.trajectory->duration_s())
    m.trajectory = std::make_shared<FirstSeconds>(m.trajectory, span_s);
  const std::clock_t start = std::clock();
  const io::FlownManeuver flown = io::solve_maneuver(m);
  Row row;
  row.cpu_s = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  row.method = method;
  row.span_s = span_s;
  row.outcome = std::string(core::to_string(flown.result.status));
  if (!flown.result.ok()) row.outcome += ": " + flown.result.message;
  row.end_s = flown.result.flown.time_s.empty() ? 0.0 : flown.result.flown.time_s.back();
  row.derivatives = flown.result.stats.rhs_total();
  return row;
}

void print(const Row& r, double duration_s) {
  const bool whole = r.end_s >= duration_s - 1e-9;
  const double per_s = r.end_s > 0.0 ? 1.0 / r.end_s : 0.0;
  std::printf("| %s | %.2f s%s | %s to %.2f s | %llu | %.1f | %.0f | %.0f%s |\n", r.method.c_str(),
              r.span_s, r.span_s >= duration_s - 1e-9 ? " (whole)" : "", r.outcome.c_str(), r.end_s,
              r.derivatives, r.cpu_s, static_cast<double>(r.derivatives) * per_s,
              r.cpu_s * per_s * duration_s, whole ? "" : " (extrapolated)");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s MANEUVER.yaml SHORT_S [KEY=VALUE ...]\n", argv[0]);
    return 2;
  }
  const std::string file = argv[1];
  const double short_s = std::stod(argv[2]);
  std::vector<io::Override> overrides;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    const auto o = jsbsim_tools::override_of(a);
    if (!o) return 2;
    overrides.push_back(*o);
  }
  try {
    const double duration_s = io::load_maneuver_file(file, overrides).trajectory->duration_s();
    auto with = [&](std::vector<io::Override> extra) {
      std::vector<io::Override> all = overrides;
      all.insert(all.end(), extra.begin(), extra.end());
      return all;
    };
    const std::vector<io::Override> lo = {{"solver.method", "lo"}, {"solver.lo_solver", "newton"}};
    const std::vector<io::Override> published = {{"solver.method", "lo"},
                                                 {"solver.lo_solver", "slsqp"}};
    std::printf(
        "| method | flown | outcome | derivatives | CPU s | derivatives per maneuver second | "
        "CPU s for the whole %.0f s |\n|---|---|---|---|---|---|---|\n",
        duration_s);
    print(fly(file, overrides, "TSS", duration_s), duration_s);
    print(fly(file, with(lo), "LO (Newton)", duration_s), duration_s);
    print(fly(file, with(lo), "LO (Newton)", short_s), duration_s);
    print(fly(file, with(published), "LO as published", short_s), duration_s);
    return 0;
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
