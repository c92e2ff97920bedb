#pragma once
// What a solver needs from a rotorcraft model. A second, fully nonlinear model (rotor,
// fuselage, tail) only has to satisfy this concept to be flown by every solver.
#include <concepts>

#include "tss/core/state.hpp"
#include "tss/model/control_limits.hpp"
#include "tss/model/mass_properties.hpp"

namespace tss::model {

template <typename M>
concept RotorcraftModel = requires(const M& m, const core::State& x, const core::Control& u) {
  { m.derivative(x, u) } -> std::convertible_to<core::State>;
  { m.limits() } -> std::convertible_to<const ControlLimits&>;
  { m.mass_properties() } -> std::convertible_to<const MassProperties&>;
  { m.gravity_mps2() } -> std::convertible_to<double>;
};

}  // namespace tss::model
