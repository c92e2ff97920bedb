#pragma once
// A simulated small-amplitude frequency sweep of the nonlinear model, as flight-test
// identification flies one: a logarithmic chirp on one control about trim, the others at trim
// but for a weak stabilising feedback (stabilizer.hpp) that keeps the unstable bare airframe
// near trim, the model integrated with the feedback inside every RK4 stage (a continuous closed
// loop: no hold lag between the recorded control and the state). The record (the control
// actually applied and the attitude's rate) goes to estimate_frequency_response. The rate, not
// the attitude, is what is identified (as flight-test practice does, the attitude response is
// the rate's divided by j omega): an attitude drifts like an integral of the input, and that
// drift leaks into every window's spectrum.
#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "tss/core/state.hpp"
#include "tss/hq/spectral_estimate.hpp"
#include "tss/hq/stabilizer.hpp"
#include "tss/model/derivative_at.hpp"
#include "tss/model/model_concept.hpp"

namespace tss::hq {

struct SweepOptions {
  double omega_start_rad_s = 0.3;
  double omega_end_rad_s = 30.0;
  double duration_s = 120.0;
  double amplitude_fraction = 0.005;  // of the swept control's full range
  double taper_s = 3.0;               // cosine fade in and out
  double step_s = 0.004;              // RK4
  int steps_per_sample = 5;           // recorded every 0.02 s
  StabilizerWeights stabilizer;
  SpectralOptions spectral;  // of the identification

  // nullptr when usable, else what is wrong.
  const char* check() const {
    if (!(omega_start_rad_s > 0.0) || !(omega_end_rad_s > omega_start_rad_s))
      return "sweep: 0 < omega_start_rad_s < omega_end_rad_s";
    if (!(duration_s > 2.0 * taper_s) || !(taper_s >= 0.0))
      return "sweep: duration_s must exceed twice taper_s";
    if (!(amplitude_fraction > 0.0) || amplitude_fraction > 0.2)
      return "sweep: amplitude_fraction must be in (0, 0.2]";
    if (!(step_s > 0.0) || step_s * omega_end_rad_s > 0.5 || steps_per_sample < 1)
      return "sweep: step_s must be positive and resolve omega_end_rad_s (step_s * omega < 0.5)";
    return nullptr;
  }

  // The chirp's value (-1..1 times the taper) at t.
  double chirp(double t) const {
    const double L = std::log(omega_end_rad_s / omega_start_rad_s);
    const double phase = omega_start_rad_s * duration_s / L * (std::exp(L * t / duration_s) - 1.0);
    double envelope = 1.0;
    if (taper_s > 0.0) {
      const double edge = std::min(t, duration_s - t) / taper_s;
      if (edge < 1.0) envelope = 0.5 - 0.5 * std::cos(std::numbers::pi * std::max(0.0, edge));
    }
    return envelope * std::sin(phase);
  }
};

struct SweepRecord {
  double sample_interval_s = 0.0;
  std::array<std::vector<double>, core::kControlSize> controls;  // as applied (native unit)
  std::array<std::vector<double>, 3> attitude_rates;  // d/dt of phi, theta, psi (rad/s)
  double largest_attitude_excursion_rad = 0.0;  // any of phi, theta, psi from trim
  bool ok = true;
  std::string message;
};

// The sweep of `control` from the trim (x0, u0), K the stabilising gain (4 x n) of the same
// linearisation; air: the steady air, or none. Every control and attitude rate is recorded.
template <model::RotorcraftModel Model>
SweepRecord simulate_sweep(const Model& model, const model::StateOf<Model>& x0,
                           const core::Control& u0, const Eigen::MatrixXd& K, int control,
                           const SweepOptions& o,
                           const env::LocalAir* air = nullptr) {
  using State = model::StateOf<Model>;
  const auto limits = model.limits();
  const double amplitude = o.amplitude_fraction * (limits.max(control) - limits.min(control));
  const auto closed_loop_control = [&](double t, const State& x) {
    // The trim flies on at its velocity: the position to hold moves with it.
    Eigen::VectorXd dx = x - x0;
    dx.template segment<3>(core::kRN) -= t * x0.template segment<3>(core::kVN);
    core::Control u = u0 - core::Control(K * dx);
    u(control) += amplitude * o.chirp(t);
    return u;
  };
  const auto f = [&](double t, const State& x) -> State {
    return model::derivative_at(model, x, closed_loop_control(t, x), air);  // compiled per model
  };
  SweepRecord r;
  r.sample_interval_s = o.step_s * o.steps_per_sample;
  const auto steps = static_cast<long>(std::llround(o.duration_s / o.step_s));
  const auto samples = std::size_t(steps / o.steps_per_sample + 1);
  for (auto& v : r.controls) v.reserve(samples);
  for (auto& v : r.attitude_rates) v.reserve(samples);
  State x = x0;
  const double h = o.step_s;
  for (long k = 0; k <= steps; ++k) {
    const double t = double(k) * h;
    const State k1 = f(t, x);
    if (k % o.steps_per_sample == 0) {
      const core::Control u = closed_loop_control(t, x);
      for (int i = 0; i < core::kControlSize; ++i) r.controls[std::size_t(i)].push_back(u(i));
      for (int a = 0; a < 3; ++a) r.attitude_rates[std::size_t(a)].push_back(k1(core::kPhi + a));
      for (int a : {core::kPhi, core::kTheta, core::kPsi})
        r.largest_attitude_excursion_rad =
            std::max(r.largest_attitude_excursion_rad, std::abs(x(a) - x0(a)));
    }
    if (k == steps) break;
    const State k2 = f(t + 0.5 * h, State(x + 0.5 * h * k1)),
                k3 = f(t + 0.5 * h, State(x + 0.5 * h * k2)), k4 = f(t + h, State(x + h * k3));
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (!x.allFinite()) {
      r.ok = false;
      r.message = "the sweep's simulation diverged at t = " + std::to_string(t) + " s";
      return r;
    }
  }
  return r;
}

}  // namespace tss::hq
