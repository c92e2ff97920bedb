// Maneuver YAML -> io::Maneuver. Every key is checked; unknown keys are errors.
#include "tss/io/maneuver_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "control_limits_field.hpp"
#include "environment_section.hpp"
#include "response_type_section.hpp"
#include "solver_section.hpp"
#include "text_file.hpp"
#include "trajectory_table.hpp"
#include "tss/core/units.hpp"
#include "tss/io/model_file.hpp"
#include "tss/io/mte_standard_file.hpp"
#include "tss/trajectory/builtin_kinds.hpp"
#include "tss/trajectory/component_trajectories.hpp"
#include "tss/trajectory/cubic_spline.hpp"
#include "tss/trajectory/expression_function.hpp"
#include "yaml_fields.hpp"
#include "yaml_overrides.hpp"

namespace tss::io {

double Maneuver::initial_airspeed_mps() const {
  const auto p0 = trajectory->at(0.0);
  return solver.environment.airspeed_mps(p0.velocity, p0.position(2));
}

double Maneuver::aerodynamics_speed_mps() const {
  return trim_speed_mps >= 0.0 ? trim_speed_mps : initial_airspeed_mps();
}

AnyModel make_any_model(const Maneuver& m) {
  return make_any_model(m.model, m.aerodynamics_speed_mps(), m.selection);
}

namespace {

using trajectory::DesiredTrajectoryPtr;
using trajectory::ScalarFunctionPtr;

struct Context {
  detail::FieldReader r;
  std::string base_directory;
};

double optional_number(const Context& c, const YAML::Node& map, const char* key,
                       const std::string& field, double fallback) {
  return map[key] ? c.r.number(map[key], field) : fallback;
}
double optional_positive(const Context& c, const YAML::Node& map, const char* key,
                         const std::string& field, double fallback) {
  return map[key] ? c.r.positive(map[key], field) : fallback;
}
double optional_non_negative(const Context& c, const YAML::Node& map, const char* key,
                             const std::string& field, double fallback) {
  if (!map[key]) return fallback;
  const double v = c.r.number(map[key], field);
  if (v < 0.0) c.r.fail(map[key], field + ": must not be negative");
  return v;
}
bool optional_bool(const Context& c, const YAML::Node& map, const char* key,
                   const std::string& field, bool fallback) {
  if (!map[key]) return fallback;
  try {
    return map[key].as<bool>();
  } catch (const YAML::Exception&) {
    c.r.fail(map[key], field + ": expected true or false, got '" + map[key].Scalar() + "'");
  }
}
std::string required_string(const Context& c, const YAML::Node& map, const char* key,
                            const std::string& field) {
  const YAML::Node n = c.r.require(map, key, field);
  if (!n.IsScalar()) c.r.fail(n, field + ": expected a string");
  return n.Scalar();
}

// An expression field: a number or a string of muparser syntax.
ScalarFunctionPtr expression(const Context& c, const YAML::Node& node, const std::string& field,
                             double scale = 1.0) {
  if (!node.IsScalar()) c.r.fail(node, field + ": expected an expression (string or number)");
  try {
    return std::make_shared<trajectory::ExpressionFunction>(node.Scalar(), scale);
  } catch (const trajectory::ExpressionError& e) {
    c.r.fail(node, field + ": " + e.what() + " at position " + std::to_string(e.position()) +
                       " in '" + node.Scalar() + "'");
  }
}

void check_finite_everywhere(const Context& c, const YAML::Node& node, const std::string& field,
                             const trajectory::ScalarFunction& f, double duration) {
  for (double t = 0.0; t <= duration + 1e-9; t += 0.01) {
    const auto d = f.eval(t);
    if (!std::isfinite(d.value) || !std::isfinite(d.d1) || !std::isfinite(d.d2) ||
        !std::isfinite(d.d3)) {
      c.r.fail(node, field + ": the expression is not finite (or not smooth) at t = " +
                         std::to_string(t) + " s");
    }
  }
}

DesiredTrajectoryPtr expression_trajectory(const Context& c, const YAML::Node& tr,
                                           double duration) {
  c.r.reject_unknown_keys(tr, {"kind", "duration", "speed", "north", "east", "down", "track_deg"},
                          "trajectory");
  auto field = [&](const char* key) {
    const std::string name = std::string("trajectory.") + key;
    const YAML::Node n = tr[key];
    const double scale = std::string(key) == "track_deg" ? core::kDegToRad : 1.0;
    auto f = expression(c, n, name, scale);
    check_finite_everywhere(c, n, name, *f, duration);
    return f;
  };
  if (!tr["down"]) c.r.fail(tr, "missing required field 'trajectory.down'");
  auto down = field("down");
  if (tr["north"]) {
    if (tr["speed"] || tr["track_deg"])
      c.r.fail(tr["north"], "trajectory: give north or speed, not both");
    if (!tr["east"]) c.r.fail(tr, "missing required field 'trajectory.east'");
    return std::make_shared<trajectory::NorthEastDownTrajectory>(field("north"), field("east"),
                                                                 down, duration);
  }
  if (!tr["speed"])
    c.r.fail(tr, "missing required field 'trajectory.speed' (or 'trajectory.north')");
  if (tr["track_deg"]) {
    if (tr["east"]) c.r.fail(tr["track_deg"], "trajectory: give east or track_deg, not both");
    return std::make_shared<trajectory::SpeedTrackDownTrajectory>(
        field("speed"), field("track_deg"), down, duration);
  }
  if (!tr["east"])
    c.r.fail(tr, "missing required field 'trajectory.east' (or 'trajectory.track_deg')");
  return std::make_shared<trajectory::SpeedEastDownTrajectory>(field("speed"), field("east"), down,
                                                               duration);
}

// A file the maneuver names, relative to the maneuver's directory; a missing one is reported
// at the naming line (problems inside it are reported in the file itself). The error_code
// overload: a name the system refuses (longer than NAME_MAX, found by the fuzzer) must be an
// InputError, not std::filesystem::filesystem_error.
std::string existing_file(const Context& c, const YAML::Node& node, const std::string& field) {
  const std::string path = (std::filesystem::path(c.base_directory) / node.Scalar()).string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    c.r.fail(node, field + ": cannot open '" + path + "'" + (ec ? " (" + ec.message() + ")" : ""));
  }
  return path;
}

// Longer maneuvers are refused rather than left to run for hours or exhaust memory.
constexpr double kMaxDurationS = 3600.0;

void check_duration(const Context& c, const YAML::Node& tr, double duration) {
  const YAML::Node at = tr["duration"] ? tr["duration"] : tr;
  if (!(duration > 0.0))
    c.r.fail(at, "trajectory.duration: must be positive, got " + detail::number_text(duration));
  if (duration > kMaxDurationS) {
    c.r.fail(at, "trajectory.duration: " + detail::number_text(duration) +
                     " s is longer than the 3600 s (one hour) a maneuver may last");
  }
}

DesiredTrajectoryPtr table_trajectory(const Context& c, const YAML::Node& tr, double& duration) {
  c.r.reject_unknown_keys(tr, {"kind", "duration", "file"}, "trajectory");
  const std::string path =
      existing_file(c, c.r.require(tr, "file", "trajectory.file"), "trajectory.file");
  const TrajectoryTable table = read_trajectory_table(path);
  const auto& t = table.time_s;
  if (!tr["duration"]) duration = t.back();
  return std::make_shared<trajectory::NorthEastDownTrajectory>(
      std::make_shared<trajectory::CubicSpline>(t, table.north_m),
      std::make_shared<trajectory::CubicSpline>(t, table.east_m),
      std::make_shared<trajectory::CubicSpline>(t, table.down_m), duration);
}

// A built-in kind's values from the file (each checked against its range; defaults for the
// rest), its duration and its own consistency check, reported at the blamed key.
trajectory::KindValues builtin_values(const Context& c, const YAML::Node& tr,
                                      const trajectory::TrajectoryKind& kind, double& duration) {
  std::vector<const char*> keys = {"kind"};
  for (const auto& p : kind.parameters) keys.push_back(p.key.c_str());
  c.r.reject_unknown_keys(tr, keys, "trajectory");
  trajectory::KindValues v = kind.defaults();
  for (const auto& p : kind.parameters) {
    const char* key = p.key.c_str();
    const std::string field = "trajectory." + p.key;
    if (!p.choices.empty()) {
      if (!tr[key]) continue;
      const std::string word = tr[key].Scalar();
      const auto found = std::find(p.choices.begin(), p.choices.end(), word);
      if (found == p.choices.end()) {
        std::string known;
        for (std::size_t i = 0; i < p.choices.size(); ++i) {
          known += (i == 0 ? "" : i + 1 == p.choices.size() ? " or " : ", ") + p.choices[i];
        }
        c.r.fail(tr[key], field + ": expected " + known + ", got '" + word + "'");
      }
      v.set(p.key, static_cast<double>(found - p.choices.begin()));
      continue;
    }
    using R = trajectory::KindParameter::Range;
    const double value =
        p.range == R::kPositive      ? optional_positive(c, tr, key, field, p.default_value)
        : p.range == R::kNonNegative ? optional_non_negative(c, tr, key, field, p.default_value)
                                     : optional_number(c, tr, key, field, p.default_value);
    v.set(p.key, value);
  }
  const auto blame = [&](const trajectory::KindProblem& problem) {
    const trajectory::KindParameter* p = kind.parameter(problem.key);
    c.r.fail_key(tr, problem.key.c_str(), "trajectory." + problem.key,
                 p ? detail::number_text(p->default_value) : "", problem.message);
  };
  duration = kind.duration_s(v);
  if (const auto problem = kind.check(v)) blame(*problem);
  check_duration(c, tr, duration);  // before the trajectory integrates over it
  return v;
}

// The `mte` section of an ADS-33 course: the standard (a file relative to the maneuver, else
// the shipped one) and the aircraft class (else the standard's Cargo/Utility entry for the
// task, then Scout/Attack, then the one for all classes).
void read_mte_section(const Context& c, const YAML::Node& root,
                      const trajectory::TrajectoryKind* kind, const trajectory::KindValues& v,
                      Maneuver& m) {
  const YAML::Node node = root["mte"];
  if (!kind || kind->mission_task.empty()) {
    if (node) {
      c.r.fail(node, "mte: trajectory.kind " + root["trajectory"]["kind"].Scalar() +
                         " is not a mission task element (the ads33_* kinds are)");
    }
    return;
  }
  MteSetup s;
  s.kind = kind;
  s.course_values = v;
  if (node) c.r.reject_unknown_keys(node, {"standard", "class"}, "mte");
  const std::string path = node && node["standard"]
                               ? existing_file(c, node["standard"], "mte.standard")
                               : default_mte_standard_path();
  try {
    s.standard = load_mte_standard_file(path);
  } catch (const InputError& e) {
    if (e.file() == c.r.file) throw;
    // A problem inside the standard: keep its own location, say where it was referenced.
    throw InputError(e.file(), e.line(), e.message() + " (mte.standard of " + c.r.file + ")");
  }
  if (node && node["class"]) {
    s.aircraft_class = node["class"].Scalar();
    if (s.aircraft_class != "cargo_utility" && s.aircraft_class != "scout_attack") {
      c.r.fail(node["class"],
               "mte.class: expected cargo_utility or scout_attack, got '" + s.aircraft_class + "'");
    }
  } else {
    s.aircraft_class = "all";
    for (const char* cls : {"scout_attack", "cargo_utility"}) {
      const auto* t = s.standard.find(s.mission_task(), cls);
      if (t && t->aircraft_class == cls) s.aircraft_class = cls;
    }
  }
  m.mte = std::move(s);
}

// given_model: the model the caller flies instead of model.builtin or model.file (which are
// then not read); the section's other keys apply to it.
void parse_model_section(const Context& c, const YAML::Node& node, const ModelSource* given_model,
                         Maneuver& m) {
  c.r.reject_unknown_keys(
      node, {"builtin", "file", "trim_speed", "interpolate", "control_rate_limits_deg_s"}, "model");
  if (node["builtin"] && node["file"]) c.r.fail(node, "model: give builtin or file, not both");
  try {
    if (given_model) {
      m.model = *given_model;
    } else if (node["file"]) {
      m.model = load_model_source_file(existing_file(c, node["file"], "model.file"));
    } else {
      const std::string name = node["builtin"] ? node["builtin"].Scalar() : "bo105";
      // The registry says why (unknown, no JSBSim adapter in this build, no such aircraft).
      const std::string problem = builtin_model_problem(name);
      if (!problem.empty()) c.r.fail(node["builtin"], "model.builtin: " + problem);
      m.model = load_builtin_source(name);
    }
  } catch (const InputError& e) {
    if (e.file() == c.r.file) throw;
    // A problem inside the model file: keep its own location, say where it was referenced.
    throw InputError(e.file(), e.line(), e.message() + " (model of " + c.r.file + ")");
  }
  if (node["control_rate_limits_deg_s"]) {  // the maneuver's own actuators: overrides the file's
    detail::control_rate_limits(c.r, node["control_rate_limits_deg_s"], m.model.limits(), "model.");
  }
  m.trim_speed_mps =
      optional_non_negative(c, node, "trim_speed", "model.trim_speed", m.trim_speed_mps);
  if (optional_bool(c, node, "interpolate", "model.interpolate", false)) {
    m.selection = model::ConditionSelection::kInterpolate;
  }
}

}  // namespace

