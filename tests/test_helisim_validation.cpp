// The nonlinear Bo-105 against published data (issue 13's validation): level-flight trim
// against the flight test, linearisation against Padfield's Helisim tables at every
// tabulated speed, and the modes. Where a target is missed the measured gap is asserted
// with a margin (docs "Nonlinear Bo-105: validation" gives the reasons), so both a
// regression and an improvement show up.
#include <gtest/gtest.h>

#include <map>

#include "model_fixtures.hpp"
#include "tss/analysis/table_comparison.hpp"
#include "tss/analysis/trim_comparison.hpp"
#include "tss/io/flight_test_file.hpp"
#include "tss/models/helisim/helisim_model.hpp"

using namespace tss;

namespace {

const io::NonlinearModel& bo105_nonlinear() {
  static const io::NonlinearModel m(test::configuration("bo105_nonlinear"));
  return m;
}

struct Linearized {
  model::padfield::Table table;
  model::BodyAxisLinearization lin;
};

const std::vector<Linearized>& linearizations() {
  static const std::vector<Linearized> all = [] {
    std::vector<Linearized> v;
    for (const auto& table : test::helicopter("bo105").tables) {
      model::TrimRequest request{.speed_mps = table.speed_mps};
      if (table.speed_mps < 1.0) request.condition = core::ExtraCondition::kHeading;
      const auto t = model::trim(bo105_nonlinear(), request);
      EXPECT_EQ(t.status, core::SolverStatus::kConverged) << table.speed_mps;
      v.push_back({table, model::linearize_body_axes(bo105_nonlinear(), t.state, t.control)});
    }
    return v;
  }();
  return all;
}

int knots(double mps) { return static_cast<int>(std::lround(core::mps_to_knots(mps))); }

}  // namespace

TEST(HelisimValidation, TrimMeetsEveryFlightTestTarget) {
  const auto curves = io::load_trim_flight_test(
      io::data_directory() + "/sources/helisim-configuration.yaml", "bo105");
  const auto checks = analysis::compare_trim<io::NonlinearModel>(bo105_nonlinear(), curves);
  ASSERT_EQ(checks.size(), 58u);  // every digitised point but power (no model power given)
  for (const auto& c : checks) {
    ASSERT_TRUE(c.converged) << c.quantity << " at " << c.speed_kt << " kt";
    EXPECT_LE(std::abs(c.difference()), c.tolerance)
        << c.quantity << " at " << c.speed_kt << " kt: model " << c.model << ", flight test "
        << c.published;
  }
}

TEST(HelisimValidation, PowerIsUnderPredictedAsIdealMomentumTheoryMust) {
  const auto curves = io::load_trim_flight_test(
      io::data_directory() + "/sources/helisim-configuration.yaml", "bo105");
  const auto& m = bo105_nonlinear();
  const auto checks = analysis::compare_trim<io::NonlinearModel>(
      m, curves, [&](const core::State& x, const core::Control& u) {
        const auto e = m.evaluate(x, u);
        return (e.main_rotor_power_W + e.tail_rotor_power_W) / 1000.0;
      });
  int power_points = 0;
  for (const auto& c : checks) {
    if (c.quantity != "power") continue;
    ++power_points;
    // Measured: 61-91% of the flight test (no induced-power factor, transmission losses,
    // fuselage download or interference).
    EXPECT_LT(c.model, c.published) << c.speed_kt;
    EXPECT_GT(c.model, 0.55 * c.published) << c.speed_kt;
  }
  EXPECT_EQ(power_points, 13);
}

TEST(HelisimValidation, PrimaryDerivativesWithinTwentyPercentOrTheirMeasuredGap) {
  // The misses, with the measured gap (docs): yaw damping at low speed (no tail-rotor
  // interference or blockage in the model), M_w and M_u past 100 kt (fuselage polynomials
  // beyond their data, no rotor-wake on the tailplane).
  const std::map<std::pair<int, std::string>, double> measured_gap = {{{0, "N_r"}, 0.40},
                                                                      {{20, "N_r"}, 0.29},
                                                                      {{120, "M_w"}, 0.30},
                                                                      {{140, "M_w"}, 0.55},
                                                                      {{140, "M_u"}, 0.32}};
  int met = 0, total = 0;
  for (const auto& [table, lin] : linearizations()) {
    for (const auto& d : analysis::primary_derivatives(lin, table)) {
      const auto gap = measured_gap.find({knots(table.speed_mps), d.name});
      const double bound = gap == measured_gap.end() ? 0.20 : gap->second;
      ++total;
      met += std::abs(d.relative_error()) <= 0.20;
      EXPECT_LE(std::abs(d.relative_error()), bound)
          << d.name << " at " << knots(table.speed_mps) << " kt: model " << d.model
          << ", published " << d.published;
      EXPECT_GT(d.model * d.published, 0.0) << d.name << ": sign";  // same sign everywhere
    }
  }
  EXPECT_EQ(total, 112);
  EXPECT_EQ(met, 107);
}

