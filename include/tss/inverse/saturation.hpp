#pragma once
// Actuator limits on both timescales (solver.saturation, docs/maneuver-format.md):
//  - stop (default): a control that would leave its position or rate limit ends the run,
//    with the time, the control and what it needed;
//  - hold: the solvers keep every control inside its limits (the slow problem minimises the
//    error it cannot remove, the fast problem and the LO/integration steps solve
//    box-constrained least squares) and the run goes on; each span a control spends held is
//    a SaturationInterval of the result.
// The box of one control step: position limits intersected with the rate limits around the
// previous control, |u - u_prev| <= rate * delta_t.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tss/core/state.hpp"
#include "tss/model/control_limits.hpp"
#include "tss/numerics/bound.hpp"

namespace tss::inverse {

enum class SaturationMode { kStop, kHold };
// A control's position or rate limit, or (models with power data, inverse/power_limit.hpp)
// the power available or the transmission's torque, which the collective runs into.
enum class LimitKind { kPosition, kRate, kPower, kTorque };

inline const char* to_string(SaturationMode m) {
  return m == SaturationMode::kStop ? "stop" : "hold";
}
inline const char* to_string(LimitKind k) {
  switch (k) {
    case LimitKind::kPosition:
      return "position";
    case LimitKind::kRate:
      return "rate";
    case LimitKind::kPower:
      return "power";
    case LimitKind::kTorque:
      return "torque";
  }
  return "?";
}

// Which problem held the control: the slow problem (the collective it commands, or the
// quasi-steady cyclic and pedals u_F_bar it plans with, which are not the flown controls),
// the fast problem (cyclic and pedals) or a step of LO or the integration method (all four).
enum class HoldingProblem { kSlow, kQuasiSteady, kFast, kStep };
inline const char* to_string(HoldingProblem p) {
  switch (p) {
    case HoldingProblem::kSlow:
      return "slow";
    case HoldingProblem::kQuasiSteady:
      return "slow (quasi-steady)";
    case HoldingProblem::kFast:
      return "fast";
    case HoldingProblem::kStep:
      return "step";
  }
  return "?";
}
// Whether the held control is one that is flown (the CSV's delta_X_sat columns).
inline bool holds_flown_control(HoldingProblem p) { return p != HoldingProblem::kQuasiSteady; }

struct SaturationInterval {
  int control = -1;  // role index (core::kDeltaA ...)
  LimitKind kind = LimitKind::kPosition;
  HoldingProblem problem = HoldingProblem::kFast;
  double start_s = 0.0, end_s = 0.0;
  // The largest demand beyond the limit: the unconstrained solution's distance past the
  // position limit (native unit) or its rate past the rate limit (native unit per s); NaN
  // where the unconstrained problem had no solution to measure.
  double max_excess = std::numeric_limits<double>::quiet_NaN();
  // Tracking error of the verifying flight (inverse/metrics.hpp): largest during the
  // interval, and largest from its end to the end of the run.
  double max_error_during_m = 0.0;
  double max_error_after_m = 0.0;
};

// The box of one control step for the controls `roles`, from the previous control.
struct ControlBox {
  core::Control lo, hi;
};

inline ControlBox step_box(const model::ControlLimits& limits, const core::Control& previous,
                           double step_s) {
  ControlBox box{limits.min, limits.max};
  for (int i = 0; i < core::kControlSize; ++i) {
    if (!limits.has_rate_limit(i)) continue;
    const double reach = limits.rate_per_s(i) * step_s;
    box.lo(i) = std::max(box.lo(i), previous(i) - reach);
    box.hi(i) = std::min(box.hi(i), previous(i) + reach);
    // Previous control outside its range (a trim at a limit): the rate still binds toward it.
    if (box.lo(i) > box.hi(i))
      box.lo(i) = box.hi(i) = std::clamp(previous(i), limits.min(i), limits.max(i));
  }
  return box;
}

// A control outside its limits at one step: which, and whether position or rate.
struct LimitViolation {
  int control = -1;  // role, or -1: none
  LimitKind kind = LimitKind::kPosition;
  double excess = 0.0;  // native unit (position) or native unit per s (rate)
};

// The first control of `u` outside its position limit, else the first outside its rate limit
// from `previous` over step_s; only the roles with mask[role] set are looked at.
inline LimitViolation first_limit_violation(const model::ControlLimits& limits,
                                            const core::Control& previous, double step_s,
                                            const core::Control& u,
                                            const std::array<bool, core::kControlSize>& mask) {
  constexpr double tol = model::kLimitTolerance;
  for (int i = 0; i < core::kControlSize; ++i) {
    if (!mask[i]) continue;
    if (u(i) > limits.max(i) + tol) return {i, LimitKind::kPosition, u(i) - limits.max(i)};
    if (u(i) < limits.min(i) - tol) return {i, LimitKind::kPosition, limits.min(i) - u(i)};
  }
  for (int i = 0; i < core::kControlSize; ++i) {
    if (!mask[i] || !limits.has_rate_limit(i)) continue;
    const double rate = std::abs(u(i) - previous(i)) / step_s;
    if (rate > limits.rate_per_s(i) + tol / step_s)
      return {i, LimitKind::kRate, rate - limits.rate_per_s(i)};
  }
  return {};
}

// How far an unconstrained value of control `role` lies beyond the limit of `kind` (0 when it
// does not: the control was held because others were).
inline double demand_beyond(const model::ControlLimits& limits, int role, LimitKind kind,
                            double previous, double unconstrained, double step_s) {
  if (kind == LimitKind::kPosition) {
    return std::max({0.0, unconstrained - limits.max(role), limits.min(role) - unconstrained});
  }
  return std::max(0.0, std::abs(unconstrained - previous) / step_s - limits.rate_per_s(role));
}

// One control of a held solution (solver.saturation: hold) against its step's box: on which
// side it is held, which limit that side is, and how far the unconstrained demand went past
// it. The fast problem, the slow problem's collective and LO's steps classify through
// classify_held, so the three agree on what counts as held and as which kind.
struct HeldLimit {
  numerics::Bound side = numerics::Bound::kFree;
  LimitKind kind = LimitKind::kPosition;
  // demand_beyond of the unconstrained solution; NaN where it had none.
  double excess = std::numeric_limits<double>::quiet_NaN();
  bool held() const { return side != numerics::Bound::kFree; }
};

// side_found: where the box solution put control `role` of the box [box_lo, box_hi] of one
// step of step_s from `previous`; unconstrained: the unconstrained solution's value of it,
// NaN where that problem had no solution. The rules:
//  - a demand beyond the box is a hold even where the box solution is inside it (a braked
//    or look-ahead solution can be);
//  - a side of the box that is the control's range is its position limit, else its rate limit;
//  - the excess is the demand's distance past that limit (demand_beyond), NaN if unknown.
inline HeldLimit classify_held(const model::ControlLimits& limits, int role,
                               numerics::Bound side_found, double box_lo, double box_hi,
                               double previous, double unconstrained, double step_s) {
  HeldLimit h;
  h.side = side_found;
  if (h.side == numerics::Bound::kFree) {
    if (unconstrained > box_hi) h.side = numerics::Bound::kUpper;
    if (unconstrained < box_lo) h.side = numerics::Bound::kLower;
  }
  const bool upper = h.side == numerics::Bound::kUpper;
  const bool at_range = upper ? box_hi == limits.max(role) : box_lo == limits.min(role);
  h.kind = at_range ? LimitKind::kPosition : LimitKind::kRate;
  if (!std::isnan(unconstrained))
    h.excess = demand_beyond(limits, role, h.kind, previous, unconstrained, step_s);
  return h;
}

// The saturation intervals of a run, built as the solvers hold controls: a hold that starts
// where an interval of the same control, kind and problem ends extends it.
class SaturationLog {
 public:
  void record(int control, LimitKind kind, HoldingProblem problem, double t0, double t1,
              double excess) {
    for (auto it = intervals_.rbegin(); it != intervals_.rend(); ++it) {
      if (it->control == control && it->kind == kind && it->problem == problem &&
          std::abs(it->end_s - t0) < 1e-9) {
        it->end_s = t1;
        it->max_excess = max_nan(it->max_excess, excess);
        return;
      }
    }
    SaturationInterval s;
    s.control = control;
    s.kind = kind;
    s.problem = problem;
    s.start_s = t0;
    s.end_s = t1;
    s.max_excess = excess;
    intervals_.push_back(s);
  }
  void record(int control, const HeldLimit& held, HoldingProblem problem, double t0, double t1) {
    record(control, held.kind, problem, t0, t1, held.excess);
  }
  std::vector<SaturationInterval>& intervals() { return intervals_; }

 private:
  static double max_nan(double a, double b) {
    if (std::isnan(a)) return b;
    if (std::isnan(b)) return a;
    return std::max(a, b);
  }
  std::vector<SaturationInterval> intervals_;
};

// The message of every method when a control leaves its range: time, control, value, range.
inline std::string saturation_message(double t, int role, double value, double lo, double hi) {
  return "control " + std::string(core::kControlNames[role]) +
         " saturates at t = " + std::to_string(t) + " s: needs " + std::to_string(value) +
         ", limits [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

// The same for a position or a rate limit: what was needed, against which limit.
inline std::string limit_message(double t, const LimitViolation& v, double value,
                                 const model::ControlLimits& limits) {
  const std::string name(core::kControlNames[v.control]);
  if (v.kind == LimitKind::kPosition) {
    return saturation_message(t, v.control, value, limits.min(v.control), limits.max(v.control));
  }
  return "control " + name + " rate-saturates at t = " + std::to_string(t) + " s: needs " +
         std::to_string(v.excess + limits.rate_per_s(v.control)) + " per s, rate limit " +
         std::to_string(limits.rate_per_s(v.control)) + " per s";
}

}  // namespace tss::inverse