namespace {

Maneuver parse_maneuver_document(const YAML::Node& root, const std::string& file_label,
                                 const std::string& base_directory,
                                 const ModelSource* given_model) {
  const Context c{detail::FieldReader{file_label}, base_directory};
  c.r.reject_unknown_keys(
      root,
      {"name", "model", "trajectory", "constraint", "environment", "solver", "output", "mte",
       "response_type"},
      "");

  Maneuver m;
  m.file = file_label;
  m.stem = std::filesystem::path(file_label).stem().string();
  m.name = root["name"] ? root["name"].Scalar() : m.stem;

  const YAML::Node model_node = root["model"] ? root["model"] : YAML::Node(YAML::NodeType::Map);
  parse_model_section(c, model_node, given_model, m);

  const YAML::Node tr = c.r.require(root, "trajectory", "trajectory");
  if (!tr.IsMap()) c.r.fail(tr, "trajectory: expected a mapping");
  const std::string kind = required_string(c, tr, "kind", "trajectory.kind");
  double duration = 0.0;
  const trajectory::TrajectoryKind* builtin = trajectory::find_builtin_kind(kind);
  trajectory::KindValues builtin_parameters;
  try {  // integrating R_N fails where the speed cannot contain the east and down rates
    if (kind == "expression") {
      duration =
          c.r.positive(c.r.require(tr, "duration", "trajectory.duration"), "trajectory.duration");
      check_duration(c, tr, duration);  // before sampling and integrating the expressions
      m.trajectory = expression_trajectory(c, tr, duration);
    } else if (kind == "table") {
      if (tr["duration"]) duration = c.r.positive(tr["duration"], "trajectory.duration");
      m.trajectory = table_trajectory(c, tr, duration);
    } else if (builtin) {
      builtin_parameters = builtin_values(c, tr, *builtin, duration);
      m.trajectory = builtin->build(builtin_parameters);
    } else {
      std::string known;
      for (const auto& k : trajectory::builtin_kinds()) known += k.name + ", ";
      c.r.fail(tr["kind"], "trajectory.kind: unknown kind '" + kind + "' (known: " + known +
                               "expression, table)");
    }
    check_duration(c, tr, duration);
    for (double t = 0.0; t <= duration + 1e-9; t += 0.05) m.trajectory->at(t);
  } catch (const trajectory::SpeedBelowRatesError& e) {
    // Only the kinds with a speed key can get here; the built-in ones default it.
    const trajectory::KindParameter* speed = builtin ? builtin->parameter("speed") : nullptr;
    c.r.fail_key(tr, "speed", "trajectory.speed",
                 speed ? detail::number_text(speed->default_value) : "", e.what());
  } catch (const std::domain_error& e) {
    c.r.fail(tr, std::string("trajectory: ") + e.what());
  }

  if (root["constraint"]) {
    const YAML::Node k = root["constraint"];
    c.r.reject_unknown_keys(k, {"sideslip_deg", "heading_deg"}, "constraint");
    if (k["sideslip_deg"] && k["heading_deg"])
      c.r.fail(k, "constraint: give sideslip_deg or heading_deg, not both");
    if (k["heading_deg"]) {
      m.constraint = {inverse::ExtraCondition::kHeading,
                      core::deg_to_rad(c.r.number(k["heading_deg"], "constraint.heading_deg"))};
    } else if (k["sideslip_deg"]) {
      m.constraint = {inverse::ExtraCondition::kSideslip,
                      core::deg_to_rad(c.r.number(k["sideslip_deg"], "constraint.sideslip_deg"))};
    }
  }
  if (builtin && builtin->heading_rad) {  // the course sets its own heading
    if (root["constraint"]) {
      c.r.fail(root["constraint"], "constraint: trajectory.kind " + builtin->name +
                                       " sets the heading itself (docs/mte.md); remove the "
                                       "constraint section");
    }
    m.constraint = {inverse::ExtraCondition::kHeading, 0.0,
                    builtin->heading_rad(builtin_parameters)};
  }
  if (m.constraint.kind == inverse::ExtraCondition::kHeading && builtin) {
    if (const auto problem = builtin->heading_problem(builtin_parameters)) {
      c.r.fail(root["constraint"]["heading_deg"], "constraint.heading_deg: " + *problem);
    }
  }
  detail::read_environment_section(c.r, root["environment"], m.solver.environment);
  detail::check_environment_along_path(c.r, root["environment"], m.solver.environment,
                                       *m.trajectory);
  detail::read_solver_section(c.r, root["solver"], m.solver);
  detail::check_solver_options(c.r, root, m.solver, duration);
  const std::string trim_speed_problem = m.model.trim_speed_problem(
      m.aerodynamics_speed_mps(), m.trim_speed_mps >= 0.0, m.initial_airspeed_mps(), m.selection);
  if (!trim_speed_problem.empty()) {
    const YAML::Node at = model_node["trim_speed"] ? model_node["trim_speed"]
                          : root["model"]          ? root["model"]
                                                   : root;
    c.r.fail(at, "model.trim_speed: " + trim_speed_problem);
  }
  if (!m.solver.environment.is_calm_standard()) {
    if (const auto problem = environment_problem(make_any_model(m), m.solver.environment))
      c.r.fail(root["environment"], "environment: " + *problem + " (model " + m.model.name() + ")");
  }
  read_mte_section(c, root, builtin, builtin_parameters, m);
  if (root["response_type"])
    m.response_type = detail::read_response_type_section(c.r, root["response_type"]);
  if (root["output"]) {
    c.r.reject_unknown_keys(root["output"], {"csv"}, "output");
    if (root["output"]["csv"]) m.csv_path = root["output"]["csv"].Scalar();
  }
  return m;
}

}  // namespace

