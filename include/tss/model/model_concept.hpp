#pragma once
// What the library needs from a rotorcraft model, and nothing more. A model
//  - declares its state size, kStateSize >= 12: the 12 rigid-body entries of core/state.hpp
//    first, in that order, then any internal states of its own (flapping, inflow, actuators);
//  - computes x_dot = f(x, u) for a state of that size and the four controls in role order
//    (delta_A, delta_B, delta_C, delta_P), in its native units;
//  - gives the control ranges.
// Optionally it may offer a trim starting point, `initial_trim_guess(speed_mps)` returning a
// TrimGuess<kStateSize> (model/trim.hpp): without one, trim starts from level attitude,
// mid-range controls and zero internal states.
#include <concepts>

#include "tss/core/state.hpp"
#include "tss/model/control_limits.hpp"

namespace tss::model {

// The model's full state vector: 12 rigid-body entries, then its internal states.
template <typename M>
using StateOf = core::StateVector<double, M::kStateSize>;

template <typename M>
inline constexpr int internal_state_size_v = M::kStateSize - core::kRigidBodyStateSize;

template <typename M>
concept RotorcraftModel = requires {
  requires M::kStateSize >= core::kRigidBodyStateSize;
}
&&requires(const M& m, const StateOf<M>& x, const core::Control& u) {
  { m.derivative(x, u) } -> std::convertible_to<StateOf<M>>;
  { m.limits() } -> std::convertible_to<const ControlLimits&>;
};

}  // namespace tss::model
