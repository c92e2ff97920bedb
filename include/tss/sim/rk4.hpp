#pragma once
// Classic fourth-order Runge-Kutta step with the control held constant over the step,
// the paper's integrator (step delta_eta). Allocation-free: fixed-size vectors only.
#include "tss/core/state.hpp"

namespace tss::sim {

// f(x, u) -> x_dot; any callable, typically CountedDynamics.
template <typename Dynamics>
core::State rk4_step(Dynamics& f, const core::State& x, const core::Control& u, double h) {
  const core::State k1 = f(x, u);
  const core::State k2 = f(core::State(x + 0.5 * h * k1), u);
  const core::State k3 = f(core::State(x + 0.5 * h * k2), u);
  const core::State k4 = f(core::State(x + h * k3), u);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// n equal RK4 steps of size h with a constant control.
template <typename Dynamics>
core::State rk4_steps(Dynamics& f, core::State x, const core::Control& u, double h, int n) {
  for (int i = 0; i < n; ++i) x = rk4_step(f, x, u, h);
  return x;
}

}  // namespace tss::sim
