#pragma once
// The verifying forward simulation every inverse method ends with: the full model flown
// open loop from the initial state with the computed controls. It is what the CSV reports.
#include <ctime>

#include "tss/inverse/result.hpp"
#include "tss/sim/forward_simulation.hpp"

namespace tss::inverse {

inline double cpu_seconds_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

template <typename Model>
void verify(const Model& model, const core::State& x0, double step_s, sim::Integrator integrator,
            InverseResult& result) {
  const double c0 = cpu_seconds_now();
  sim::SimulationOptions options;
  options.step_s = step_s;
  options.integrator = integrator;
  result.flown =
      sim::simulate(model, x0, computed_controls(result), 0.0, result.end_time_s, options);
  result.stats.verification.cpu_seconds = cpu_seconds_now() - c0;
  result.stats.verification.rhs_evaluations = result.flown.rhs_evaluations;
}

}  // namespace tss::inverse
