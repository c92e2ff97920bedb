// The pilot's stick through the command models' inverses (pilot_stick.hpp).
#include "tss/hq/pilot_stick.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <variant>

#include "tss/trajectory/cubic_spline.hpp"

namespace tss::hq {

namespace {

// psi as a continuous angle (the flown heading may wrap at +-pi).
std::vector<double> unwrapped(std::vector<double> angle) {
  for (std::size_t k = 1; k < angle.size(); ++k) {
    const double jump = angle[k] - angle[k - 1];
    angle[k] -= 2.0 * std::numbers::pi * std::round(jump / (2.0 * std::numbers::pi));
  }
  return angle;
}

// A sampled signal's value and first two derivatives at t (the spline's; held at the end).
class Signal {
 public:
  Signal(const std::vector<double>& t, const std::vector<double>& y)
      : spline_(t, y), end_s_(t.back()) {}
  trajectory::Derivatives3 at(double t_s) const { return spline_.eval(std::min(t_s, end_s_)); }

 private:
  trajectory::CubicSpline spline_;
  double end_s_;
};

// The stick of an attitude axis, rate or ACAH, from the attitude's spline.
double attitude_axis_stick(const CommandModel& model, const trajectory::Derivatives3& x,
                           double x0) {
  return std::visit(
      [&](const auto& c) {
        using C = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<C, AttitudeCommand>) {
          const double w = c.natural_frequency_rad_s;
          return (x.d2 + 2.0 * c.damping * w * x.d1 + w * w * (x.value - x0)) /
                 (c.attitude_per_stick_rad * w * w);
        } else {
          return (c.time_constant_s * x.d2 + x.d1) / c.rate_per_stick_rad_s;
        }
      },
      model);
}

const char* model_name(const CommandModel& m) {
  return std::holds_alternative<RateCommand>(m) ? "rate" : "attitude (ACAH)";
}

}  // namespace

PilotStick pilot_stick(const ResponseTypes& types, double equivalent_delay_s,
                       const FlownResponse& flown) {
  const auto& t = flown.time_s;
  const std::size_t n = t.size();
  for (const auto* v : {&flown.phi_rad, &flown.theta_rad, &flown.psi_rad, &flown.height_m,
                        &flown.forward_speed_mps, &flown.lateral_speed_mps}) {
    if (v->size() != n) throw std::invalid_argument("pilot_stick: samples of unequal length");
  }
  if (n < 3) throw std::invalid_argument("pilot_stick: needs three or more samples");
  if (!(equivalent_delay_s >= 0.0)) throw std::invalid_argument("pilot_stick: negative delay");
  PilotStick stick;
  stick.equivalent_delay_s = equivalent_delay_s;
  const double lead = equivalent_delay_s;

  auto attitude_axis = [&](const char* name, const char* column, const CommandModel& model,
                           const std::vector<double>& angle) {
    const Signal x(t, angle);
    StickAxis axis{name, column, model_name(model), std::vector<double>(n)};
    for (std::size_t k = 0; k < n; ++k)
      axis.position[k] = attitude_axis_stick(model, x.at(t[k] + lead), angle.front());
    stick.axes.push_back(std::move(axis));
  };
  auto speed_axis = [&](const char* name, const char* column, const TranslationalRateCommand& c,
                        const std::vector<double>& speed) {
    const Signal v(t, speed);
    StickAxis axis{name, column, "translational rate (TRC)", std::vector<double>(n)};
    for (std::size_t k = 0; k < n; ++k) {
      const auto s = v.at(t[k] + lead);
      axis.position[k] =
          (c.time_constant_s * s.d1 + s.value - speed.front()) / c.speed_per_stick_mps;
    }
    stick.axes.push_back(std::move(axis));
  };

  if (types.roll) attitude_axis("lateral stick", "stick_lateral", *types.roll, flown.phi_rad);
  if (types.lateral)
    speed_axis("lateral stick", "stick_lateral", *types.lateral, flown.lateral_speed_mps);
  if (types.pitch)
    attitude_axis("longitudinal stick", "stick_longitudinal", *types.pitch, flown.theta_rad);
  if (types.longitudinal) {
    speed_axis("longitudinal stick", "stick_longitudinal", *types.longitudinal,
               flown.forward_speed_mps);
  }
  if (types.yaw) attitude_axis("pedals", "pedals", *types.yaw, unwrapped(flown.psi_rad));
  if (types.heave) {
    const Signal h(t, flown.height_m);
    const VerticalRateCommand& c = *types.heave;
    StickAxis axis{"collective", "stick_collective", "vertical rate", std::vector<double>(n)};
    for (std::size_t k = 0; k < n; ++k) {
      const auto s = h.at(t[k] + lead);
      axis.position[k] = (c.time_constant_s * s.d2 + s.d1) / c.climb_rate_per_stick_mps;
    }
    stick.axes.push_back(std::move(axis));
  }
  return stick;
}

}  // namespace tss::hq
