// Transmission zeros against systems whose zeros are known, and the analysis at trim.
#include <gtest/gtest.h>

#include "model_fixtures.hpp"
#include "tss/analysis/linear_analysis.hpp"

using namespace tss;
using Eigen::MatrixXd;

TEST(TransmissionZeros, SisoZeroIsTheNumeratorRoot) {
  // G(s) = (s + 2) / (s^2 + 3 s + 5), controllable canonical form.
  MatrixXd A(2, 2), B(2, 1), C(1, 2), D = MatrixXd::Zero(1, 1);
  A << 0, 1, -5, -3;
  B << 0, 1;
  C << 2, 1;
  const auto z = analysis::transmission_zeros(A, B, C, D);
  ASSERT_EQ(z.size(), 1u);
  EXPECT_NEAR(z[0].real(), -2.0, 1e-8);
  EXPECT_NEAR(z[0].imag(), 0.0, 1e-8);
}

TEST(TransmissionZeros, SisoComplexPairAndNoZeroForConstantNumerator) {
  // G(s) = (s^2 + 2 s + 10) / (s^3 + 6 s^2 + 11 s + 6): zeros -1 +- 3j.
  MatrixXd A(3, 3), B(3, 1), C(1, 3), D = MatrixXd::Zero(1, 1);
  A << 0, 1, 0, 0, 0, 1, -6, -11, -6;
  B << 0, 0, 1;
  C << 10, 2, 1;
  const auto z = analysis::transmission_zeros(A, B, C, D);
  ASSERT_EQ(z.size(), 2u);
  EXPECT_NEAR(z[0].real(), -1.0, 1e-8);
  EXPECT_NEAR(std::abs(z[0].imag()), 3.0, 1e-8);
  EXPECT_NEAR(z[1].imag(), -z[0].imag(), 1e-8);
  C << 1, 0, 0;  // G = 1 / den: no finite zeros
  EXPECT_TRUE(analysis::transmission_zeros(A, B, C, D).empty());
}

TEST(TransmissionZeros, MimoZerosSurviveInputMixing) {
  // G = diag((s + 3)/((s + 1)(s + 2)), (s + 4)/(s + 5)): zeros -3 and -4 (by hand: the
  // determinant's numerator). Mixing the inputs by an invertible T leaves them unchanged.
  MatrixXd A = MatrixXd::Zero(3, 3), B = MatrixXd::Zero(3, 2), C = MatrixXd::Zero(2, 3),
           D = MatrixXd::Zero(2, 2);
  A.topLeftCorner(2, 2) << 0, 1, -2, -3;
  A(2, 2) = -5;
  B(1, 0) = 1;
  B(2, 1) = 1;
  C.row(0) << 3, 1, 0;
  C(1, 2) = -1;
  D(1, 1) = 1;  // (s + 4)/(s + 5) = 1 - 1/(s + 5)
  MatrixXd T(2, 2);
  T << 1.0, 0.7, -0.4, 2.0;
  const auto z = analysis::transmission_zeros(A, B * T, C, D * T);
  ASSERT_EQ(z.size(), 2u);
  EXPECT_NEAR(z[0].real(), -4.0, 1e-8);
  EXPECT_NEAR(z[1].real(), -3.0, 1e-8);
  EXPECT_NEAR(std::abs(z[0].imag()) + std::abs(z[1].imag()), 0.0, 1e-8);
}

