// Sweeps of the nonlinear model beside the linearisation (hq_sweep.hpp).
#include "hq_sweep.hpp"

#include <cmath>
#include <numbers>

#include "tss/hq/small_amplitude.hpp"
#include "tss/hq/spectral_estimate.hpp"
#include "tss/models/compiled_models.hpp"  // the trim compiled once

namespace tss::io::detail {

namespace {

struct Axis {
  const char* name;
  int control;
  int attitude;
};
constexpr Axis kAxes[] = {{"roll", core::kDeltaA, core::kPhi},
                          {"pitch", core::kDeltaB, core::kTheta},
                          {"yaw", core::kDeltaP, core::kPsi}};

nlohmann::json axis_comparison(const hq::MultiInputResponse& id, const Eigen::MatrixXd& A,
                               const Eigen::MatrixXd& B, const Axis& axis, const hq::BodeData& grid_of) {
  nlohmann::json j;
  double sign = 1.0;
  hq::PhaseAnchor anchor;
  const hq::Response linear =
      hq::bare_airframe_response(A, B, axis.attitude, axis.control, 0.0, &sign, &anchor);
  const hq::BodeData bode = hq::sample_bode(linear, grid_of.omega_rad_s.front(),
                                            grid_of.omega_rad_s.back(), 20, anchor);
  double worst_gain = 0.0, worst_phase = 0.0;
  int compared = 0;
  for (std::size_t i = 0; i < bode.omega_rad_s.size(); ++i) {
    const double w = bode.omega_rad_s[i];
    // The attitude's response is its rate's over j omega; `linear` carries the sign already.
    const std::complex<double> attitude =
        id.response[i][std::size_t(axis.control)] / std::complex<double>(0.0, w);
    const std::complex<double> ratio = sign * attitude / linear(w);
    const double gain_diff = 20.0 * std::log10(std::abs(ratio));
    const double phase_diff = std::arg(ratio) * 180.0 / std::numbers::pi;
    j["omega_rad_s"].push_back(w);
    j["linear_gain_dB"].push_back(bode.gain_dB[i]);
    j["linear_phase_deg"].push_back(bode.phase_deg[i]);
    j["sweep_gain_dB"].push_back(bode.gain_dB[i] + gain_diff);
    j["sweep_phase_deg"].push_back(bode.phase_deg[i] + phase_diff);
    j["coherence"].push_back(id.coherence[i]);
    if (w >= kSweepCompareLowRadS && w <= kSweepCompareHighRadS &&
        id.coherence[i] >= kSweepCoherence) {
      ++compared;
      worst_gain = std::max(worst_gain, std::abs(gain_diff));
      worst_phase = std::max(worst_phase, std::abs(phase_diff));
    }
  }
  j["compared_points"] = compared;
  j["largest_gain_difference_dB"] = compared ? nlohmann::json(worst_gain) : nlohmann::json(nullptr);
  j["largest_phase_difference_deg"] =
      compared ? nlohmann::json(worst_phase) : nlohmann::json(nullptr);
  return j;
}

}  // namespace

nlohmann::json sweep_comparison(const AnyModel& any, const model::TrimRequest& request,
                                const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                const hq::SweepOptions& options) {
  nlohmann::json j;
  j["compare_band_rad_s"] = {kSweepCompareLowRadS, kSweepCompareHighRadS};
  j["coherence_needed"] = kSweepCoherence;
  j["duration_s"] = options.duration_s;
  j["omega_rad_s"] = {options.omega_start_rad_s, options.omega_end_rad_s};
  j["amplitude_fraction"] = options.amplitude_fraction;
  double largest = 0.0;
  std::visit(
      [&](const auto& m) {
        const auto trim = model::trim(m, request);
        const auto& limits = m.limits();
        const Eigen::Vector4d range = limits.max - limits.min;
        const Eigen::MatrixXd K =
            hq::stabilizing_gain(A, B, range, options.step_s, options.stabilizer);
        const env::LocalAir* air = request.air ? &*request.air : nullptr;
        // One sweep per control (the collective's too: it moves every attitude), all four
        // controls and three attitude rates recorded in each.
        std::vector<hq::SweepRecord> sweeps;
        for (int c = 0; c < core::kControlSize; ++c) {
          sweeps.push_back(hq::simulate_sweep(m, trim.state, trim.control, K, c, options, air));
          if (!sweeps.back().ok) {
            j["message"] = std::string(core::kControlNames[std::size_t(c)]) + " sweep: " +
                           sweeps.back().message;
            return;
          }
          largest = std::max(largest, sweeps.back().largest_attitude_excursion_rad);
        }
        // The grid: 20 points per decade over the sweep's band, less its ends (the taper's).
        const hq::BodeData grid = hq::sample_bode(
            [](double) { return std::complex<double>(1.0); }, options.omega_start_rad_s * 1.5,
            options.omega_end_rad_s / 1.5, 20);
        for (int a = 0; a < 3; ++a) {
          std::vector<hq::MultiInputRecord> records;
          for (const auto& s : sweeps)
            records.push_back({{s.controls.begin(), s.controls.end()},
                               s.attitude_rates[std::size_t(a)]});
          const hq::MultiInputResponse id = hq::estimate_multi_input_response(
              records, sweeps.front().sample_interval_s, grid.omega_rad_s, options.spectral);
          j[kAxes[a].name] = axis_comparison(id, A, B, kAxes[a], grid);
        }
      },
      any);
  j["largest_attitude_excursion_deg"] = largest * 180.0 / std::numbers::pi;
  return j;
}

}  // namespace tss::io::detail
