#pragma once
// State and control vectors. Every model's state starts with the 12 rigid-body entries of the
// paper's eq. 5, in the order below; a model may append internal states of its own (rotor
// flapping, inflow, actuators), so its state size is kStateSize or more (see
// model/model_concept.hpp).
#include <Eigen/Dense>
#include <array>
#include <cstddef>
#include <string_view>

namespace tss::core {

// x = (V_N, V_E, V_D, p, q, r, phi, theta, psi, R_N, R_E, R_D): inertial (north-east-down)
// velocity in m/s, body rates in rad/s, Euler angles in rad, inertial position in m.
enum StateIndex : int {
  kVN = 0,
  kVE,
  kVD,
  kP,
  kQ,
  kR,
  kPhi,
  kTheta,
  kPsi,
  kRN,
  kRE,
  kRD,
  kStateSize  // the rigid-body states; a model's own size is Model::kStateSize >= this
};
inline constexpr int kRigidBodyStateSize = kStateSize;

// u = (delta_A lateral cyclic, delta_B longitudinal cyclic, delta_C collective, delta_P
// pedal), each in the model's native unit (blade pitch in rad for the Helisim models).
enum ControlIndex : int { kDeltaA = 0, kDeltaB, kDeltaC, kDeltaP, kControlSize };

// A state of N entries (12 rigid-body entries, then N - 12 internal ones).
template <typename Scalar, int N = kStateSize>
using StateVector = Eigen::Matrix<Scalar, N, 1>;
template <typename Scalar>
using ControlVector = Eigen::Matrix<Scalar, kControlSize, 1>;
template <typename Scalar>
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <typename Scalar>
using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;

using State = StateVector<double>;
using Control = ControlVector<double>;

inline constexpr std::array<std::string_view, kStateSize> kStateNames = {
    "V_N", "V_E", "V_D", "p", "q", "r", "phi", "theta", "psi", "R_N", "R_E", "R_D"};
inline constexpr std::array<std::string_view, kControlSize> kControlNames = {"delta_A", "delta_B",
                                                                             "delta_C", "delta_P"};

// Named views into a state vector: segments of 3 with frames in the names.
template <typename Derived>
auto velocity_I(Eigen::MatrixBase<Derived>& x) {
  return x.template segment<3>(kVN);
}
template <typename Derived>
auto velocity_I(const Eigen::MatrixBase<Derived>& x) {
  return x.template segment<3>(kVN);
}
template <typename Derived>
auto rates_B(Eigen::MatrixBase<Derived>& x) {
  return x.template segment<3>(kP);
}
template <typename Derived>
auto rates_B(const Eigen::MatrixBase<Derived>& x) {
  return x.template segment<3>(kP);
}
template <typename Derived>
auto euler(Eigen::MatrixBase<Derived>& x) {
  return x.template segment<3>(kPhi);
}
template <typename Derived>
auto euler(const Eigen::MatrixBase<Derived>& x) {
  return x.template segment<3>(kPhi);
}
template <typename Derived>
auto position_I(Eigen::MatrixBase<Derived>& x) {
  return x.template segment<3>(kRN);
}
template <typename Derived>
auto position_I(const Eigen::MatrixBase<Derived>& x) {
  return x.template segment<3>(kRN);
}

}  // namespace tss::core
