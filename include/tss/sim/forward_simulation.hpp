#pragma once
// Forward simulation of the full 12-state model driven by a control history u(t), with
// RK4 at a fixed step or CVODE sampled at the same step, behind one function.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "tss/sim/control_history.hpp"
#include "tss/sim/counted_dynamics.hpp"
#include "tss/sim/cvode_integrator.hpp"
#include "tss/sim/rk4.hpp"

namespace tss::sim {

enum class Integrator { kRk4, kCvode };

struct SimulationOptions {
  double step_s = 1.0 / 32.0;  // delta_eta; also the output sample interval
  Integrator integrator = Integrator::kRk4;
  CvodeOptions cvode;
};

struct Trajectory {
  std::vector<double> time_s;
  std::vector<core::State> state;
  std::vector<core::Control> control;  // the control held over the step that starts here
  std::uint64_t rhs_evaluations = 0;
  bool ok = true;
  std::string message;
};

template <model::RotorcraftModel Model, ControlHistory History>
Trajectory simulate(const Model& model, const core::State& x0, const History& u, double t0_s,
                    double t1_s, const SimulationOptions& options = {}) {
  CountedDynamics<Model> f(model);
  const double h = options.step_s;
  const auto steps = static_cast<std::size_t>(std::llround((t1_s - t0_s) / h));
  Trajectory out;
  out.time_s.reserve(steps + 1);
  out.state.reserve(steps + 1);
  out.control.reserve(steps + 1);

  CvodeIntegrator* cvode = nullptr;
  std::unique_ptr<CvodeIntegrator> cvode_owner;
  if (options.integrator == Integrator::kCvode) {
    cvode_owner = std::make_unique<CvodeIntegrator>(
        [&f](const core::State& x, const core::Control& c) { return f(x, c); }, options.cvode);
    cvode = cvode_owner.get();
    cvode->reset(t0_s, x0);
  }

  core::State x = x0;
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = t0_s + static_cast<double>(k) * h;
    const core::Control uk = u(t + 0.5 * h);
    out.time_s.push_back(t);
    out.state.push_back(x);
    out.control.push_back(uk);
    if (k == steps) break;
    if (cvode) {
      if (!cvode->advance(t + h, uk, x)) {
        out.ok = false;
        out.message = cvode->message();
        break;
      }
    } else {
      x = rk4_step(f, x, uk, h);
    }
    if (!x.allFinite()) {
      out.ok = false;
      out.message = "state became non-finite at t = " + std::to_string(t + h) + " s";
      break;
    }
  }
  out.rhs_evaluations = f.evaluations();
  return out;
}

}  // namespace tss::sim
