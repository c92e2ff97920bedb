// Direction-cosine matrices and Euler kinematics (paper eq. 4).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "tss/core/rotation.hpp"

using namespace tss::core;

namespace {
const Vector3<double> kAttitudes[] = {
    {0.0, 0.0, 0.0}, {0.3, -0.2, 1.1}, {-1.2, 0.7, -2.9}, {2.5, 1.2, 0.4}, {0.05, -1.4, 3.1}};
}

TEST(Rotation, DcmIsOrthonormalWithUnitDeterminant) {
  for (const auto& e : kAttitudes) {
    const Matrix3<double> R = dcm_IB(e);
    EXPECT_LT((R.transpose() * R - Matrix3<double>::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  }
}

TEST(Rotation, DcmComposesElementaryRotations) {
  // R_IB = Rz(psi) Ry(theta) Rx(phi) for the 3-2-1 sequence.
  const double phi = 0.3, theta = -0.2, psi = 1.1;
  const Matrix3<double> expected = (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_LT((dcm_IB(phi, theta, psi) - expected).norm(), 1e-14);
}

// R_dot = R * skew(omega_B): the Euler rates of eq. 4 must reproduce the finite-difference
// derivative of the rotation for any body rate.
TEST(Rotation, EulerKinematicsMatchFiniteDifferenceOfRotation) {
  const Vector3<double> omega_B(0.4, -0.7, 0.25);
  for (const auto& e : kAttitudes) {
    if (std::abs(std::cos(e(1))) < 0.2) continue;  // away from the eq. 4 singularity
    const Vector3<double> e_dot = euler_rate_matrix(e(0), e(1)) * omega_B;
    const double h = 1e-6;
    const Matrix3<double> R_dot_fd =
        (dcm_IB(Vector3<double>(e + h * e_dot)) - dcm_IB(Vector3<double>(e - h * e_dot))) / (2 * h);
    const Matrix3<double> R_dot = dcm_IB(e) * skew(omega_B);
    EXPECT_LT((R_dot_fd - R_dot).norm(), 1e-8) << e.transpose();
  }
}

TEST(Rotation, BodyRatesFromEulerRatesInvertsEq4) {
  const Vector3<double> omega_B(-0.3, 0.9, 0.1);
  for (const auto& e : kAttitudes) {
    if (std::abs(std::cos(e(1))) < 0.2) continue;
    const Vector3<double> e_dot = euler_rate_matrix(e(0), e(1)) * omega_B;
    EXPECT_LT((body_rates_from_euler_rates(e(0), e(1), e_dot) - omega_B).norm(), 1e-12);
  }
}

TEST(Rotation, SkewIsTheCrossProduct) {
  const Vector3<double> a(1.0, -2.0, 0.5), b(0.3, 0.2, -4.0);
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
}
