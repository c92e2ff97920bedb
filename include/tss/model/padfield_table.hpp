#pragma once
// Padfield's published linearisation tables of his Helisim model (Helicopter Flight Dynamics, App.
// 4B.3) and their conversion to the aerodynamic derivatives of LinearAeroModel.
//
// The published A matrices are full small-perturbation system matrices: the force rows hold
// the trim kinematic and gravity terms as well as the aerodynamics. We recover the trim
// attitude from the gravity terms and remove the kinematic terms; the test that this is
// right is that re-linearising the nonlinear model reproduces the published A and B.
#include <Eigen/Core>
#include <cmath>

#include "tss/model/flight_condition.hpp"

namespace tss::model::padfield {

// Padfield's orderings.
enum TableState : int { kTu = 0, kTw, kTq, kTtheta, kTv, kTp, kTphi, kTr, kTableSize };
enum TableControl : int { kTtheta0 = 0, kTtheta1s, kTtheta1c, kTtheta0tr, kTableControls };

using TableA = Eigen::Matrix<double, kTableSize, kTableSize>;
using TableB = Eigen::Matrix<double, kTableSize, kTableControls>;

struct Table {
  double speed_mps = 0.0;
  TableA A = TableA::Zero();  // rows X, Z, M, theta_dot, Y, L, phi_dot, N
  TableB B = TableB::Zero();
};

// Map between the table's force/moment rows and LinearAeroModel's rows, and between the
// table's (u, w, q, v, p, r) columns and (u, v, w, p, q, r).
inline constexpr int kRowOfAero[kAeroRows] = {kTu, kTv, kTw, kTp, kTq, kTr};  // X Y Z L M N
inline constexpr int kColumnOfAero[kAeroStateColumns] = {kTu, kTv, kTw, kTp, kTq, kTr};
// Role (delta_A, delta_B, delta_C, delta_P) -> native control column
// (delta_A = theta_1c, delta_B = theta_1s, delta_C = theta_0, delta_P = theta_0tr).
inline constexpr int kNativeOfRole[core::kControlSize] = {kTtheta1c, kTtheta1s, kTtheta0,
                                                          kTtheta0tr};

struct TrimAttitude {
  double phi_rad = 0.0;
  double theta_rad = 0.0;
  core::Vector3<double> velocity_B_mps = core::Vector3<double>::Zero();
};

// Trim roll and pitch from the gravity terms, A[Y][phi] = g cos(phi) cos(theta),
// A[Z][phi] = -g sin(phi) cos(theta), A[X][theta] = -g cos(theta),
// A[Z][theta] = -g cos(phi) sin(theta); body velocity of level flight with v_B = 0.
inline TrimAttitude trim_from_table(const Table& t) {
  TrimAttitude trim;
  trim.phi_rad = std::atan2(-t.A(kTw, kTphi), t.A(kTv, kTphi));
  trim.theta_rad = std::atan2(t.A(kTw, kTtheta) / std::cos(trim.phi_rad), t.A(kTu, kTtheta));
  trim.theta_rad = std::atan(std::tan(trim.theta_rad));  // both entries negative: stay in (-90, 90)
  // Level flight, zero sideslip: V_D = -sin(theta) u + cos(phi) cos(theta) w = 0.
  const double w_over_u = std::tan(trim.theta_rad) / std::cos(trim.phi_rad);
  const double u = t.speed_mps / std::sqrt(1.0 + w_over_u * w_over_u);
  trim.velocity_B_mps << u, 0.0, u * w_over_u;
  return trim;
}

// Row indices of the table (rows X, Z, M, ., Y, L, ., N are indexed like the columns).
inline AeroDerivatives derivatives_from_table(const Table& t, const TrimAttitude& trim) {
  AeroDerivatives d;
  for (int row = 0; row < kAeroRows; ++row) {
    for (int col = 0; col < kAeroStateColumns; ++col) {
      d.state(row, col) = t.A(kRowOfAero[row], kColumnOfAero[col]);
    }
    for (int role = 0; role < core::kControlSize; ++role) {
      d.control(row, role) = t.B(kRowOfAero[row], kNativeOfRole[role]);
    }
  }
  // Remove the kinematic terms of the linearised body-axis force equations
  // (u_dot = r v - q w + ..., v_dot = p w - r u + ..., w_dot = q u - p v + ...).
  const double U = trim.velocity_B_mps(0), W = trim.velocity_B_mps(2);
  d.state(kFx, kQc) += W;
  d.state(kFy, kPc) -= W;
  d.state(kFy, kRc) += U;
  d.state(kFz, kQc) -= U;
  return d;
}

inline FlightCondition flight_condition_from_table(const Table& t,
                                                   const core::Control& trim_controls) {
  const TrimAttitude trim = trim_from_table(t);
  FlightCondition fc;
  fc.speed_mps = t.speed_mps;
  fc.phi_rad = trim.phi_rad;
  fc.theta_rad = trim.theta_rad;
  fc.velocity_B_mps = trim.velocity_B_mps;
  fc.controls = trim_controls;
  fc.derivatives = derivatives_from_table(t, trim);
  return fc;
}

}  // namespace tss::model::padfield
