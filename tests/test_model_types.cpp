// The same battery on every model type (in the style of manif's common tester): trim,
// linearisation, forward simulation, every inverse method and the analysis, on the shipped
// linear-aero Bo-105 (12 states) and on the example's Bo-105 with first-order actuators
// (examples/custom_model: 4 internal states). The oracles are analytic or independent paths:
// a lagged model's equilibrium is its base model's with the actuators at the controls; its
// poles are the base poles plus -1/tau; its transmission zeros are the base zeros (a lag adds
// no zeros); RK4 against CVODE; the inverse solution replayed through CVODE.
#include <gtest/gtest.h>

#include <algorithm>

#include "actuator_lag_model.hpp"
#include "model_fixtures.hpp"
#include "tss/analysis/linear_analysis.hpp"
#include "tss/core/units.hpp"
#include "tss/inverse/compiled_models.hpp"
#include "tss/trajectory/maneuvers.hpp"

using namespace tss;

namespace {

constexpr double kLagS = 0.05;  // the example's actuator time constant

model::LinearAeroModel bo105_60kt() {
  return model::make_model(test::helicopter("bo105"), core::knots_to_mps(60.0));
}

// Each model type: how to build it and what it adds to the base model's poles.
template <typename Model>
struct ModelTraits;

template <>
struct ModelTraits<model::LinearAeroModel> {
  static model::LinearAeroModel make() { return bo105_60kt(); }
  static std::vector<std::complex<double>> added_poles() { return {}; }
};

using LaggedBo105 = custom::ActuatorLagModel<model::LinearAeroModel>;
template <>
struct ModelTraits<LaggedBo105> {
  static LaggedBo105 make() { return LaggedBo105(bo105_60kt(), core::Control::Constant(kLagS)); }
  static std::vector<std::complex<double>> added_poles() {
    return std::vector<std::complex<double>>(4, {-1.0 / kLagS, 0.0});
  }
};

template <typename Model>
class EveryModel : public ::testing::Test {
 protected:
  using Traits = ModelTraits<Model>;
  static constexpr int kInternal = model::internal_state_size_v<Model>;
  Model model = Traits::make();
  model::LinearAeroModel base = bo105_60kt();
  model::TrimRequest level{.speed_mps = core::knots_to_mps(60.0)};
};

using ModelTypes = ::testing::Types<model::LinearAeroModel, LaggedBo105>;
TYPED_TEST_SUITE(EveryModel, ModelTypes);

// Every entry of `got` is within tol of a distinct entry of `want`.
bool same_multiset(std::vector<std::complex<double>> got, std::vector<std::complex<double>> want,
                   double tol) {
  if (got.size() != want.size()) return false;
  for (const auto& g : got) {
    const auto it = std::min_element(want.begin(), want.end(), [&](auto a, auto b) {
      return std::abs(a - g) < std::abs(b - g);
    });
    if (std::abs(*it - g) > tol * (1.0 + std::abs(g))) return false;
    want.erase(it);
  }
  return true;
}

std::vector<std::complex<double>> values(const std::vector<analysis::Mode>& modes) {
  std::vector<std::complex<double>> v;
  for (const auto& m : modes) v.push_back(m.value);
  return v;
}

}  // namespace

TYPED_TEST(EveryModel, TrimsToTheBaseModelsEquilibrium) {
  const auto t = model::trim(this->model, this->level);
  ASSERT_EQ(t.status, core::SolverStatus::kConverged) << t.message;
  EXPECT_LT(t.residual_norm, 1e-9);
  const auto base_trim = model::trim(this->base, this->level);
  EXPECT_LT((t.state.template head<12>() - base_trim.state).template lpNorm<Eigen::Infinity>(),
            1e-9);
  EXPECT_LT((t.control - base_trim.control).template lpNorm<Eigen::Infinity>(), 1e-9);
  // Every state derivative but the position's vanishes, internal states included.
  const auto xdot = this->model.derivative(t.state, t.control);
  EXPECT_LT(xdot.template head<9>().template lpNorm<Eigen::Infinity>(), 1e-9);
  if constexpr (TestFixture::kInternal > 0) {
    EXPECT_LT(xdot.template tail<TestFixture::kInternal>().template lpNorm<Eigen::Infinity>(),
              1e-9);
    EXPECT_LT((t.state.template tail<4>() - t.control).template lpNorm<Eigen::Infinity>(), 1e-9);
  }
}

TYPED_TEST(EveryModel, PolesAreTheBasePolesPlusTheActuators) {
  const auto t = model::trim(this->model, this->level);
  const auto lin = model::linearize(this->model, t.state, t.control);
  ASSERT_EQ(lin.A.rows(), TypeParam::kStateSize);
  std::vector<std::complex<double>> poles;
  for (const auto& p : model::eigenvalues(lin.A)) poles.push_back(p);
  const auto bt = model::trim(this->base, this->level);
  std::vector<std::complex<double>> expected;
  for (const auto& p : model::eigenvalues(model::linearize(this->base, bt.state, bt.control).A))
    expected.push_back(p);
  for (const auto& p : TestFixture::Traits::added_poles()) expected.push_back(p);
  EXPECT_TRUE(same_multiset(poles, expected, 1e-5));
}

