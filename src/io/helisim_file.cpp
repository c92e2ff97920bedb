// Loading of Helisim-level nonlinear model files; see data/models/bo105_nonlinear.yaml.
#include "tss/io/helisim_file.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <utility>

#include "control_limits_field.hpp"
#include "text_file.hpp"
#include "tss/core/units.hpp"
#include "yaml_fields.hpp"

namespace tss::io {

namespace {

using model::helisim::Configuration;

// Reads the fields of one section in order; every problem names "section.key".
struct SectionReader {
  const detail::FieldReader& r;
  YAML::Node node;
  std::string section;

  std::string field(const char* key) const { return section + "." + key; }
  YAML::Node at(const char* key) const { return r.require(node, key, field(key)); }
  double positive(const char* key) const { return r.positive(at(key), field(key)); }
  double number(const char* key) const { return r.number(at(key), field(key)); }
  double non_negative(const char* key) const {
    const double v = number(key);
    if (v < 0.0)
      r.fail(node[key], field(key) + ": must not be negative, got " + node[key].Scalar());
    return v;
  }
  int count(const char* key, int minimum) const {
    const double v = number(key);
    if (v != static_cast<int>(v) || v < minimum) {
      r.fail(node[key], field(key) + ": must be an integer of at least " + std::to_string(minimum) +
                            ", got " + node[key].Scalar());
    }
    return static_cast<int>(v);
  }
  core::Vector3<double> position(const char* key) const {
    const YAML::Node p = at(key);
    if (!p.IsSequence() || p.size() != 3) r.fail(p, field(key) + ": expected [x, y, z] in metres");
    return core::Vector3<double>(r.number(p[0], field(key) + "[x]"),
                                 r.number(p[1], field(key) + "[y]"),
                                 r.number(p[2], field(key) + "[z]"));
  }
  void cubic(const char* key, double (&c)[4]) const {
    const YAML::Node p = at(key);
    if (!p.IsSequence() || p.size() != 4) r.fail(p, field(key) + ": expected [c0, c1, c2, c3]");
    for (int i = 0; i < 4; ++i) c[i] = r.number(p[i], field(key) + "[" + std::to_string(i) + "]");
  }
  bool flag(const char* key, bool fallback) const {
    if (!node[key]) return fallback;
    const std::string v = node[key].Scalar();
    if (v == "true") return true;
    if (v == "false") return false;
    r.fail(node[key], field(key) + ": expected true or false, got '" + v + "'");
  }
};

SectionReader section(const detail::FieldReader& r, const YAML::Node& root, const char* name,
                      std::initializer_list<const char*> keys) {
  const YAML::Node node = r.require(root, name, name);
  if (!node.IsMap()) r.fail(node, std::string(name) + ": expected a mapping");
  r.reject_unknown_keys(node, keys, name);
  return SectionReader{r, node, name};
}

void read_disc(const SectionReader& s, model::helisim::RotorDisc& disc) {
  disc.radius_m = s.positive("radius_m");
  disc.omega_radps = s.positive("omega_radps");
  disc.blade_count = s.count("blade_count", 2);
  disc.chord_m = s.positive("chord_m");
  disc.lift_slope_per_rad = s.positive("lift_slope_per_rad");
  disc.profile_drag_delta0 = s.non_negative("profile_drag_delta0");
  disc.hub_position_B_m = s.position("hub_position_m");
}

void read_surface(const SectionReader& s, model::helisim::SurfaceData& surface) {
  surface.area_m2 = s.positive("area_m2");
  surface.lift_slope_per_rad = s.non_negative("lift_slope_per_rad");
  surface.incidence_rad = s.number("incidence_rad");
  surface.max_lift_coefficient = s.non_negative("max_lift_coefficient");
  surface.position_B_m = s.position("position_m");
}

// A mapping below a section ("power.available"), its keys checked.
SectionReader subsection(const SectionReader& parent, const char* key,
                         std::initializer_list<const char*> keys) {
  const std::string name = parent.field(key);
  const YAML::Node node = parent.at(key);
  if (!node.IsMap()) parent.r.fail(node, name + ": expected a mapping");
  parent.r.reject_unknown_keys(node, keys, name);
  return SectionReader{parent.r, node, name};
}

// The optional power section (models/helisim/power.hpp): kW and kN m in the file.
model::helisim::PowerData read_power(const detail::FieldReader& r, const YAML::Node& root) {
  const SectionReader p =
      section(r, root, "power", {"induced_power_factor", "transmission_loss", "available"});
  model::helisim::PowerData power;
  power.induced_power_factor = p.number("induced_power_factor");
  if (power.induced_power_factor < 1.0)
    r.fail(p.node["induced_power_factor"],
           "power.induced_power_factor: must be at least 1 (ideal momentum theory), got " +
               p.node["induced_power_factor"].Scalar());
  const SectionReader loss = subsection(p, "transmission_loss", {"main_rotor", "tail_rotor"});
  for (const auto& [key, eta] : {std::pair{"main_rotor", &power.main_rotor_transmission_loss},
                                 std::pair{"tail_rotor", &power.tail_rotor_transmission_loss}}) {
    *eta = loss.non_negative(key);
    if (*eta >= 1.0)
      r.fail(loss.node[key], loss.field(key) + ": a fraction of the rotor's power, below 1, got " +
                                 loss.node[key].Scalar());
  }
  if (p.node["available"]) {
    const SectionReader a = subsection(
        p, "available", {"sea_level_power_kW", "density_ratio_exponent", "torque_limit_kNm"});
    model::helisim::PowerAvailableData av;
    av.sea_level_power_W = 1000.0 * a.positive("sea_level_power_kW");
    av.density_ratio_exponent = a.non_negative("density_ratio_exponent");
    if (a.node["torque_limit_kNm"]) av.torque_limit_Nm = 1000.0 * a.positive("torque_limit_kNm");
    power.available = av;
  }
  return power;
}

HelisimFile parse_document(const std::string& yaml_text, const std::string& file_label) {
  const detail::FieldReader r{file_label};
  const YAML::Node root = detail::load_document(yaml_text, file_label);
  r.reject_unknown_keys(
      root,
      {"name", "source", "model", "gravity_mps2", "air_density_kgpm3", "mass_kg", "inertia_kgm2",
       "control_limits_deg", "control_rate_limits_deg_s", "inflow", "main_rotor", "tail_rotor",
       "fuselage", "tailplane", "fin", "power"},
      "");
  const YAML::Node kind = r.require(root, "model", "model");
  if (kind.Scalar() != "helisim")
    r.fail(kind, "model: expected 'helisim', got '" + kind.Scalar() + "'");
  HelisimFile file;
  Configuration& c = file.configuration;
  c.name = r.require(root, "name", "name").as<std::string>();
  if (root["source"]) c.source = root["source"].as<std::string>();
  if (root["gravity_mps2"]) c.gravity_mps2 = r.positive(root["gravity_mps2"], "gravity_mps2");
  if (root["air_density_kgpm3"]) {
    c.air_density_kgpm3 = r.number(root["air_density_kgpm3"], "air_density_kgpm3");
    if (c.air_density_kgpm3 < 0.0)
      r.fail(root["air_density_kgpm3"], "air_density_kgpm3: must not be negative");
  }
  c.mass.mass_kg = r.positive(r.require(root, "mass_kg", "mass_kg"), "mass_kg");
  const SectionReader inertia = section(r, root, "inertia_kgm2", {"Ixx", "Iyy", "Izz", "Ixz"});
  c.mass.Ixx_kgm2 = inertia.positive("Ixx");
  c.mass.Iyy_kgm2 = inertia.positive("Iyy");
  c.mass.Izz_kgm2 = inertia.positive("Izz");
  c.mass.Ixz_kgm2 = inertia.number("Ixz");
  if (!c.mass.is_valid()) r.fail(inertia.node, "inertia_kgm2: Ixx * Izz must exceed Ixz^2");
  c.limits = detail::model_control_limits(r, root);

  if (root["inflow"]) {
    const SectionReader in =
        section(r, root, "inflow", {"model", "wake_skew_gradient", "moment_driven_harmonics"});
    if (in.node["model"]) {
      const std::string m = in.node["model"].Scalar();
      if (m == "dynamic")
        file.inflow = model::helisim::InflowKind::kDynamic;
      else if (m != "quasi_static")
        r.fail(in.node["model"], "inflow.model: expected quasi_static or dynamic, got '" + m + "'");
    }
    c.inflow_harmonics.wake_skew = in.flag("wake_skew_gradient", true);
    c.inflow_harmonics.moment_driven = in.flag("moment_driven_harmonics", false);
  }

  const SectionReader mr = section(
      r, root, "main_rotor",
      {"rotation", "radius_m", "omega_radps", "blade_count", "chord_m", "lift_slope_per_rad",
       "twist_rad", "profile_drag_delta0", "profile_drag_delta2", "flap_spring_Nm_per_rad",
       "flap_inertia_kgm2", "shaft_tilt_forward_rad", "hub_position_m"});
  auto& rotor = c.main_rotor;
  if (mr.node["rotation"]) {
    const std::string sense = mr.node["rotation"].Scalar();
    if (sense == "clockwise")
      rotor.rotation = model::helisim::Rotation::kClockwise;
    else if (sense != "anticlockwise")
      r.fail(mr.node["rotation"],
             "main_rotor.rotation: expected anticlockwise or clockwise, got '" + sense + "'");
  }
  read_disc(mr, rotor);
  rotor.twist_rad = mr.number("twist_rad");
  rotor.profile_drag_delta2 = mr.non_negative("profile_drag_delta2");
  rotor.flap_spring_Nm_per_rad = mr.non_negative("flap_spring_Nm_per_rad");
  rotor.flap_inertia_kgm2 = mr.positive("flap_inertia_kgm2");
  rotor.shaft_tilt_forward_rad = mr.number("shaft_tilt_forward_rad");

  const SectionReader tr = section(r, root, "tail_rotor",
                                   {"radius_m", "omega_radps", "blade_count", "chord_m",
                                    "lift_slope_per_rad", "profile_drag_delta0", "hub_position_m"});
  read_disc(tr, c.tail_rotor);

  const SectionReader fu =
      section(r, root, "fuselage",
              {"reference_speed_mps", "reference_density_kgpm3", "valid_angle_deg", "X_N", "Z_N",
               "M_Nm", "Y_N", "N_Nm", "moment_scale"});
  auto& f = c.fuselage;
  f.reference_speed_mps = fu.positive("reference_speed_mps");
  f.reference_density_kgpm3 = fu.positive("reference_density_kgpm3");
  const double valid_deg = fu.positive("valid_angle_deg");
  if (valid_deg > 90.0)
    r.fail(fu.node["valid_angle_deg"], "fuselage.valid_angle_deg: must not exceed 90");
  f.valid_angle_rad = core::deg_to_rad(valid_deg);
  fu.cubic("X_N", f.X_N);
  fu.cubic("Z_N", f.Z_N);
  fu.cubic("M_Nm", f.M_Nm);
  fu.cubic("Y_N", f.Y_N);
  fu.cubic("N_Nm", f.N_Nm);
  f.moment_scale = fu.non_negative("moment_scale");

  const std::initializer_list<const char*> surface_keys = {
      "area_m2", "lift_slope_per_rad", "incidence_rad", "max_lift_coefficient", "position_m"};
  read_surface(section(r, root, "tailplane", surface_keys), c.tailplane);
  read_surface(section(r, root, "fin", surface_keys), c.fin);

  if (root["power"]) c.power = read_power(r, root);

  if (std::string why; !c.is_valid(&why)) r.fail(root, why);  // cannot happen after the checks
  return file;
}

}  // namespace

HelisimFile parse_helisim(const std::string& yaml_text, const std::string& file_label) {
  return detail::with_yaml_errors_located(file_label,
                                          [&] { return parse_document(yaml_text, file_label); });
}

HelisimFile load_helisim_file(const std::string& path) {
  return parse_helisim(read_text_file(path, "model file"), path);
}

bool is_helisim_file(const std::string& path) {
  // Only regular files: yaml-cpp leaks its buffers when reading a directory fails.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    return root.IsMap() && root["model"] && root["model"].IsScalar() &&
           root["model"].Scalar() == "helisim";
  } catch (const std::exception&) {  // YAML errors, and a directory or unreadable file
    return false;                    // (std::ios_failure): the loader reports those
  }
}

}  // namespace tss::io
