#pragma once
// The two-timescale inverse simulation (paper Sec. III) in two schemes:
//  - drift-corrected (default): slow problem, fast problem and verification interleaved per
//    slow interval; each interval starts from the simulated state and asks the slow problem
//    to remove the accumulated position and velocity error along a critically damped
//    second-order decay (bandwidth drift_bandwidth_rad_s);
//  - the paper's scheme: the whole slow solution on the ideal trajectory, then the fast
//    problem, then the open-loop verifying simulation.
// Both return open-loop control histories.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "tss/inverse/attitude_filter.hpp"
#include "tss/inverse/fast_problem.hpp"
#include "tss/inverse/model_failure.hpp"
#include "tss/inverse/power_limit.hpp"
#include "tss/inverse/result.hpp"
#include "tss/inverse/slow_problem.hpp"
#include "tss/inverse/verification.hpp"
#include "tss/trajectory/desired_trajectory.hpp"

namespace tss::inverse {

namespace detail {

// Error at tau of e_ddot + 2 w e_dot + w^2 e = 0 from (e0, e_dot0): (e0 + (e_dot0 + w e0) tau) e^-w
// tau.
inline core::Vector3<double> critically_damped(const core::Vector3<double>& e0,
                                               const core::Vector3<double>& e_dot0, double w,
                                               double tau) {
  return (e0 + (e_dot0 + w * e0) * tau) * std::exp(-w * tau);
}

// Its rate: (e_dot0 - w (e_dot0 + w e0) tau) e^-w tau.
inline core::Vector3<double> critically_damped_rate(const core::Vector3<double>& e0,
                                                    const core::Vector3<double>& e_dot0, double w,
                                                    double tau) {
  return (e_dot0 - w * (e_dot0 + w * e0) * tau) * std::exp(-w * tau);
}

}  // namespace detail

template <model::RotorcraftModel Model>
class TssSolver {
 public:
  using State = model::StateOf<Model>;

  TssSolver(const Model& model, const trajectory::DesiredTrajectory& desired,
            const Constraint& constraint, const TssOptions& options)
      : model_(model), desired_(desired), constraint_(constraint), options_(options) {}

  void set_progress(ProgressCallback progress) { progress_ = std::move(progress); }
  // The environment flown in (not owned); none: calm ISA sea-level air.
  void set_air(const env::AirField* air) { air_ = air; }

  // x0, u0: the trimmed initial state (internal states included) and controls.
  InverseResult solve(const State& x0, const core::Control& u0) {
    InverseResult result;
    result.method = Method::kTss;
    TssDetails& details = result.details.emplace<TssDetails>();
    details.drift_correction = options_.drift_correction;
    if (const auto problem = options_.problem()) {  // a caller of this class, not solve()
      result.status = core::SolverStatus::kInvalidInput;
      result.message = "invalid options: tss." + problem->text();
      return result;
    }
    result.fast_step_s = options_.fast_step_s();
    const int intervals =
        static_cast<int>(std::floor(desired_.duration_s() / options_.slow_step_s + 1e-9));
    const SlowControl z0(u0(core::kDeltaC), x0(core::kPhi), x0(core::kTheta), x0(core::kPsi));
    result.commands = CommandSpline(0.0, options_.slow_step_s, z0);
    // Everything the loops append to is sized here: nothing allocates per interval.
    result.commands.reserve(static_cast<std::size_t>(intervals) + 2);
    details.slow.reserve(intervals);
    result.fast_controls.reserve(static_cast<std::size_t>(intervals) * options_.fast_intervals + 1);
    x_end_ = x0;
    computed_to_s_ = 0.0;
    if (options_.verification_reuses_fast_flight()) {
      result.flown.internal_size = model::internal_state_size_v<Model>;
      result.flown.reserve(static_cast<std::size_t>(intervals) * options_.fast_intervals *
                               options_.rk4_steps_per_fast_interval() +
                           1);
    }
    if (options_.drift_correction) {
      solve_interleaved(x0, u0, z0, intervals, result);
    } else {
      solve_paper_scheme(x0, u0, z0, intervals, result);
    }
    result.saturation_mode = options_.saturation;
    result.saturations = std::move(saturations_.intervals());
    saturations_ = SaturationLog();
    details.held_slow_intervals = held_slow_intervals_;
    held_slow_intervals_ = 0;
    if (options_.verification_reuses_fast_flight()) {
      close_reused_flight(x_end_, result);
    } else {
      inverse::verify(model_, x0, options_.integration_step_s, options_.verification_integrator,
                      result, air_);
    }
    return result;
  }

