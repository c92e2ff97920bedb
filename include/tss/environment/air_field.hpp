#pragma once
// The environment made ready to fly in: the spec of environment.hpp with its turbulence record
// generated (from the seed, for the maneuver's duration), asked for the air at a time and a
// position. Immutable once built, so one field serves every thread of a sweep.
#include <cmath>
#include <memory>
#include <optional>

#include "tss/environment/dryden.hpp"
#include "tss/environment/environment.hpp"
#include "tss/environment/local_air.hpp"

namespace tss::env {

// The steady part of the air at position_I_m: the atmosphere there, the sheared steady wind,
// the height above the ground (no gusts, no turbulence): what a trim is in.
inline LocalAir steady_air_at(const Environment& e, const core::Vector3<double>& position_I_m) {
  LocalAir a;
  a.air = isa_air(e.atmosphere.altitude_of(position_I_m(2)), e.atmosphere.temperature_offset_K);
  a.height_above_ground_m = e.height_above_ground_m(position_I_m(2));
  a.ground_effect = e.ground_effect && e.has_ground();
  a.wind_I_mps = e.steady_wind_I_mps(position_I_m(2));
  return a;
}

class AirField {
 public:
  // duration_s: how long the turbulence record must last; start_position_down_m: the path's
  // R_D at t = 0 (the turbulence's default height); mean_airspeed_mps: the spectra's default V.
  AirField(Environment environment, double duration_s, double start_position_down_m,
           double mean_airspeed_mps)
      : e_(std::move(environment)) {
    if (e_.wind.turbulence) {
      const TurbulenceSpec& t = *e_.wind.turbulence;
      const double height =
          t.height_m ? *t.height_m : e_.height_above_ground_m(start_position_down_m);
      const double V = t.airspeed_mps ? *t.airspeed_mps : mean_airspeed_mps;
      dryden_ = DrydenParameters::low_altitude(t.wind_20ft_mps, height, V);
      record_ =
          std::make_shared<const DrydenRecord>(dryden_, duration_s, t.sample_interval_s, t.seed);
      // Turbulence axes: u along the mean wind (toward where it blows), north without one.
      const double along = e_.wind.steady.speed_mps > 0.0 ? e_.wind.steady.from_rad + M_PI : 0.0;
      cos_along_ = std::cos(along);
      sin_along_ = std::sin(along);
    }
  }

  const Environment& environment() const { return e_; }
  const DrydenParameters& dryden() const { return dryden_; }  // meaningful with turbulence
  bool has_turbulence() const { return record_ != nullptr; }

  // The turbulence velocity, north-east-down, at t_s.
  core::Vector3<double> turbulence_I(double t_s) const {
    if (!record_) return core::Vector3<double>::Zero();
    const core::Vector3<double> uvw = record_->at(t_s);
    return {cos_along_ * uvw(0) - sin_along_ * uvw(1), sin_along_ * uvw(0) + cos_along_ * uvw(1),
            uvw(2)};
  }

  // The air at the centre of gravity at position_I_m (north-east-down from the origin), t_s.
  LocalAir at(double t_s, const core::Vector3<double>& position_I_m) const {
    LocalAir a = steady_air_at(e_, position_I_m);
    for (const Gust& g : e_.wind.gusts) a.wind_I_mps += g.wind_I(t_s);
    if (record_) a.wind_I_mps += turbulence_I(t_s);
    return a;
  }

 private:
  Environment e_;
  DrydenParameters dryden_;
  std::shared_ptr<const DrydenRecord> record_;
  double cos_along_ = 1.0, sin_along_ = 0.0;
};

}  // namespace tss::env
