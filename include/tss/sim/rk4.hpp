#pragma once
// The model flown by RK4 with the control held constant over each step, the paper's
// integrator (step delta_eta). The step itself is numerics::rk4_step; this only holds u.
#include "tss/core/state.hpp"
#include "tss/numerics/rk4.hpp"

namespace tss::sim {

// f(x, u) -> x_dot; any callable, typically CountedDynamics. x is any model's state.
template <typename Dynamics, typename State>
State rk4_step(Dynamics& f, const State& x, const core::Control& u, double h) {
  return numerics::rk4_step([&](double, const State& y) { return State(f(y, u)); }, 0.0, x, h);
}

// n equal RK4 steps of size h with a constant control.
template <typename Dynamics, typename State>
State rk4_steps(Dynamics& f, State x, const core::Control& u, double h, int n) {
  for (int i = 0; i < n; ++i) x = rk4_step(f, x, u, h);
  return x;
}

}  // namespace tss::sim