 private:
  using Dynamics = sim::CountedDynamics<Model>;

  // Where the interval from t0 should take the slow states that start at `start`: the desired
  // path at t1 (and at t0 + hold.horizon_s, the hold's objective), plus what is left of
  // the error at t0 after a critically damped decay (none when the start is on the path).
  SlowTarget slow_target(double t0, const SlowStart& start) const {
    const auto des0 = desired_.at(t0);
    const core::Vector3<double> e0 = start.position_I - des0.position,
                                e_dot0 = start.velocity_I - des0.velocity;
    const double w = options_.drift_bandwidth_rad_s;
    SlowTarget target;
    const double dt = options_.slow_step_s;
    const auto des1 = desired_.at(t0 + dt);
    target.position_I = des1.position + detail::critically_damped(e0, e_dot0, w, dt);
    target.velocity_I = des1.velocity + detail::critically_damped_rate(e0, e_dot0, w, dt);
    target.extra_rad = constraint_.target_rad(t0 + dt);
    // Past the end of the maneuver the path goes on at its final velocity.
    const double h = options_.hold.horizon_s;
    const double t_h = std::min(t0 + h, desired_.duration_s());
    const auto des_h = desired_.at(t_h);
    target.horizon_position_I = des_h.position + (t0 + h - t_h) * des_h.velocity +
                                detail::critically_damped(e0, e_dot0, w, h);
    target.horizon_velocity_I = des_h.velocity + detail::critically_damped_rate(e0, e_dot0, w, h);
    return target;
  }

  AttitudeFilter make_filter(const State& x0) const {
    AttitudeFilter filter(options_.attitude_filter_frequency_rad_s,
                          options_.attitude_filter_damping, options_.attitude_filter_lead);
    filter.reset(core::euler(x0));
    return filter;
  }
  static core::Vector3<double> fast_part(const core::Control& u) {
    return {u(core::kDeltaA), u(core::kDeltaB), u(core::kDeltaP)};
  }

