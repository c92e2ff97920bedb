// The small-amplitude criteria from a linearisation (small_amplitude.hpp).
#include "tss/hq/small_amplitude.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "tss/core/state.hpp"

namespace tss::hq {

const char* SmallAmplitudeOptions::check() const {
  if (!(equivalent_delay_s >= 0.0) || !std::isfinite(equivalent_delay_s))
    return "equivalent_delay_s must be finite and not negative";
  if (const char* problem = bandwidth.check()) return problem;
  for (const auto* axis : {&response_types.roll, &response_types.pitch, &response_types.yaw})
    if (*axis)
      if (const char* problem = std::visit([](const auto& c) { return hq::check(c); }, **axis))
        return problem;
  if (response_types.heave)
    if (const char* problem = hq::check(*response_types.heave)) return problem;
  for (const auto* axis : {&response_types.lateral, &response_types.longitudinal})
    if (*axis)
      if (const char* problem = hq::check(**axis)) return problem;
  if ((response_types.lateral && response_types.roll) ||
      (response_types.longitudinal && response_types.pitch))
    return "an axis has both an attitude-axis command model and a translational rate command";
  if (!(heave_fit_duration_s > 0.0)) return "heave_fit_duration_s must be positive";
  if (!(heave_sample_interval_s > 0.0) || heave_sample_interval_s > heave_fit_duration_s)
    return "heave_sample_interval_s must be positive and at most heave_fit_duration_s";
  if (!(yaw_due_to_collective_time_s > 0.0)) return "yaw_due_to_collective_time_s must be positive";
  return nullptr;
}

Response bare_airframe_response(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                int attitude_state, int control, double delay_s,
                                double* control_sign, PhaseAnchor* anchor) {
  Eigen::RowVectorXd c = Eigen::RowVectorXd::Zero(A.rows());
  c(attitude_state) = 1.0;
  StateSpaceResponse h(A, B.col(control), c);
  const double sign = h.initial_sign();
  if (control_sign) *control_sign = sign;
  if (anchor) {
    const double w = h.asymptote_frequency_rad_s();
    *anchor = {w, -90.0 * h.relative_degree() - w * delay_s * 180.0 / std::numbers::pi};
  }
  return delayed(std::move(h), delay_s, sign);
}

namespace {

const char* command_name(const CommandModel& m) {
  return std::holds_alternative<RateCommand>(m) ? "rate command model"
                                                : "attitude command (ACAH) model";
}

AxisCriteria axis_criteria(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, int state,
                           int control, const std::optional<CommandModel>& command,
                           const SmallAmplitudeOptions& options) {
  AxisCriteria axis;
  BandwidthOptions b = options.bandwidth;
  if (command) {
    b.response_type = std::holds_alternative<AttitudeCommand>(*command) ? ResponseType::kAttitude
                                                                        : ResponseType::kRate;
    axis.source = command_name(*command);
    axis.bandwidth = bandwidth(command_model_response(*command, options.equivalent_delay_s), b);
  } else {
    b.response_type = ResponseType::kRate;  // a bare airframe is a rate response
    axis.source = "bare airframe";
    PhaseAnchor anchor;
    const Response h = bare_airframe_response(A, B, state, control, options.equivalent_delay_s,
                                              &axis.control_sign, &anchor);
    axis.bandwidth = bandwidth(h, b, anchor);
  }
  return axis;
}

// A stick commanding a translational rate has no attitude command model: the attitude criteria
// do not apply (ADS-33 judges a TRC by its translational rate response; no boundary is shipped).
AxisCriteria translational_rate_axis() {
  AxisCriteria axis;
  axis.source = "translational rate command (TRC) model";
  axis.bandwidth.undefined_because =
      "a translational rate command: the stick commands a ground speed, and the attitude "
      "bandwidth and phase delay criteria do not apply to it";
  return axis;
}

// Responses of the state x' = A x + B e_control to a unit step of `control` from x = 0, sampled
// every `interval` s up to `duration` s (RK4, 10 steps per sample; the linear system's fastest
// modes at hover are far slower than 1000 rad/s).
std::vector<Eigen::VectorXd> step_response(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                           int control, double duration, double interval) {
  const Eigen::VectorXd b = B.col(control);
  const int samples = int(std::floor(duration / interval + 1e-9));
  const double h = interval / 10.0;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
  std::vector<Eigen::VectorXd> out{x};
  auto f = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd { return A * y + b; };
  for (int i = 0; i < samples; ++i) {
    for (int k = 0; k < 10; ++k) {
      const Eigen::VectorXd k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2),
                            k4 = f(x + h * k3);
      x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    out.push_back(x);
  }
  return out;
}

// The mean over the on-axis [omega_bw, omega_180] of |off / on| (50 points, log spaced).
std::optional<double> coupling_ratio(const Response& on, const Response& off,
                                     const Bandwidth& on_axis) {
  if (!on_axis.omega_bw_rad_s || !on_axis.omega_180_rad_s) return std::nullopt;
  const double lo = *on_axis.omega_bw_rad_s, hi = *on_axis.omega_180_rad_s;
  double sum = 0.0;
  constexpr int kPoints = 50;
  for (int i = 0; i < kPoints; ++i) {
    const double w = lo * std::pow(hi / lo, double(i) / (kPoints - 1));
    sum += std::abs(off(w)) / std::abs(on(w));
  }
  return sum / kPoints;
}

}  // namespace

SmallAmplitudeCriteria small_amplitude_criteria(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                                const SmallAmplitudeOptions& options) {
  if (const char* problem = options.check()) throw std::invalid_argument(problem);
  if (A.rows() < core::kStateSize || A.cols() != A.rows() || B.rows() != A.rows() ||
      B.cols() != core::kControlSize)
    throw std::invalid_argument("small_amplitude_criteria: A must be n x n (n >= 12), B n x 4");
  const auto& types = options.response_types;
  SmallAmplitudeCriteria r;
  r.roll = types.lateral ? translational_rate_axis()
                         : axis_criteria(A, B, core::kPhi, core::kDeltaA, types.roll, options);
  r.pitch = types.longitudinal
                ? translational_rate_axis()
                : axis_criteria(A, B, core::kTheta, core::kDeltaB, types.pitch, options);
  r.yaw = axis_criteria(A, B, core::kPsi, core::kDeltaP, types.yaw, options);

  const double delay = options.equivalent_delay_s;
  std::vector<double> t, hdot;
  if (types.heave) {  // the command model's response behind the delay
    r.heave_source = "vertical rate command model";
    for (double s = 0.0; s <= options.heave_fit_duration_s + 1e-9;
         s += options.heave_sample_interval_s) {
      t.push_back(s);
      hdot.push_back(s > delay ? 1.0 - std::exp(-(s - delay) / types.heave->time_constant_s)
                               : 0.0);
    }
  } else {  // the bare airframe's vertical rate, -V_D, behind the delay (linear, so a shift)
    r.heave_source = "bare airframe";
    const auto x = step_response(A, B, core::kDeltaC, options.heave_fit_duration_s,
                                 options.heave_sample_interval_s);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double s = double(i) * options.heave_sample_interval_s;
      t.push_back(s);
      const double shifted = s - delay;
      if (shifted <= 0.0) {
        hdot.push_back(0.0);
        continue;
      }
      // Linear interpolation between the samples the delayed time falls between.
      const double k = shifted / options.heave_sample_interval_s;
      const std::size_t j = std::size_t(std::floor(k));
      const double a = k - double(j);
      const double v0 = -x[j](core::kVD), v1 = j + 1 < x.size() ? -x[j + 1](core::kVD) : v0;
      hdot.push_back((1.0 - a) * v0 + a * v1);
    }
  }
  r.heave = fit_heave_response(t, hdot);

