#pragma once
// Desired trajectories built from scalar functions of time:
//  - north, east, down given directly;
//  - speed |V|(t), east and down given: the north velocity follows from |V|, and R_N is
//    integrated (the paper's hurdle-hop and slalom);
//  - speed, ground-track angle chi(t) and down given: R_N and R_E are integrated (the turn).
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "tss/trajectory/desired_trajectory.hpp"
#include "tss/trajectory/scalar_function.hpp"

namespace tss::trajectory {

// The desired speed V(t) cannot contain the east/down rates prescribed with it.
class SpeedBelowRatesError : public std::domain_error {
 public:
  using std::domain_error::domain_error;
};

class NorthEastDownTrajectory final : public DesiredTrajectory {
 public:
  NorthEastDownTrajectory(ScalarFunctionPtr north, ScalarFunctionPtr east, ScalarFunctionPtr down,
                          double duration_s)
      : f_{std::move(north), std::move(east), std::move(down)}, duration_(duration_s) {}

  TrajectoryPoint at(double t) const override {
    TrajectoryPoint p;
    for (int i = 0; i < 3; ++i) {
      const Derivatives3 d = f_[i]->eval(t);
      p.position(i) = d.value;
      p.velocity(i) = d.d1;
      p.acceleration(i) = d.d2;
      p.jerk(i) = d.d3;
    }
    return p;
  }
  double duration_s() const override { return duration_; }

 private:
  std::array<ScalarFunctionPtr, 3> f_;
  double duration_;
};

// Horizontal position integrated from a horizontal velocity known with two derivatives.
// Nodes every 1/16 s hold the integral (5-point Gauss-Legendre per cell); a query adds the
// integral from the node below, so positions are exact to quadrature precision (~1e-12 m).
class IntegratedHorizontalTrajectory : public DesiredTrajectory {
 public:
  struct Horizontal {
    double vn, ve, an, ae, jn, je;
  };

  TrajectoryPoint at(double t) const override {
    const Derivatives3 d = down_->eval(t);
    const Horizontal h = horizontal(t);
    TrajectoryPoint p;
    const double tq = std::clamp(t, 0.0, duration_);
    const std::size_t k = std::min(static_cast<std::size_t>(tq / kNodeStep), nodes_.size() - 1);
    const auto extra = integral(static_cast<double>(k) * kNodeStep, tq);
    p.position << nodes_[k][0] + extra[0] + (t - tq) * h.vn,
        nodes_[k][1] + extra[1] + (t - tq) * h.ve, d.value;
    p.velocity << h.vn, h.ve, d.d1;
    p.acceleration << h.an, h.ae, d.d2;
    p.jerk << h.jn, h.je, d.d3;
    return p;
  }
  double duration_s() const override { return duration_; }

 protected:
  IntegratedHorizontalTrajectory(ScalarFunctionPtr down, double duration_s, double north0,
                                 double east0)
      : down_(std::move(down)), duration_(duration_s), north0_(north0), east0_(east0) {}

  virtual Horizontal horizontal(double t) const = 0;

  // Call at the end of the derived constructor.
  void build_nodes() {
    const auto n = static_cast<std::size_t>(std::ceil(duration_ / kNodeStep)) + 1;
    nodes_.assign(n, {north0_, east0_});
    for (std::size_t k = 1; k < n; ++k) {
      const auto cell =
          integral(static_cast<double>(k - 1) * kNodeStep, static_cast<double>(k) * kNodeStep);
      nodes_[k] = {nodes_[k - 1][0] + cell[0], nodes_[k - 1][1] + cell[1]};
    }
  }

  // sqrt(Q) and its first two derivatives from Q, Q', Q''; Q <= 0 means the desired speed
  // cannot contain the prescribed rates.
  static Derivatives3 sqrt_of_squares(double Q, double Q1, double Q2, double t) {
    if (!(Q > 0.0)) {
      throw SpeedBelowRatesError(
          "desired speed is smaller than the east/down rates it must contain at t = " +
          std::to_string(t) + " s");
    }
    const double s = std::sqrt(Q);
    return {s, Q1 / (2 * s), Q2 / (2 * s) - Q1 * Q1 / (4 * s * s * s), 0.0};
  }

