#pragma once
// Forward simulation of a model driven by a control history u(t), with RK4 at a fixed step
// or CVODE sampled at the same step, behind one function.
#include <cmath>
#include <cstdint>
#include <exception>
#include <memory>
#include <string>

#include "tss/model/model_concept.hpp"
#include "tss/sim/control_history.hpp"
#include "tss/sim/counted_dynamics.hpp"
#include "tss/sim/cvode_integrator.hpp"
#include "tss/sim/rk4.hpp"
#include "tss/sim/trajectory.hpp"

namespace tss::sim {

enum class Integrator { kRk4, kCvode };

struct SimulationOptions {
  double step_s = 1.0 / 32.0;  // delta_eta; also the output sample interval
  Integrator integrator = Integrator::kRk4;
  CvodeOptions cvode;
  const env::AirField* air = nullptr;  // the environment; none: calm ISA sea-level air
};

template <model::RotorcraftModel Model, ControlHistory History>
Trajectory simulate(const Model& model, const model::StateOf<Model>& x0, const History& u,
                    double t0_s, double t1_s, const SimulationOptions& options = {}) {
  using State = model::StateOf<Model>;
  CountedDynamics<Model> f(model, options.air);
  const double h = options.step_s;
  const auto steps = static_cast<std::size_t>(std::llround((t1_s - t0_s) / h));
  Trajectory out;
  out.internal_size = model::internal_state_size_v<Model>;
  out.reserve(steps + 1);

  std::unique_ptr<CvodeIntegrator> cvode;
  if (options.integrator == Integrator::kCvode) {
    cvode = std::make_unique<CvodeIntegrator>(
        Model::kStateSize,
        [&f](double t, const double* x_in, const core::Control& c, double* xdot_out) {
          Eigen::Map<State> xdot(xdot_out);
          xdot = f(t, State(Eigen::Map<const State>(x_in)), c);
        },
        options.cvode);
    cvode->reset(t0_s, x0.data());
  }

  State x = x0;
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = t0_s + static_cast<double>(k) * h;
    const core::Control uk = u(t + 0.5 * h);
    out.push_back(t, x, uk);
    if (k == steps) break;
    if (cvode) {
      if (!cvode->advance(t + h, uk, x.data())) {
        out.ok = false;
        out.message = cvode->message() + " at t = " + std::to_string(t) + " s";
        break;
      }
    } else {
      try {  // a model's exception ends the flight here, the samples before it kept
        x = rk4_step(f, t, x, uk, h);
      } catch (const std::exception& e) {
        out.ok = false;
        out.message = "the model failed at t = " + std::to_string(t) + " s: " + e.what();
        break;
      }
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
