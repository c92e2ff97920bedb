// The Helisim-level nonlinear model against what it must satisfy independently of the
// published tables: closed-form hover blade-element results, momentum theory, brute-force
// integration of the same blade element, a time-marched flap equation, zero loads without
// air, finiteness over the envelope, and dynamic inflow at equilibrium equal to quasi-static.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "model_fixtures.hpp"
#include "tss/io/helisim_file.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/model_file.hpp"
#include "tss/model/linearize.hpp"
#include "tss/model/trim.hpp"
#include "tss/models/helisim/helisim_model.hpp"
#include "tss/numerics/rk4.hpp"

using namespace tss;
using namespace tss::model::helisim;

namespace {

HelisimModel<> bo105() { return HelisimModel<>(test::configuration("bo105_nonlinear")); }

// The blade-element integrands of blade_element_rotor.hpp at one point, written again.
struct PointLoads {
  double lift, drag;
};
PointLoads point_loads(const DiscConstants& k, const DiscInput<double>& in,
                       const DiscSolution<double>& s, double r, double psi) {
  const double c = std::cos(psi), sn = std::sin(psi);
  const double beta = s.flapping(0) + s.flapping(1) * c + s.flapping(2) * sn;
  const double beta_prime = -s.flapping(1) * sn + s.flapping(2) * c;
  const double theta = in.theta0 + k.twist_rad * r + in.theta1c * c + in.theta1s * sn;
  const double UT = r + in.mu * sn;
  const double UP = s.lambda_i0 * (1 + s.k_x * r * c) + r * (s.lambda_1c * c + s.lambda_1s * sn) -
                    in.mu_z + in.mu * beta * c + r * beta_prime -
                    r * (in.p_bar * sn + in.q_bar * c);
  const double delta = k.profile_drag_delta0 + k.profile_drag_delta2 * s.C_T * s.C_T;
  return {UT * UT * theta - UT * UP,
          UT * UP * theta - UP * UP + delta / k.lift_slope_per_rad * UT * UT};
}

DiscInput<double> forward_flight_input() {
  DiscInput<double> in;
  in.mu = 0.25;
  in.mu_z = -0.02;
  in.p_bar = 0.01;
  in.q_bar = -0.008;
  in.theta0 = core::deg_to_rad(12.0);
  in.theta1c = core::deg_to_rad(1.0);
  in.theta1s = core::deg_to_rad(-3.0);
  return in;
}

}  // namespace

TEST(HelisimRotor, HoverMatchesClosedFormBladeElementAndMomentumTheory) {
  const DiscConstants k = bo105().disc_constants();
  DiscInput<double> in;
  in.theta0 = core::deg_to_rad(13.0);
  const auto s = solve_disc(k, in, InflowHarmonics{});
  const double a_sigma = k.lift_slope_per_rad * k.solidity;
  const double lambda = s.lambda_i0;
  // C_T = (a sigma / 2)(theta0/3 + theta_tw/4 - lambda/2); Glauert in hover: lambda = sqrt(C_T/2).
  EXPECT_NEAR(s.C_T, 0.5 * a_sigma * (in.theta0 / 3 + k.twist_rad / 4 - lambda / 2), 1e-12);
  EXPECT_NEAR(lambda, std::sqrt(s.C_T / 2), 1e-12);
  // beta_0 = (gamma/8)(theta0 + 4/5 theta_tw - 4/3 lambda) / lambda_beta^2; no cyclic flapping.
  EXPECT_NEAR(s.flapping(0),
              k.lock_number / 8 * (in.theta0 + 0.8 * k.twist_rad - 4.0 / 3.0 * lambda) /
                  k.flap_frequency_squared,
              1e-12);
  EXPECT_NEAR(s.flapping(1), 0.0, 1e-14);
  EXPECT_NEAR(s.flapping(2), 0.0, 1e-14);
  // C_Q = C_T lambda + sigma delta / 8 (induced plus profile torque); no in-plane force.
  const double delta = k.profile_drag_delta0 + k.profile_drag_delta2 * s.C_T * s.C_T;
  EXPECT_NEAR(s.C_Q, s.C_T * lambda + k.solidity * delta / 8, 1e-12);
  EXPECT_NEAR(s.C_X, 0.0, 1e-14);
  EXPECT_NEAR(s.C_Y, 0.0, 1e-14);
}

