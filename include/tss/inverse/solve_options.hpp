#pragma once
// Everything inverse::solve needs to know besides the model, the trajectory and the extra
// condition: the method and all its settings, in one plain struct with a validity check.
#include <cmath>
#include <string>

#include "tss/inverse/options.hpp"
#include "tss/inverse/result.hpp"

namespace tss::inverse {

struct SolveOptions {
  Method method = Method::kTss;
  // The two-timescale settings; LO and the integration method take their step (delta_t =
  // slow_step_s / fast_intervals), integration step and verification integrator from here.
  TssOptions tss;
  double lo_delay_s = 0.5;  // LO's look-ahead delta_tau (the integration method: delta_t)
  int lo_max_newton_iterations = 20;
  // LO and integration steps: Newton (default) or SLSQP as the paper's LO (lo_slsqp_step.hpp).
  LoOptions::StepSolver lo_solver = LoOptions::StepSolver::kNewton;
  ProgressCallback progress;  // optional: (time done, total time) as the solve advances

  // The baselines' options as the method runs them.
  LoOptions lo() const {
    LoOptions lo;
    lo.step_s = tss.fast_step_s();
    lo.integration_step_s = tss.integration_step_s;
    lo.delay_s = method == Method::kIntegration ? lo.step_s : lo_delay_s;
    lo.position_tolerance_m = tss.position_tolerance_m;
    lo.max_newton_iterations = lo_max_newton_iterations;
    lo.step_solver = lo_solver;
    lo.jacobian_update = tss.jacobian_update;
    lo.verification_integrator = tss.verification_integrator;
    lo.saturation = tss.saturation;
    return lo;
  }

  // Field names in the messages are this struct's (tss.fast_intervals, lo_delay_s, ...).
  bool is_valid(std::string* why) const {
    std::string inner;
    if (!tss.is_valid(&inner)) {
      if (why) *why = "tss." + inner;
      return false;
    }
    if (tss.jacobian_update == numerics::JacobianUpdate::kFixed) {
      if (why) *why = "tss.jacobian_update must be carried or fresh";
      return false;
    }
    if (method == Method::kLo) {
      if (!(lo_delay_s > 0.0) || !std::isfinite(lo_delay_s)) {
        if (why) *why = "lo_delay_s must be positive and finite";
        return false;
      }
      if (!lo().is_valid(&inner)) {
        if (why) *why = inner.rfind("delay_s", 0) == 0 ? "lo_" + inner : "lo: " + inner;
        return false;
      }
    }
    if (method != Method::kTss && lo_max_newton_iterations < 1) {
      if (why) *why = "lo_max_newton_iterations must be at least 1";
      return false;
    }
    return true;
  }
};

}  // namespace tss::inverse
