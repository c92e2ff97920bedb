#pragma once
// A model the library does not contain: any 12-state aerodynamic model driven through
// first-order actuators. The four actuator positions are internal states of the model
// (state entries 12..15, after the rigid-body ones), so the commanded controls u reach the
// aerodynamics only through
//   a_dot = (u - a) / tau,
// which makes every control response lag by tau. It satisfies tss::model::RotorcraftModel:
// kStateSize, derivative(x, u) and limits(), plus the optional initial_trim_guess.
#include <tss/core/state.hpp>
#include <tss/model/control_limits.hpp>
#include <tss/model/model_concept.hpp>
#include <tss/model/trim_guess.hpp>

namespace custom {

template <tss::model::RotorcraftModel Aero>
class ActuatorLagModel {
 public:
  static_assert(Aero::kStateSize == tss::core::kRigidBodyStateSize, "wraps a 12-state model");
  static constexpr int kActuatorStart = tss::core::kRigidBodyStateSize;  // a_A, a_B, a_C, a_P
  static constexpr int kStateSize = kActuatorStart + tss::core::kControlSize;
  template <typename Scalar>
  using State = tss::core::StateVector<Scalar, kStateSize>;

  // time_constants_s: tau of each actuator, in control role order (delta_A, delta_B,
  // delta_C, delta_P).
  ActuatorLagModel(Aero aero, tss::core::Control time_constants_s)
      : aero_(std::move(aero)), tau_s_(time_constants_s) {}

  template <typename Scalar>
  State<Scalar> derivative(const State<Scalar>& x,
                           const tss::core::ControlVector<Scalar>& u) const {
    const tss::core::ControlVector<Scalar> a = x.template tail<tss::core::kControlSize>();
    const tss::core::StateVector<Scalar> rigid = x.template head<kActuatorStart>();
    State<Scalar> xdot;
    xdot.template head<kActuatorStart>() = aero_.derivative(rigid, a);
    xdot.template tail<tss::core::kControlSize>() =
        (u - a).cwiseQuotient(tau_s_.template cast<Scalar>());
    return xdot;
  }

  const tss::model::ControlLimits& limits() const { return aero_.limits(); }
  const Aero& aerodynamics() const { return aero_; }

  // Trim: the aerodynamic model's guess, with the actuators at the guessed controls.
  tss::model::TrimGuess<kStateSize> initial_trim_guess(double speed_mps) const {
    tss::model::TrimGuess<kStateSize> guess;
    if constexpr (requires { aero_.initial_trim_guess(speed_mps); }) {
      const auto g = aero_.initial_trim_guess(speed_mps);
      guess.phi_rad = g.phi_rad;
      guess.theta_rad = g.theta_rad;
      guess.controls = g.controls;
    } else {
      guess.controls = 0.5 * (limits().min + limits().max);
    }
    guess.internal = guess.controls;
    return guess;
  }

 private:
  Aero aero_;
  tss::core::Control tau_s_;
};

}  // namespace custom
