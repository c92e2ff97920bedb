#pragma once
// Options of the two-timescale solver: plain structs with the paper's defaults and a
// validity check that says what is wrong (the YAML layer only fills these).
#include <cmath>
#include <string>

#include "tss/sim/forward_simulation.hpp"

namespace tss::inverse {

enum class ExtraCondition { kSideslip, kHeading };
enum class SlowPredictor { kCubicHelix, kRk4 };

struct Constraint {
  ExtraCondition kind = ExtraCondition::kSideslip;
  double value_rad = 0.0;  // beta or psi
};

struct TssOptions {
  double slow_step_s = 0.25;               // Delta_t
  int fast_intervals = 4;                  // N, delta_t = Delta_t / N
  double integration_step_s = 1.0 / 32.0;  // delta_eta (RK4)
  bool drift_correction = true;            // interleave slow, fast and verification (default)
  double drift_bandwidth_rad_s = 1.0;      // critically damped decay of the tracking error
  SlowPredictor predictor = SlowPredictor::kCubicHelix;
  bool neglect_fast_control_forces = false;       // u_F_bar' = 0 in the slow forces (paper Fig. 10)
  double attitude_filter_frequency_rad_s = 20.0;  // omega_n of the command filter
  double attitude_filter_damping = 1.0;           // zeta of the command filter
  // Feed the filter 2 zeta / omega_n ahead to cancel its lag. Off by default: it halves the
  // Bo-105 errors but makes the Puma's slow loop ring (README, drift-corrected scheme).
  bool attitude_filter_lead = false;
  // Fast-problem output: attitude error + rate_time_s * Euler-rate error at the end of each
  // delta_t. 0 is the paper's pure end-attitude condition (see README: it rings at delta_t).
  double fast_rate_time_s = 0.1;
  double position_tolerance_m = 1e-6;    // slow problem: |R(t_i) - R_target| after NLopt
  double attitude_tolerance_rad = 1e-9;  // fast problem Newton
  int max_slow_iterations = 200;
  int max_newton_iterations = 10;
  sim::Integrator verification_integrator = sim::Integrator::kRk4;

  double fast_step_s() const { return slow_step_s / fast_intervals; }
  int rk4_steps_per_fast_interval() const {
    return static_cast<int>(std::lround(fast_step_s() / integration_step_s));
  }

  // delta_t / delta_eta is a whole number of RK4 steps (and not absurdly many).
  bool integration_step_divides_fast_step() const {
    const double ratio = fast_step_s() / integration_step_s;
    return std::abs(ratio - std::round(ratio)) <= 1e-9 && ratio >= 1.0 - 1e-9 && ratio <= 1e6;
  }

  bool is_valid(std::string* why) const {
    auto fail = [&](const std::string& m) {
      if (why) *why = m;
      return false;
    };
    if (!(slow_step_s > 0.0) || !std::isfinite(slow_step_s))
      return fail("slow_step must be positive");
    if (fast_intervals < 1) return fail("fast_intervals must be a positive integer");
    if (!(integration_step_s > 0.0) || !std::isfinite(integration_step_s))
      return fail("integration_step must be positive");
    if (!integration_step_divides_fast_step())
      return fail("integration_step must divide delta_t = slow_step / fast_intervals");
    if (!(drift_bandwidth_rad_s > 0.0)) return fail("drift_bandwidth must be positive");
    if (!(attitude_filter_frequency_rad_s > 0.0))
      return fail("attitude filter frequency must be positive");
    if (!(attitude_filter_damping > 0.0)) return fail("attitude filter damping must be positive");
    if (!(fast_rate_time_s >= 0.0)) return fail("fast_rate_time must not be negative");
    return true;
  }
};

}  // namespace tss::inverse