TYPED_TEST(EveryModel, TrimHoldsAndRk4AgreesWithCvode) {
  const auto t = model::trim(this->model, this->level);
  const double T = 10.0;
  const auto held = sim::simulate(this->model, t.state, sim::ConstantControl{t.control}, 0.0, T);
  ASSERT_TRUE(held.ok);
  const core::Vector3<double> expected = core::position_I(t.state) + T * core::velocity_I(t.state);
  EXPECT_LT((core::position_I(held.state.back()) - expected).norm(), 1e-6);
  EXPECT_EQ(held.internal_size, TestFixture::kInternal);
  EXPECT_EQ(held.internal_state.size(), held.size() * TestFixture::kInternal);

  // A 1 deg collective step for 1 s: RK4 at 1/32 s against CVODE at tight tolerances.
  auto step = [&](double time) {
    core::Control u = t.control;
    if (time >= 1.0 && time < 2.0) u(core::kDeltaC) += core::deg_to_rad(1.0);
    return u;
  };
  sim::SimulationOptions cvode;
  cvode.integrator = sim::Integrator::kCvode;
  const auto a = sim::simulate(this->model, t.state, step, 0.0, 5.0);
  const auto b = sim::simulate(this->model, t.state, step, 0.0, 5.0, cvode);
  ASSERT_TRUE(b.ok) << b.message;
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    worst = std::max(worst, (core::position_I(a.state[k]) - core::position_I(b.state[k])).norm());
  EXPECT_LT(worst, 1e-3);
  // The step is felt: the helicopter climbed by far more than the integrators differ.
  EXPECT_GT(std::abs(a.state.back()(core::kRD) - t.state(core::kRD)), 0.1);
}

TYPED_TEST(EveryModel, EveryMethodFliesTheHurdleHopAndItsReplayThroughCvodeAgrees) {
  const auto hop = trajectory::make_trajectory(trajectory::HurdleHop{});
  const inverse::Constraint beta0{core::ExtraCondition::kSideslip, 0.0};
  struct Case {
    inverse::Method method;
    bool drift;
    double max_error_m;  // the bound each method meets on the linear-aero Bo-105 (README)
  };
  // Integration method: exact at every step's end, so its error is the replay's alone.
  for (const Case c :
       {Case{inverse::Method::kTss, true, 1.0}, Case{inverse::Method::kTss, false, 5.0},
        Case{inverse::Method::kLo, true, 1.0}, Case{inverse::Method::kIntegration, true, 1.0}}) {
    inverse::SolveOptions o;
    o.method = c.method;
    o.tss.drift_correction = c.drift;
    const auto r = inverse::solve(this->model, *hop, beta0, o);
    const std::string label = std::string(inverse::to_string(c.method)) + (c.drift ? "" : " paper");
    if (c.method == inverse::Method::kIntegration) {
      // It diverges on this hop after the maneuver (README, baselines); what is asserted is a
      // clean failure or success, never a crash.
      EXPECT_TRUE(r.ok() || r.status == core::SolverStatus::kMaxIterations ||
                  r.status == core::SolverStatus::kNonFinite ||
                  r.status == core::SolverStatus::kSaturated)
          << label << ": " << r.message;
      continue;
    }
    ASSERT_TRUE(r.ok()) << label << ": " << r.message;
    EXPECT_LT(r.metrics.max_position_error_m, c.max_error_m) << label;
    EXPECT_TRUE(r.metrics.within_limits) << label;
    EXPECT_EQ(r.flown.internal_size, TestFixture::kInternal);
    // Independent replay: the computed controls flown by CVODE from the same start.
    sim::SimulationOptions cvode;
    cvode.integrator = sim::Integrator::kCvode;
    model::StateOf<TypeParam> x0 = model::StateOf<TypeParam>::Zero();
    x0.template head<12>() = r.flown.state.front();
    for (int i = 0; i < TestFixture::kInternal; ++i) x0(12 + i) = r.flown.internal(0, i);
    const auto replay =
        sim::simulate(this->model, x0, inverse::computed_controls(r), 0.0, r.end_time_s, cvode);
    ASSERT_TRUE(replay.ok) << replay.message;
    double worst = 0.0;
    for (std::size_t k = 0; k < replay.size(); ++k) {
      worst = std::max(
          worst, (core::position_I(replay.state[k]) - core::position_I(r.flown.state[k])).norm());
    }
    EXPECT_LT(worst, 0.05) << label;
  }
}

TYPED_TEST(EveryModel, TransmissionZerosAreTheBaseModelsZeros) {
  for (auto extra : {core::ExtraCondition::kSideslip, core::ExtraCondition::kHeading}) {
    const auto a = analysis::analyze_trim(this->model, this->level, extra);
    const auto b = analysis::analyze_trim(this->base, this->level, extra);
    ASSERT_EQ(a.trim.status, core::SolverStatus::kConverged);
    EXPECT_EQ(a.A.rows(), TypeParam::kStateSize);
    EXPECT_EQ(a.poles.size(), static_cast<std::size_t>(TypeParam::kStateSize));
    EXPECT_TRUE(same_multiset(values(a.zeros), values(b.zeros), 1e-4))
        << "zeros differ from the base model's";
  }
}