TEST(HelisimRotor, HoverCyclicFlappingSolvesTheHarmonicBalanceByHand) {
  // At mu = 0 the cyclic flap equations reduce to two linear equations:
  //   (lb2 - 1) b1c + (gamma/8) b1s = (gamma/8)(theta1c + q) + 2 p
  //   (lb2 - 1) b1s - (gamma/8) b1c = (gamma/8)(theta1s + p) - 2 q
  const DiscConstants k = bo105().disc_constants();
  DiscInput<double> in;
  in.theta0 = core::deg_to_rad(13.0);
  in.theta1c = core::deg_to_rad(1.5);
  in.theta1s = core::deg_to_rad(-2.0);
  in.p_bar = 0.004;
  in.q_bar = -0.006;
  const auto s = solve_disc(k, in, InflowHarmonics{});
  const double e = k.flap_frequency_squared - 1.0, g = k.lock_number / 8;
  Eigen::Matrix2d A;
  A << e, g, -g, e;
  const Eigen::Vector2d b(g * (in.theta1c + in.q_bar) + 2 * in.p_bar,
                          g * (in.theta1s + in.p_bar) - 2 * in.q_bar);
  const Eigen::Vector2d beta = A.lu().solve(b);
  EXPECT_NEAR(s.flapping(1), beta(0), 1e-12);
  EXPECT_NEAR(s.flapping(2), beta(1), 1e-12);
}

TEST(HelisimRotor, QuadratureEqualsBruteForceIntegrationInForwardFlight) {
  const DiscConstants k = bo105().disc_constants();
  const DiscInput<double> in = forward_flight_input();
  const auto s = solve_disc(k, in, InflowHarmonics{});
  // Midpoint rule on 400 x 400 points: converges to the exact integrals as 1/N^2.
  const int N = 400;
  double CT = 0, CX = 0, CY = 0, CQ = 0;
  for (int j = 0; j < N; ++j) {
    const double psi = 2 * M_PI * (j + 0.5) / N;
    const double c = std::cos(psi), sn = std::sin(psi);
    const double beta = s.flapping(0) + s.flapping(1) * c + s.flapping(2) * sn;
    for (int i = 0; i < N; ++i) {
      const double r = (i + 0.5) / N;
      const auto l = point_loads(k, in, s, r, psi);
      const double w = 1.0 / (double(N) * N);
      CT += w * l.lift;
      CX += w * (beta * l.lift * c - l.drag * sn);
      CY += w * (-beta * l.lift * sn - l.drag * c);
      CQ += w * r * l.drag;
    }
  }
  const double scale = 0.5 * k.solidity * k.lift_slope_per_rad;
  EXPECT_NEAR(s.C_T, scale * CT, 1e-7);
  EXPECT_NEAR(s.C_X, scale * CX, 1e-8);
  EXPECT_NEAR(s.C_Y, scale * CY, 1e-8);
  EXPECT_NEAR(s.C_Q, scale * CQ, 1e-8);
  // And the thrust is the momentum-theory thrust of its inflow (Glauert).
  const double lambda = s.lambda_i0 - in.mu_z;
  EXPECT_NEAR(s.C_T, 2 * s.lambda_i0 * std::sqrt(in.mu * in.mu + lambda * lambda), 1e-12);
  // The wake-skew gradient is Coleman's tan(chi/2) of the converged inflow.
  EXPECT_NEAR(s.k_x, std::tan(0.5 * std::atan2(in.mu, lambda)), 1e-10);
}

