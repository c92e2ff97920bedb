#pragma once
// Control ranges and rate limits in the model's native unit (its ControlUnit), and the
// fraction-of-full-range convention of the paper's figures (-1..1 for delta_A, delta_B,
// delta_P; 0..1 for delta_C).
//
// Rate of a control history: the controls are constant over each control step delta_t
// (a C1 spline for the two-timescale collective), so the rate of a piecewise-constant control
// is its change from one step to the next divided by delta_t, the actuator's ramp between
// the two values; |u_k - u_(k-1)| <= rate_per_s * delta_t.
#include <cmath>
#include <limits>
#include <string>

#include "tss/core/state.hpp"

namespace tss::model {

// A control within this of its limit counts as inside (native units, rad): the limits are
// exact numbers, the controls come out of iterations converged to about 1e-9.
inline constexpr double kLimitTolerance = 1e-9;

// What a model's control numbers are: blade-pitch angles in rad (the built-in models), or a
// simulator's normalised pilot inputs with no angle behind them (JSBSim's fcs/*-cmd-norm). The
// reports label the controls with it; the solvers do not look at it.
enum class ControlUnit { kRadian, kNormalised };

inline const char* to_string(ControlUnit unit) {
  return unit == ControlUnit::kRadian ? "rad" : "normalised";
}

struct ControlLimits {
  core::Control min = core::Control::Constant(-1.0);
  core::Control max = core::Control::Constant(1.0);
  // Largest |du/dt| (native unit per second); infinity: no rate limit.
  core::Control rate_per_s = core::Control::Constant(std::numeric_limits<double>::infinity());
  ControlUnit unit = ControlUnit::kRadian;  // of min, max, rate_per_s and the controls

  bool contains(const core::Control& u, double tolerance = 0.0) const {
    return ((u - min).array() >= -tolerance).all() && ((max - u).array() >= -tolerance).all();
  }
  // Index of the first control outside its range, or -1.
  int first_violation(const core::Control& u, double tolerance = 0.0) const {
    for (int i = 0; i < core::kControlSize; ++i) {
      if (u(i) < min(i) - tolerance || u(i) > max(i) + tolerance) return i;
    }
    return -1;
  }
  double fraction(int i, double value) const {
    const double share = (value - min(i)) / (max(i) - min(i));  // 0..1 of the travel
    return i == core::kDeltaC ? share : 2.0 * share - 1.0;
  }
  bool has_rate_limit(int i) const { return std::isfinite(rate_per_s(i)); }
  bool is_valid(std::string* why = nullptr) const {
    for (int i = 0; i < core::kControlSize; ++i) {
      if (!(min(i) < max(i))) {
        if (why) *why = std::string(core::kControlNames[i]) + ": min must be below max";
        return false;
      }
      if (!(rate_per_s(i) > 0.0)) {
        if (why) *why = std::string(core::kControlNames[i]) + ": rate limit must be positive";
        return false;
      }
    }
    return true;
  }
};

}  // namespace tss::model
