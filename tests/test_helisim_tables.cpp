// Re-linearising the nonlinear model at every tabulated condition must give back Padfield's
// published A and B (to table precision) and the eigenvalues of the published A.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "model_fixtures.hpp"
#include "tss/core/units.hpp"
#include "tss/model/body_axis_linearization.hpp"
#include "tss/model/linearize.hpp"

using namespace tss;
using namespace tss::model;

namespace {

// Table precision: absolute 2e-3 or relative 1e-3, whichever is larger.
bool within_table_precision(double published, double ours) {
  return std::abs(published - ours) <= std::max(2e-3, 1e-3 * std::abs(published));
}

// The one known misprint (see data/models/bo105.yaml and data/sources/helisim-linear-models.yaml):
// Bo-105 at 40 kt, row theta_dot, column r is printed -0.0291; the trim roll implied by the gravity
// terms and the phi_dot row gives +0.0291.
bool is_known_misprint(const std::string& heli, double speed_kt, int row, int col) {
  return heli == "bo105" && std::abs(speed_kt - 40.0) < 1e-9 && row == padfield::kTtheta &&
         col == padfield::kTr;
}

BodyAxisLinearization relinearize(const Helicopter& heli, std::size_t i) {
  const LinearAeroModel m = make_model(heli, heli.conditions[i].speed_mps);
  return linearize_body_axes(m, reference_state(m.reference()), m.reference().controls);
}

}  // namespace

class HelisimTables : public ::testing::TestWithParam<const char*> {};

TEST_P(HelisimTables, RelinearisationRecoversPublishedAandB) {
  const std::string name = GetParam();
  const Helicopter& heli = test::helicopter(name);
  ASSERT_EQ(heli.conditions.size(), 8u);
  int misprints_seen = 0;
  for (std::size_t i = 0; i < heli.tables.size(); ++i) {
    const auto& table = heli.tables[i];
    const double kt = core::mps_to_knots(table.speed_mps);
    const BodyAxisLinearization lin = relinearize(heli, i);
    for (int r = 0; r < padfield::kTableSize; ++r) {
      for (int c = 0; c < padfield::kTableSize; ++c) {
        if (is_known_misprint(name, kt, r, c)) {
          // Our value has the opposite sign of the printed one.
          EXPECT_NEAR(lin.A(r, c), -table.A(r, c), 2e-3);
          ++misprints_seen;
          continue;
        }
        EXPECT_TRUE(within_table_precision(table.A(r, c), lin.A(r, c)))
            << name << " " << kt << " kt A(" << r << "," << c << "): published " << table.A(r, c)
            << ", re-linearised " << lin.A(r, c);
      }
      for (int c = 0; c < padfield::kTableControls; ++c) {
        EXPECT_TRUE(within_table_precision(table.B(r, c), lin.B(r, c)))
            << name << " " << kt << " kt B(" << r << "," << c << "): published " << table.B(r, c)
            << ", re-linearised " << lin.B(r, c);
      }
    }
  }
  EXPECT_EQ(misprints_seen, name == "bo105" ? 1 : 0);
}

TEST_P(HelisimTables, EigenvaluesMatchThePublishedA) {
  const std::string name = GetParam();
  const Helicopter& heli = test::helicopter(name);
  for (std::size_t i = 0; i < heli.tables.size(); ++i) {
    padfield::TableA published = heli.tables[i].A;
    const double kt = core::mps_to_knots(heli.tables[i].speed_mps);
    if (is_known_misprint(name, kt, padfield::kTtheta, padfield::kTr)) {
      published(padfield::kTtheta, padfield::kTr) *= -1.0;
    }
    const auto ours = eigenvalues(relinearize(heli, i).A);
    const auto theirs = eigenvalues(published);
    // Greedy nearest matching; the spectra have no near-coincident pairs at table precision.
    std::vector<bool> used(8, false);
    for (int k = 0; k < 8; ++k) {
      int best = -1;
      for (int j = 0; j < 8; ++j) {
        if (!used[j] &&
            (best < 0 || std::abs(ours(j) - theirs(k)) < std::abs(ours(best) - theirs(k))))
          best = j;
      }
      used[best] = true;
      EXPECT_LT(std::abs(ours(best) - theirs(k)), 1e-2 + 1e-2 * std::abs(theirs(k)))
          << name << " " << kt << " kt: published eigenvalue " << theirs(k) << ", ours "
          << ours(best);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllHelicopters, HelisimTables, ::testing::ValuesIn(test::kHelicopters));

TEST(HelisimTables, TrimAttitudeComesFromTheGravityTerms) {
  // Bo-105 hover: A[Y][phi] = 9.7927, A[Z][phi] = 0.4445 -> phi_e = atan(-0.4445 / 9.7927).
  const auto& fc = test::helicopter("bo105").conditions[0];
  EXPECT_NEAR(fc.phi_rad, std::atan2(-0.4445, 9.7927), 1e-12);
  EXPECT_NEAR(fc.velocity_B_mps.norm(), 0.0, 1e-12);
  // 60 kt: level flight, the body velocity has the tabulated speed and no side component.
  const auto& fc60 = test::helicopter("bo105").conditions[3];
  EXPECT_NEAR(fc60.velocity_B_mps.norm(), core::knots_to_mps(60.0), 1e-9);
  EXPECT_EQ(fc60.velocity_B_mps(1), 0.0);
  EXPECT_NEAR(reference_state(fc60)(core::kVD), 0.0, 1e-12);
}
