#include "mte_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "exit_codes.hpp"
#include "set_option.hpp"
#include "tss/io/agility.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/mte_report.hpp"
#include "tss/io/solve_maneuver.hpp"

namespace tss::app {

namespace {

std::string fixed(double v, int digits) {
  char s[48];
  std::snprintf(s, sizeof s, "%.*f", digits, v);
  return s;
}

std::string limit_text(const io::AgilityPoint& p) {
  if (p.feasible) return "-";
  if (p.limit.reached && p.limit.control >= 0) {
    return std::string(core::kControlNames[p.limit.control]) + " " +
           inverse::to_string(p.limit.kind) + " at " + fixed(p.limit.time_s, 2) + " s";
  }
  return p.message;
}

void print_boundary(const io::AgilityBoundary& b) {
  std::printf("| flight | factor | completion time (s) | parameters | feasible | first limit |\n");
  std::printf("|---:|---:|---:|---|---|---|\n");
  int n = 0;
  for (const auto& p : b.flights) {
    std::string values;
    for (const auto& [k, v] : p.values)
      values += (values.empty() ? "" : ", ") + k + " " + fixed(v, 3);
    std::printf("| %d | %s | %s | %s | %s | %s |\n", ++n, fixed(p.factor, 4).c_str(),
                fixed(p.completion_time_s, 3).c_str(), values.c_str(), p.feasible ? "yes" : "no",
                limit_text(p).c_str());
  }
  using S = io::AgilityBoundary::Status;
  if (b.status == S::kFound) {
    std::printf("\nBoundary: feasible at %s s, not at %s s (%s).\n",
                fixed(b.feasible.completion_time_s, 3).c_str(),
                fixed(b.infeasible.completion_time_s, 3).c_str(), limit_text(b.infeasible).c_str());
  } else if (b.status == S::kFeasibleThroughout) {
    std::printf("\nNo boundary: still feasible at factor %s (completion %s s).\n",
                fixed(b.feasible.factor, 3).c_str(),
                fixed(b.feasible.completion_time_s, 3).c_str());
  } else {
    std::printf("\nNo boundary: not feasible even at factor %s (%s).\n",
                fixed(b.infeasible.factor, 3).c_str(), limit_text(b.infeasible).c_str());
  }
}
}  // namespace

int mte_command(int argc, char** argv) {
  CLI::App app{"An ADS-33 course: its assessment, or its agility boundary", "tss_inverse mte"};
  std::string maneuver_path;
  bool min_time = false, json = false;
  io::AgilityOptions options;
  std::vector<io::Override> overrides;
  app.add_option("maneuver", maneuver_path, "maneuver YAML of an ads33_* course")->required();
  app.add_flag("--min-time", min_time,
               "find the shortest completion time (the slalom: highest speed) flown within every "
               "control limit, by bisection");
  app.add_option("--tolerance", options.relative_tolerance,
                 "relative width of the final bracket (default 0.01)");
  app.add_flag("--json", json, "print the search as JSON");
  add_set_option(app, overrides);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kUsage;
  }
  try {
    if (!min_time) {
      io::Maneuver m = io::load_maneuver_file(maneuver_path, overrides);
      const io::FlownManeuver flown = io::solve_maneuver(m);
      const io::RunDescription run{&m, flown.model_name, &flown.limits, &flown.result, 0.0};
      std::printf("%s", io::mte_markdown(run).c_str());
      return flown.result.ok() ? kOk : kNoBoundary;
    }
    const io::AgilityBoundary b = io::find_agility_boundary(maneuver_path, overrides, options);
    if (json) {
      std::printf("%s", io::agility_json(b).c_str());
    } else {
      print_boundary(b);
    }
    return b.status == io::AgilityBoundary::Status::kFound ? kOk : kNoBoundary;
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kInvalidInput;
  }
}

}  // namespace tss::app
