#pragma once
// A helicopter as shipped in data/models: mass, limits and the tabulated flight conditions,
// and the choice of the flight condition a LinearAeroModel is built about.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "tss/model/control_limits.hpp"
#include "tss/model/flight_condition.hpp"
#include "tss/model/mass_properties.hpp"
#include "tss/model/padfield_table.hpp"
#include "tss/models/linear_aero/linear_aero_model.hpp"

namespace tss::model {

struct Helicopter {
  std::string name;
  std::string source;
  double gravity_mps2 = 9.81;
  MassProperties mass;
  ControlLimits limits;
  std::vector<padfield::Table> tables;      // sorted by speed
  std::vector<FlightCondition> conditions;  // one per table, same order
};

// Flight condition about which to linearise the aerodynamics for a requested speed.
// Throws std::invalid_argument outside the tabulated range with interpolation.
inline FlightCondition select_condition(const Helicopter& heli, double speed_mps,
                                        ConditionSelection selection) {
  const auto& cs = heli.conditions;
  if (cs.empty()) throw std::invalid_argument(heli.name + ": no flight conditions");
  if (selection == ConditionSelection::kNearest || cs.size() == 1) {
    const auto nearest = std::min_element(cs.begin(), cs.end(), [&](const auto& a, const auto& b) {
      return std::abs(a.speed_mps - speed_mps) < std::abs(b.speed_mps - speed_mps);
    });
    return *nearest;
  }
  if (speed_mps < cs.front().speed_mps || speed_mps > cs.back().speed_mps) {
    throw std::invalid_argument(heli.name + ": speed " + std::to_string(speed_mps) +
                                " m/s is outside the tabulated range");
  }
  std::size_t hi = 1;
  while (hi + 1 < cs.size() && cs[hi].speed_mps < speed_mps) ++hi;
  const double s = (speed_mps - cs[hi - 1].speed_mps) / (cs[hi].speed_mps - cs[hi - 1].speed_mps);
  return interpolate(cs[hi - 1], cs[hi], s);
}

inline LinearAeroModel make_model(const Helicopter& heli, double speed_mps,
                                  ConditionSelection selection = ConditionSelection::kNearest,
                                  ModelOptions options = {}) {
  return LinearAeroModel(heli.name, heli.mass, heli.gravity_mps2,
                         select_condition(heli, speed_mps, selection), heli.limits, options);
}

}  // namespace tss::model
