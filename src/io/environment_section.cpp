// The environment section's keys, read into env::Environment, and its check located.
#include "environment_section.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "tss/core/units.hpp"
#include "tss/inverse/run_air.hpp"

namespace tss::io::detail {
namespace {

// The node a problem's field path ("wind.gusts[1].duration_s") names, or the deepest one the
// file has on the way (the section when the key was left at its default).
YAML::Node node_at_path(const YAML::Node& section, const std::string& path) {
  YAML::Node node = section;
  std::size_t begin = 0;
  while (begin < path.size()) {
    std::size_t end = path.find('.', begin);
    if (end == std::string::npos) end = path.size();
    std::string part = path.substr(begin, end - begin);
    int index = -1;
    if (const auto bracket = part.find('['); bracket != std::string::npos) {
      index = std::stoi(part.substr(bracket + 1));
      part = part.substr(0, bracket);
    }
    if (!node.IsMap() || !node[part]) return node;
    YAML::Node child = node[part];
    if (index >= 0) {
      if (!child.IsSequence() || index >= static_cast<int>(child.size())) return child;
      child = child[index];
    }
    node = child;
    begin = end + 1;
  }
  return node;
}

double number_or(const FieldReader& r, const YAML::Node& map, const char* key,
                 const std::string& field, double fallback) {
  return map[key] ? r.number(map[key], field + "." + key) : fallback;
}

env::WindShear read_shear(const FieldReader& r, const YAML::Node& node) {
  r.reject_unknown_keys(node, {"law", "exponent", "roughness_m", "reference_height_m"},
                        "environment.wind.shear");
  env::WindShear s;
  const YAML::Node law = r.require(node, "law", "environment.wind.shear.law");
  const std::string name = law.IsScalar() ? law.Scalar() : "";
  if (name == "power") {
    s.law = env::WindShear::Law::kPower;
    s.exponent = r.number(r.require(node, "exponent", "environment.wind.shear.exponent"),
                          "environment.wind.shear.exponent");
    if (node["roughness_m"])
      r.fail(node["roughness_m"], "environment.wind.shear.roughness_m: belongs to the log law");
  } else if (name == "log") {
    s.law = env::WindShear::Law::kLog;
    s.roughness_m = r.number(r.require(node, "roughness_m", "environment.wind.shear.roughness_m"),
                             "environment.wind.shear.roughness_m");
    if (node["exponent"])
      r.fail(node["exponent"], "environment.wind.shear.exponent: belongs to the power law");
  } else {
    r.fail(law, "environment.wind.shear.law: expected power or log, got '" + name + "'");
  }
  s.reference_height_m =
      number_or(r, node, "reference_height_m", "environment.wind.shear", s.reference_height_m);
  return s;
}

env::Gust read_gust(const FieldReader& r, const YAML::Node& node, const std::string& field) {
  r.reject_unknown_keys(node, {"amplitude_mps", "duration_s", "start_s", "from_deg", "vertical"},
                        field);
  env::Gust g;
  g.amplitude_mps = r.number(r.require(node, "amplitude_mps", field + ".amplitude_mps"),
                             field + ".amplitude_mps");
  g.duration_s =
      r.number(r.require(node, "duration_s", field + ".duration_s"), field + ".duration_s");
  g.start_s = number_or(r, node, "start_s", field, 0.0);
  if (node["from_deg"] && node["vertical"])
    r.fail(node, field + ": give from_deg (a horizontal gust) or vertical (up or down), not both");
  if (node["vertical"]) {
    const std::string v = node["vertical"].IsScalar() ? node["vertical"].Scalar() : "";
    if (v == "up")
      g.direction = env::Gust::Direction::kUp;
    else if (v == "down")
      g.direction = env::Gust::Direction::kDown;
    else
      r.fail(node["vertical"], field + ".vertical: expected up or down, got '" + v + "'");
  } else {
    if (!node["from_deg"])
      r.fail(node, field + ": give from_deg (a horizontal gust) or vertical (up or down)");
    g.from_rad = core::deg_to_rad(r.number(node["from_deg"], field + ".from_deg"));
  }
  return g;
}

env::TurbulenceSpec read_turbulence(const FieldReader& r, const YAML::Node& node) {
  const std::string field = "environment.wind.turbulence";
  r.reject_unknown_keys(node, {"wind_20ft_mps", "intensity", "seed", "height_m", "airspeed_mps"},
                        field);
  env::TurbulenceSpec t;
  if (node["wind_20ft_mps"] && node["intensity"])
    r.fail(node, field + ": give wind_20ft_mps or intensity, not both");
  if (node["intensity"]) {
    // MIL-F-8785C's wind speeds at 20 ft for the three intensities.
    const std::string i = node["intensity"].IsScalar() ? node["intensity"].Scalar() : "";
    const double knots = i == "light" ? 15.0 : i == "moderate" ? 30.0 : i == "severe" ? 45.0 : -1.0;
    if (knots < 0.0)
      r.fail(node["intensity"],
             field + ".intensity: expected light, moderate or severe, got '" + i + "'");
    t.wind_20ft_mps = core::knots_to_mps(knots);
  } else {
    t.wind_20ft_mps = r.number(r.require(node, "wind_20ft_mps", field + ".wind_20ft_mps"),
                               field + ".wind_20ft_mps");
  }
  if (node["seed"]) {
    const YAML::Node s = node["seed"];
    std::uint64_t seed = 0;
    if (!s.IsScalar() || !YAML::convert<std::uint64_t>::decode(s, seed) ||
        s.Scalar().front() == '-')
      r.fail(s, field + ".seed: expected a non-negative integer, got '" +
                    (s.IsScalar() ? s.Scalar() : "") + "'");
    t.seed = seed;
  }
  if (node["height_m"]) t.height_m = r.number(node["height_m"], field + ".height_m");
  if (node["airspeed_mps"])
    t.airspeed_mps = r.number(node["airspeed_mps"], field + ".airspeed_mps");
  return t;
}

void read_wind(const FieldReader& r, const YAML::Node& node, env::Wind& w) {
  r.reject_unknown_keys(node, {"speed_mps", "from_deg", "shear", "gusts", "turbulence"},
                        "environment.wind");
  w.steady.speed_mps = number_or(r, node, "speed_mps", "environment.wind", 0.0);
  if (node["from_deg"])
    w.steady.from_rad = core::deg_to_rad(r.number(node["from_deg"], "environment.wind.from_deg"));
  if (node["shear"]) w.steady.shear = read_shear(r, node["shear"]);
  if (const YAML::Node gusts = node["gusts"]) {
    if (!gusts.IsSequence()) r.fail(gusts, "environment.wind.gusts: expected a list of gusts");
    for (std::size_t i = 0; i < gusts.size(); ++i)
      w.gusts.push_back(
          read_gust(r, gusts[i], "environment.wind.gusts[" + std::to_string(i) + "]"));
  }
  if (node["turbulence"]) w.turbulence = read_turbulence(r, node["turbulence"]);
}

}  // namespace

void read_environment_section(const FieldReader& r, const YAML::Node& section,
                              env::Environment& e) {
  if (!section) return;
  r.reject_unknown_keys(
      section, {"altitude_m", "temperature_offset_K", "ground_altitude_m", "ground_effect", "wind"},
      "environment");
  // Either key, even at its default, asks for ISA along the path's height (Atmosphere).
  e.atmosphere.follows_height = section["altitude_m"] || section["temperature_offset_K"];
  e.atmosphere.altitude_m = number_or(r, section, "altitude_m", "environment", 0.0);
  e.atmosphere.temperature_offset_K =
      number_or(r, section, "temperature_offset_K", "environment", 0.0);
  if (section["ground_altitude_m"])
    e.ground_altitude_m = r.number(section["ground_altitude_m"], "environment.ground_altitude_m");
  if (section["ground_effect"])
    e.ground_effect = r.flag(section["ground_effect"], "environment.ground_effect");
  if (section["wind"]) read_wind(r, section["wind"], e.wind);
  if (const auto problem = e.problem())
    r.fail(node_at_path(section, problem->field), "environment." + problem->text());
}

void check_environment_along_path(const FieldReader& r, const YAML::Node& section,
                                  const env::Environment& e,
                                  const trajectory::DesiredTrajectory& desired) {
  if (!section) return;
  if (e.has_ground()) {
    // Every 0.01 s and the end: a path dipping under the ground for less than that is not seen.
    const double T = desired.duration_s();
    const int n = std::max(1, static_cast<int>(std::ceil(T / 0.01)));
    for (int k = 0; k <= n; ++k) {
      const double t = T * k / n;
      const double h = e.height_above_ground_m(desired.at(t).position(2));
      if (h < 0.0) {
        r.fail(section["ground_altitude_m"],
               "environment.ground_altitude_m: the desired path goes under the ground at t = " +
                   number_text(t) + " s (its c.g. " + number_text(-h) +
                   " m below it): move the ground or the path");
      }
    }
  }
  // The turbulence's defaults come from the path (inverse/run_air.hpp), so their problems are
  // found with it; with both given there is nothing to check, and the record air_for_run builds
  // (the solve builds it again) is not made here.
  const bool takes_defaults =
      e.wind.turbulence && (!e.wind.turbulence->height_m || !e.wind.turbulence->airspeed_mps);
  if (takes_defaults) {
    const auto run = inverse::air_for_run(e, desired);
    if (!run.problem.empty()) r.fail(section["wind"]["turbulence"], run.problem);
  }
}

}  // namespace tss::io::detail