// One blade's flap equation marched in azimuth at the converged inflow until periodic:
//   beta'' + lb2 beta = (gamma/2) int l r dr + 2 (p cos psi - q sin psi).
// Its first harmonics are the quasi-steady multiblade flapping, exactly in hover; in forward
// flight the marched blade also carries the higher harmonics the multiblade form drops.
Eigen::Vector3d marched_flapping(const DiscConstants& k, const DiscInput<double>& in,
                                 DiscSolution<double> s) {
  auto moment = [&](double psi, double beta, double beta_prime) {
    s.flapping << beta, 0.0, 0.0;  // point_loads reads this blade's beta as a coning angle
    double sum = 0;
    const int nr = 64;
    for (int i = 0; i < nr; ++i) {
      const double r = (i + 0.5) / nr;
      auto l = point_loads(k, in, s, r, psi);
      l.lift -= (r + in.mu * std::sin(psi)) * r * beta_prime;  // U_P's r beta' term
      sum += l.lift * r / nr;
    }
    return 0.5 * k.lock_number * sum + 2 * (in.p_bar * std::cos(psi) - in.q_bar * std::sin(psi));
  };
  Eigen::Vector2d y(0.05, 0.0);  // beta, beta'
  const double h = 2 * M_PI / 720;
  Eigen::Vector3d harmonics = Eigen::Vector3d::Zero();
  const int revolutions = 40;
  for (int n = 0; n < revolutions * 720; ++n) {
    const double psi = n * h;
    auto f = [&](double t, const Eigen::Vector2d& z) {
      return Eigen::Vector2d(z(1), moment(t, z(0), z(1)) - k.flap_frequency_squared * z(0));
    };
    if (n >= (revolutions - 1) * 720) {  // last revolution: the Fourier coefficients
      harmonics += Eigen::Vector3d(1.0, 2 * std::cos(psi), 2 * std::sin(psi)) * y(0) / 720.0;
    }
    y = numerics::rk4_step(f, psi, y, h);
  }
  return harmonics;
}

TEST(HelisimRotor, QuasiSteadyFlappingIsTheFirstHarmonicOfTheMarchedBlade) {
  const DiscConstants k = bo105().disc_constants();
  DiscInput<double> hover;
  hover.theta0 = core::deg_to_rad(13.0);
  hover.theta1c = core::deg_to_rad(1.0);
  hover.p_bar = 0.005;
  const auto s_hover = solve_disc(k, hover, InflowHarmonics{});
  const Eigen::Vector3d hover_marched = marched_flapping(k, hover, s_hover);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s_hover.flapping(i), hover_marched(i), 2e-6) << i;
  const DiscInput<double> forward = forward_flight_input();
  const auto s = solve_disc(k, forward, InflowHarmonics{});
  const Eigen::Vector3d marched = marched_flapping(k, forward, s);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.flapping(i), marched(i), core::deg_to_rad(0.05)) << i;
  }
}

TEST(HelisimModel, NoAirNoLoads) {
  model::helisim::Configuration c = test::configuration("bo105_nonlinear");
  c.air_density_kgpm3 = 0.0;
  const HelisimModel<> m(c);
  core::State x = core::State::Zero();
  x << 40.0, 5.0, -3.0, 0.3, -0.2, 0.1, 0.2, -0.1, 1.0, 0.0, 0.0, -50.0;
  const core::Control u(0.02, -0.03, 0.2, 0.1);
  const auto e = m.evaluate(x, u);
  EXPECT_EQ(e.total.force_B_N.norm(), 0.0);
  EXPECT_EQ(e.total.moment_B_Nm.norm(), 0.0);
  EXPECT_EQ(e.main_rotor_power_W, 0.0);
  // The derivative is the free rigid body's: gravity, Euler's equations, kinematics.
  const auto xdot = m.derivative(x, u);
  const core::Vector3<double> zero = core::Vector3<double>::Zero();
  const core::State free =
      model::rigid_body_derivative(x, model::attitude_of(x), zero, zero, c.mass, c.gravity_mps2);
  EXPECT_LT((xdot - free).norm(), 1e-12);
  EXPECT_NEAR(xdot(core::kVD), c.gravity_mps2, 1e-12);
}

