#pragma once
// Direction-cosine matrices and Euler kinematics for the 3-2-1 (psi, theta, phi) sequence.
#include <cmath>

#include "tss/core/state.hpp"

namespace tss::core {

// R_IB: maps body-axis components to inertial (north-east-down) components, v_I = R_IB v_B.
template <typename Scalar>
Matrix3<Scalar> dcm_IB(Scalar phi, Scalar theta, Scalar psi) {
  using std::cos;
  using std::sin;
  const Scalar cf = cos(phi), sf = sin(phi);
  const Scalar ct = cos(theta), st = sin(theta);
  const Scalar cp = cos(psi), sp = sin(psi);
  Matrix3<Scalar> R;
  R << ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,  //
      ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp,   //
      -st, sf * ct, cf * ct;
  return R;
}

template <typename Scalar>
Matrix3<Scalar> dcm_IB(const Vector3<Scalar>& euler_rad) {
  return dcm_IB(euler_rad(0), euler_rad(1), euler_rad(2));
}

// Paper eq. 4: Euler-angle rates from body rates, euler_dot = T(phi, theta) * omega_B.
// Singular at theta = +-90 deg, which the maneuvers here never approach.
template <typename Scalar>
Matrix3<Scalar> euler_rate_matrix(Scalar phi, Scalar theta) {
  using std::cos;
  using std::sin;
  using std::tan;
  const Scalar cf = cos(phi), sf = sin(phi);
  const Scalar tt = tan(theta), sec = Scalar(1) / cos(theta);
  Matrix3<Scalar> T;
  T << Scalar(1), sf * tt, cf * tt,  //
      Scalar(0), cf, -sf,            //
      Scalar(0), sf * sec, cf * sec;
  return T;
}

// Inverse of eq. 4: body rates that produce the given Euler-angle rates.
template <typename Scalar>
Vector3<Scalar> body_rates_from_euler_rates(Scalar phi, Scalar theta,
                                            const Vector3<Scalar>& euler_dot) {
  using std::cos;
  using std::sin;
  const Scalar cf = cos(phi), sf = sin(phi), ct = cos(theta), st = sin(theta);
  Matrix3<Scalar> W;
  W << Scalar(1), Scalar(0), -st,  //
      Scalar(0), cf, sf * ct,      //
      Scalar(0), -sf, cf * ct;
  return W * euler_dot;
}

// R_IB and the eq. 4 matrix from one evaluation of the trigonometric functions: the model's
// derivative needs both, and the sines and cosines dominate its cost.
template <typename Scalar>
struct AttitudeMatrices {
  Matrix3<Scalar> R_IB;
  Matrix3<Scalar> euler_rate;  // euler_dot = euler_rate * omega_B

  AttitudeMatrices(Scalar phi, Scalar theta, Scalar psi) {
    using std::cos;
    using std::sin;
    const Scalar cf = cos(phi), sf = sin(phi);
    const Scalar ct = cos(theta), st = sin(theta);
    const Scalar cp = cos(psi), sp = sin(psi);
    R_IB << ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,  //
        ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp,      //
        -st, sf * ct, cf * ct;
    const Scalar sec = Scalar(1) / ct, tt = st * sec;
    euler_rate << Scalar(1), sf * tt, cf * tt,  //
        Scalar(0), cf, -sf,                     //
        Scalar(0), sf * sec, cf * sec;
  }
};

// Skew-symmetric matrix: skew(a) * b = a x b.
template <typename Scalar>
Matrix3<Scalar> skew(const Vector3<Scalar>& a) {
  Matrix3<Scalar> S;
  S << Scalar(0), -a(2), a(1),  //
      a(2), Scalar(0), -a(0),   //
      -a(1), a(0), Scalar(0);
  return S;
}

}  // namespace tss::core
