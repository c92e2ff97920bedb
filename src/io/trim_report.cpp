// Trim and trim analysis as JSON (the command's --json and the Python package).
#include "tss/io/trim_report.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "environment_section.hpp"
#include "text_file.hpp"
#include "trim_air.hpp"
#include "tss/core/units.hpp"
#include "tss/environment/air_field.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/model_registry.hpp"
#include "tss/models/compiled_models.hpp"  // trim and analysis compiled once

namespace tss::io {

namespace {

// What only the model knows about its trim (its plug-in's trim_details), at each dotted path.
template <typename Model>
void add_trim_details(const Model& m, const model::StateOf<Model>& x, const core::Control& u,
                      const env::LocalAir* air, nlohmann::json& j) {
  using Plugin = typename detail::PluginOfModel<Model, ModelPlugins>::type;
  for (const ReportValue& v : Plugin::trim_details(m, x, u, air)) {
    std::string pointer = "/" + v.path;
    for (char& c : pointer)
      if (c == '.') c = '/';
    j[nlohmann::json::json_pointer(pointer)] = v.value;
  }
}

nlohmann::json air_json(const env::LocalAir& a) {
  return {{"density_kgpm3", a.air.density_kgpm3},
          {"density_ratio", a.air.density_ratio},
          {"temperature_K", a.air.temperature_K},
          {"wind_NED_mps", {a.wind_I_mps(0), a.wind_I_mps(1), a.wind_I_mps(2)}},
          {"height_above_ground_m", std::isfinite(a.height_above_ground_m)
                                        ? nlohmann::json(a.height_above_ground_m)
                                        : nlohmann::json(nullptr)},
          {"ground_effect", a.ground_effect}};
}

template <typename Model>
JsonReport trim_json(const Model& m, double speed_mps, const env::Environment& environment) {
  model::TrimRequest request{.speed_mps = speed_mps, .air = detail::trim_air(m, environment)};
  if (request.airspeed_mps() < 1.0) request.condition = core::ExtraCondition::kHeading;
  model::BasicTrimResult<Model::kStateSize> t;
  try {
    t = model::trim(m, request);
  } catch (const std::exception& failure) {  // a function model's own failure
    nlohmann::json j;
    j["model"] = m.name();
    j["speed_mps"] = speed_mps;
    j["status"] = std::string(core::to_string(core::SolverStatus::kAborted));
    j["message"] = failure.what();
    return {j.dump(2), false};
  }
  const bool converged = t.status == core::SolverStatus::kConverged;
  const env::LocalAir* air = request.air ? &*request.air : nullptr;
  const auto poles = model::eigenvalues(model::linearize(m, t.state, t.control, 1e-6, air).A);
  nlohmann::json j;
  j["model"] = m.name();
  j["speed_mps"] = speed_mps;
  j["status"] = std::string(core::to_string(t.status));
  j["iterations"] = t.iterations;
  j["residual"] = t.residual_norm;
  j["attitude_deg"] = {{"phi", core::rad_to_deg(t.state(core::kPhi))},
                       {"theta", core::rad_to_deg(t.state(core::kTheta))},
                       {"psi", core::rad_to_deg(t.state(core::kPsi))}};
  // Each control in the model's unit ("value", "unit"); angles also as "rad" and "deg".
  const model::ControlUnit unit = m.limits().unit;
  j["control_unit"] = model::to_string(unit);
  for (int i = 0; i < core::kControlSize; ++i) {
    nlohmann::json c = {{"value", t.control(i)},
                        {"unit", model::to_string(unit)},
                        {"fraction", m.limits().fraction(i, t.control(i))}};
    if (unit == model::ControlUnit::kRadian) {
      c["rad"] = t.control(i);
      c["deg"] = core::rad_to_deg(t.control(i));
    }
    j["controls"][std::string(core::kControlNames[i])] = c;
  }
  // The model's own states after the 12 rigid-body ones (rotor, inflow, lags), as trimmed.
  j["internal_states"] = nlohmann::json::array();
  for (int i = core::kRigidBodyStateSize; i < Model::kStateSize; ++i)
    j["internal_states"].push_back(t.state(i));
  for (int i = 0; i < poles.size(); ++i) j["poles"].push_back({poles(i).real(), poles(i).imag()});
  if (converged) add_trim_details(m, t.state, t.control, air, j);
  if (air) j["environment"] = air_json(*air);
  return {j.dump(2), converged};
}

nlohmann::json modes_json(const std::vector<analysis::Mode>& modes) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& m : modes) {
    list.push_back({{"real", m.value.real()},
                    {"imag", m.value.imag()},
                    {"zero", m.is_zero},
                    {"damping", m.is_zero ? nlohmann::json(nullptr) : nlohmann::json(m.damping)},
                    {"frequency_rad_s", m.frequency_rad_s},
                    {"period_s", std::isinf(m.period_s) ? nlohmann::json(nullptr)
                                                        : nlohmann::json(m.period_s)}});
  }
  return list;
}

}  // namespace