  // Drift-corrected scheme. The slow problem runs one interval ahead: while interval i is
  // flown from the simulated state x(t_i), interval i+1 is solved from the slow states
  // predicted at t_{i+1} from x(t_i) under z_i. That makes the C1 cubic through the interval
  // solutions available causally with the paper's centred nodes, (z_i + z_{i+1})/2 at
  // t_{i+1}, instead of lagging the commands by half an interval.
  void solve_interleaved(const State& x0, const core::Control& u0, const SlowControl& z0,
                         int intervals, InverseResult& result) {
    Dynamics slow_f(model_, air_), fast_f(model_, air_);
    SlowProblem<Model> slow(slow_f, options_, constraint_, x0, u0);
    FastProblem<Model> fast(fast_f, options_);
    AttitudeFilter filter = make_filter(x0);
    State x = x0;
    core::Vector3<double> u_fast = fast_part(u0);
    const double dt = options_.slow_step_s;

    auto solve_interval = [&](int i, const SlowStart& start, const SlowControl& guess,
                              SlowControl& z) {
      const double t0 = i * dt;
      const double c0 = phase_seconds_now();
      slow_f.set_time(t0);  // the quasi-steady balance sees the air of the interval's start
      const SlowTarget target = slow_target(t0, start);
      const CollectiveCeiling ceiling = power_ceiling(t0, start, target, x, u_fast);
      const SlowSolution sol = slow.solve(start, target, guess, ceiling);
      result.stats.slow.cpu_seconds += phase_seconds_now() - c0;
      result.stats.slow_evaluations += sol.iterations;
      result.tss()->slow.push_back(
          {t0, sol.z, sol.fast_controls_bar, sol.position_residual_m, sol.iterations});
      z = sol.z;
      record_slow_hold(sol, t0);
      return record_slow_failure(sol, t0, result);
    };

    // A model's exception ends the run where the controls have got to, the flight kept.
    try {
      SlowControl z_now;
      if (intervals == 0 ||
          !solve_interval(0, {core::position_I(x), core::velocity_I(x)}, z0, z_now)) {
        result.stats.slow.rhs_evaluations = slow_f.evaluations() + ceilings_.take_evaluations();
        return;
      }
      for (int i = 0; i < intervals; ++i) {
        const double t0 = i * dt;
        SlowControl z_next = z_now;
        bool next_solved = false;
        if (i + 1 < intervals) {
          double c0 = phase_seconds_now();
          slow_f.set_time(t0);
          const SlowStart predicted =
              slow.predict_end({core::position_I(x), core::velocity_I(x)}, z_now);
          result.stats.slow.cpu_seconds += phase_seconds_now() - c0;
          next_solved = solve_interval(i + 1, predicted, z_now, z_next);
        }
        if (next_solved) {
          result.commands.push_node(0.5 * (z_now + z_next), (z_next - z_now) / dt);
        } else {
          // The last interval, or the next one failed (its failure is recorded): this interval
          // is still flown, on a command that ends level, so that the results reach the failure.
          result.commands.push_node(z_now, SlowControl::Zero());
        }
        const double c0 = phase_seconds_now();
        const bool fast_ok = fly_fast_intervals(fast, filter, t0, x, u_fast, result);
        result.stats.fast.cpu_seconds += phase_seconds_now() - c0;
        result.end_time_s = fast_ok ? t0 + dt : result.failure_time_s;
        if (!fast_ok || (!next_solved && i + 1 < intervals)) break;
        z_now = z_next;
      }
    } catch (const std::exception& e) {
      record_model_failure(e, computed_to_s_, result);
    }
    result.stats.slow.rhs_evaluations = slow_f.evaluations() + ceilings_.take_evaluations();
    result.stats.fast.rhs_evaluations = fast_f.evaluations();
  }

  // hold, with a model that has a power limit: the largest collective the power and torque
  // limits allow over the interval, at its start (the slow states there, the attitude,
  // internal states and cyclic and pedals flown now) and at the velocity it is to end with
  // (arresting a descent needs more power at the end than at the start), which the slow
  // problem's collective does not exceed.
  CollectiveCeiling power_ceiling(double t0, const SlowStart& start, const SlowTarget& target,
                                  State x, const core::Vector3<double>& u_fast) {
    core::Control u;
    u << u_fast(0), u_fast(1), 0.0, u_fast(2);
    CollectiveCeiling lowest;
    core::position_I(x) = start.position_I;
    for (const core::Vector3<double>& v : {start.velocity_I, target.velocity_I}) {
      core::velocity_I(x) = v;
      const CollectiveCeiling c = ceilings_.at(t0, x, u, air_);
      if (c.value_rad < lowest.value_rad) lowest = c;
    }
    return lowest;
  }

