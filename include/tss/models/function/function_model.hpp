#pragma once
// A model given as functions instead of as a C++ type: its state size N (the 12 rigid-body
// states of core/state.hpp in that order, then its own), x_dot = f(x, u), its control ranges
// and, optionally, where trim starts. It is how a model from outside C++ is flown (the Python
// package's model=obj, a simulator's callback). The solvers are compiled once for each size in
// FunctionModelSizes (tss/models/function/compiled.hpp).
//
// It sees the environment when it is given x_dot = f(x, u, air) too (the air at the aircraft:
// environment/local_air.hpp); without it, it flies calm ISA sea-level air only and says so
// (environment_problem), as any model without derivative(x, u, air).
//
// The function is foreign code, so its failures are stopped here rather than inside the
// solvers: an exception it throws, or a derivative that is not finite, becomes a
// std::runtime_error naming the entry, which inverse::solve reports as status `aborted` with
// the message (and trim as `aborted`), never a crash or a silent NaN.
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "tss/core/number_text.hpp"
#include "tss/core/state.hpp"
#include "tss/environment/environment.hpp"
#include "tss/environment/local_air.hpp"
#include "tss/model/control_limits.hpp"
#include "tss/model/trim_guess.hpp"

namespace tss::model {

template <int N>
class FunctionModel {
 public:
  static_assert(N >= core::kRigidBodyStateSize, "the 12 rigid-body states come first");
  static constexpr int kStateSize = N;
  using State = core::StateVector<double, N>;
  using DerivativeFunction = std::function<State(const State& x, const core::Control& u)>;
  using AirDerivativeFunction =
      std::function<State(const State& x, const core::Control& u, const env::LocalAir& air)>;
  using TrimGuessFunction = std::function<TrimGuess<N>(double speed_mps)>;

  // trim_guess empty: trim starts from level attitude, mid-range controls and zero internal
  // states (model/trim.hpp's default). derivative_in_air empty: calm ISA sea-level air only;
  // given, it is what a flight in an environment calls, and `derivative` stays the calm one.
  FunctionModel(std::string name, ControlLimits limits, DerivativeFunction derivative,
                TrimGuessFunction trim_guess = {}, AirDerivativeFunction derivative_in_air = {})
      : name_(std::move(name)),
        limits_(limits),
        derivative_(std::move(derivative)),
        derivative_in_air_(std::move(derivative_in_air)),
        trim_guess_(std::move(trim_guess)) {}

  const std::string& name() const { return name_; }
  const ControlLimits& limits() const { return limits_; }
  // For a maneuver's own rate limits (model.control_rate_limits_deg_s) over the given ones.
  ControlLimits& mutable_limits() { return limits_; }

  State derivative(const State& x, const core::Control& u) const {
    const State x_dot = derivative_(x, u);
    if (!x_dot.allFinite()) throw std::runtime_error(not_finite_message(x_dot, x, u));
    return x_dot;
  }
  State derivative(const State& x, const core::Control& u, const env::LocalAir& air) const {
    if (!derivative_in_air_) return derivative(x, u);  // calm air (environment_problem)
    const State x_dot = derivative_in_air_(x, u, air);
    if (!x_dot.allFinite()) throw std::runtime_error(not_finite_message(x_dot, x, u));
    return x_dot;
  }
  bool sees_environment() const { return static_cast<bool>(derivative_in_air_); }
  std::optional<std::string> environment_problem(const env::Environment&) const {
    if (sees_environment()) return std::nullopt;
    return std::string(
        "this model does not see the environment (it has no derivative(x, u, air)): it flies in "
        "calm ISA sea-level air out of ground effect only");
  }

  TrimGuess<N> initial_trim_guess(double speed_mps) const {
    if (trim_guess_) return trim_guess_(speed_mps);
    TrimGuess<N> guess;
    guess.controls = 0.5 * (limits_.min + limits_.max);
    return guess;
  }

 private:
  // "model M: derivative not finite: d/dt V_N = nan at x = [...], u = [...]".
  std::string not_finite_message(const State& x_dot, const State& x, const core::Control& u) const {
    int i = 0;
    while (i < N && std::isfinite(x_dot(i))) ++i;
    const std::string entry = i < core::kRigidBodyStateSize
                                  ? std::string(core::kStateNames[static_cast<std::size_t>(i)])
                                  : "internal state " + std::to_string(i);
    return "model " + name_ + ": derivative not finite: d/dt " + entry + " = " +
           core::number_text(x_dot(i)) + " at x = " + vector_text(x) + ", u = " + vector_text(u);
  }
  template <typename Vector>
  static std::string vector_text(const Vector& v) {
    std::string text = "[";
    for (int i = 0; i < v.size(); ++i) text += (i ? ", " : "") + core::number_text(v(i));
    return text + "]";
  }

  std::string name_;
  ControlLimits limits_;
  DerivativeFunction derivative_;
  AirDerivativeFunction derivative_in_air_;
  TrimGuessFunction trim_guess_;
};

}  // namespace tss::model
