#include "tss/io/agility.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "mte_json.hpp"
#include "text_file.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/mte_report.hpp"
#include "tss/io/solve_maneuver.hpp"

namespace tss::io {

namespace {

struct Search {
  const std::string& text;
  const std::string& label;
  const std::string& base_directory;
  const std::vector<Override>& overrides;
  const trajectory::TrajectoryKind* kind = nullptr;
  trajectory::KindValues values;           // the file's (with its overrides)
  const ModelSource* given_model = nullptr;  // flown instead of the file's (a Python model)
};

std::string exact_text(double v) {
  char s[40];
  std::snprintf(s, sizeof s, "%.17g", v);
  return s;
}

// One flight at `factor` times the file's aggressiveness.
AgilityPoint fly_at(const Search& s, double factor, mte::MteAssessment* assessment) {
  AgilityPoint p;
  p.factor = factor;
  // The file's saturation mode (stop by default): a flight is feasible when the method's
  // solution flies the whole course within every limit and on it (MteAssessment::flies_course).
  // Hold mode (solver.saturation: hold among the overrides) lets the path give way where a limit
  // binds; its held problems add control content of their own (docs/mte.md).
  std::vector<Override> o = s.overrides;
  for (const auto& key : s.kind->aggressiveness_keys) {
    const double v = s.values[key] * (s.kind->harder_when_larger ? factor : 1.0 / factor);
    p.values.emplace_back(key, v);
    o.push_back({"trajectory." + key, exact_text(v)});
  }
  const Maneuver m = parse_maneuver(s.text, s.label, s.base_directory, o, s.given_model);
  const FlownManeuver flown = solve_maneuver(m);
  const RunDescription run{&m, flown.model_name, &flown.limits, &flown.result, 0.0};
  const auto a = assess_mte(run);
  const trajectory::CourseTiming timing = m.mte->timing();
  p.completion_time_s = timing.task_end_s - timing.task_start_s;
  p.feasible = a->flies_course();
  p.limit = a->limit;
  p.message = flown.result.message;
  if (a->feasible() && !p.feasible)
    p.message = "within every limit, but off the course: a tracked item beyond its adequate band";
  p.max_position_error_m = flown.result.metrics.max_position_error_m;
  if (assessment) *assessment = *a;
  return p;
}

nlohmann::json point_json(const AgilityPoint& p) {
  nlohmann::json values;
  for (const auto& [k, v] : p.values) values[k] = v;
  nlohmann::json j = {{"factor", p.factor},
                      {"values", values},
                      {"completion_time_s", p.completion_time_s},
                      {"feasible", p.feasible},
                      {"max_position_error_m", p.max_position_error_m},
                      {"message", p.message}};
  if (p.limit.reached && p.limit.control >= 0) {
    j["limit"] = {{"control", std::string(core::kControlNames[p.limit.control])},
                  {"kind", inverse::to_string(p.limit.kind)},
                  {"time_s", detail::number_or_null(p.limit.time_s)}};
  } else {
    j["limit"] = nullptr;
  }
  return j;
}

}  // namespace

std::string AgilityOptions::problem() const {
  if (!(relative_tolerance > 0.0 && relative_tolerance < 1.0))
    return "relative_tolerance must be in (0, 1)";
  if (!(max_factor > 1.0 && max_factor <= 100.0)) return "max_factor must be in (1, 100]";
  return "";
}

const char* to_string(AgilityBoundary::Status s) {
  switch (s) {
    case AgilityBoundary::Status::kFound:
      return "found";
    case AgilityBoundary::Status::kFeasibleThroughout:
      return "feasible_throughout";
    case AgilityBoundary::Status::kInfeasibleThroughout:
      return "infeasible_throughout";
  }
  return "?";
}

AgilityBoundary find_agility_boundary(const std::string& yaml_text, const std::string& file_label,
                                      const std::string& base_directory,
                                      const std::vector<Override>& overrides,
                                      const AgilityOptions& options,
                                      const ModelSource* given_model) {
  if (const std::string why = options.problem(); !why.empty()) {
    throw InputError(file_label, 0, "agility search: " + why);
  }
  const Maneuver m = parse_maneuver(yaml_text, file_label, base_directory, overrides, given_model);
  if (!m.mte) {
    throw InputError(file_label, 0,
                     "agility search: trajectory.kind is not a mission task element (the ads33_* "
                     "kinds are)");
  }
  Search s{yaml_text,   file_label,           base_directory, overrides,
           m.mte->kind, m.mte->course_values, given_model};
  AgilityBoundary b;
  mte::MteAssessment at_feasible, scratch;
  auto fly = [&](double factor) {
    AgilityPoint p = fly_at(s, factor, &scratch);
    b.flights.push_back(p);
    if (p.feasible) at_feasible = scratch;
    return p;
  };
  // Bracket: from the file's aggressiveness, doubling (or halving) until the outcome changes.
  AgilityPoint first = fly(1.0);
  AgilityPoint lo = first, hi = first;  // lo feasible, hi infeasible once bracketed
  if (first.feasible) {
    for (double f = 2.0;; f *= 2.0) {
      const AgilityPoint p = fly(std::min(f, options.max_factor));
      if (!p.feasible) {
        hi = p;
        break;
      }
      lo = p;
      if (f >= options.max_factor) {
        b.status = AgilityBoundary::Status::kFeasibleThroughout;
        b.feasible = lo;
        b.assessment = at_feasible;
        return b;
      }
    }
  } else {
    for (double f = 0.5;; f *= 0.5) {
      const AgilityPoint p = fly(std::max(f, 1.0 / options.max_factor));
      if (p.feasible) {
        lo = p;
        break;
      }
      hi = p;
      if (f <= 1.0 / options.max_factor) {
        b.status = AgilityBoundary::Status::kInfeasibleThroughout;
        b.infeasible = hi;
        return b;
      }
    }
  }
  // Bisection on the factor (geometric: the bracket spans up to a factor of two).
  while (hi.factor - lo.factor > options.relative_tolerance * lo.factor) {
    const AgilityPoint p = fly(std::sqrt(lo.factor * hi.factor));
    (p.feasible ? lo : hi) = p;
  }
  b.feasible = lo;
  b.infeasible = hi;
  // Every feasible flight is more aggressive than the one before: the last one's assessment
  // is lo's.
  b.assessment = at_feasible;
  return b;
}

AgilityBoundary find_agility_boundary(const std::string& path,
                                      const std::vector<Override>& overrides,
                                      const AgilityOptions& options) {
  const std::string text = read_text_file(path, "maneuver file");
  return find_agility_boundary(text, path, std::filesystem::path(path).parent_path().string(),
                               overrides, options);
}

std::string agility_json(const AgilityBoundary& b) {
  nlohmann::json j;
  j["status"] = to_string(b.status);
  j["feasible"] = b.status == AgilityBoundary::Status::kInfeasibleThroughout
                      ? nlohmann::json(nullptr)
                      : point_json(b.feasible);
  j["infeasible"] = b.status == AgilityBoundary::Status::kFeasibleThroughout
                        ? nlohmann::json(nullptr)
                        : point_json(b.infeasible);
  nlohmann::json flights = nlohmann::json::array();
  for (const auto& p : b.flights) flights.push_back(point_json(p));
  j["flights"] = flights;
  if (b.status != AgilityBoundary::Status::kInfeasibleThroughout)
    j["assessment"] = detail::mte_object(b.assessment);
  return j.dump(2) + "\n";
}

}  // namespace tss::io
