// Numerical Jacobians of the 12-state model against closed forms and spectra.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "model_fixtures.hpp"
#include "tss/model/body_axis_linearization.hpp"
#include "tss/model/linearize.hpp"
#include "tss/models/linear_aero/helicopter.hpp"

using namespace tss;

TEST(Linearize, ControlJacobianMatchesTheLinearAerodynamics) {
  // Forces and moments are linear in u: dV_dot_I/du = R_IB * D_F, d omega_dot/du = D_M at
  // omega = 0, exactly.
  const auto m = model::make_model(test::helicopter("bo105"), 30.87);
  core::State x = model::reference_state(m.reference(), 0.4);
  const auto lin = model::linearize(m, x, m.reference().controls);
  const auto R_IB = core::dcm_IB(core::Vector3<double>(core::euler(x)));
  const Eigen::Matrix<double, 3, 4> expected_force =
      R_IB * m.reference().derivatives.control.topRows<3>();
  EXPECT_LT((lin.B.topRows<3>() - expected_force).norm(), 1e-7);
  EXPECT_LT((lin.B.middleRows<3>(3) - m.reference().derivatives.control.bottomRows<3>()).norm(),
            1e-7);
  EXPECT_LT(lin.B.bottomRows<6>().norm(), 1e-12);  // attitude and position: no direct effect
}

TEST(Linearize, KinematicRowsAreExact) {
  const auto m = model::make_model(test::helicopter("lynx"), 40.0);
  core::State x = model::reference_state(m.reference());
  x(core::kP) = 0.1;
  x(core::kQ) = -0.05;
  x(core::kR) = 0.2;
  const auto lin = model::linearize(m, x, m.reference().controls);
  // R_dot = V_I.
  EXPECT_LT((lin.A.block<3, 3>(core::kRN, core::kVN) - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  // d(euler_dot)/d(omega) = T(phi, theta) of eq. 4.
  EXPECT_LT((lin.A.block<3, 3>(core::kPhi, core::kP) -
             core::euler_rate_matrix(x(core::kPhi), x(core::kTheta)))
                .norm(),
            1e-8);
}

TEST(Linearize, TwelveStateSpectrumIsTheBodyAxisSpectrumPlusFourZeros) {
  for (const char* name : test::kHelicopters) {
    const auto m = model::make_model(test::helicopter(name), 41.15);  // 80 kt
    const core::State x = model::reference_state(m.reference(), 1.0);
    const auto ev12 = model::eigenvalues(model::linearize(m, x, m.reference().controls).A);
    const auto ev8 = model::eigenvalues(model::linearize_body_axes(m, x, m.reference().controls).A);
    std::vector<std::complex<double>> rest(ev12.data(), ev12.data() + 12);
    for (int k = 0; k < 8; ++k) {
      const auto it = std::min_element(rest.begin(), rest.end(), [&](auto a, auto b) {
        return std::abs(a - ev8(k)) < std::abs(b - ev8(k));
      });
      EXPECT_LT(std::abs(*it - ev8(k)), 1e-5) << name << ": " << ev8(k);
      rest.erase(it);
    }
    for (const auto& z : rest) EXPECT_LT(std::abs(z), 1e-5) << name;  // psi, R_N, R_E, R_D
  }
}