  void solve_paper_scheme(const State& x0, const core::Control& u0, const SlowControl& z0,
                          int intervals, InverseResult& result) {
    Dynamics slow_f(model_, air_), fast_f(model_, air_);
    SlowProblem<Model> slow(slow_f, options_, constraint_, x0, u0);
    const double dt = options_.slow_step_s;
    // 1. The whole slow solution on the ideal trajectory.
    double c0 = phase_seconds_now();
    SlowControl z_prev = z0;
    std::vector<SlowControl> solutions;
    solutions.reserve(intervals);
    int solved = 0;
    for (int i = 0; i < intervals; ++i) {
      const double t0 = i * dt;
      const auto des0 = desired_.at(t0);
      const SlowStart start{des0.position, des0.velocity};
      slow_f.set_time(t0);
      SlowSolution sol;
      try {
        sol = slow.solve(start, slow_target(t0, start), z_prev);
      } catch (const std::exception& e) {  // the intervals solved before it are still flown
        record_model_failure(e, t0, result);
        break;
      }
      result.stats.slow_evaluations += sol.iterations;
      result.tss()->slow.push_back(
          {t0, sol.z, sol.fast_controls_bar, sol.position_residual_m, sol.iterations});
      record_slow_hold(sol, t0);
      if (!record_slow_failure(sol, t0, result)) break;
      solutions.push_back(sol.z);
      z_prev = sol.z;
      ++solved;
    }
    // C1 cubic through the interval solutions: node values are the means of neighbouring
    // intervals, slopes their differences.
    for (int i = 1; i <= solved; ++i) {
      const SlowControl& a = solutions[i - 1];
      const SlowControl& b = i < solved ? solutions[i] : a;
      result.commands.push_node(0.5 * (a + b),
                                i < solved ? SlowControl((b - a) / dt) : SlowControl::Zero());
    }
    result.stats.slow.cpu_seconds = phase_seconds_now() - c0;
    result.end_time_s = solved * dt;

    // 2. The fast problem along the slow solution: slow states from the ideal trajectory.
    c0 = phase_seconds_now();
    FastProblem<Model> fast(fast_f, options_);
    AttitudeFilter filter = make_filter(x0);
    State x = x0;
    core::Vector3<double> u_fast = fast_part(u0);
    try {
      for (int i = 0; i < solved; ++i) {
        if (!fly_fast_intervals(fast, filter, i * dt, x, u_fast, result,
                                /*slow_from_ideal=*/true)) {
          result.end_time_s = result.failure_time_s;
          break;
        }
      }
    } catch (const std::exception& e) {
      record_model_failure(e, computed_to_s_, result);
    }
    result.stats.fast.cpu_seconds = phase_seconds_now() - c0;
    result.stats.slow.rhs_evaluations = slow_f.evaluations();
    result.stats.fast.rhs_evaluations = fast_f.evaluations();
  }

  // Fast problem over the N sub-intervals of the slow interval starting at t0. x and u_fast
  // carry over. Returns false (with the failure recorded) on saturation or divergence.
  bool fly_fast_intervals(FastProblem<Model>& fast, AttitudeFilter& filter, double t0, State& x,
                          core::Vector3<double>& u_fast, InverseResult& result,
                          bool slow_from_ideal = false) {
    const double h = options_.fast_step_s();
    for (int k = 0; k < options_.fast_intervals; ++k) {
      const double tk = t0 + k * h;
      if (slow_from_ideal) {
        const auto des = desired_.at(tk);
        core::velocity_I(x) = des.velocity;
        core::position_I(x) = des.position;
      }
      filter.advance(tk, tk + h, result.commands);
      const auto fr = fast.solve(x, tk, result.commands, filter.attitude(), filter.rate(), u_fast);
      result.stats.newton_iterations += fr.iterations;
      if (fr.status != core::SolverStatus::kConverged) {
        // The first failure in time is the one reported (a later slow interval's may have
        // been recorded already).
        result.status = fr.status;
        result.failure_time_s = tk;
        result.failed_control = -1;
        if (fr.violated_control >= 0) {
          const int role = fr.violated_control;
          const int idx = role == core::kDeltaA ? 0 : role == core::kDeltaB ? 1 : 2;
          set_limit_failure(result, tk, role, fr.violation, fr.fast_controls(idx), model_.limits());
        } else {
          result.message = "fast problem did not converge at t = " + std::to_string(tk) +
                           " s (attitude residual " + std::to_string(fr.residual_rad) + " rad)";
        }
        return false;
      }
      if (fr.held_unmet) ++result.unmet_held_steps;
      for (int j = 0; j < 3; ++j) {
        if (fr.held[j].held())
          saturations_.record(kFastRoles[j], fr.held[j], HoldingProblem::kFast, tk, tk + h);
      }
      u_fast = fr.fast_controls;
      core::Control u;
      u << u_fast(0), u_fast(1), 0.0, u_fast(2);
      result.fast_controls.push_back(tk, u);
      if (!slow_from_ideal && options_.verification_reuses_fast_flight()) {
        const double h_eta = options_.integration_step_s;
        const auto& steps = fast.flight();
        for (std::size_t j = 0; j < steps.size(); ++j)
          result.flown.push_back(tk + static_cast<double>(j) * h_eta, steps[j].state,
                                 steps[j].control);
      }
      x = fr.end_state;
      x_end_ = x;
      computed_to_s_ = tk + h;
    }
    if (progress_) progress_(t0 + options_.slow_step_s, desired_.duration_s());
    return true;
  }

