#pragma once
// How a model tells its power. A model that knows what its engines must deliver offers
//   power_demand(x, u, const env::LocalAir* air)  -> std::optional<PowerDemand>
//   power_available(const env::LocalAir* air)     -> std::optional<PowerAvailable>
// (air == nullptr: calm ISA sea-level air), each empty when its data has no power section.
// The inverse methods then write power and torque beside the flight and treat the available
// power and the transmission torque as limits (inverse/power_limit.hpp). A model without them
// (the linear tables, a user's model) has no power and no power limit.
#include <limits>
#include <optional>

#include "tss/environment/local_air.hpp"
#include "tss/model/model_concept.hpp"

namespace tss::model {

// What the engines must deliver at one state and control.
struct PowerDemand {
  double engine_power_W = 0.0;        // at the engines: both rotors with their losses
  double main_rotor_power_W = 0.0;    // at the main-rotor mast
  double main_rotor_torque_Nm = 0.0;  // at the main-rotor mast: its power over its speed
};

// What they can deliver in the air they breathe; an absent limit is +infinity.
struct PowerAvailable {
  double engine_power_W = std::numeric_limits<double>::infinity();
  double main_rotor_torque_Nm = std::numeric_limits<double>::infinity();  // transmission
};

template <typename M>
concept ComputesPower = RotorcraftModel<M> &&
    requires(const M& m, const StateOf<M>& x, const core::Control& u, const env::LocalAir* air) {
  { m.power_demand(x, u, air) } -> std::convertible_to<std::optional<PowerDemand>>;
  { m.power_available(air) } -> std::convertible_to<std::optional<PowerAvailable>>;
};

// Whether `model` has power data: power columns, report fields and power limits follow it.
template <RotorcraftModel M>
bool has_power(const M& model) {
  if constexpr (ComputesPower<M>) {
    return model.power_available(nullptr).has_value();
  } else {
    (void)model;
    return false;
  }
}

}  // namespace tss::model
