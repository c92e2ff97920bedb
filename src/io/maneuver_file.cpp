// Maneuver YAML -> io::Maneuver. Every key is checked; unknown keys are errors.
#include "tss/io/maneuver_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "control_limits_field.hpp"
#include "text_file.hpp"
#include "trajectory_table.hpp"
#include "tss/core/units.hpp"
#include "tss/io/model_file.hpp"
#include "tss/trajectory/component_trajectories.hpp"
#include "tss/trajectory/cubic_spline.hpp"
#include "tss/trajectory/expression_function.hpp"
#include "tss/trajectory/maneuvers.hpp"
#include "yaml_fields.hpp"
#include "yaml_overrides.hpp"

namespace tss::io {

double Maneuver::aerodynamics_speed_mps() const {
  return trim_speed_mps >= 0.0 ? trim_speed_mps : trajectory->at(0.0).velocity.norm();
}

model::LinearAeroModel make_model(const Maneuver& m) {
  if (m.nonlinear) {
    throw std::invalid_argument(m.file + ": the maneuver's model is nonlinear (" +
                                m.nonlinear->configuration.name + "): use make_any_model");
  }
  return model::make_model(m.helicopter, m.aerodynamics_speed_mps(), m.selection);
}

AnyModel make_any_model(const Maneuver& m) {
  if (m.nonlinear) {
    ModelSource source;
    source.nonlinear = m.nonlinear;
    return io::make_any_model(source, m.aerodynamics_speed_mps());
  }
  return make_model(m);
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
// One of a fixed set of words, each naming a value: `solver.predictor: expected helix or rk4,
// got 'x'` otherwise.
template <typename T>
T choice(const Context& c, const YAML::Node& map, const char* key, const std::string& field,
         std::initializer_list<std::pair<const char*, T>> options, T fallback) {
  if (!map[key]) return fallback;
  const std::string word = map[key].Scalar();
  std::string known;
  std::size_t i = 0;
  for (const auto& [name, value] : options) {
    if (word == name) return value;
    known += (i == 0 ? "" : i + 1 == options.size() ? " or " : ", ") + std::string(name);
    ++i;
  }
  c.r.fail(map[key], field + ": expected " + known + ", got '" + word + "'");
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

// A built-in maneuver's parts must fit in its duration and start at or after t = 0: otherwise
// the file would fly half a hop, or start trimmed in the middle of one.
void check_parts_fit(const Context& c, const YAML::Node& tr, double duration, double start,
                     double part, const char* part_key, double default_duration) {
  if (start < 0.0) {
    c.r.fail_key(tr, "start", "trajectory.start", "",
                 "must not be negative, got " + detail::number_text(start) + " s");
  }
  if (start + part > duration + 1e-9) {
    c.r.fail_key(tr, "duration", "trajectory.duration", detail::number_text(default_duration),
                 detail::number_text(duration) + " s is shorter than start + " + part_key + " = " +
                     detail::number_text(start + part) + " s: the maneuver would be cut off");
  }
}

DesiredTrajectoryPtr builtin_trajectory(const Context& c, const YAML::Node& tr,
                                        const std::string& kind, double& duration) {
  auto num = [&](const char* key, double fallback) {
    return optional_number(c, tr, key, std::string("trajectory.") + key, fallback);
  };
  auto pos = [&](const char* key, double fallback) {
    return optional_positive(c, tr, key, std::string("trajectory.") + key, fallback);
  };
  if (kind == "hurdle_hop") {
    c.r.reject_unknown_keys(
        tr, {"kind", "duration", "speed", "height", "start", "hop_duration", "altitude"},
        "trajectory");
    trajectory::HurdleHop m;
    m.duration_s = pos("duration", m.duration_s);
    m.speed_mps = pos("speed", m.speed_mps);
    m.height_m = num("height", m.height_m);
    m.start_s = num("start", m.start_s);
    m.hop_duration_s = pos("hop_duration", m.hop_duration_s);
    m.altitude_m = num("altitude", m.altitude_m);
    duration = m.duration_s;
    check_duration(c, tr, duration);  // before the trajectory integrates over it
    check_parts_fit(c, tr, duration, m.start_s, m.hop_duration_s, "hop_duration",
                    trajectory::HurdleHop{}.duration_s);
    return trajectory::make_trajectory(m);
  }
  if (kind == "slalom") {
    c.r.reject_unknown_keys(
        tr, {"kind", "duration", "speed", "lateral_scale", "start", "slalom_duration", "altitude"},
        "trajectory");
    trajectory::Slalom m;
    m.duration_s = pos("duration", m.duration_s);
    m.speed_mps = pos("speed", m.speed_mps);
    m.lateral_scale = num("lateral_scale", m.lateral_scale);
    m.start_s = num("start", m.start_s);
    m.slalom_duration_s = pos("slalom_duration", m.slalom_duration_s);
    m.altitude_m = num("altitude", m.altitude_m);
    duration = m.duration_s;
    check_duration(c, tr, duration);  // before the trajectory integrates over it
    check_parts_fit(c, tr, duration, m.start_s, m.slalom_duration_s, "slalom_duration",
                    trajectory::Slalom{}.duration_s);
    return trajectory::make_trajectory(m);
  }
  if (kind == "side_step") {
    c.r.reject_unknown_keys(
        tr, {"kind", "duration", "distance", "start", "step_duration", "altitude"}, "trajectory");
    trajectory::SideStep m;
    m.duration_s = pos("duration", m.duration_s);
    m.distance_m = num("distance", m.distance_m);
    m.start_s = num("start", m.start_s);
    m.step_duration_s = pos("step_duration", m.step_duration_s);
    m.altitude_m = num("altitude", m.altitude_m);
    duration = m.duration_s;
    check_duration(c, tr, duration);  // before the trajectory integrates over it
    check_parts_fit(c, tr, duration, m.start_s, m.step_duration_s, "step_duration",
                    trajectory::SideStep{}.duration_s);
    return trajectory::make_trajectory(m);
  }
  // turn
  c.r.reject_unknown_keys(tr,
                          {"kind", "direction", "initial_speed", "final_speed", "turn_angle_deg",
                           "start", "turn_duration", "settle", "altitude"},
                          "trajectory");
  trajectory::Turn m;
  if (tr["direction"]) {
    const std::string dir = tr["direction"].Scalar();
    if (dir != "left" && dir != "right")
      c.r.fail(tr["direction"], "trajectory.direction: expected left or right, got '" + dir + "'");
    m.direction =
        dir == "left" ? trajectory::Turn::Direction::kLeft : trajectory::Turn::Direction::kRight;
  }
  m.initial_speed_mps = pos("initial_speed", m.initial_speed_mps);
  m.final_speed_mps = pos("final_speed", m.final_speed_mps);
  m.turn_angle_deg = num("turn_angle_deg", m.turn_angle_deg);
  m.start_s = num("start", m.start_s);
  m.turn_duration_s = pos("turn_duration", m.turn_duration_s);
  m.settle_s = num("settle", m.settle_s);
  m.altitude_m = num("altitude", m.altitude_m);
  if (m.start_s < 0.0)
    c.r.fail_key(tr, "start", "trajectory.start", "",
                 "must not be negative, got " + detail::number_text(m.start_s) + " s");
  if (m.settle_s < 0.0)
    c.r.fail_key(tr, "settle", "trajectory.settle", "",
                 "must not be negative, got " + detail::number_text(m.settle_s) + " s");
  duration = m.duration_s();  // start + turn_duration + settle
  check_duration(c, tr, duration);
  return trajectory::make_trajectory(m);
}

void parse_model_section(const Context& c, const YAML::Node& node, Maneuver& m) {
  c.r.reject_unknown_keys(
      node, {"builtin", "file", "trim_speed", "interpolate", "control_rate_limits_deg_s"}, "model");
  if (node["builtin"] && node["file"]) c.r.fail(node, "model: give builtin or file, not both");
  try {
    if (node["file"]) {
      const std::string path = existing_file(c, node["file"], "model.file");
      if (is_helisim_file(path)) {
        m.nonlinear = load_helisim_file(path);
      } else {
        m.helicopter = load_model_file(path);
      }
    } else {
      const std::string name = node["builtin"] ? node["builtin"].Scalar() : "bo105";
      const auto names = builtin_model_names();
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        c.r.fail(node["builtin"], "model.builtin: unknown model '" + name +
                                      "' (known: " + builtin_model_list() + ")");
      }
      if (is_nonlinear_builtin(name)) {
        m.nonlinear = load_builtin_helisim(name);
      } else {
        m.helicopter = load_builtin_model(name);
      }
    }
  } catch (const InputError& e) {
    if (e.file() == c.r.file) throw;
    // A problem inside the model file: keep its own location, say where it was referenced.
    throw InputError(e.file(), e.line(), e.message() + " (model of " + c.r.file + ")");
  }
  if (node["control_rate_limits_deg_s"]) {  // the maneuver's own actuators: overrides the file's
    model::ControlLimits& limits =
        m.nonlinear ? m.nonlinear->configuration.limits : m.helicopter.limits;
    detail::control_rate_limits(c.r, node["control_rate_limits_deg_s"], limits, "model.");
  }
  m.trim_speed_mps =
      optional_non_negative(c, node, "trim_speed", "model.trim_speed", m.trim_speed_mps);
  if (optional_bool(c, node, "interpolate", "model.interpolate", false)) {
    m.selection = model::ConditionSelection::kInterpolate;
  }
}

void parse_solver_section(const Context& c, const YAML::Node& s, Maneuver& m) {
  c.r.reject_unknown_keys(s,
                          {"method",
                           "slow_step",
                           "fast_intervals",
                           "integration_step",
                           "lo_delay",
                           "drift_correction",
                           "drift_bandwidth",
                           "predictor",
                           "neglect_fast_control_forces",
                           "attitude_filter_frequency",
                           "attitude_filter_damping",
                           "attitude_filter_lead",
                           "fast_rate_time",
                           "integrator",
                           "jacobian_update",
                           "lo_solver",
                           "saturation",
                           "saturation_extra_weight",
                           "saturation_attitude_rate",
                           "saturation_rate_time",
                           "saturation_horizon"},
                          "solver");
  auto& o = m.solver.tss;
  m.solver.method =
      choice(c, s, "method", "solver.method",
             {{"tss", Method::kTss}, {"lo", Method::kLo}, {"integration", Method::kIntegration}},
             m.solver.method);
  o.slow_step_s = optional_positive(c, s, "slow_step", "solver.slow_step", o.slow_step_s);
  if (s["fast_intervals"]) {
    const double n = c.r.number(s["fast_intervals"], "solver.fast_intervals");
    if (!(n >= 1.0) || n != std::floor(n) || n > 1000) {
      c.r.fail(s["fast_intervals"], "solver.fast_intervals: must be a positive integer, got " +
                                        s["fast_intervals"].Scalar());
    }
    o.fast_intervals = static_cast<int>(n);
  }
  o.integration_step_s =
      optional_positive(c, s, "integration_step", "solver.integration_step", o.integration_step_s);
  m.solver.lo_delay_s = optional_positive(c, s, "lo_delay", "solver.lo_delay", m.solver.lo_delay_s);
  o.drift_correction =
      optional_bool(c, s, "drift_correction", "solver.drift_correction", o.drift_correction);
  o.drift_bandwidth_rad_s =
      optional_positive(c, s, "drift_bandwidth", "solver.drift_bandwidth", o.drift_bandwidth_rad_s);
  o.neglect_fast_control_forces =
      optional_bool(c, s, "neglect_fast_control_forces", "solver.neglect_fast_control_forces",
                    o.neglect_fast_control_forces);
  o.attitude_filter_frequency_rad_s =
      optional_positive(c, s, "attitude_filter_frequency", "solver.attitude_filter_frequency",
                        o.attitude_filter_frequency_rad_s);
  o.attitude_filter_damping = optional_positive(
      c, s, "attitude_filter_damping", "solver.attitude_filter_damping", o.attitude_filter_damping);
  o.attitude_filter_lead = optional_bool(c, s, "attitude_filter_lead",
                                         "solver.attitude_filter_lead", o.attitude_filter_lead);
  o.jacobian_update = choice(c, s, "jacobian_update", "solver.jacobian_update",
                             {{"carried", numerics::JacobianUpdate::kCarried},
                              {"fresh", numerics::JacobianUpdate::kFresh}},
                             o.jacobian_update);
  o.fast_rate_time_s =
      optional_non_negative(c, s, "fast_rate_time", "solver.fast_rate_time", o.fast_rate_time_s);
  m.solver.lo_solver = choice(c, s, "lo_solver", "solver.lo_solver",
                              {{"newton", inverse::LoOptions::StepSolver::kNewton},
                               {"slsqp", inverse::LoOptions::StepSolver::kSlsqp}},
                              m.solver.lo_solver);
  o.saturation =
      choice(c, s, "saturation", "solver.saturation",
             {{"stop", inverse::SaturationMode::kStop}, {"hold", inverse::SaturationMode::kHold}},
             o.saturation);
  o.saturation_extra_weight_m_per_rad =
      optional_positive(c, s, "saturation_extra_weight", "solver.saturation_extra_weight",
                        o.saturation_extra_weight_m_per_rad);
  o.saturation_attitude_rate_rad_s = core::deg_to_rad(
      optional_positive(c, s, "saturation_attitude_rate", "solver.saturation_attitude_rate",
                        core::rad_to_deg(o.saturation_attitude_rate_rad_s)));
  o.saturation_rate_time_s = optional_non_negative(
      c, s, "saturation_rate_time", "solver.saturation_rate_time", o.saturation_rate_time_s);
  o.saturation_horizon_s = optional_non_negative(
      c, s, "saturation_horizon", "solver.saturation_horizon", o.saturation_horizon_s);
  o.predictor = choice(
      c, s, "predictor", "solver.predictor",
      {{"helix", inverse::SlowPredictor::kCubicHelix}, {"rk4", inverse::SlowPredictor::kRk4}},
      o.predictor);
  o.verification_integrator =
      choice(c, s, "integrator", "solver.integrator",
             {{"rk4", sim::Integrator::kRk4}, {"cvode", sim::Integrator::kCvode}},
             o.verification_integrator);
  if (!o.integration_step_divides_fast_step()) {
    const YAML::Node at = s["integration_step"] ? s["integration_step"] : s;
    c.r.fail(at, "solver.integration_step: " + detail::number_text(o.integration_step_s) +
                     " s must divide delta_t = slow_step / fast_intervals = " +
                     detail::number_text(o.fast_step_s()) + " s (at most 10^6 steps)");
  }
  std::string why;
  if (!o.is_valid(&why)) c.r.fail(s, "solver: " + why);
}

}  // namespace

namespace {

Maneuver parse_maneuver_document(const YAML::Node& root, const std::string& file_label,
                                 const std::string& base_directory) {
  const Context c{detail::FieldReader{file_label}, base_directory};
  c.r.reject_unknown_keys(root, {"name", "model", "trajectory", "constraint", "solver", "output"},
                          "");

  Maneuver m;
  m.file = file_label;
  m.stem = std::filesystem::path(file_label).stem().string();
  m.name = root["name"] ? root["name"].Scalar() : m.stem;

  const YAML::Node model_node = root["model"] ? root["model"] : YAML::Node(YAML::NodeType::Map);
  parse_model_section(c, model_node, m);

  const YAML::Node tr = c.r.require(root, "trajectory", "trajectory");
  if (!tr.IsMap()) c.r.fail(tr, "trajectory: expected a mapping");
  const std::string kind = required_string(c, tr, "kind", "trajectory.kind");
  double duration = 0.0;
  try {  // integrating R_N fails where the speed cannot contain the east and down rates
    if (kind == "expression") {
      duration =
          c.r.positive(c.r.require(tr, "duration", "trajectory.duration"), "trajectory.duration");
      check_duration(c, tr, duration);  // before sampling and integrating the expressions
      m.trajectory = expression_trajectory(c, tr, duration);
    } else if (kind == "table") {
      if (tr["duration"]) duration = c.r.positive(tr["duration"], "trajectory.duration");
      m.trajectory = table_trajectory(c, tr, duration);
    } else if (kind == "hurdle_hop" || kind == "slalom" || kind == "side_step" || kind == "turn") {
      m.trajectory = builtin_trajectory(c, tr, kind, duration);
    } else {
      c.r.fail(tr["kind"], "trajectory.kind: unknown kind '" + kind +
                               "' (known: hurdle_hop, slalom, side_step, turn, expression, table)");
    }
    check_duration(c, tr, duration);
    for (double t = 0.0; t <= duration + 1e-9; t += 0.05) m.trajectory->at(t);
  } catch (const trajectory::SpeedBelowRatesError& e) {
    // Only the kinds with a speed key can get here; the built-in ones default it.
    const double default_speed =
        kind == "slalom" ? trajectory::Slalom{}.speed_mps : trajectory::HurdleHop{}.speed_mps;
    c.r.fail_key(tr, "speed", "trajectory.speed", detail::number_text(default_speed), e.what());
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
  if (m.constraint.kind == inverse::ExtraCondition::kHeading && kind == "turn") {
    // A turn's heading follows its track: a fixed heading would be a flat turn in sideslip.
    const double angle = tr["turn_angle_deg"]
                             ? c.r.number(tr["turn_angle_deg"], "trajectory.turn_angle_deg")
                             : trajectory::Turn{}.turn_angle_deg;
    if (angle != 0.0) {
      c.r.fail(
          root["constraint"]["heading_deg"],
          "constraint.heading_deg: a turn of " + detail::number_text(angle) +
              " deg cannot hold its heading; constrain the sideslip (constraint.sideslip_deg)");
    }
  }
  if (root["solver"]) parse_solver_section(c, root["solver"], m);
  // Memory and time grow with the number of RK4 steps; refuse what would not finish.
  constexpr double kMaxIntegrationSteps = 1e6;
  if (duration / m.solver.tss.integration_step_s > kMaxIntegrationSteps) {
    const YAML::Node solver = root["solver"];
    const YAML::Node at = solver && solver["integration_step"] ? solver["integration_step"]
                          : solver                             ? solver
                                                               : root;
    c.r.fail(at,
             "solver.integration_step: " + detail::number_text(m.solver.tss.integration_step_s) +
                 " s makes " + detail::number_text(duration / m.solver.tss.integration_step_s) +
                 " RK4 steps over the maneuver (at most 10^6)");
  }
  if (std::string why; !m.solver.is_valid(&why)) {
    // The look-ahead must be a whole number of integration steps (LO only).
    const YAML::Node solver = root["solver"];
    const YAML::Node at = solver && solver["lo_delay"] ? solver["lo_delay"]
                          : solver                     ? solver
                                                       : root;
    c.r.fail(at, "solver.lo_delay: " + detail::number_text(m.solver.lo_delay_s) +
                     " s must be a multiple of solver.integration_step = " +
                     detail::number_text(m.solver.tss.integration_step_s) +
                     " s and at least delta_t (" + why + ")");
  }
  // The linear aerodynamics hold near their reference: more than one table step (20 kt) away
  // from the initial speed, the helicopter would start where they do not apply.
  if (m.trim_speed_mps >= 0.0 && !m.nonlinear) {
    const double V0 = m.trajectory->at(0.0).velocity.norm();
    if (std::abs(m.trim_speed_mps - V0) > core::knots_to_mps(20.0)) {
      c.r.fail(model_node["trim_speed"],
               "model.trim_speed: " + detail::number_text(m.trim_speed_mps) +
                   " m/s is more than 20 kt (one table step) from the trajectory's initial speed " +
                   detail::number_text(V0) + " m/s: the linear aerodynamics would not hold there");
    }
  }
  try {  // the aerodynamics must exist at the trim speed (interpolation stays in the tables)
    if (!m.nonlinear)
      model::select_condition(m.helicopter, m.aerodynamics_speed_mps(), m.selection);
  } catch (const std::invalid_argument& e) {
    const YAML::Node at = model_node["trim_speed"] ? model_node["trim_speed"]
                          : root["model"]          ? root["model"]
                                                   : root;
    c.r.fail(at, std::string("model.trim_speed: ") + e.what());
  }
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
                                   base_directory);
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
                        const std::string& base_directory, const std::vector<Override>& overrides) {
  auto parse_with = [&](std::size_t count) {
    return detail::with_yaml_errors_located(file_label, [&] {
      return parse_maneuver_document(
          document_with_overrides(yaml_text, file_label, overrides, count), file_label,
          base_directory);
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

Maneuver load_maneuver_file(const std::string& path) {
  return parse_maneuver(read_text_file(path, "maneuver file"), path,
                        std::filesystem::path(path).parent_path().string());
}

}  // namespace tss::io
