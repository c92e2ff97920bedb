#pragma once
// Linearisation in Padfield's body-axis form: states (u, w, q, theta, v, p, phi, r), rows
// (X, Z, M, theta_dot, Y, L, phi_dot, N), controls in native order. Derived from the 12-state
// model through the exact kinematics v_B_dot = R_IB^T V_I_dot - omega x v_B, so comparing
// it with a published table tests the whole nonlinear model, not a re-statement of it.
#include "tss/core/rotation.hpp"
#include "tss/model/padfield_table.hpp"
#include "tss/model/rigid_body.hpp"
#include "tss/numerics/finite_difference.hpp"

namespace tss::model {

using BodyState8 = Eigen::Matrix<double, padfield::kTableSize, 1>;

// Body-axis derivative of the 8 Padfield states at heading psi (the heading is ignorable).
template <typename Model>
BodyState8 body_axis_derivative(const Model& model, const BodyState8& y, double psi_rad,
                                const core::Control& u) {
  using namespace padfield;
  core::Vector3<double> v_B(y(kTu), y(kTv), y(kTw));
  core::Vector3<double> omega_B(y(kTp), y(kTq), y(kTr));
  const core::Matrix3<double> R_IB = core::dcm_IB(y(kTphi), y(kTtheta), psi_rad);
  core::State x = core::State::Zero();
  core::velocity_I(x) = R_IB * v_B;
  core::rates_B(x) = omega_B;
  x(core::kPhi) = y(kTphi);
  x(core::kTheta) = y(kTtheta);
  x(core::kPsi) = psi_rad;
  const core::State xdot = model.derivative(x, u);
  const core::Vector3<double> v_B_dot =
      R_IB.transpose() * core::velocity_I(xdot) - omega_B.cross(v_B);
  BodyState8 ydot;
  ydot(kTu) = v_B_dot(0);
  ydot(kTv) = v_B_dot(1);
  ydot(kTw) = v_B_dot(2);
  ydot(kTp) = xdot(core::kP);
  ydot(kTq) = xdot(core::kQ);
  ydot(kTr) = xdot(core::kR);
  ydot(kTphi) = xdot(core::kPhi);
  ydot(kTtheta) = xdot(core::kTheta);
  return ydot;
}

struct BodyAxisLinearization {
  padfield::TableA A;
  padfield::TableB B;  // native control order (theta_0, theta_1s, theta_1c, theta_0tr)
};

template <typename Model>
BodyAxisLinearization linearize_body_axes(const Model& model, const core::State& trim_state,
                                          const core::Control& trim_control, double h = 1e-6) {
  using namespace padfield;
  const core::Vector3<double> v_B = velocity_B(trim_state);
  BodyState8 y0;
  y0 << v_B(0), v_B(2), trim_state(core::kQ), trim_state(core::kTheta), v_B(1),
      trim_state(core::kP), trim_state(core::kPhi), trim_state(core::kR);
  const double psi = trim_state(core::kPsi);
  BodyAxisLinearization lin;
  const numerics::DifferenceStep step{h, numerics::DifferenceStep::kAbsolute,
                                      numerics::FiniteDifference::kCentral};
  const BodyState8 sized = BodyState8::Zero();  // central differences read only its size
  lin.A = numerics::difference_jacobian<kTableSize, kTableSize>(
      [&](const BodyState8& y) { return body_axis_derivative(model, y, psi, trim_control); }, y0,
      sized, step);
  const Eigen::Matrix<double, kTableSize, core::kControlSize> by_role =
      numerics::difference_jacobian<kTableSize, core::kControlSize>(
          [&](const core::Control& u) { return body_axis_derivative(model, y0, psi, u); },
          trim_control, sized, step);
  for (int role = 0; role < core::kControlSize; ++role)
    lin.B.col(kNativeOfRole[role]) = by_role.col(role);
  return lin;
}

}  // namespace tss::model