ModelSource load_named_model(const std::string& name_or_file) {
  // A built-in name the build cannot load (jsbsim:NAME): the registry says why.
  if (names_builtin_model(name_or_file)) return load_builtin_source(name_or_file);
  return load_model_source_file(name_or_file);
}

JsonReport trim_report(const ModelSource& source, double speed_mps,
                       model::ConditionSelection selection, const env::Environment& environment) {
  const double table_speed = detail::table_speed_mps(speed_mps, environment);
  return std::visit([&](const auto& m) { return trim_json(m, speed_mps, environment); },
                    make_any_model(source, table_speed, selection));
}

namespace {
EnvironmentFile parse_environment_file(const std::string& yaml_text,
                                       const std::string& file_label) {
  return detail::with_yaml_errors_located(file_label, [&] {
    const YAML::Node root = detail::load_document(yaml_text, file_label);
    const detail::FieldReader r{file_label};
    if (!root["environment"]) r.fail(root, "no environment section in the file");
    EnvironmentFile file{{}, file_label, detail::line_of(root["environment"])};
    detail::read_environment_section(r, root["environment"], file.environment);
    return file;
  });
}
}  // namespace

env::Environment parse_environment(const std::string& yaml_text, const std::string& file_label) {
  return parse_environment_file(yaml_text, file_label).environment;
}

EnvironmentFile read_environment_file(const std::string& path) {
  return parse_environment_file(read_text_file(path, "environment file"), path);
}

env::Environment load_environment_file(const std::string& path) {
  return read_environment_file(path).environment;
}

namespace {
// The analysis of `source` at V in `e`; heading: outputs with heading, not sideslip.
JsonReport analysis_json(const ModelSource& source, double V, bool heading,
                         const env::Environment& e) {
  const io::AnyModel any = make_any_model(source, detail::table_speed_mps(V, e));
  const auto air = std::visit([&](const auto& model) { return detail::trim_air(model, e); }, any);
  const model::TrimRequest request{.speed_mps = V, .air = air};
  if (!heading && request.airspeed_mps() < 1.0) heading = true;  // sideslip undefined at hover
  const auto extra =
      heading ? inverse::ExtraCondition::kHeading : inverse::ExtraCondition::kSideslip;
  nlohmann::json j;
  j["model"] = source.name();
  j["speed_mps"] = V;
  analysis::TrimAnalysis a;
  try {
    a = std::visit([&](const auto& model) { return analysis::analyze_trim(model, request, extra); },
                   any);
  } catch (const std::exception& failure) {  // a function model's own failure
    j["trim"] = {{"status", std::string(core::to_string(core::SolverStatus::kAborted))},
                 {"message", failure.what()}};
    return {j.dump(2), false};
  }
  j["trim"] = {
      {"status", std::string(core::to_string(a.trim.status))},
      {"residual", a.trim.residual_norm},
      {"phi_deg", core::rad_to_deg(a.trim.state(core::kPhi))},
      {"theta_deg", core::rad_to_deg(a.trim.state(core::kTheta))},
      {"psi_deg", core::rad_to_deg(a.trim.state(core::kPsi))},
      {"controls", {a.trim.control(0), a.trim.control(1), a.trim.control(2), a.trim.control(3)}}};
  j["outputs"] = heading ? "R_N, R_E, R_D, psi" : "R_N, R_E, R_D, beta";
  j["poles"] = modes_json(a.poles);
  j["transmission_zeros"] = modes_json(a.zeros);
  if (air) j["environment"] = air_json(*air);
  return {j.dump(2), a.trim.status == core::SolverStatus::kConverged};
}
}  // namespace

JsonReport analysis_report(const std::string& target, double speed_mps, bool heading,
                           const env::Environment& environment) {
  env::Environment e = environment;
  ModelSource source;
  double default_speed = core::knots_to_mps(60.0);
  if (is_builtin_model(target) || is_model_source_file(target)) {
    source = load_named_model(target);
  } else {
    const Maneuver m = load_maneuver_file(target);
    source = m.model;
    if (environment.is_calm_standard()) e = m.solver.environment;
    default_speed = m.trajectory->at(0.0).velocity.norm();  // over the ground
    heading = heading || m.constraint.kind == inverse::ExtraCondition::kHeading;
  }
  return analysis_json(source, speed_mps >= 0.0 ? speed_mps : default_speed, heading, e);
}

JsonReport analysis_report(const ModelSource& source, double speed_mps, bool heading,
                           const env::Environment& environment) {
  return analysis_json(source, speed_mps >= 0.0 ? speed_mps : core::knots_to_mps(60.0), heading,
                       environment);
}

}  // namespace tss::io