Maneuver parse_maneuver(const std::string& yaml_text, const std::string& file_label,
                        const std::string& base_directory) {
  return detail::with_yaml_errors_located(file_label, [&] {
    return parse_maneuver_document(detail::load_document(yaml_text, file_label), file_label,
                                   base_directory, nullptr);
  });
}

namespace {
// The document with the first `count` overrides applied; an override that cannot be applied
// is an InputError naming it.
YAML::Node document_with_overrides(const std::string& yaml_text, const std::string& file_label,
                                   const std::vector<Override>& overrides, std::size_t count) {
  YAML::Node root = detail::load_document(yaml_text, file_label);
  for (std::size_t i = 0; i < count; ++i) {
    try {
      detail::set_dotted_key(root, overrides[i].key, overrides[i].value_yaml);
    } catch (const std::invalid_argument& e) {
      throw InputError(file_label, 0, override_text(overrides[i]) + ": " + e.what());
    }
  }
  return root;
}
}  // namespace

std::string override_text(const Override& o) { return "override " + o.key + "=" + o.value_yaml; }

Maneuver parse_maneuver(const std::string& yaml_text, const std::string& file_label,
                        const std::string& base_directory, const std::vector<Override>& overrides,
                        const ModelSource* given_model) {
  auto parse_with = [&](std::size_t count) {
    return detail::with_yaml_errors_located(file_label, [&] {
      return parse_maneuver_document(
          document_with_overrides(yaml_text, file_label, overrides, count), file_label,
          base_directory, given_model);
    });
  };
  if (overrides.empty()) return parse_with(0);
  try {
    return parse_with(overrides.size());
  } catch (const InputError&) {
    // Which override made it fail? The file alone reports its own error at its own line;
    // otherwise the first override whose addition fails is named (an overridden node has no
    // line in the file).
    parse_with(0);
    for (std::size_t k = 1; k <= overrides.size(); ++k) {
      try {
        parse_with(k);
      } catch (const InputError& e) {
        if (e.message().rfind("override ", 0) == 0) throw;
        throw InputError(file_label, 0, override_text(overrides[k - 1]) + ": " + e.message());
      }
    }
    throw;  // not reached: the parse with every override failed
  }
}

Maneuver load_maneuver_file(const std::string& path) { return load_maneuver_file(path, {}); }

Maneuver load_maneuver_file(const std::string& path, const std::vector<Override>& overrides) {
  return parse_maneuver(read_text_file(path, "maneuver file"), path,
                        std::filesystem::path(path).parent_path().string(), overrides);
}

}  // namespace tss::io
