#pragma once
// C1 piecewise-cubic (Hermite) commands joining the slow-interval solutions, so that
// delta_C(t) and the attitude commands phi, theta, psi are continuous with their slopes.
#include <algorithm>
#include <vector>

#include "tss/core/state.hpp"

namespace tss::inverse {

using SlowControl = Eigen::Matrix<double, 4, 1>;  // (delta_C, phi, theta, psi)

class CommandSpline {
 public:
  CommandSpline() = default;
  CommandSpline(double t0, double step_s, const SlowControl& initial) : t0_(t0), dt_(step_s) {
    values_.push_back(initial);
    slopes_.push_back(SlowControl::Zero());
  }
  // Room for `nodes` nodes, so that push_node does not allocate inside the solver loops.
  void reserve(std::size_t nodes) {
    values_.reserve(nodes);
    slopes_.reserve(nodes);
  }
  // Appends the node at t0 + size() * step.
  void push_node(const SlowControl& value, const SlowControl& slope) {
    values_.push_back(value);
    slopes_.push_back(slope);
  }
  std::size_t nodes() const { return values_.size(); }
  double end_time() const { return t0_ + dt_ * static_cast<double>(values_.size() - 1); }
  const SlowControl& node_value(std::size_t i) const { return values_[i]; }
  const SlowControl& node_slope(std::size_t i) const { return slopes_[i]; }

  // Value and time derivative at t; held before the first node, extrapolated linearly with
  // the last node's slope after the last node.
  void eval(double t, SlowControl& value, SlowControl& rate) const {
    if (values_.size() < 2 || t <= t0_) {
      value = values_.front();
      rate.setZero();
      return;
    }
    if (t >= end_time()) {
      value = values_.back() + (t - end_time()) * slopes_.back();
      rate = slopes_.back();
      return;
    }
    const auto k = std::min(static_cast<std::size_t>((t - t0_) / dt_), values_.size() - 2);
    const double s = (t - t0_ - dt_ * static_cast<double>(k)) / dt_;
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
    const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    value = h00 * values_[k] + h10 * dt_ * slopes_[k] + h01 * values_[k + 1] +
            h11 * dt_ * slopes_[k + 1];
    const double d00 = (6 * s * s - 6 * s) / dt_, d10 = 3 * s * s - 4 * s + 1;
    const double d01 = (-6 * s * s + 6 * s) / dt_, d11 = 3 * s * s - 2 * s;
    rate = d00 * values_[k] + d10 * slopes_[k] + d01 * values_[k + 1] + d11 * slopes_[k + 1];
  }
  // The collective delta_C(t) alone (the fast problem's integrations need only this).
  double collective(double t) const {
    if (values_.size() < 2 || t <= t0_) return values_.front()(0);
    if (t >= end_time()) return values_.back()(0) + (t - end_time()) * slopes_.back()(0);
    const auto k = std::min(static_cast<std::size_t>((t - t0_) / dt_), values_.size() - 2);
    const double s = (t - t0_ - dt_ * static_cast<double>(k)) / dt_;
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
    const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    return h00 * values_[k](0) + h10 * dt_ * slopes_[k](0) + h01 * values_[k + 1](0) +
           h11 * dt_ * slopes_[k + 1](0);
  }
  SlowControl value(double t) const {
    SlowControl v, r;
    eval(t, v, r);
    return v;
  }

 private:
  double t0_ = 0.0, dt_ = 1.0;
  std::vector<SlowControl> values_;
  std::vector<SlowControl> slopes_;
};

}  // namespace tss::inverse
