#pragma once
// ADS-33's small-amplitude criteria of an aircraft at one trimmed flight condition, from its
// linearisation there (A, B: the model's state and control matrices) or, per axis, from the
// command model of a response type under ideal model following:
//   roll, pitch, yaw: attitude bandwidth and phase delay of phi / delta_A, theta / delta_B and
//     psi / delta_P, the other controls fixed (bandwidth.hpp);
//   heave: the first-order-plus-delay fit of the vertical rate over 5 s after a collective step
//     (heave_fit.hpp);
//   coupling: pitch due to roll and roll due to pitch (the off-axis over the on-axis attitude
//     gain, averaged between the on-axis bandwidth and omega_180), and the yaw rate 3 s after
//     a collective step.
// Compiled once (src/hq/small_amplitude.cpp): nothing here depends on the model's type.
#include <Eigen/Dense>
#include <optional>
#include <string>

#include "tss/hq/bandwidth.hpp"
#include "tss/hq/command_model.hpp"
#include "tss/hq/heave_fit.hpp"

namespace tss::hq {

// The response type of each axis; an empty axis is the bare airframe's. In hover the roll and
// pitch sticks may command translational rates instead (lateral, longitudinal: TRC), with no
// attitude command model on that axis.
struct ResponseTypes {
  std::optional<CommandModel> roll, pitch, yaw;
  std::optional<VerticalRateCommand> heave;
  std::optional<TranslationalRateCommand> lateral, longitudinal;

  bool empty() const { return !roll && !pitch && !yaw && !heave && !lateral && !longitudinal; }
};

struct SmallAmplitudeOptions {
  // Of actuators and rotor, added to every axis's response (the shipped models' rotors are
  // quasi-steady, so their bare airframes have none of this phase lag: docs/hq.md).
  double equivalent_delay_s = 0.0;
  ResponseTypes response_types;
  BandwidthOptions bandwidth;  // its response_type is set per axis from response_types
  double heave_fit_duration_s = 5.0;
  double heave_sample_interval_s = 0.01;
  double yaw_due_to_collective_time_s = 3.0;

  // nullptr when usable, else what is wrong.
  const char* check() const;
};

struct AxisCriteria {
  Bandwidth bandwidth;
  std::string source;  // "bare airframe" or the command model's name
  double control_sign = 1.0;  // -1: the control's positive sense moves the attitude negatively
};

struct Coupling {
  std::optional<double> pitch_due_to_roll;  // |theta / delta_A| / |phi / delta_A|
  std::optional<double> roll_due_to_pitch;  // |phi / delta_B| / |theta / delta_B|
  std::optional<double> yaw_rate_per_collective_rad_s_per_control_unit;
  std::string note;
};

struct SmallAmplitudeCriteria {
  AxisCriteria roll, pitch, yaw;
  HeaveFit heave;
  std::string heave_source;
  Coupling coupling;
};

// A and B of a state of n >= 12 entries in the order of core::StateIndex, controls in the order
// of core::ControlIndex. Throws std::invalid_argument for options that fail check().
SmallAmplitudeCriteria small_amplitude_criteria(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                                const SmallAmplitudeOptions& options = {});

// The bare airframe's attitude response of `attitude_state` to `control` (the other controls
// fixed), sign-corrected as the pilot's inceptor would be, behind delay_s; its phase anchor
// (at the high-frequency asymptote) and the sign through the pointers when given.
Response bare_airframe_response(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                int attitude_state, int control, double delay_s,
                                double* control_sign = nullptr, PhaseAnchor* anchor = nullptr);

}  // namespace tss::hq
