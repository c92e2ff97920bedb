#pragma once
// A flown trajectory: samples of time, state and the control held over the following step.
// The 12 rigid-body states are stored as core::State; a model's internal states, if it has
// any, follow in one flat array (internal_size values per sample), so that results, output
// and bindings need not be templated on the model.
#include <cstdint>
#include <string>
#include <vector>

#include "tss/core/state.hpp"

namespace tss::sim {

struct Trajectory {
  std::vector<double> time_s;
  std::vector<core::State> state;      // rigid-body states
  int internal_size = 0;               // the model's internal states per sample
  std::vector<double> internal_state;  // sample k: [k * internal_size, (k + 1) * internal_size)
  std::vector<core::Control> control;  // the control held over the step that starts here
  std::uint64_t rhs_evaluations = 0;
  bool ok = true;
  std::string message;

  void reserve(std::size_t samples) {
    time_s.reserve(samples);
    state.reserve(samples);
    control.reserve(samples);
    internal_state.reserve(samples * static_cast<std::size_t>(internal_size));
  }
  // Appends a sample of a model's full state (12 rigid-body entries, then internal_size
  // internal ones).
  template <int StateSize>
  void push_back(double t, const core::StateVector<double, StateSize>& x, const core::Control& u) {
    static_assert(StateSize >= core::kRigidBodyStateSize);
    constexpr int kInternal = StateSize - core::kRigidBodyStateSize;
    time_s.push_back(t);
    state.push_back(x.template head<core::kRigidBodyStateSize>());
    for (int i = 0; i < kInternal; ++i) internal_state.push_back(x(core::kRigidBodyStateSize + i));
    control.push_back(u);
  }
  std::size_t size() const { return time_s.size(); }
  // Keeps the first `samples` samples (a run stopped at one of them).
  void truncate(std::size_t samples) {
    if (samples >= size()) return;
    time_s.resize(samples);
    state.resize(samples);
    control.resize(samples);
    internal_state.resize(samples * static_cast<std::size_t>(internal_size));
  }
  // Internal state i at sample k.
  double internal(std::size_t k, int i) const {
    return internal_state[k * static_cast<std::size_t>(internal_size) +
                          static_cast<std::size_t>(i)];
  }
};

}  // namespace tss::sim