 private:
  std::array<double, 2> integral(double a, double b) const {
    static constexpr double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                    0.5384693101056831, 0.9061798459386640};
    static constexpr double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                    0.4786286704993665, 0.2369268850561891};
    std::array<double, 2> sum{0.0, 0.0};
    if (b <= a) return sum;
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    for (int i = 0; i < 5; ++i) {
      const Horizontal h = horizontal(mid + half * x[i]);
      sum[0] += w[i] * h.vn;
      sum[1] += w[i] * h.ve;
    }
    return {sum[0] * half, sum[1] * half};
  }

  static constexpr double kNodeStep = 1.0 / 16.0;
  ScalarFunctionPtr down_;
  double duration_, north0_, east0_;
  std::vector<std::array<double, 2>> nodes_;

 protected:
  const ScalarFunction& down() const { return *down_; }
};

// |V|(t), R_E(t), R_D(t) given; V_N = sqrt(V^2 - V_E^2 - V_D^2) > 0.
class SpeedEastDownTrajectory final : public IntegratedHorizontalTrajectory {
 public:
  SpeedEastDownTrajectory(ScalarFunctionPtr speed, ScalarFunctionPtr east, ScalarFunctionPtr down,
                          double duration_s, double north0 = 0.0)
      : IntegratedHorizontalTrajectory(std::move(down), duration_s, north0, 0.0),
        speed_(std::move(speed)),
        east_(std::move(east)) {
    build_nodes();
  }

  TrajectoryPoint at(double t) const override {
    TrajectoryPoint p = IntegratedHorizontalTrajectory::at(t);
    p.position(1) = east_->eval(t).value;  // given, not integrated
    return p;
  }

 protected:
  Horizontal horizontal(double t) const override {
    const Derivatives3 V = speed_->eval(t), E = east_->eval(t), D = down().eval(t);
    const double Q = V.value * V.value - E.d1 * E.d1 - D.d1 * D.d1;
    const double Q1 = 2 * (V.value * V.d1 - E.d1 * E.d2 - D.d1 * D.d2);
    const double Q2 =
        2 * (V.d1 * V.d1 + V.value * V.d2 - E.d2 * E.d2 - E.d1 * E.d3 - D.d2 * D.d2 - D.d1 * D.d3);
    const Derivatives3 vn = sqrt_of_squares(Q, Q1, Q2, t);
    return {vn.value, E.d1, vn.d1, E.d2, vn.d2, E.d3};
  }

 private:
  ScalarFunctionPtr speed_, east_;
};

// |V|(t), ground-track angle chi(t) (rad, from north) and R_D(t) given.
class SpeedTrackDownTrajectory final : public IntegratedHorizontalTrajectory {
 public:
  SpeedTrackDownTrajectory(ScalarFunctionPtr speed, ScalarFunctionPtr track_rad,
                           ScalarFunctionPtr down, double duration_s, double north0 = 0.0,
                           double east0 = 0.0)
      : IntegratedHorizontalTrajectory(std::move(down), duration_s, north0, east0),
        speed_(std::move(speed)),
        track_(std::move(track_rad)) {
    build_nodes();
  }

 protected:
  Horizontal horizontal(double t) const override {
    const Derivatives3 V = speed_->eval(t), chi = track_->eval(t), D = down().eval(t);
    const double Q = V.value * V.value - D.d1 * D.d1;
    const double Q1 = 2 * (V.value * V.d1 - D.d1 * D.d2);
    const double Q2 = 2 * (V.d1 * V.d1 + V.value * V.d2 - D.d2 * D.d2 - D.d1 * D.d3);
    const Derivatives3 vh = sqrt_of_squares(Q, Q1, Q2, t);
    const double c = std::cos(chi.value), s = std::sin(chi.value);
    const double w = chi.d1, w1 = chi.d2;
    return {vh.value * c,
            vh.value * s,
            vh.d1 * c - vh.value * s * w,
            vh.d1 * s + vh.value * c * w,
            vh.d2 * c - 2 * vh.d1 * s * w - vh.value * (c * w * w + s * w1),
            vh.d2 * s + 2 * vh.d1 * c * w + vh.value * (-s * w * w + c * w1)};
  }

 private:
  ScalarFunctionPtr speed_, track_;
};

}  // namespace tss::trajectory
