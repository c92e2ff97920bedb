#pragma once
// solver.saturation: hold. A held run is ok only when it held what it was asked to hold and
// came back to its path: its verifying flight within every control's position and rate limits
// (RunMetrics::within_limits), its power within the power available and its mast torque within
// the limit (to kHeldPowerTolerance), and within kRecoveredErrorM of the path at its end.
// Otherwise it ends saturated, with the reason and the time it shows in the message; the
// flight stays whole (it was flown to the end: its end is the failure time) and keeps its
// saturation intervals. A run that held nothing is judged as in stop mode, so that a maneuver
// that never saturates gives the same result in both modes.
#include <cmath>
#include <string>

#include "tss/core/number_text.hpp"
#include "tss/inverse/metrics.hpp"
#include "tss/inverse/power_limit.hpp"
#include "tss/inverse/result.hpp"

namespace tss::inverse {

// How far a held flight's power (or torque) may exceed its limit, as a fraction of the limit:
// the hold sets the collective's ceiling at the start of each slow interval and at the
// velocity it is to end with (each step's start in LO and the integration method), and the
// flight between those points can ask a little more (0.95 % on the shipped power-limited
// bob-up, docs/environment.md). Beyond this the hold has not held the power.
inline constexpr double kHeldPowerTolerance = 0.02;

namespace detail {
inline void held_run_failed(InverseResult& r, int control, LimitKind kind, std::string why) {
  r.status = core::SolverStatus::kSaturated;
  r.failure_time_s = r.flown.time_s.back();
  r.failed_control = control;
  r.failed_limit = kind;
  r.message = "hold: " + std::move(why);
}
}  // namespace detail

// After compute_metrics: the run's status says whether the hold held.
inline void judge_held_run(InverseResult& r) {
  if (r.saturation_mode != SaturationMode::kHold || !r.ok() || r.flown.time_s.empty()) return;
  if (const auto e = first_power_excess(r.power, kHeldPowerTolerance)) {
    const bool power = e->kind == LimitKind::kPower;
    const double t = r.flown.time_s[e->sample];
    detail::held_run_failed(
        r, core::kDeltaC, e->kind,
        std::string(power ? "the flight needs more power than is available" : "the mast torque "
                                                                             "exceeds its limit") +
            " at t = " + core::number_text(t) + " s (" + core::number_text(e->needed * 1e-3) +
            (power ? " kW, available " : " kN m, limit ") + core::number_text(e->limit * 1e-3) +
            (power ? " kW" : " kN m") + "): more than " +
            core::number_text(100 * kHeldPowerTolerance) +
            " % over; this method or scheme does not hold it");
    return;
  }
  if (!r.metrics.within_limits) {
    detail::held_run_failed(r, -1, LimitKind::kPosition,
                            "the verifying flight leaves a control's position or rate limit");
    return;
  }
  if (r.metrics.final_position_error_m > kRecoveredErrorM && !r.saturations.empty()) {
    int control = -1;
    LimitKind kind = LimitKind::kPosition;
    double first = INFINITY;
    for (const auto& s : r.saturations) {
      if (s.start_s < first) first = s.start_s, control = s.control, kind = s.kind;
    }
    detail::held_run_failed(
        r, control, kind,
        "not back on the path by the end: " + core::number_text(r.metrics.final_position_error_m) +
            " m off at t = " + core::number_text(r.flown.time_s.back()) + " s (more than " +
            core::number_text(kRecoveredErrorM) + " m)");
  }
}

}  // namespace tss::inverse
