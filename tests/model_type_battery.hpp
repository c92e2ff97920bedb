// The same battery on every shipped model type and the example's (in the style of manif's
// common tester): trim, poles, transmission zeros, forward simulation and every inverse method,
// on the linear-aero Bo-105 (12 states), the nonlinear Bo-105 with quasi-static and with
// dynamic inflow (12 and 13 states), and the example's linear Bo-105 with first-order
// actuators (examples/custom_model: 16 states). A typed-test pattern, instantiated in
// test_model_types_linear.cpp and test_model_types_nonlinear.cpp, so that the two halves
// compile in parallel (one file took 8 minutes under the sanitizers).
//
// Every case checks the type against an oracle that does not go through the code under test:
//  - trim: published data the model does not read (the linear model: the pitch attitude from
//    the published table's gravity terms, the controls from the flight-test trim curves; the
//    nonlinear models: the flight test within their validated tolerances, and the dynamic
//    inflow's equilibrium is the quasi-static one's), or, for the lagged model, its base
//    model's equilibrium with the actuators at the controls;
//  - poles, two ways: type by type (the published table's eigenvalues; the nonlinear
//    model's body-axis linearisation through the exact kinematics; the base poles plus
//    -1/tau), and for every type as the exponents of the model's own free response, flown
//    from the trim along each mode's eigenvector by a small-step RK4 written here (a wrong
//    eigenvalue or eigenvector, or a linearisation that is not the model's, would not follow);
//  - transmission zeros: the Rosenbrock matrix loses rank at each one (singular values, not
//    the QZ algorithm that found them), and the lagged model's are its base model's;
//  - RK4 against CVODE, and the inverse solution replayed through CVODE.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <sstream>

#include "lagged_bo105.hpp"
#include "model_fixtures.hpp"
#include "tss/analysis/linear_analysis.hpp"
#include "tss/core/units.hpp"
#include "tss/io/flight_test_file.hpp"
#include "tss/model/body_axis_linearization.hpp"
#include "tss/models/compiled_models.hpp"
#include "tss/numerics/eigenvalues.hpp"
#include "tss/trajectory/maneuvers.hpp"

using namespace tss;

