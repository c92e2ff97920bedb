#pragma once
// Scalar functions of time with their first three derivatives: the building blocks of the
// desired trajectories (a component R_E(t), a speed V(t), a track angle chi(t)).
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

namespace tss::trajectory {

struct Derivatives3 {
  double value = 0.0, d1 = 0.0, d2 = 0.0, d3 = 0.0;
};

class ScalarFunction {
 public:
  virtual ~ScalarFunction() = default;
  virtual Derivatives3 eval(double t) const = 0;
};
using ScalarFunctionPtr = std::shared_ptr<const ScalarFunction>;

class Constant final : public ScalarFunction {
 public:
  explicit Constant(double value) : value_(value) {}
  Derivatives3 eval(double) const override { return {value_, 0.0, 0.0, 0.0}; }

 private:
  double value_;
};

// The paper's smooth transition S(tau) = (8 + cos(3 pi tau / T) - 9 cos(pi tau / T)) / 16,
// rising from 0 at tau = 0 to 1 at tau = T with zero first, second and third derivatives at
// both ends. As a step (side-step, turn) it holds 1 after T; as a hop (hurdle-hop) the same
// formula continues over [T, 2T] back to 0, which is the paper's hurdle with T = 10 s.
class SmoothTransition final : public ScalarFunction {
 public:
  enum class Shape { kStep, kHop };
  SmoothTransition(double base, double amplitude, double start_s, double rise_time_s, Shape shape)
      : base_(base), amplitude_(amplitude), start_(start_s), T_(rise_time_s), shape_(shape) {}

  Derivatives3 eval(double t) const override {
    const double tau = t - start_;
    const double end = shape_ == Shape::kStep ? T_ : 2.0 * T_;
    if (tau <= 0.0) return {base_, 0.0, 0.0, 0.0};
    if (tau >= end) return {base_ + (shape_ == Shape::kStep ? amplitude_ : 0.0), 0.0, 0.0, 0.0};
    const double w = std::numbers::pi / T_, a = amplitude_ / 16.0;
    const double c1 = std::cos(w * tau), s1 = std::sin(w * tau);
    const double c3 = std::cos(3 * w * tau), s3 = std::sin(3 * w * tau);
    return {base_ + a * (8.0 + c3 - 9.0 * c1), a * (-3 * w * s3 + 9 * w * s1),
            a * (-9 * w * w * c3 + 9 * w * w * c1), a * (27 * w * w * w * s3 - 9 * w * w * w * s1)};
  }

 private:
  double base_, amplitude_, start_, T_;
  Shape shape_;
};

// sum_k amplitude_k sin(omega_k (t - start)) inside (start, end), 0 outside (the slalom).
class SineSeries final : public ScalarFunction {
 public:
  struct Term {
    double amplitude, omega_rad_s;
  };
  SineSeries(std::vector<Term> terms, double start_s, double end_s)
      : terms_(std::move(terms)), start_(start_s), end_(end_s) {}

  Derivatives3 eval(double t) const override {
    Derivatives3 d;
    if (t <= start_ || t >= end_) return d;
    for (const Term& k : terms_) {
      const double w = k.omega_rad_s, s = std::sin(w * (t - start_)),
                   c = std::cos(w * (t - start_));
      d.value += k.amplitude * s;
      d.d1 += k.amplitude * w * c;
      d.d2 -= k.amplitude * w * w * s;
      d.d3 -= k.amplitude * w * w * w * c;
    }
    return d;
  }

 private:
  std::vector<Term> terms_;
  double start_, end_;
};

}  // namespace tss::trajectory
