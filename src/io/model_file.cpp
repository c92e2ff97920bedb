// Loading of helicopter model files; see data/models/*.yaml for the format.
#include "tss/io/model_file.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "control_limits_field.hpp"
#include "text_file.hpp"
#include "tss/core/units.hpp"
#include "yaml_fields.hpp"

namespace tss::io {

namespace {

// Native control names in the file, in role order (delta_A, delta_B, delta_C, delta_P).
constexpr const char* kNativeNameOfRole[core::kControlSize] = {"theta_1c", "theta_1s", "theta_0",
                                                               "theta_0tr"};

core::Control native_controls_deg(const detail::FieldReader& r, const YAML::Node& node,
                                  const std::string& field) {
  if (!node.IsMap())
    r.fail(node, field + ": expected a mapping of theta_0, theta_1s, theta_1c, theta_0tr");
  r.reject_unknown_keys(node, {"theta_0", "theta_1s", "theta_1c", "theta_0tr"}, field);
  core::Control u;
  for (int role = 0; role < core::kControlSize; ++role) {
    const std::string key = kNativeNameOfRole[role];
    u(role) =
        core::deg_to_rad(r.number(r.require(node, key, field + "." + key), field + "." + key));
  }
  return u;
}

}  // namespace

namespace {

model::Helicopter parse_model_document(const std::string& yaml_text,
                                       const std::string& file_label) {
  const detail::FieldReader r{file_label};
  const YAML::Node root = detail::load_document(yaml_text, file_label);
  r.reject_unknown_keys(root,
                        {"name", "source", "gravity_mps2", "mass_kg", "inertia_kgm2",
                         "control_limits_deg", "control_rate_limits_deg_s", "flight_conditions"},
                        "");

  model::Helicopter heli;
  heli.name = r.require(root, "name", "name").as<std::string>();
  if (root["source"]) heli.source = root["source"].as<std::string>();
  if (root["gravity_mps2"]) heli.gravity_mps2 = r.positive(root["gravity_mps2"], "gravity_mps2");
  heli.mass.mass_kg = r.positive(r.require(root, "mass_kg", "mass_kg"), "mass_kg");

  const YAML::Node inertia = r.require(root, "inertia_kgm2", "inertia_kgm2");
  r.reject_unknown_keys(inertia, {"Ixx", "Iyy", "Izz", "Ixz"}, "inertia_kgm2");
  heli.mass.Ixx_kgm2 =
      r.positive(r.require(inertia, "Ixx", "inertia_kgm2.Ixx"), "inertia_kgm2.Ixx");
  heli.mass.Iyy_kgm2 =
      r.positive(r.require(inertia, "Iyy", "inertia_kgm2.Iyy"), "inertia_kgm2.Iyy");
  heli.mass.Izz_kgm2 =
      r.positive(r.require(inertia, "Izz", "inertia_kgm2.Izz"), "inertia_kgm2.Izz");
  heli.mass.Ixz_kgm2 = r.number(r.require(inertia, "Ixz", "inertia_kgm2.Ixz"), "inertia_kgm2.Ixz");
  if (!heli.mass.is_valid()) r.fail(inertia, "inertia_kgm2: Ixx * Izz must exceed Ixz^2");

  heli.limits = detail::model_control_limits(r, root);

  const YAML::Node conditions = r.require(root, "flight_conditions", "flight_conditions");
  if (!conditions.IsSequence() || conditions.size() == 0) {
    r.fail(conditions, "flight_conditions: expected a non-empty list");
  }
  for (std::size_t i = 0; i < conditions.size(); ++i) {
    const YAML::Node fc = conditions[i];
    const std::string where = "flight_conditions[" + std::to_string(i + 1) + "]";
    if (!fc.IsMap()) r.fail(fc, where + ": expected a mapping");
    r.reject_unknown_keys(fc, {"speed_kt", "trim_controls_deg", "A", "B"}, where);
    model::padfield::Table table;
    const YAML::Node speed = r.require(fc, "speed_kt", where + ".speed_kt");
    table.speed_mps = core::knots_to_mps(r.number(speed, where + ".speed_kt"));
    if (table.speed_mps < 0.0) r.fail(speed, where + ".speed_kt: must not be negative");
    if (!heli.tables.empty() && !(table.speed_mps > heli.tables.back().speed_mps)) {
      r.fail(speed, where + ".speed_kt: speeds must increase from one condition to the next");
    }
    table.A = r.matrix<model::padfield::TableA>(r.require(fc, "A", where + ".A"), where + ".A");
    table.B = r.matrix<model::padfield::TableB>(r.require(fc, "B", where + ".B"), where + ".B");
    const core::Control trim_controls =
        native_controls_deg(r, r.require(fc, "trim_controls_deg", where + ".trim_controls_deg"),
                            where + ".trim_controls_deg");
    heli.tables.push_back(table);
    heli.conditions.push_back(model::padfield::flight_condition_from_table(table, trim_controls));
  }
  return heli;
}

}  // namespace

model::Helicopter parse_model(const std::string& yaml_text, const std::string& file_label) {
  return detail::with_yaml_errors_located(
      file_label, [&] { return parse_model_document(yaml_text, file_label); });
}

bool is_model_file(const std::string& path) {
  // Only regular files: yaml-cpp leaks its buffers when reading a directory fails.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    return root.IsMap() && root["flight_conditions"];
  } catch (const std::exception&) {  // YAML errors, a directory or unreadable file
    return false;                    // (std::ios_failure): the loaders report those
  }
}

model::Helicopter load_model_file(const std::string& path) {
  return parse_model(read_text_file(path, "model file"), path);
}

}  // namespace tss::io