namespace {

using Complex = std::complex<double>;
using Poles = std::vector<Complex>;

constexpr double kLagS = 0.05;  // the example's actuator time constant
const double kSpeed60kt = core::knots_to_mps(60.0);

model::LinearAeroModel bo105_60kt() {
  return model::make_model(test::helicopter("bo105"), kSpeed60kt);
}

const model::padfield::Table& published_table_60kt() {
  for (const auto& t : test::helicopter("bo105").tables)
    if (std::abs(t.speed_mps - kSpeed60kt) < 0.01) return t;
  throw std::runtime_error("no 60 kt table");
}

// A value of a digitised flight-test curve at speed_kt, linearly between its points.
double flight_test_at(const std::string& quantity, double speed_kt) {
  static const auto curves = io::load_trim_flight_test(
      io::data_directory() + "/sources/helisim-configuration.yaml", "bo105");
  for (const auto& c : curves) {
    if (c.quantity != quantity) continue;
    for (std::size_t i = 1; i < c.speed_kt.size(); ++i) {
      if (speed_kt <= c.speed_kt[i]) {
        const double f = (speed_kt - c.speed_kt[i - 1]) / (c.speed_kt[i] - c.speed_kt[i - 1]);
        return c.value[i - 1] + f * (c.value[i] - c.value[i - 1]);
      }
    }
  }
  throw std::runtime_error("no flight-test curve " + quantity);
}

Poles eigenvalues_of(const Eigen::MatrixXd& A) {
  Poles v;
  for (const auto& p : model::eigenvalues(A)) v.push_back(p);
  return v;
}

Poles with_neutral_modes(Poles poles) {
  // Heading and the three positions are ignorable in level flight: four zero eigenvalues.
  for (int i = 0; i < 4; ++i) poles.emplace_back(0.0, 0.0);
  return poles;
}

// Every entry of `got` is within tol of a distinct entry of `want` (absolute near zero).
bool same_multiset(Poles got, Poles want, double tol) {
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

std::string text_of(const Poles& poles) {
  std::ostringstream s;
  for (const auto& p : poles) s << p << " ";
  return s.str();
}

// Each model type: how to build it and its type-specific oracles.
template <typename Model>
struct ModelTraits;

template <>
struct ModelTraits<model::LinearAeroModel> {
  static model::LinearAeroModel make() { return bo105_60kt(); }
  static void expect_published_trim(const model::LinearAeroModel&, const model::TrimResult& t) {
    // Pitch from the published gravity terms (X_theta = -g cos Theta, Z_theta = -g sin Theta
    // in level flight), controls from the flight-test curves; the model reads neither.
    const auto& A = published_table_60kt().A;
    using namespace model::padfield;
    const double theta = std::atan(A(kTw, kTtheta) / A(kTu, kTtheta));
    EXPECT_NEAR(t.state(core::kTheta), theta, 1e-3);
    EXPECT_NEAR(core::rad_to_deg(t.control(core::kDeltaC)), flight_test_at("theta0", 60.0), 0.01);
    EXPECT_NEAR(core::rad_to_deg(t.control(core::kDeltaB)), flight_test_at("theta1s", 60.0), 0.01);
    EXPECT_NEAR(core::rad_to_deg(t.control(core::kDeltaA)), flight_test_at("theta1c", 60.0), 0.01);
    EXPECT_NEAR(core::rad_to_deg(t.control(core::kDeltaP)), flight_test_at("theta0T", 60.0), 0.01);
  }
  // The published 8 x 8 body-axis matrix's eigenvalues (Padfield's table as printed). The
  // model re-derives the gravity and kinematic terms from the trim attitude with g = 9.81,
  // while the table prints them to four decimals: the two agree to the table's rounding
  // (measured: 1.2e-5 at most, the phugoid), so 1e-4; a wrong derivative moves a mode by 1e-2
  // or more.
  static Poles expected_poles(const model::LinearAeroModel&, const model::TrimResult&) {
    return with_neutral_modes(eigenvalues_of(published_table_60kt().A));
  }
  static constexpr double kPoleTolerance = 1e-4;
};

// Both inflow variants of the nonlinear model share their oracles.
template <model::helisim::InflowKind Inflow>
struct NonlinearTraits {
  using Model = model::helisim::HelisimModel<Inflow>;
  static Model make() { return Model(test::configuration("bo105_nonlinear")); }
  static void expect_published_trim(const Model& m, const model::TrimResult& t) {
    // The flight test within the tolerances the model was validated to (issue 13; the README's
    // validation table), at 60 kt.
    using analysis::trim_tolerance_deg;
    auto deg = [](double rad) { return core::rad_to_deg(rad); };
    EXPECT_NEAR(deg(t.state(core::kTheta)), flight_test_at("Theta", 60.0),
                trim_tolerance_deg("Theta"));
    EXPECT_NEAR(deg(t.control(core::kDeltaC)), flight_test_at("theta0", 60.0),
                trim_tolerance_deg("theta0"));
    EXPECT_NEAR(deg(t.control(core::kDeltaB)), flight_test_at("theta1s", 60.0),
                trim_tolerance_deg("theta1s"));
    EXPECT_NEAR(deg(t.control(core::kDeltaA)), flight_test_at("theta1c", 60.0),
                trim_tolerance_deg("theta1c"));
    EXPECT_NEAR(deg(t.control(core::kDeltaP)), flight_test_at("theta0T", 60.0),
                trim_tolerance_deg("theta0T"));
    if constexpr (Inflow == model::helisim::InflowKind::kDynamic) {
      // Its inflow at equilibrium is the quasi-static balance: the other type's trim.
      const model::helisim::HelisimModel<model::helisim::InflowKind::kQuasiStatic> quasi_static(
          test::configuration("bo105_nonlinear"));
      const auto q = model::trim(quasi_static, model::TrimRequest{.speed_mps = kSpeed60kt});
      ASSERT_EQ(q.status, core::SolverStatus::kConverged);
      EXPECT_LT((t.state - q.state).template lpNorm<Eigen::Infinity>(), 1e-6);
      EXPECT_LT((t.control - q.control).template lpNorm<Eigen::Infinity>(), 1e-6);
    }
    (void)m;
  }
  // Quasi-static: the 8 x 8 body-axis linearisation (u, w, q, theta, v, p, phi, r through the
  // exact kinematics) has the same modes as the 12-state inertial-velocity one. Dynamic
  // inflow: no second linearisation here; its poles are checked by the free response alone.
  static Poles expected_poles(const Model& m, const model::TrimResult& t) {
    if constexpr (Inflow == model::helisim::InflowKind::kQuasiStatic) {
      const auto lin = model::linearize_body_axes(m, t.state, t.control);
      return with_neutral_modes(eigenvalues_of(lin.A));
    } else {
      return {};
    }
  }
  static constexpr double kPoleTolerance = 1e-4;
};
template <>
struct ModelTraits<io::NonlinearModel> : NonlinearTraits<model::helisim::InflowKind::kQuasiStatic> {
};
template <>
struct ModelTraits<io::NonlinearDynamicInflowModel>
    : NonlinearTraits<model::helisim::InflowKind::kDynamic> {};

using LaggedBo105 = custom::ActuatorLagModel<model::LinearAeroModel>;
template <>
struct ModelTraits<LaggedBo105> {
  static LaggedBo105 make() { return LaggedBo105(bo105_60kt(), core::Control::Constant(kLagS)); }
  // Its equilibrium is the base model's with the actuators resting at the controls.
  static void expect_published_trim(const LaggedBo105& m, const model::TrimResult& t) {
    const auto base = model::trim(m.aerodynamics(), model::TrimRequest{.speed_mps = kSpeed60kt});
    ASSERT_EQ(base.status, core::SolverStatus::kConverged);
    EXPECT_LT((t.state - base.state).template lpNorm<Eigen::Infinity>(), 1e-9);
    EXPECT_LT((t.control - base.control).template lpNorm<Eigen::Infinity>(), 1e-9);
  }
  // The base model's poles and one -1/tau per actuator (a cascade adds its own poles).
  static Poles expected_poles(const LaggedBo105& m, const model::TrimResult&) {
    const auto bt = model::trim(m.aerodynamics(), model::TrimRequest{.speed_mps = kSpeed60kt});
    Poles p = eigenvalues_of(model::linearize(m.aerodynamics(), bt.state, bt.control).A);
    for (int i = 0; i < core::kControlSize; ++i) p.emplace_back(-1.0 / kLagS, 0.0);
    return p;
  }
  static constexpr double kPoleTolerance = 1e-5;
};

template <typename Model>
class EveryModel : public ::testing::Test {
 protected:
  using Traits = ModelTraits<Model>;
  static constexpr int kInternal = model::internal_state_size_v<Model>;
  Model model = Traits::make();
  model::TrimRequest level{.speed_mps = kSpeed60kt};
};

TYPED_TEST_SUITE_P(EveryModel);

// sigma_min / sigma_max of a complex matrix R: the eigenvalues of the real symmetric
// [[0, M], [M^T, 0]], M = [[Re R, -Im R], [Im R, Re R]], are +-sigma_i of R (each twice), so
// the compiled eigenvalue solver gives them without squaring the condition number.
double smallest_over_largest_singular_value(const Eigen::MatrixXcd& R) {
  const Eigen::Index n = R.rows();
  Eigen::MatrixXd M(2 * n, 2 * n);
  M << R.real(), -R.imag(), R.imag(), R.real();
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(4 * n, 4 * n);
  S.topRightCorner(2 * n, 2 * n) = M;
  S.bottomLeftCorner(2 * n, 2 * n) = M.transpose();
  const Eigen::VectorXd sigma = numerics::eigenvalues_of(S).real().cwiseAbs();
  return sigma.minCoeff() / sigma.maxCoeff();
}

// Flies the model from x0 for t_s with held controls by RK4 at step h: the oracle's own
// integrator, not the library's.
template <typename Model, typename State>
State fly(const Model& m, State x, const core::Control& u, double t_s, double h) {
  const int n = static_cast<int>(std::ceil(t_s / h));
  h = t_s / n;
  for (int i = 0; i < n; ++i) {
    const State k1 = m.derivative(x, u);
    const State k2 = m.derivative(State(x + 0.5 * h * k1), u);
    const State k3 = m.derivative(State(x + 0.5 * h * k2), u);
    const State k4 = m.derivative(State(x + h * k3), u);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

TYPED_TEST_P(EveryModel, TrimsToThePublishedOrIndependentEquilibrium) {
  const auto t = model::trim(this->model, this->level);
  ASSERT_EQ(t.status, core::SolverStatus::kConverged) << t.message;
  EXPECT_LT(t.residual_norm, 1e-9);
  // Every state derivative but the position's vanishes, internal states included.
  const auto xdot = this->model.derivative(t.state, t.control);
  EXPECT_LT(xdot.template head<9>().template lpNorm<Eigen::Infinity>(), 1e-8);
  if constexpr (TestFixture::kInternal > 0) {
    EXPECT_LT(xdot.template tail<TestFixture::kInternal>().template lpNorm<Eigen::Infinity>(),
              1e-8);
  }
  TestFixture::Traits::expect_published_trim(this->model, model::rigid_body_part(t));
}

TYPED_TEST_P(EveryModel, PolesAreTheTypesIndependentOnes) {
  const auto t = model::trim(this->model, this->level);
  ASSERT_EQ(t.status, core::SolverStatus::kConverged);
  const auto lin = model::linearize(this->model, t.state, t.control);
  ASSERT_EQ(lin.A.rows(), TypeParam::kStateSize);
  const Poles poles = eigenvalues_of(lin.A);
  const Poles expected =
      TestFixture::Traits::expected_poles(this->model, model::rigid_body_part(t));
  if (!expected.empty()) {
    EXPECT_TRUE(same_multiset(poles, expected, TestFixture::Traits::kPoleTolerance))
        << "poles " << text_of(poles) << "\nexpected " << text_of(expected);
  }
}

TYPED_TEST_P(EveryModel, PolesAreTheExponentsOfTheModelsOwnFreeResponse) {
  // Started from the trim along a mode's eigenvector v, the model itself (flown here by a
  // small-step RK4) moves as Re(v exp(s t)) to first order. A wrong pole or a linearisation
  // that is not the model's would not follow.
  using State = model::StateOf<TypeParam>;
  const auto t = model::trim(this->model, this->level);
  ASSERT_EQ(t.status, core::SolverStatus::kConverged);
  const auto A = model::linearize(this->model, t.state, t.control).A;
  const auto modes = numerics::eigen_decomposition(A);
  int checked = 0;
  for (int i = 0; i < modes.values.size(); ++i) {
    const Complex s = modes.values(i);
    if (std::abs(s) < 1e-3) continue;  // the neutral modes (heading, positions)
    const Eigen::VectorXcd v = modes.vectors.col(i);
    // Phase so that the largest entry is real, scale so it is 1e-5 of its unit.
    int big = 0;
    v.cwiseAbs().maxCoeff(&big);
    const Eigen::VectorXcd v1 = v / v(big);
    const double epsilon = 1e-5;
    const double duration_s = std::min(0.5 / std::abs(s), 2.0);
    const double h = std::min(1e-3, 0.02 / std::abs(s));
    const State start = t.state + epsilon * State(v1.real());
    State reference = t.state;  // the trim flown for the same time: positions advance
    core::position_I(reference) += duration_s * core::velocity_I(t.state);
    const State flown = fly(this->model, start, t.control, duration_s, h);
    const State predicted = epsilon * State((v1 * std::exp(s * duration_s)).real());
    const double error = (flown - reference - predicted).norm() / (epsilon * v1.norm());
    EXPECT_LT(error, 1e-4) << "pole " << s << " after " << duration_s << " s";
    ++checked;
  }
  EXPECT_GE(checked, TypeParam::kStateSize - 4);
}

TYPED_TEST_P(EveryModel, TrimHoldsAndRk4AgreesWithCvode) {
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

TYPED_TEST_P(EveryModel, EveryMethodFliesTheHurdleHopAndItsReplayThroughCvodeAgrees) {
  const auto hop = trajectory::make_trajectory(trajectory::HurdleHop{});
  const inverse::Constraint beta0{core::ExtraCondition::kSideslip, 0.0};
  struct Case {
    inverse::Method method;
    bool drift;
    double max_error_m;  // the bound each method meets on the shipped Bo-105s (docs)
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
      // It diverges on this hop after the maneuver (docs, baselines); what is asserted is a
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

TYPED_TEST_P(EveryModel, TransmissionZerosMakeTheRosenbrockMatrixLoseRank) {
  // At a transmission zero z, [A - zI, B; C, 0] is singular: its smallest singular value is
  // rounding-level against its largest, while a point beside it is not.
  auto rank_gap = [](const analysis::TrimAnalysis& a, Complex z) {
    const int n = static_cast<int>(a.A.rows());
    Eigen::MatrixXcd R = Eigen::MatrixXcd::Zero(n + 4, n + 4);
    R.topLeftCorner(n, n) = a.A.cast<Complex>() - z * Eigen::MatrixXcd::Identity(n, n);
    R.topRightCorner(n, 4) = a.B.cast<Complex>();
    R.bottomLeftCorner(4, n) = a.C.cast<Complex>();
    return smallest_over_largest_singular_value(R);
  };
  for (auto extra : {core::ExtraCondition::kSideslip, core::ExtraCondition::kHeading}) {
    const auto a = analysis::analyze_trim(this->model, this->level, extra);
    ASSERT_EQ(a.trim.status, core::SolverStatus::kConverged);
    EXPECT_EQ(a.A.rows(), TypeParam::kStateSize);
    EXPECT_EQ(a.poles.size(), static_cast<std::size_t>(TypeParam::kStateSize));
    // The zeros as QZ found them (analyze_trim rounds those under 1e-6 to 0).
    const auto zeros = analysis::transmission_zeros(a.A, a.B, a.C, Eigen::MatrixXd::Zero(4, 4));
    ASSERT_EQ(zeros.size(), a.zeros.size());
    ASSERT_FALSE(zeros.empty());
    for (const Complex z : zeros) {
      EXPECT_LT(rank_gap(a, z), 1e-7) << "zero " << z;
      EXPECT_GT(rank_gap(a, z + 0.1 * (1.0 + std::abs(z))), 1e-6) << "beside " << z;
    }
  }
}

REGISTER_TYPED_TEST_SUITE_P(EveryModel, TrimsToThePublishedOrIndependentEquilibrium,
                            PolesAreTheTypesIndependentOnes,
                            PolesAreTheExponentsOfTheModelsOwnFreeResponse,
                            TrimHoldsAndRk4AgreesWithCvode,
                            EveryMethodFliesTheHurdleHopAndItsReplayThroughCvodeAgrees,
                            TransmissionZerosMakeTheRosenbrockMatrixLoseRank);

}  // namespace