  if (!types.empty()) {
    r.coupling.note = "response types: under ideal model following the axes are decoupled";
    if (types.roll || types.pitch || types.lateral || types.longitudinal) return r;
  }
  const Response roll_on = bare_airframe_response(A, B, core::kPhi, core::kDeltaA, delay);
  const Response pitch_off_roll = bare_airframe_response(A, B, core::kTheta, core::kDeltaA, delay);
  const Response pitch_on = bare_airframe_response(A, B, core::kTheta, core::kDeltaB, delay);
  const Response roll_off_pitch = bare_airframe_response(A, B, core::kPhi, core::kDeltaB, delay);
  r.coupling.pitch_due_to_roll = coupling_ratio(roll_on, pitch_off_roll, r.roll.bandwidth);
  r.coupling.roll_due_to_pitch = coupling_ratio(pitch_on, roll_off_pitch, r.pitch.bandwidth);
  if (!types.yaw) {
    const auto x = step_response(A, B, core::kDeltaC, options.yaw_due_to_collective_time_s,
                                 options.yaw_due_to_collective_time_s / 300.0);
    r.coupling.yaw_rate_per_collective_rad_s_per_control_unit = x.back()(core::kR);  // per unit step
  }
  if (!r.coupling.pitch_due_to_roll || !r.coupling.roll_due_to_pitch)
    r.coupling.note += std::string(r.coupling.note.empty() ? "" : "; ") +
                       "a pitch-roll ratio needs the on-axis bandwidth and omega_180";
  return r;
}

}  // namespace tss::hq
