#pragma once
// The agility boundary of an MTE course (docs/mte.md): the most aggressive version of the
// course (shortest completion time; for the slalom, highest speed) still flown within every
// control limit, found by bisection on the course's aggressiveness parameters
// (TrajectoryKind::aggressiveness_keys, scaled together from the file's values), with the
// limit that binds just past it and the MTE assessment at it. Every flight of the search is
// flown in the maneuver's saturation mode (stop by default): feasible means flown to the end
// within every control's position and rate limits (and the power's) and within the standard's
// adequate band of every tracked item (MteAssessment::flies_course).
#include <string>
#include <utility>
#include <vector>

#include "tss/io/maneuver_file.hpp"
#include "tss/mte/assessment.hpp"

namespace tss::io {

struct AgilityOptions {
  // Stop when the bracket's aggressiveness factors differ by less than this, relatively.
  double relative_tolerance = 0.01;
  // Search no further than this factor from the file's values, either way.
  double max_factor = 8.0;
  // Names the first field that cannot be used, or "".
  std::string problem() const;
};

// One flight of the search.
struct AgilityPoint {
  double factor = 1.0;  // aggressiveness relative to the file (> 1: harder)
  std::vector<std::pair<std::string, double>> values;  // the scaled parameters, SI
  double completion_time_s = 0.0;                      // the course's task time
  bool feasible = false;
  mte::LimitReached limit;  // the first limit reached, when not feasible
  std::string message;      // the run's
  double max_position_error_m = 0.0;
};

struct AgilityBoundary {
  enum class Status {
    kFound,                // feasible and infeasible points within the tolerance
    kFeasibleThroughout,   // still feasible at max_factor: no boundary in the range
    kInfeasibleThroughout  // not feasible even at 1 / max_factor
  } status = Status::kFound;
  AgilityPoint feasible;              // the most aggressive feasible point found
  AgilityPoint infeasible;            // the least aggressive infeasible point found
  mte::MteAssessment assessment;      // at `feasible`
  std::vector<AgilityPoint> flights;  // every flight of the search, in order
};

const char* to_string(AgilityBoundary::Status s);

// The maneuver (YAML text as parse_maneuver reads it, with overrides) must be an ADS-33
// course; throws InputError when it is not or the text is bad.
// given_model: flown instead of the file's model (a Python model), or nullptr.
AgilityBoundary find_agility_boundary(const std::string& yaml_text, const std::string& file_label,
                                      const std::string& base_directory,
                                      const std::vector<Override>& overrides,
                                      const AgilityOptions& options = {},
                                      const ModelSource* given_model = nullptr);
AgilityBoundary find_agility_boundary(const std::string& path,
                                      const std::vector<Override>& overrides,
                                      const AgilityOptions& options = {});

// The search as JSON text (the command's --json, Python's min_time).
std::string agility_json(const AgilityBoundary& b);

}  // namespace tss::io