  // The verifying flight kept from the fast problem: its last sample (the state where the
  // controls end, with the control the history holds there, as sim::simulate would record),
  // and the outcome. The fast problem failed on any non-finite state before it got here.
  void close_reused_flight(const State& x_end, InverseResult& result) const {
    const double h = options_.integration_step_s;
    result.flown.push_back(result.end_time_s, x_end,
                           computed_controls(result)(result.end_time_s + 0.5 * h));
    result.flown.rhs_evaluations = 0;
    result.flown.ok = x_end.allFinite();
    result.verification.integrator = sim::Integrator::kRk4;
    result.verification.ok = result.flown.ok;
    result.verification.message = result.flown.ok ? "" : "non-finite state at the end";
  }

  // The controls a held slow interval kept at their limits, over [t0, t0 + Delta_t].
  void record_slow_hold(const SlowSolution& sol, double t0) {
    if (sol.status != core::SolverStatus::kConverged) return;
    if (sol.solved_held) ++held_slow_intervals_;
    if (!sol.held()) return;
    const double dt = options_.slow_step_s;
    if (sol.held_collective.held())
      saturations_.record(core::kDeltaC, sol.held_collective, HoldingProblem::kSlow, t0, t0 + dt);
    for (int j = 0; j < 3; ++j) {
      if (sol.held_quasi_steady[j] == numerics::Bound::kFree) continue;
      saturations_.record(kFastRoles[j], LimitKind::kPosition, HoldingProblem::kQuasiSteady, t0,
                          t0 + dt, std::numeric_limits<double>::quiet_NaN());
    }
  }

  bool record_slow_failure(const SlowSolution& sol, double t0, InverseResult& result) {
    if (sol.status == core::SolverStatus::kConverged) return true;
    result.status = sol.status;
    result.failure_time_s = t0;
    result.end_time_s = t0;
    if (sol.status == core::SolverStatus::kSaturated) {
      const int role = sol.violated_control;
      const double value = role == core::kDeltaC   ? sol.z(0)
                           : role == core::kDeltaA ? sol.fast_controls_bar(0)
                           : role == core::kDeltaB ? sol.fast_controls_bar(1)
                                                   : sol.fast_controls_bar(2);
      set_limit_failure(result, t0, role, sol.violation, value, model_.limits());
      result.message += " (slow problem: the trajectory is not flyable within the control limits)";
    } else {
      result.message = "slow problem did not converge at t = " + std::to_string(t0) +
                       " s (interval to " + std::to_string(t0 + options_.slow_step_s) +
                       " s): position residual " + std::to_string(sol.position_residual_m) +
                       " m, extra-condition residual " + std::to_string(sol.extra_residual) +
                       " rad" + (sol.message.empty() ? "" : " (" + sol.message + ")");
    }
    return false;
  }

  const Model& model_;
  const trajectory::DesiredTrajectory& desired_;
  Constraint constraint_;
  TssOptions options_;
  ProgressCallback progress_;
  const env::AirField* air_ = nullptr;
  State x_end_ = State::Zero();  // where the flown sub-intervals have got to
  double computed_to_s_ = 0.0;   // how far the fast controls are computed
  SaturationLog saturations_;    // hold: the controls kept at their limits so far
  int held_slow_intervals_ = 0;  // hold: slow intervals the held problem solved so far
  // hold: the power's ceilings on each slow interval's collective.
  CollectiveCeilings<Model> ceilings_{model_, options_.saturation};
};

}  // namespace tss::inverse
