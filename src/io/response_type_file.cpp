// The response_type section (response_type_file.hpp).
#include "tss/io/response_type_file.hpp"

#include "response_type_section.hpp"
#include "text_file.hpp"
#include "yaml_fields.hpp"

namespace tss::io {

namespace {

// A first-order command model (rate, vertical rate, translational rate): its time constant,
// required, and its response per stick, `gain_key`, optional.
template <typename Command>
Command read_first_order(const detail::FieldReader& r, const YAML::Node& node,
                         const std::string& field, const char* gain_key, double Command::*gain) {
  r.reject_unknown_keys(node, {"type", "time_constant_s", gain_key}, field);
  Command c;
  c.time_constant_s = r.positive(r.require(node, "time_constant_s", field + ".time_constant_s"),
                                 field + ".time_constant_s");
  if (node[gain_key]) c.*gain = r.number(node[gain_key], field + "." + gain_key);
  if (const char* problem = hq::check(c)) r.fail(node, field + ": " + problem);
  return c;
}

// One axis's command model; heave accepts the rate type alone.
hq::CommandModel read_command_model(const detail::FieldReader& r, const YAML::Node& node,
                                    const std::string& field, bool rate_only) {
  if (!node.IsMap()) r.fail(node, field + ": expected a mapping with a type");
  const YAML::Node type = r.require(node, "type", field + ".type");
  const std::string name = type.IsScalar() ? type.Scalar() : "";
  hq::CommandModel model;
  if (name == "rate") {
    model = read_first_order(r, node, field, "rate_per_stick_rad_s",
                             &hq::RateCommand::rate_per_stick_rad_s);
  } else if (name == "attitude" && !rate_only) {
    r.reject_unknown_keys(node, {"type", "natural_frequency_rad_s", "damping",
                                 "attitude_per_stick_rad"}, field);
    hq::AttitudeCommand c;
    c.natural_frequency_rad_s =
        r.positive(r.require(node, "natural_frequency_rad_s", field + ".natural_frequency_rad_s"),
                   field + ".natural_frequency_rad_s");
    c.damping = r.positive(r.require(node, "damping", field + ".damping"), field + ".damping");
    if (node["attitude_per_stick_rad"])
      c.attitude_per_stick_rad =
          r.number(node["attitude_per_stick_rad"], field + ".attitude_per_stick_rad");
    if (const char* problem = hq::check(c)) r.fail(node, field + ": " + problem);
    model = c;
  } else {
    r.fail(type, field + ".type: expected " +
                     std::string(rate_only ? "rate" : "rate, attitude or translational_rate") +
                     ", got '" + name + "'");
  }
  return model;
}

hq::VerticalRateCommand read_heave(const detail::FieldReader& r, const YAML::Node& node,
                                   const std::string& field) {
  if (!node.IsMap()) r.fail(node, field + ": expected a mapping with a type");
  const YAML::Node type = r.require(node, "type", field + ".type");
  if (!type.IsScalar() || type.Scalar() != "rate")
    r.fail(type, field + ".type: expected rate (a vertical rate command), got '" +
                     (type.IsScalar() ? type.Scalar() : std::string()) + "'");
  return read_first_order(r, node, field, "climb_rate_per_stick_mps",
                          &hq::VerticalRateCommand::climb_rate_per_stick_mps);
}

hq::TranslationalRateCommand read_translational_rate(const detail::FieldReader& r,
                                                     const YAML::Node& node,
                                                     const std::string& field) {
  return read_first_order(r, node, field, "speed_per_stick_mps",
                          &hq::TranslationalRateCommand::speed_per_stick_mps);
}

bool is_translational_rate(const YAML::Node& node) {
  return node.IsDefined() && node.IsMap() && node["type"] && node["type"].IsScalar() &&
         node["type"].Scalar() == "translational_rate";
}

}  // namespace

namespace detail {

ResponseTypeSection read_response_type_section(const FieldReader& r, const YAML::Node& section) {
  if (!section.IsMap()) r.fail(section, "response_type: expected a mapping of axes");
  r.reject_unknown_keys(section, {"equivalent_delay_s", "roll", "pitch", "yaw", "heave"},
                        "response_type");
  ResponseTypeSection s;
  if (section["equivalent_delay_s"]) {
    const double d = r.number(section["equivalent_delay_s"], "response_type.equivalent_delay_s");
    if (d < 0.0)
      r.fail(section["equivalent_delay_s"],
             "response_type.equivalent_delay_s: must not be negative");
    s.equivalent_delay_s = d;
  }
  // roll and pitch: rate, attitude (ACAH) or, in hover, translational_rate (TRC).
  if (is_translational_rate(section["roll"]))
    s.types.lateral = read_translational_rate(r, section["roll"], "response_type.roll");
  else if (section["roll"])
    s.types.roll = read_command_model(r, section["roll"], "response_type.roll", false);
  if (is_translational_rate(section["pitch"]))
    s.types.longitudinal = read_translational_rate(r, section["pitch"], "response_type.pitch");
  else if (section["pitch"])
    s.types.pitch = read_command_model(r, section["pitch"], "response_type.pitch", false);
  if (section["yaw"])  // yaw: rate command with heading hold
    s.types.yaw = read_command_model(r, section["yaw"], "response_type.yaw", true);
  if (section["heave"]) s.types.heave = read_heave(r, section["heave"], "response_type.heave");
  return s;
}

}  // namespace detail

ResponseTypeSection parse_response_type_section(const std::string& yaml_text,
                                                const std::string& file_label) {
  return detail::with_yaml_errors_located(file_label, [&] {
    const YAML::Node root = detail::load_document(yaml_text, file_label);
    const detail::FieldReader r{file_label};
    if (!root.IsMap() || !root["response_type"]) r.fail(root, "no response_type section in the file");
    return detail::read_response_type_section(r, root["response_type"]);
  });
}

ResponseTypeSection load_response_type_file(const std::string& path) {
  return parse_response_type_section(read_text_file(path, "response-type file"), path);
}

}  // namespace tss::io
