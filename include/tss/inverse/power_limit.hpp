#pragma once
// Power as a limit, for models with power data (model/power_support.hpp). After a method has
// flown its verifying flight:
//  - power_history: the engines' power and the mast torque at every sample, with what the
//    air there lets them deliver (the CSV's power columns, the report's power section);
//  - first_power_excess: the first sample where the power or the torque is over its limit;
//  - stop_at_power_limit (solver.saturation: stop): the run ends there, as a control
//    leaving its range ends it, with status saturated, `limit: power` (or `torque`), the
//    time and the margin; the flight is kept up to that time. The collective is the control
//    charged with it: it is what asks the engines for the power.
//  - collective_ceiling (solver.saturation: hold): the largest collective whose power and
//    torque are within their limits at a state, which the collective's box then does not
//    exceed (the slow problem's per interval in the drift-corrected scheme, each step's in LO
//    and the integration method), so that the path, not the engines, gives way; the span is
//    a saturation interval with `limit: power` (cap_collective, mark_power_hold).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "tss/core/number_text.hpp"
#include "tss/environment/air_field.hpp"
#include "tss/inverse/result.hpp"
#include "tss/model/power_support.hpp"

namespace tss::inverse {

template <model::RotorcraftModel Model>
PowerHistory power_history(const Model& model, const sim::Trajectory& flown,
                           const env::AirField* air) {
  PowerHistory h;
  if constexpr (model::ComputesPower<Model>) {
    if (!model::has_power(model)) return h;
    const std::size_t n = flown.size();
    h.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
      model::StateOf<Model> x;
      x.template head<core::kRigidBodyStateSize>() = flown.state[k];
      constexpr int kInternal = Model::kStateSize - core::kRigidBodyStateSize;
      if constexpr (kInternal > 0) {
        for (int i = 0; i < kInternal; ++i) x(core::kRigidBodyStateSize + i) = flown.internal(k, i);
      }
      // The control applied from this sample (the last repeats the one before it).
      const core::Control& u = flown.control[k + 1 < n ? k : (k > 0 ? k - 1 : 0)];
      std::optional<env::LocalAir> local;
      if (air) local = air->at(flown.time_s[k], core::position_I(flown.state[k]));
      const env::LocalAir* a = local ? &*local : nullptr;
      const auto demand = model.power_demand(x, u, a);
      const auto available = model.power_available(a);
      h.engine_power_W.push_back(demand->engine_power_W);
      h.main_rotor_power_W.push_back(demand->main_rotor_power_W);
      h.main_rotor_torque_Nm.push_back(demand->main_rotor_torque_Nm);
      h.available_power_W.push_back(available->engine_power_W);
      h.torque_limit_Nm.push_back(available->main_rotor_torque_Nm);
    }
  } else {
    (void)model, (void)flown, (void)air;
  }
  return h;
}

// The first sample over the power available or the torque limit: which, and by how much.
struct PowerExcess {
  std::size_t sample = 0;
  LimitKind kind = LimitKind::kPower;
  double needed = 0.0, limit = 0.0;  // W (power) or N m (torque)
};

// tolerance: a fraction of the limit that does not count yet (the hold's, held_outcome.hpp).
inline std::optional<PowerExcess> first_power_excess(const PowerHistory& h,
                                                     double tolerance = 0.0) {
  const double allowed = 1.0 + tolerance;
  for (std::size_t k = 0; k < h.size(); ++k) {
    if (h.engine_power_W[k] > allowed * h.available_power_W[k])
      return PowerExcess{k, LimitKind::kPower, h.engine_power_W[k], h.available_power_W[k]};
    if (h.main_rotor_torque_Nm[k] > allowed * h.torque_limit_Nm[k])
      return PowerExcess{k, LimitKind::kTorque, h.main_rotor_torque_Nm[k], h.torque_limit_Nm[k]};
  }
  return std::nullopt;
}

inline std::string power_limit_message(double t, const PowerExcess& e) {
  const bool power = e.kind == LimitKind::kPower;
  const double scale = 1e-3;  // kW, kN m
  const char* unit = power ? " kW" : " kN m";
  return std::string(power ? "power" : "main-rotor torque") +
         " limit reached at t = " + std::to_string(t) + " s: needs " +
         core::number_text(e.needed * scale) + unit + ", " + (power ? "available " : "limit ") +
         core::number_text(e.limit * scale) + unit + " (margin " +
         core::number_text((e.limit - e.needed) * scale) + unit + ")";
}

// solver.saturation: stop. A run already stopped earlier (a control limit, a failure) keeps
// its own reason when that came first.
inline void stop_at_power_limit(InverseResult& r) {
  const auto e = first_power_excess(r.power);
  if (!e) return;
  const double t = r.flown.time_s[e->sample];
  if (r.status != core::SolverStatus::kConverged && !(t < r.failure_time_s)) return;
  r.status = core::SolverStatus::kSaturated;
  r.failure_time_s = t;
  r.end_time_s = t;
  r.failed_control = core::kDeltaC;
  r.failed_limit = e->kind;
  r.message = power_limit_message(t, *e);
  // The flight and its power up to that time.
  const std::size_t keep = e->sample + 1;
  r.flown.truncate(keep);
  r.power.truncate(keep);
}