TEST(LinearAnalysis, Bo105At60ktHasFiniteConjugateZerosAndThePolesOfTheLinearisation) {
  const auto m = model::make_model(test::helicopter("bo105"), core::knots_to_mps(60.0));
  const auto a =
      analysis::analyze_trim(m, model::TrimRequest{.speed_mps = core::knots_to_mps(60.0)},
                             core::ExtraCondition::kSideslip);
  ASSERT_EQ(a.trim.status, core::SolverStatus::kConverged);
  ASSERT_FALSE(a.zeros.empty());
  for (const auto& z : a.zeros) {
    EXPECT_TRUE(std::isfinite(z.value.real()) && std::isfinite(z.value.imag()));
    EXPECT_LT(std::abs(z.value), 100.0);
    if (std::abs(z.value.imag()) > 1e-9) {  // its conjugate is there too
      const bool paired = std::any_of(a.zeros.begin(), a.zeros.end(), [&](const analysis::Mode& w) {
        return std::abs(w.value - std::conj(z.value)) < 1e-6;
      });
      EXPECT_TRUE(paired) << z.value;
    }
  }
  const auto eig = model::eigenvalues(model::linearize(m, a.trim.state, a.trim.control).A);
  ASSERT_EQ(a.poles.size(), 12u);
  for (int i = 0; i < 12; ++i) {
    const bool found = std::any_of(a.poles.begin(), a.poles.end(), [&](const analysis::Mode& p) {
      return std::abs(p.value - eig(i)) < 1e-9 ||
             (p.is_zero && std::abs(eig(i)) < analysis::kZeroPoleMagnitude);
    });
    EXPECT_TRUE(found) << eig(i);
  }
  // Damping and period of the oscillatory modes are consistent with the values.
  for (const auto& p : a.poles) {
    if (std::abs(p.value.imag()) > 1e-6) {
      EXPECT_NEAR(p.period_s * std::abs(p.value.imag()), 2 * M_PI, 1e-9);
    }
    EXPECT_NEAR(p.damping * p.frequency_rad_s, -p.value.real(), 1e-9);
  }
}

// The docs' table of transmission zeros (Baselines and transmission zeros), to the digits
// it shows: 60 kt with the sideslip output for the three helicopters, and hover with the
// heading output for the Bo-105. A change of the model, the trim or the zero rule shows here.
TEST(LinearAnalysis, TransmissionZerosAreTheReadmeTable) {
  struct Row {
    const char* helicopter;
    double speed_mps;
    core::ExtraCondition output;
    std::vector<std::complex<double>> zeros;  // upper half-plane members of the pairs
  };
  const double V60 = core::knots_to_mps(60.0);
  const Row rows[] = {
      {"bo105", V60, core::ExtraCondition::kSideslip, {{-0.108, 7.376}, {0.0098, 9.938}}},
      {"lynx", V60, core::ExtraCondition::kSideslip, {{-0.175, 5.358}, {0.0055, 9.328}}},
      {"puma", V60, core::ExtraCondition::kSideslip, {{-0.115, 2.666}, {0.0021, 4.618}}},
      {"bo105", 0.0, core::ExtraCondition::kHeading, {{0.0048, 7.222}, {0.0100, 9.873}}},
  };
  for (const Row& row : rows) {
    const auto m = model::make_model(test::helicopter(row.helicopter), row.speed_mps);
    const auto a =
        analysis::analyze_trim(m, model::TrimRequest{.speed_mps = row.speed_mps}, row.output);
    ASSERT_EQ(a.zeros.size(), 2 * row.zeros.size()) << row.helicopter;
    for (const auto& z : row.zeros) {
      const bool found = std::any_of(a.zeros.begin(), a.zeros.end(), [&](const analysis::Mode& w) {
        return std::abs(w.value.real() - z.real()) < 5e-4 &&
               std::abs(w.value.imag() - z.imag()) < 5e-4;
      });
      EXPECT_TRUE(found) << row.helicopter << " at " << row.speed_mps << " m/s: " << z;
    }
  }
}

// Near-zero poles (the free position and heading integrators) are reported as zeros, not as
// modes with a damping ratio and a period of 10^7 s.
TEST(LinearAnalysis, IntegratorPolesAreReportedAsZero) {
  const auto m = model::make_model(test::helicopter("bo105"), core::knots_to_mps(60.0));
  const auto a =
      analysis::analyze_trim(m, model::TrimRequest{.speed_mps = core::knots_to_mps(60.0)},
                             core::ExtraCondition::kSideslip);
  const auto zero_poles = std::count_if(a.poles.begin(), a.poles.end(),
                                        [](const analysis::Mode& p) { return p.is_zero; });
  EXPECT_EQ(zero_poles, 4);  // R_N, R_E, R_D and psi do not feed back in level flight
  for (const auto& p : a.poles) {
    if (p.is_zero) {
      EXPECT_EQ(p.value, std::complex<double>(0.0));
      EXPECT_TRUE(std::isinf(p.period_s));
    } else {
      EXPECT_GT(std::abs(p.value), analysis::kZeroPoleMagnitude);
      EXPECT_TRUE(std::isinf(p.period_s) || p.period_s < 1e4) << p.value;
    }
  }
}