TEST(HelisimModel, HoverTrimThrustCarriesTheWeightAtTheMomentumInflow) {
  const auto m = bo105();
  const auto t = model::trim(m, model::TrimRequest{.condition = core::ExtraCondition::kHeading});
  ASSERT_EQ(t.status, core::SolverStatus::kConverged) << t.message;
  const auto e = m.evaluate(t.state, t.control);
  const auto& mr = m.configuration().main_rotor;
  const double thrust_N = e.disc.C_T * 1.225 * mr.disc_area_m2() * std::pow(mr.tip_speed_mps(), 2);
  const double weight_N = m.mass_properties().mass_kg * m.configuration().gravity_mps2;
  // No fuselage download in hover (free-stream airframe): the thrust is the weight, within
  // the shaft tilt and the tail rotor's tilt of the force balance.
  EXPECT_NEAR(thrust_N / weight_N, 1.0, 0.01);
  EXPECT_NEAR(e.disc.lambda_i0, std::sqrt(e.disc.C_T / 2.0), 1e-10);  // Glauert in hover
  // Ideal hover induced power T v_i is most of the power; the rest is profile and tail rotor.
  const double induced_W = thrust_N * e.disc.lambda_i0 * mr.tip_speed_mps();
  EXPECT_GT(e.main_rotor_power_W, induced_W);
  EXPECT_LT(e.main_rotor_power_W, 1.5 * induced_W);
}

TEST(HelisimModel, DerivativeIsFiniteOverTheEnvelope) {
  std::mt19937 rng(13);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  for (const char* name : test::kNonlinearHelicopters) {
    const HelisimModel<> m(test::configuration(name));
    const auto& L = m.limits();
    for (int n = 0; n < 4000; ++n) {
      core::State x = core::State::Zero();
      x(core::kPhi) = uniform(-1.2, 1.2);
      x(core::kTheta) = uniform(-1.0, 1.0);
      x(core::kPsi) = uniform(-M_PI, M_PI);
      const core::Vector3<double> v_B(uniform(-20, 90), uniform(-25, 25), uniform(-20, 20));
      core::velocity_I(x) = core::dcm_IB(x(core::kPhi), x(core::kTheta), x(core::kPsi)) * v_B;
      core::rates_B(x) << uniform(-1.5, 1.5), uniform(-1.5, 1.5), uniform(-1.5, 1.5);
      core::Control u;
      for (int i = 0; i < 4; ++i) u(i) = uniform(L.min(i), L.max(i));
      if (n % 4 == 0) core::velocity_I(x).setZero();  // hover and its neighbourhood
      ASSERT_TRUE(m.derivative(x, u).allFinite()) << name << " at sample " << n;
    }
  }
}

TEST(HelisimModel, ClockwiseRotorIsTheMirrorImage) {
  // The same helicopter with the rotor turning the other way: mirrored state (v, p, r, phi,
  // psi negated) gives mirrored loads (Y, L, N negated), X, Z and M unchanged.
  model::helisim::Configuration c = test::configuration("bo105_nonlinear");
  c.fin.incidence_rad = 0.0;  // the fin and tail rotor are not mirrored: take them out
  c.tail_rotor.hub_position_B_m.setZero();
  c.fin.area_m2 = 0.0;
  const HelisimModel<> anticlockwise(c);
  c.main_rotor.rotation = Rotation::kClockwise;
  const HelisimModel<> clockwise(c);
  core::State x = core::State::Zero();
  const core::Vector3<double> v_B(35.0, 4.0, 2.0);
  x(core::kPhi) = 0.1;
  x(core::kTheta) = 0.05;
  core::velocity_I(x) = core::dcm_IB(0.1, 0.05, 0.0) * v_B;
  core::rates_B(x) << 0.1, 0.05, -0.08;
  const core::Control u(0.02, -0.03, 0.21, 0.0);
  core::State xm = core::State::Zero();
  xm(core::kPhi) = -0.1;
  xm(core::kTheta) = 0.05;
  core::velocity_I(xm) = core::dcm_IB(-0.1, 0.05, 0.0) * core::Vector3<double>(35.0, -4.0, 2.0);
  core::rates_B(xm) << -0.1, 0.05, 0.08;
  const auto a = anticlockwise.evaluate(x, u).main_rotor;
  const auto b = clockwise.evaluate(xm, u).main_rotor;
  EXPECT_NEAR(b.force_B_N(0), a.force_B_N(0), 1e-6);
  EXPECT_NEAR(b.force_B_N(1), -a.force_B_N(1), 1e-6);
  EXPECT_NEAR(b.force_B_N(2), a.force_B_N(2), 1e-6);
  EXPECT_NEAR(b.moment_B_Nm(0), -a.moment_B_Nm(0), 1e-5);
  EXPECT_NEAR(b.moment_B_Nm(1), a.moment_B_Nm(1), 1e-5);
  EXPECT_NEAR(b.moment_B_Nm(2), -a.moment_B_Nm(2), 1e-5);
  EXPECT_GT(a.moment_B_Nm(2), 1000.0);  // the torque reaction is there to be mirrored
}

