#pragma once
// Response types as command models (explicit model following): under ideal model following the
// aircraft's attitude responds to the pilot's stick as the command model does, behind an
// equivalent delay of actuators and rotor (a parameter: docs/hq.md).
//   rate:      attitude / stick = K / (s (T s + 1))            (rate command, first order)
//   attitude:  attitude / stick = K w^2 / (s^2 + 2 zeta w s + w^2)   (ACAH, second order)
// K is the response at a full deflection of the stick from centre (stick 1; the stick runs -1 to
// 1, centred at the trim): rad/s or rad; the bandwidth does not depend on it. Two more act on
// the flight path rather than the attitude (docs/hq.md):
//   vertical rate (heave):      climb rate / stick = K / (T s + 1)
//   translational rate (TRC):   ground speed in heading axes / stick = K / (T s + 1)  (hover)
#include <cmath>
#include <complex>
#include <string>
#include <variant>

#include "tss/hq/frequency_response.hpp"

namespace tss::hq {

struct RateCommand {
  double time_constant_s = 0.3;
  double rate_per_stick_rad_s = 1.0;  // steady rate per full stick travel
};

struct AttitudeCommand {
  double natural_frequency_rad_s = 4.0;
  double damping = 0.707;
  double attitude_per_stick_rad = 0.5;  // steady attitude per full stick travel
};

using CommandModel = std::variant<RateCommand, AttitudeCommand>;

struct VerticalRateCommand {
  double time_constant_s = 2.5;
  double climb_rate_per_stick_mps = 5.0;  // steady climb rate at a full collective deflection
};

// A translational rate command in hover: the pitch (longitudinal) or roll (lateral) stick
// commands the ground speed along (across) the heading instead of an attitude.
struct TranslationalRateCommand {
  double time_constant_s = 3.0;
  double speed_per_stick_mps = 5.0;  // steady ground speed at a full deflection
};

// nullptr when usable, else what is wrong (named as the response-type file names it).
inline const char* check(const RateCommand& c) {
  if (!(c.time_constant_s > 0.0) || !std::isfinite(c.time_constant_s))
    return "time_constant_s must be positive";
  if (!(c.rate_per_stick_rad_s != 0.0) || !std::isfinite(c.rate_per_stick_rad_s))
    return "rate_per_stick_rad_s must be finite and nonzero";
  return nullptr;
}
inline const char* check(const AttitudeCommand& c) {
  if (!(c.natural_frequency_rad_s > 0.0) || !std::isfinite(c.natural_frequency_rad_s))
    return "natural_frequency_rad_s must be positive";
  if (!(c.damping > 0.0) || !std::isfinite(c.damping))
    return "damping must be positive (0 is an undamped oscillator, no attitude hold)";
  if (!(c.attitude_per_stick_rad != 0.0) || !std::isfinite(c.attitude_per_stick_rad))
    return "attitude_per_stick_rad must be finite and nonzero";
  return nullptr;
}

inline const char* check(const VerticalRateCommand& c) {
  if (!(c.time_constant_s > 0.0) || !std::isfinite(c.time_constant_s))
    return "time_constant_s must be positive";
  if (!(c.climb_rate_per_stick_mps != 0.0) || !std::isfinite(c.climb_rate_per_stick_mps))
    return "climb_rate_per_stick_mps must be finite and nonzero";
  return nullptr;
}
inline const char* check(const TranslationalRateCommand& c) {
  if (!(c.time_constant_s > 0.0) || !std::isfinite(c.time_constant_s))
    return "time_constant_s must be positive";
  if (!(c.speed_per_stick_mps != 0.0) || !std::isfinite(c.speed_per_stick_mps))
    return "speed_per_stick_mps must be finite and nonzero";
  return nullptr;
}

// The attitude's response to the stick at omega (rad/s).
inline Complex command_response(const RateCommand& c, double omega) {
  const Complex s(0.0, omega);
  return c.rate_per_stick_rad_s / (s * (c.time_constant_s * s + 1.0));
}
inline Complex command_response(const AttitudeCommand& c, double omega) {
  const Complex s(0.0, omega);
  const double w = c.natural_frequency_rad_s;
  return c.attitude_per_stick_rad * w * w / (s * s + 2.0 * c.damping * w * s + w * w);
}

// The command model's attitude response behind delay_s, as a Response.
inline Response command_model_response(const CommandModel& model, double delay_s) {
  return std::visit(
      [delay_s](const auto& c) -> Response {
        return delayed([c](double omega) { return command_response(c, omega); }, delay_s);
      },
      model);
}

}  // namespace tss::hq
