#pragma once
// The fast (inner) problem of one sub-interval [t0, t0 + delta_t] (paper Sec. III): the fast
// controls u_F = (delta_A, delta_B, delta_P), constant over delta_t, such that the attitude
// at the end meets the filtered command. Newton's method (numerics/newton.hpp) with a
// forward-difference Jacobian from short RK4 integrations of the model (step delta_eta),
// warm-started from the previous sub-interval; by default the Jacobian is carried over from
// the previous sub-interval and recomputed when a step stalls. The model's internal states
// ride along in the integrations. Fixed-size types only: no heap allocation.
#include <vector>

#include "tss/core/solver_status.hpp"
#include "tss/inverse/command_spline.hpp"
#include "tss/inverse/options.hpp"
#include "tss/model/model_concept.hpp"
#include "tss/numerics/newton.hpp"
#include "tss/sim/counted_dynamics.hpp"
#include "tss/sim/rk4.hpp"

namespace tss::inverse {

template <int StateSize>
struct FastResult {
  core::SolverStatus status = core::SolverStatus::kMaxIterations;
  core::Vector3<double> fast_controls = core::Vector3<double>::Zero();
  core::StateVector<double, StateSize> end_state = core::StateVector<double, StateSize>::Zero();
  int iterations = 0;
  double residual_rad = 0.0;
  int violated_control = -1;  // role index when saturated
};

template <model::RotorcraftModel Model>
class FastProblem {
 public:
  using State = model::StateOf<Model>;
  using Result = FastResult<Model::kStateSize>;

  FastProblem(sim::CountedDynamics<Model>& dynamics, const TssOptions& options)
      : f_(dynamics), options_(options) {
    flight_.resize(static_cast<std::size_t>(options.rk4_steps_per_fast_interval()));
  }

  // The RK4 steps of the last solve's converged integration: the state at the start of each
  // step and the control held over it. In the drift-corrected scheme this is the verifying
  // flight of the sub-interval, bit for bit.
  struct FlownStep {
    State state;
    core::Control control;
  };
  const std::vector<FlownStep>& flight() const { return flight_; }

  // Full-model state at t0 + delta_t from x0 with fast controls u_F and the collective of
  // the command spline (held over each RK4 step at its mid-step value); `record` keeps the
  // steps in flight().
  State integrate(const State& x0, double t0, const CommandSpline& commands,
                  const core::Vector3<double>& fast, bool record = false) {
    const int n = options_.rk4_steps_per_fast_interval();
    const double h = options_.integration_step_s;
    State x = x0;
    for (int k = 0; k < n; ++k) {
      const double collective = commands.collective(t0 + (k + 0.5) * h);
      core::Control u;
      u << fast(0), fast(1), collective, fast(2);
      if (record) flight_[static_cast<std::size_t>(k)] = {x, u};
      x = sim::rk4_step(f_, x, u, h);
    }
    return x;
  }

  Result solve(const State& x0, double t0, const CommandSpline& commands,
               const core::Vector3<double>& target_attitude,
               const core::Vector3<double>& target_rate, const core::Vector3<double>& fast_guess) {
    Result result;
    numerics::NewtonSettings settings;
    settings.max_iterations = options_.max_newton_iterations;
    settings.tolerance = options_.attitude_tolerance_rad;
    settings.update = options_.jacobian_update;
    State x_end;
    // Linear extrapolation from the two previous sub-intervals starts Newton closer.
    const core::Vector3<double> start =
        has_previous_ ? core::Vector3<double>(2.0 * fast_guess - previous_) : fast_guess;
    previous_ = fast_guess;
    has_previous_ = true;
    const auto outcome = numerics::solve_newton<3>(
        [&](const core::Vector3<double>& u, bool probe) {
          const State x = integrate(x0, t0, commands, u, !probe);
          if (!probe) x_end = x;
          return residual(x, target_attitude, target_rate);
        },
        start, settings, jacobian_);
    const core::Vector3<double>& u = outcome.x;
    result.status = outcome.status;
    result.iterations = outcome.iterations;
    result.fast_controls = u;
    result.end_state = x_end;
    result.residual_rad = outcome.residual.template lpNorm<Eigen::Infinity>();
    core::Control full;
    full << u(0), u(1), commands.value(t0)(0), u(2);
    result.violated_control = f_.model().limits().first_violation(full, model::kLimitTolerance);
    if (result.violated_control == core::kDeltaC) result.violated_control = -1;  // slow side's job
    if (result.status == core::SolverStatus::kConverged && result.violated_control >= 0) {
      result.status = core::SolverStatus::kSaturated;
    }
    return result;
  }

 private:
  core::Vector3<double> residual(const State& x, const core::Vector3<double>& attitude,
                                 const core::Vector3<double>& rate) const {
    const core::Vector3<double> euler = core::euler(x);
    if (options_.fast_rate_time_s == 0.0) return euler - attitude;
    const core::Vector3<double> euler_rate =
        core::euler_rate_matrix(x(core::kPhi), x(core::kTheta)) * core::rates_B(x);
    return euler - attitude + options_.fast_rate_time_s * (euler_rate - rate);
  }

  sim::CountedDynamics<Model>& f_;
  const TssOptions& options_;
  numerics::NewtonJacobian<3> jacobian_;  // carried from sub-interval to sub-interval
  core::Vector3<double> previous_ = core::Vector3<double>::Zero();  // solution before the guess
  bool has_previous_ = false;
  std::vector<FlownStep> flight_;  // sized once: one entry per RK4 step of delta_t
};

}  // namespace tss::inverse