TEST(HelisimModel, DynamicInflowAtEquilibriumIsTheQuasiStaticModel) {
  const model::helisim::Configuration& c = test::configuration("bo105_nonlinear");
  const HelisimModel<InflowKind::kQuasiStatic> quasi(c);
  const HelisimModel<InflowKind::kDynamic> dynamic(c);
  const auto tq = model::trim(quasi, model::TrimRequest{.speed_mps = 30.87});
  const auto td = model::trim(dynamic, model::TrimRequest{.speed_mps = 30.87});
  ASSERT_EQ(td.status, core::SolverStatus::kConverged) << td.message;
  EXPECT_LT((tq.control - td.control).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_NEAR(td.state(HelisimModel<InflowKind::kDynamic>::kInflowIndex),
              quasi.evaluate(tq.state, tq.control).disc.lambda_i0, 1e-9);
  // The extra pole is the inflow's, Omega (3 pi / 8) (dC_T/dlambda_i - 2 V - ...): real and
  // faster than any rigid-body mode (the roll subsidence is -14 1/s).
  const auto poles = model::eigenvalues(model::linearize(dynamic, td.state, td.control).A);
  const auto quasi_poles = model::eigenvalues(model::linearize(quasi, tq.state, tq.control).A);
  double fastest = 0.0, fastest_quasi = 0.0;
  for (int i = 0; i < poles.size(); ++i) fastest = std::min(fastest, poles(i).real());
  for (int i = 0; i < quasi_poles.size(); ++i)
    fastest_quasi = std::min(fastest_quasi, quasi_poles(i).real());
  EXPECT_LT(fastest, 1.5 * fastest_quasi) << fastest << " vs " << fastest_quasi;
}

TEST(HelisimModelFile, ShippedFilesAgreeWithTheLinearTablesMassAndInertia) {
  for (const char* name : test::kNonlinearHelicopters) {
    const auto& c = test::configuration(name);
    std::string why;
    EXPECT_TRUE(c.is_valid(&why)) << name << ": " << why;
    const std::string linear = std::string(name).substr(0, std::string(name).find('_'));
    const auto& heli = test::helicopter(linear);
    EXPECT_NEAR(c.mass.mass_kg, heli.mass.mass_kg, 1.0) << name;  // the Lynx differs by 1 kg
    EXPECT_EQ(c.mass.Ixx_kgm2, heli.mass.Ixx_kgm2) << name;
    EXPECT_EQ(c.mass.Ixz_kgm2, heli.mass.Ixz_kgm2) << name;
    // The Puma's pedal range is mirrored for its clockwise rotor (puma_nonlinear.yaml).
    const bool mirrored = c.main_rotor.rotation == model::helisim::Rotation::kClockwise;
    for (int i = 0; i < core::kControlSize; ++i) {
      if (mirrored && i == core::kDeltaP) {
        EXPECT_EQ(c.limits.min(i), -heli.limits.max(i)) << name;
        EXPECT_EQ(c.limits.max(i), -heli.limits.min(i)) << name;
        continue;
      }
      EXPECT_EQ(c.limits.min(i), heli.limits.min(i)) << name << " " << i;
      EXPECT_EQ(c.limits.max(i), heli.limits.max(i)) << name << " " << i;
    }
  }
}

namespace {
std::string shipped_nonlinear_text() {
  std::ifstream in(io::data_directory() + "/models/bo105_nonlinear.yaml");
  return std::string(std::istreambuf_iterator<char>(in), {});
}
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}
std::string load_error(const std::string& text) {
  try {
    io::parse_helisim(text, "bad.yaml");
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "(no error)";
}
int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}
}  // namespace

