#pragma once
// The environment a maneuver is flown in, as its file says it (the `environment` section):
// the atmosphere, the wind (steady and sheared, gusts, turbulence) and the ground. A plain
// struct with one validity check whose fields name the file's keys. The default is calm ISA
// sea-level air with the ground far below: the air every model flew in before environments
// existed, and the only air a model that knows nothing of them can fly in.
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tss/core/option_problem.hpp"
#include "tss/environment/atmosphere.hpp"
#include "tss/environment/dryden.hpp"
#include "tss/environment/wind.hpp"

namespace tss::env {

struct Wind {
  SteadyWind steady;
  std::vector<Gust> gusts = {};
  std::optional<TurbulenceSpec> turbulence = std::nullopt;

  bool is_calm() const { return steady.speed_mps == 0.0 && gusts.empty() && !turbulence; }
};

struct Environment {
  Atmosphere atmosphere;
  Wind wind;
  // Altitude of the ground (same reference as atmosphere.altitude_m); none: far below, out of
  // ground effect, and no height for the shear or the turbulence.
  std::optional<double> ground_altitude_m = std::nullopt;
  bool ground_effect = true;  // the nonlinear models' main rotor near the ground

  // Calm ISA sea-level air out of ground effect: what a model that cannot see the
  // environment flies in.
  bool is_calm_standard() const {
    return !atmosphere.varies_with_height() && wind.is_calm() &&
           (!ground_altitude_m || !ground_effect);
  }
  bool has_ground() const { return ground_altitude_m.has_value(); }

  // Height of a point above the ground, m (infinite without ground). position_down_m is the
  // point's R_D (north-east-down from the maneuver's origin).
  double height_above_ground_m(double position_down_m) const {
    if (!ground_altitude_m) return std::numeric_limits<double>::infinity();
    return atmosphere.altitude_m - position_down_m - *ground_altitude_m;
  }

  // The steady (sheared) wind at a point of R_D position_down_m, north-east-down, m/s.
  core::Vector3<double> steady_wind_I_mps(double position_down_m) const {
    return wind.steady.wind_I(height_above_ground_m(position_down_m));
  }
  // The speed of velocity_I relative to that wind (the ground speed in calm air).
  double airspeed_mps(const core::Vector3<double>& velocity_I, double position_down_m) const {
    if (wind.steady.speed_mps == 0.0) return velocity_I.norm();
    return (velocity_I - steady_wind_I_mps(position_down_m)).norm();
  }

  // The first thing wrong, as "wind.gusts[1].duration_s: must be positive ...".
  std::optional<core::OptionProblem> problem() const {
    auto under = [](const std::string& prefix, std::optional<core::OptionProblem> p) {
      if (p) p->field = prefix + p->field;
      return p;
    };
    if (auto p = atmosphere.problem()) return p;
    if (ground_altitude_m) {
      if (!std::isfinite(*ground_altitude_m))
        return core::OptionProblem{"ground_altitude_m", "must be finite"};
      if (*ground_altitude_m > atmosphere.altitude_m)
        return core::OptionProblem{"ground_altitude_m",
                                   "is above the maneuver's origin (altitude_m " +
                                       core::number_text(atmosphere.altitude_m) +
                                       "): the path would start underground"};
    }
    if (auto p = core::detail::non_negative("wind.speed_mps", wind.steady.speed_mps)) return p;
    if (auto p = core::detail::finite("wind.from_deg", wind.steady.from_rad)) return p;
    if (auto p = under("wind.shear.", wind.steady.shear.problem())) return p;
    if (wind.steady.shear.law != WindShear::Law::kNone && !ground_altitude_m)
      return core::OptionProblem{
          "wind.shear", "needs the ground (ground_altitude_m): shear is over height above it"};
    for (std::size_t i = 0; i < wind.gusts.size(); ++i) {
      if (auto p = under("wind.gusts[" + std::to_string(i) + "].", wind.gusts[i].problem()))
        return p;
    }
    if (wind.turbulence) {
      if (auto p = under("wind.turbulence.", wind.turbulence->problem())) return p;
      if (!wind.turbulence->height_m && !ground_altitude_m)
        return core::OptionProblem{"wind.turbulence.height_m",
                                   "is needed without the ground (ground_altitude_m): the scale "
                                   "lengths are set by the height above it"};
    }
    return std::nullopt;
  }
  bool is_valid(std::string* why) const { return core::detail::valid(problem(), why); }
};

}  // namespace tss::env
