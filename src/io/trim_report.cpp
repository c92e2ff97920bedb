// Trim and trim analysis as JSON (the command's --json and the Python package).
#include "tss/io/trim_report.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "tss/core/units.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/model_registry.hpp"
#include "tss/models/compiled_models.hpp"  // trim and analysis compiled once

namespace tss::io {

namespace {

// What only the model knows about its trim (its plug-in's trim_details), at each dotted path.
template <typename Model>
void add_trim_details(const Model& m, const model::StateOf<Model>& x, const core::Control& u,
                      nlohmann::json& j) {
  using Plugin = typename detail::PluginOfModel<Model, ModelPlugins>::type;
  for (const ReportValue& v : Plugin::trim_details(m, x, u)) {
    std::string pointer = "/" + v.path;
    for (char& c : pointer)
      if (c == '.') c = '/';
    j[nlohmann::json::json_pointer(pointer)] = v.value;
  }
}

template <typename Model>
JsonReport trim_json(const Model& m, double speed_mps) {
  model::TrimRequest request{.speed_mps = speed_mps};
  if (speed_mps < 1.0) request.condition = core::ExtraCondition::kHeading;
  const auto t = model::trim(m, request);
  const bool converged = t.status == core::SolverStatus::kConverged;
  const auto poles = model::eigenvalues(model::linearize(m, t.state, t.control).A);
  nlohmann::json j;
  j["model"] = m.name();
  j["speed_mps"] = speed_mps;
  j["status"] = std::string(core::to_string(t.status));
  j["iterations"] = t.iterations;
  j["residual"] = t.residual_norm;
  j["attitude_deg"] = {{"phi", core::rad_to_deg(t.state(core::kPhi))},
                       {"theta", core::rad_to_deg(t.state(core::kTheta))},
                       {"psi", core::rad_to_deg(t.state(core::kPsi))}};
  for (int i = 0; i < core::kControlSize; ++i) {
    j["controls"][std::string(core::kControlNames[i])] = {
        {"rad", t.control(i)},
        {"deg", core::rad_to_deg(t.control(i))},
        {"fraction", m.limits().fraction(i, t.control(i))}};
  }
  for (int i = 0; i < poles.size(); ++i) j["poles"].push_back({poles(i).real(), poles(i).imag()});
  if (converged) add_trim_details(m, t.state, t.control, j);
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
  if (is_builtin_model(name_or_file)) return load_builtin_source(name_or_file);
  return load_model_source_file(name_or_file);
}

JsonReport trim_report(const ModelSource& source, double speed_mps,
                       model::ConditionSelection selection) {
  return std::visit([&](const auto& m) { return trim_json(m, speed_mps); },
                    make_any_model(source, speed_mps, selection));
}

JsonReport analysis_report(const std::string& target, double speed_mps, bool heading) {
  ModelSource source;
  double default_speed = core::knots_to_mps(60.0);
  if (is_builtin_model(target) || is_model_source_file(target)) {
    source = load_named_model(target);
  } else {
    const Maneuver m = load_maneuver_file(target);
    source = m.model;
    default_speed = m.trajectory->at(0.0).velocity.norm();
    heading = heading || m.constraint.kind == inverse::ExtraCondition::kHeading;
  }
  const double V = speed_mps >= 0.0 ? speed_mps : default_speed;
  if (!heading && V < 1.0) heading = true;  // sideslip is undefined at hover
  const auto extra =
      heading ? inverse::ExtraCondition::kHeading : inverse::ExtraCondition::kSideslip;
  const auto a = std::visit(
      [&](const auto& model) {
        return analysis::analyze_trim(model, model::TrimRequest{.speed_mps = V}, extra);
      },
      make_any_model(source, V));
  nlohmann::json j;
  j["model"] = source.name();
  j["speed_mps"] = V;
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
  return {j.dump(2), a.trim.status == core::SolverStatus::kConverged};
}

}  // namespace tss::io