TEST(HelisimModelFile, BadFilesGiveLocatedErrors) {
  const std::string good = shipped_nonlinear_text();
  ASSERT_FALSE(good.empty());
  EXPECT_EQ(load_error(good), "(no error)");
  // A missing rotor field names the field, at the section (its first line of entries).
  const std::string missing = replaced(good, "  chord_m: 0.27\n", "");
  EXPECT_EQ(load_error(missing), "bad.yaml:" + std::to_string(line_of(missing, "main_rotor:") + 1) +
                                     ": missing required field 'main_rotor.chord_m'");
  // A negative radius names its line.
  const std::string negative = replaced(good, "radius_m: 4.91", "radius_m: -4.91");
  EXPECT_EQ(load_error(negative),
            "bad.yaml:" + std::to_string(line_of(negative, "radius_m: -4.91")) +
                ": main_rotor.radius_m: must be positive, got -4.91");
  // An inertia that no body has (Ixz^2 > Ixx Izz).
  const std::string inertia = replaced(good, "Ixz: 660.0", "Ixz: 3000.0");
  // (A named line number: GCC 12 sees a false array-bounds overflow in ":" + a temporary.)
  const std::string inertia_line = std::to_string(line_of(inertia, "inertia_kgm2"));
  EXPECT_NE(
      load_error(inertia).find(":" + inertia_line + ": inertia_kgm2: Ixx * Izz must exceed Ixz^2"),
      std::string::npos)
      << load_error(inertia);
  // Unknown keys and wrong kinds.
  EXPECT_NE(load_error(replaced(good, "  blade_count: 4\n", "  blade_count: 4\n  blades: 4\n"))
                .find("unknown key 'blades' in main_rotor"),
            std::string::npos);
  EXPECT_NE(
      load_error(replaced(good, "blade_count: 4", "blade_count: 3.5")).find("must be an integer"),
      std::string::npos);
  EXPECT_NE(load_error(replaced(good, "model: quasi_static", "model: lagged")).find("inflow.model"),
            std::string::npos);
  // The rotation sense belongs to the main rotor only.
  EXPECT_NE(load_error(replaced(good, "tail_rotor:\n", "tail_rotor:\n  rotation: clockwise\n"))
                .find("unknown key 'rotation' in tail_rotor"),
            std::string::npos);
  EXPECT_NE(load_error(replaced(good, "rotation: anticlockwise", "rotation: widdershins"))
                .find("main_rotor.rotation: expected anticlockwise or clockwise"),
            std::string::npos);
}

TEST(HelisimModelFile, ADirectoryIsNotAModelFileAndNothingThrowsButInputError) {
  // Found by the fuzzer: model.file naming a directory made the kind check throw
  // std::ios_failure out of yaml-cpp.
  EXPECT_FALSE(io::is_helisim_file(io::data_directory()));
  EXPECT_FALSE(io::is_model_file(io::data_directory()));
  const std::string maneuver =
      "model:\n  file: .\ntrajectory:\n  kind: side_step\nconstraint:\n  heading_deg: 0\n";
  try {
    io::parse_maneuver(maneuver, "m.yaml", io::data_directory());
    ADD_FAILURE() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read"), std::string::npos) << e.what();
  }
}
