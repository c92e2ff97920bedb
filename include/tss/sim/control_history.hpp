#pragma once
// Control histories u(t) that drive a forward simulation. Integrators hold the control
// constant over each integration step at its mid-step value u(t + h/2), so a piecewise-
// constant history whose switch times are multiples of the step is reproduced exactly.
#include <algorithm>
#include <concepts>
#include <vector>

#include "tss/core/state.hpp"

namespace tss::sim {

template <typename H>
concept ControlHistory = requires(const H& h, double t) {
  { h(t) } -> std::convertible_to<core::Control>;
};

struct ConstantControl {
  core::Control value;
  core::Control operator()(double) const { return value; }
};

// u(t) = values[k] for times[k] <= t < times[k+1]; the last value holds after times.back().
class PiecewiseConstantControl {
 public:
  PiecewiseConstantControl() = default;
  PiecewiseConstantControl(std::vector<double> times, std::vector<core::Control> values)
      : times_(std::move(times)), values_(std::move(values)) {}

  void reserve(std::size_t n) {
    times_.reserve(n);
    values_.reserve(n);
  }
  void push_back(double t_start, const core::Control& u) {
    times_.push_back(t_start);
    values_.push_back(u);
  }
  core::Control operator()(double t) const {
    if (values_.empty()) return core::Control::Zero();
    const auto it = std::upper_bound(times_.begin(), times_.end(), t);
    const auto k = it == times_.begin() ? 0 : static_cast<std::size_t>(it - times_.begin()) - 1;
    return values_[k];
  }
  std::size_t size() const { return values_.size(); }

 private:
  std::vector<double> times_;
  std::vector<core::Control> values_;
};

}  // namespace tss::sim