// The largest collective in [lo, hi] at which state x with the other controls of u needs no
// more than the power available and the torque limit; `kind` says which binds. hi (or lo)
// when the whole range is within (or beyond) them. Power rises with collective, so the
// relative excess g = max(P / P_a, Q / Q_lim) - 1 has one root, found by the Illinois
// variant of regula falsi to kTolerance_rad.
struct CollectiveCeiling {
  double value_rad = std::numeric_limits<double>::infinity();  // infinity: no ceiling
  LimitKind kind = LimitKind::kPower;
  int evaluations = 0;  // model evaluations it took
};

template <model::RotorcraftModel Model>
CollectiveCeiling collective_ceiling(const Model& model, const model::StateOf<Model>& x,
                                     core::Control u, const env::LocalAir* air, double lo,
                                     double hi) {
  CollectiveCeiling c;
  if constexpr (model::ComputesPower<Model>) {
    const auto available = model.power_available(air);
    if (!available ||
        (std::isinf(available->engine_power_W) && std::isinf(available->main_rotor_torque_Nm)))
      return c;
    constexpr double kTolerance_rad = 1e-7;
    constexpr int kMaxEvaluations = 40;
    LimitKind binding = LimitKind::kPower;
    auto excess = [&](double collective) {
      u(core::kDeltaC) = collective;
      ++c.evaluations;
      const auto d = model.power_demand(x, u, air);
      const double power = d->engine_power_W / available->engine_power_W - 1.0;
      const double torque = d->main_rotor_torque_Nm / available->main_rotor_torque_Nm - 1.0;
      binding = power >= torque ? LimitKind::kPower : LimitKind::kTorque;
      return std::max(power, torque);
    };
    double a = lo, b = hi;
    double ga = excess(a);
    LimitKind kind_a = binding;
    double gb = excess(b);
    c.kind = binding;
    if (!(gb > 0.0)) return c;  // the whole range within the limits
    if (ga >= 0.0) {            // even the lowest collective is beyond them
      c.value_rad = lo;
      c.kind = kind_a;
      return c;
    }
    int side = 0;
    while (b - a > kTolerance_rad && c.evaluations < kMaxEvaluations) {
      const double m = (a * gb - b * ga) / (gb - ga);
      const double gm = excess(m);
      if (gm > 0.0) {
        b = m, gb = gm, c.kind = binding;
        if (side == -1) ga *= 0.5;
        side = -1;
      } else {
        a = m, ga = gm;
        if (side == +1) gb *= 0.5;
        side = +1;
      }
      if (gm == 0.0) break;
    }
    c.value_rad = a;  // the side within the limits
  } else {
    (void)model, (void)x, (void)u, (void)air, (void)lo, (void)hi;
  }
  return c;
}

// hold, with a model that has a power limit: the ceilings a solver asks for, over the
// collective's whole range, in the air at the aircraft, and the model evaluations they took;
// with any other mode or model it finds none.
template <model::RotorcraftModel Model>
class CollectiveCeilings {
 public:
  CollectiveCeilings(const Model& model, SaturationMode mode)
      : model_(model), active_(mode == SaturationMode::kHold && model::has_power(model)) {}

  // At state x at time t (the air there; none: calm ISA sea level) with the other controls of u.
  CollectiveCeiling at(double t, const model::StateOf<Model>& x, const core::Control& u,
                       const env::AirField* air) {
    if (!active_) return {};
    std::optional<env::LocalAir> local;
    if (air) local = air->at(t, core::position_I(x));
    const auto& lim = model_.limits();
    const CollectiveCeiling c = collective_ceiling(model_, x, u, local ? &*local : nullptr,
                                                   lim.min(core::kDeltaC), lim.max(core::kDeltaC));
    evaluations_ += static_cast<std::uint64_t>(c.evaluations);
    return c;
  }
  // The evaluations so far, counted from zero again.
  std::uint64_t take_evaluations() { return std::exchange(evaluations_, 0); }

 private:
  const Model& model_;
  bool active_;
  std::uint64_t evaluations_ = 0;
};

// hold: caps the collective's side [lo, hi] of a step's box at the ceiling (never below lo,
// which the rate limit sets); whether the ceiling is now its upper side.
inline bool cap_collective(double lo, double& hi, const CollectiveCeiling& ceiling) {
  if (!(ceiling.value_rad < hi)) return false;
  hi = std::max(lo, ceiling.value_rad);
  return true;
}

// A collective held on the upper side of a box that cap_collective capped: held by the power
// (or the torque), its excess the unconstrained demand past the ceiling (NaN if none).
inline void mark_power_hold(HeldLimit& held, const CollectiveCeiling& ceiling, double hi,
                            double unconstrained) {
  if (held.side != numerics::Bound::kUpper) return;
  held.kind = ceiling.kind;
  held.excess = std::isnan(unconstrained) ? unconstrained : std::max(0.0, unconstrained - hi);
}

}  // namespace tss::inverse
