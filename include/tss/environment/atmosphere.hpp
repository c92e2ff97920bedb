#pragma once
// The International Standard Atmosphere (ICAO Doc 7488, U.S. Standard Atmosphere 1976, which
// agree below 32 km): a troposphere with a lapse of -6.5 K/km from 288.15 K and 101325 Pa at
// sea level to the tropopause at 11 km, then an isothermal layer at 216.65 K to 20 km.
// Altitudes are geopotential (the difference from geometric altitude is 0.06 % at 4000 m and
// is neglected). A temperature offset (ISA+20, a hot day) moves the temperature at every
// altitude and leaves the pressure of the standard at that altitude: the density follows from
// the gas law, rho = p / (R T).
#include <cmath>
#include <optional>
#include <string>

#include "tss/core/option_problem.hpp"

namespace tss::env {

// The standard's defining constants.
inline constexpr double kSeaLevelTemperatureK = 288.15;
inline constexpr double kSeaLevelPressurePa = 101325.0;
inline constexpr double kSeaLevelDensityKgpm3 = 1.225;
inline constexpr double kLapseRateKpm = -0.0065;
inline constexpr double kTropopauseAltitudeM = 11000.0;
// Dry air, R* / M0 with the U.S. Standard Atmosphere 1976's R* = 8314.32 J/(kmol K) and
// M0 = 28.9644 kg/kmol (287.053); ICAO's rounded 287.05287 moves the 11 km pressure by 0.02 Pa.
inline constexpr double kGasConstantJpkgK = 8314.32 / 28.9644;
inline constexpr double kStandardGravityMps2 = 9.80665;
inline constexpr double kHeatCapacityRatio = 1.4;
// The range this library covers: the ISO 2533 table starts at -2000 m; above 20 km the
// standard's next layer (a +1 K/km lapse) is not implemented.
inline constexpr double kLowestAltitudeM = -2000.0;
inline constexpr double kHighestAltitudeM = 20000.0;

// The air at one point.
struct AirState {
  double temperature_K = kSeaLevelTemperatureK;
  double pressure_Pa = kSeaLevelPressurePa;
  double density_kgpm3 = kSeaLevelDensityKgpm3;
  double density_ratio = 1.0;  // sigma = rho / rho_0, rho_0 the standard's sea-level density
  double speed_of_sound_mps = 340.2941077869353;  // sqrt(gamma R T) at 288.15 K
};

// The atmosphere a maneuver is flown in: ISA at the altitude of the maneuver's origin, with a
// temperature offset. Given (an altitude or a temperature offset other than 0, or
// follows_height set: a file that names either key), the path's own height moves the aircraft
// through it; not given, the air is sea level's at every height, whatever the wind, so that calm
// air is the limit of a vanishing wind and a wind does not change the atmosphere.
struct Atmosphere {
  double altitude_m = 0.0;            // of the maneuver's origin (R = 0), above sea level
  double temperature_offset_K = 0.0;  // ISA + this at every altitude
  bool follows_height = false;        // ISA at the aircraft's height even at 0 m and ISA+0

  bool is_standard_sea_level() const { return altitude_m == 0.0 && temperature_offset_K == 0.0; }
  // Whether the density changes with the path's height.
  bool varies_with_height() const { return follows_height || !is_standard_sea_level(); }
  // The altitude of a point at position_down_m (R_D) in this atmosphere's table.
  double altitude_of(double position_down_m) const {
    return varies_with_height() ? altitude_m - position_down_m : altitude_m;
  }

  std::optional<core::OptionProblem> problem() const {
    if (!(altitude_m >= kLowestAltitudeM && altitude_m <= kHighestAltitudeM))
      return core::OptionProblem{
          "altitude_m", "must be within the ISA table this library covers, -2000 to 20000 m, got " +
                            core::number_text(altitude_m)};
    if (!(std::isfinite(temperature_offset_K) && temperature_offset_K > -100.0 &&
          temperature_offset_K < 100.0))
      return core::OptionProblem{
          "temperature_offset_K",
          "must be between -100 and 100 K, got " + core::number_text(temperature_offset_K)};
    return std::nullopt;
  }
};

// ISA at altitude_m (geopotential) with a temperature offset. The two layers' formulas are
// used as they are a little beyond the covered range (a path that dips below -2000 m), and the
// density is computed as rho_0 * delta / theta so that sea level gives 1.225 exactly.
inline AirState isa_air(double altitude_m, double temperature_offset_K = 0.0) {
  constexpr double exponent = -kStandardGravityMps2 / (kGasConstantJpkgK * kLapseRateKpm);
  constexpr double tropopause_temperature_K =
      kSeaLevelTemperatureK + kLapseRateKpm * kTropopauseAltitudeM;  // 216.65 K
  double standard_K, pressure_ratio;
  if (altitude_m <= kTropopauseAltitudeM) {
    standard_K = kSeaLevelTemperatureK + kLapseRateKpm * altitude_m;
    pressure_ratio = std::pow(standard_K / kSeaLevelTemperatureK, exponent);
  } else {
    standard_K = tropopause_temperature_K;
    const double at_tropopause =
        std::pow(tropopause_temperature_K / kSeaLevelTemperatureK, exponent);
    pressure_ratio =
        at_tropopause * std::exp(-kStandardGravityMps2 * (altitude_m - kTropopauseAltitudeM) /
                                 (kGasConstantJpkgK * tropopause_temperature_K));
  }
  AirState a;
  a.temperature_K = standard_K + temperature_offset_K;
  a.pressure_Pa = kSeaLevelPressurePa * pressure_ratio;
  a.density_ratio = pressure_ratio / (a.temperature_K / kSeaLevelTemperatureK);
  a.density_kgpm3 = kSeaLevelDensityKgpm3 * a.density_ratio;
  a.speed_of_sound_mps = std::sqrt(kHeatCapacityRatio * kGasConstantJpkgK * a.temperature_K);
  return a;
}

}  // namespace tss::env