TEST(HelisimValidation, ModesWithinTwentyFivePercentAndTheSpiralWithinThreeHundredths) {
  int met = 0, total = 0;
  for (const auto& [table, lin] : linearizations()) {
    const int kt = knots(table.speed_mps);
    for (const auto& mode : analysis::compare_modes(lin.A, table.A)) {
      ++total;
      if (mode.name == "spiral") {
        // Measured miss at 20 kt: -0.078 against -0.030 1/s.
        const double bound = kt == 20 ? 0.06 : 0.03;
        met += std::abs(mode.model - mode.published) <= 0.03;
        EXPECT_LE(std::abs(mode.model - mode.published), bound) << kt << " kt";
        continue;
      }
      const double zeta_error =
          (mode.damping_model() - mode.damping_published()) / std::abs(mode.damping_published());
      // Measured miss at 140 kt: the heave subsidence -0.640 against -0.448 (M_w, above).
      const double bound = kt == 140 && mode.name == "heave subsidence" ? 0.50 : 0.25;
      met += std::abs(mode.frequency_error()) <= 0.25 && std::abs(zeta_error) <= 0.25;
      EXPECT_LE(std::abs(mode.frequency_error()), bound) << mode.name << " at " << kt << " kt";
      EXPECT_LE(std::abs(zeta_error), 0.25) << mode.name << " at " << kt << " kt";
      EXPECT_EQ(mode.model.real() > 0, mode.published.real() > 0) << mode.name << ": stability";
    }
  }
  EXPECT_EQ(total, 47);
  EXPECT_EQ(met, 45);
}

TEST(HelisimValidation, RotationSenseMatchesThePublishedSignPattern) {
  // Anticlockwise rotor seen from above: more collective yaws the nose right (torque
  // reaction), tail-rotor thrust to the right; the published hover table has both.
  const auto& hover = linearizations().front();
  using namespace model::padfield;
  EXPECT_GT(hover.lin.B(kTr, kTtheta0), 0.0);
  EXPECT_GT(hover.table.B(kTr, kTtheta0), 0.0);
  EXPECT_NEAR(hover.lin.B(kTr, kTtheta0) / hover.table.B(kTr, kTtheta0), 1.0, 0.05);
  EXPECT_GT(hover.lin.B(kTv, kTtheta0tr), 0.0);
  EXPECT_NEAR(hover.lin.B(kTv, kTtheta0tr) / hover.table.B(kTv, kTtheta0tr), 1.0, 0.05);
}

TEST(HelisimValidation, MomentScaleChoiceIsWhatBringsMwToTheTables) {
  // The fuselage moment polynomials as transcribed (moment_scale 1) give M_w 3.7-5.0 times
  // and N_v 0.29-0.40 times the published values at 40-100 kt: the evidence for 0.3048.
  model::helisim::Configuration c = test::configuration("bo105_nonlinear");
  ASSERT_DOUBLE_EQ(c.fuselage.moment_scale, 0.3048);
  c.fuselage.moment_scale = 1.0;
  const io::NonlinearModel unscaled(c);
  for (const auto& table : test::helicopter("bo105").tables) {
    const int kt = knots(table.speed_mps);
    if (kt < 40 || kt > 100) continue;
    const auto t = model::trim(unscaled, model::TrimRequest{.speed_mps = table.speed_mps});
    const auto lin = model::linearize_body_axes(unscaled, t.state, t.control);
    using namespace model::padfield;
    const double Mw_ratio = lin.A(kTq, kTw) / table.A(kTq, kTw);
    const double Nv_ratio = lin.A(kTr, kTv) / table.A(kTr, kTv);
    EXPECT_GT(Mw_ratio, 3.5) << kt;
    EXPECT_LT(Mw_ratio, 5.5) << kt;
    EXPECT_GT(Nv_ratio, 0.25) << kt;
    EXPECT_LT(Nv_ratio, 0.45) << kt;
  }
}
