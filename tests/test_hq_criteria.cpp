// The small-amplitude criteria (include/tss/hq): closed forms, a published case, the heave
// fit, a state-space realisation against its transfer function, and the model route.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <fstream>
#include <numbers>

#include "cli_fixtures.hpp"
#include "tss/core/state.hpp"
#include "tss/hq/frequency_sweep.hpp"
#include "tss/hq/small_amplitude.hpp"
#include "tss/hq/spectral_estimate.hpp"
#include "tss/io/hq_levels_file.hpp"
#include "tss/io/hq_report.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/response_type_file.hpp"

namespace {

using tss::hq::Complex;
constexpr double kDeg = 180.0 / std::numbers::pi;

// phi / delta_A = L / (s (s + a) (tau s + 1)): a roll-rate damper with an actuator lag.
struct LagRollAxis {
  double L = 10.0, a = 2.0, tau = 0.05;
  Complex operator()(double w) const {
    const Complex s(0.0, w);
    return L / (s * (s + a) * (tau * s + 1.0));
  }
  double omega_180() const { return std::sqrt(a / tau); }
  // atan(w/a) + atan(w tau) = 45 deg: w^2 tau / a + w (1/a + tau) - 1 = 0.
  double omega_135() const {
    const double A = tau / a, B = 1.0 / a + tau;
    return (-B + std::sqrt(B * B + 4.0 * A)) / (2.0 * A);
  }
  double phase_deg(double w) const { return -90.0 - kDeg * (std::atan(w / a) + std::atan(w * tau)); }
  double tau_p() const {
    const double w2 = 2.0 * omega_180();
    return -(phase_deg(w2) + 180.0) / (kDeg * w2);
  }
  // |H(w)| 6 dB above |H(w_180)|: w^2 (w^2 + a^2) (tau^2 w^2 + 1) = D with D = that product at
  // w_180 over 10^0.6, a cubic in u = w^2 increasing for u > 0, solved by bisection on (0, w_180^2).
  double omega_gain() const {
    const double w = omega_180();
    const auto p = [&](double u) { return u * (u + a * a) * (tau * tau * u + 1.0); };
    const double D = p(w * w) / std::pow(10.0, 0.6);
    double lo = 0.0, hi = w * w;
    for (int i = 0; i < 200; ++i) (p(0.5 * (lo + hi)) < D ? lo : hi) = 0.5 * (lo + hi);
    return std::sqrt(0.5 * (lo + hi));
  }
};

TEST(HqBandwidth, ThirdOrderRollAxisMatchesItsClosedForms) {
  const LagRollAxis axis;
  const auto b = tss::hq::bandwidth(axis);
  ASSERT_TRUE(b.omega_180_rad_s && b.omega_bw_phase_rad_s && b.omega_bw_gain_rad_s &&
              b.phase_delay_s);
  EXPECT_NEAR(*b.omega_180_rad_s / axis.omega_180(), 1.0, 1e-4);
  EXPECT_NEAR(*b.omega_bw_phase_rad_s / axis.omega_135(), 1.0, 1e-4);
  EXPECT_NEAR(*b.omega_bw_gain_rad_s / axis.omega_gain(), 1.0, 1e-4);
  EXPECT_NEAR(*b.phase_delay_s / axis.tau_p(), 1.0, 1e-4);
  // Rate response type: the lesser of the two bandwidths.
  EXPECT_EQ(*b.omega_bw_rad_s, std::min(*b.omega_bw_phase_rad_s, *b.omega_bw_gain_rad_s));
  EXPECT_TRUE(b.undefined_because.empty());
}

TEST(HqBandwidth, ADelayAddsItsPhaseToThePhaseDelay) {
  // A pure delay d adds -omega d rad at every frequency: at a fixed omega_180 the phase delay
  // gains exactly d. Put the delay on a response whose omega_180 it does not move: the
  // crossing is recomputed, so compare with the closed form at the new crossing instead.
  const LagRollAxis axis;
  const double d = 0.04;
  const auto b = tss::hq::bandwidth(tss::hq::delayed(axis, d));
  ASSERT_TRUE(b.omega_180_rad_s && b.phase_delay_s);
  const double w = *b.omega_180_rad_s;
  EXPECT_NEAR(axis.phase_deg(w) - kDeg * w * d, -180.0, 1e-6);
  const double expected = -(axis.phase_deg(2 * w) - kDeg * 2 * w * d + 180.0) / (kDeg * 2 * w);
  EXPECT_NEAR(*b.phase_delay_s / expected, 1.0, 1e-6);
  EXPECT_LT(w, axis.omega_180());  // the delay brings the crossing down
}

TEST(HqBandwidth, PublishedFixedWingCase) {
  // G = (1 + 0.5 s) / (s (s^2 + 5.6 s + 16) (1 + s / 25)): omega_135 = 4.5832,
  // omega_180 = 10.129 rad/s, tau_p = 0.0246 s (an open bandwidth calculator's test case).
  const auto g = [](double w) {
    const Complex s(0.0, w);
    return (1.0 + 0.5 * s) / (s * (s * s + 5.6 * s + 16.0) * (1.0 + s / 25.0));
  };
  const auto b = tss::hq::bandwidth(g);
  ASSERT_TRUE(b.omega_180_rad_s && b.omega_bw_phase_rad_s && b.phase_delay_s);
  EXPECT_NEAR(*b.omega_bw_phase_rad_s, 4.5832, 5e-5);
  EXPECT_NEAR(*b.omega_180_rad_s, 10.129, 5e-4);
  EXPECT_NEAR(*b.phase_delay_s, 0.0246, 5e-5);
}

TEST(HqBandwidth, AcahCommandModelAloneHasItsClosedFormPhaseBandwidthAndNoOmega180) {
  for (const double zeta : {0.5, 0.707, 1.0}) {
    const tss::hq::AttitudeCommand acah{.natural_frequency_rad_s = 3.0, .damping = zeta};
    tss::hq::BandwidthOptions o;
    o.response_type = tss::hq::ResponseType::kAttitude;
    const auto b = tss::hq::bandwidth(tss::hq::command_model_response(acah, 0.0), o);
    ASSERT_TRUE(b.omega_bw_phase_rad_s);
    EXPECT_NEAR(*b.omega_bw_phase_rad_s / (3.0 * (zeta + std::sqrt(zeta * zeta + 1.0))), 1.0, 1e-4);
    EXPECT_EQ(b.omega_bw_rad_s, b.omega_bw_phase_rad_s);  // attitude type: the phase bandwidth
    // Second order without delay: the phase tends to -180 deg and never reaches it.
    EXPECT_FALSE(b.omega_180_rad_s);
    EXPECT_FALSE(b.phase_delay_s);
    EXPECT_FALSE(b.undefined_because.empty());
  }
}

TEST(HqBandwidth, RateCommandModelWithDelayHasTheFirstOrderPlusDelayCrossing) {
  // K / (s (T s + 1)) e^(-d s): -90 - atan(w T) - w d = -180 deg, solved here by bisection.
  const tss::hq::RateCommand rate{.time_constant_s = 0.3};
  const double d = 0.1;
  const auto b = tss::hq::bandwidth(tss::hq::command_model_response(rate, d));
  ASSERT_TRUE(b.omega_180_rad_s);
  double lo = 0.1, hi = 100.0;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    (std::atan(m * 0.3) + m * d > std::numbers::pi / 2 ? hi : lo) = m;
  }
  EXPECT_NEAR(*b.omega_180_rad_s / lo, 1.0, 1e-6);
}

TEST(HqStateSpace, RealisationMatchesItsTransferFunctionAndSignIsThePilots) {
  // (phi, p, actuator): actuator' = (u - actuator) / tau, p' = -a p + L actuator, phi' = p.
  const LagRollAxis axis;
  Eigen::MatrixXd A(3, 3);
  A << 0, 1, 0, 0, -axis.a, axis.L, 0, 0, -1.0 / axis.tau;
  for (const double sign : {1.0, -1.0}) {
    const Eigen::VectorXd b = Eigen::Vector3d(0, 0, sign / axis.tau);
    const tss::hq::StateSpaceResponse h(A, b, Eigen::RowVector3d(1, 0, 0));
    EXPECT_EQ(h.initial_sign(), sign);
    for (const double w : {0.3, 1.0, 6.0, 30.0})
      EXPECT_LT(std::abs(h(w) - sign * axis(w)), 1e-12 * std::abs(axis(w)));
  }
}

// The same axis inside a 13-state linearisation (the 13th state the actuator), through the
// criteria's own route: the pilot's sign, bandwidth, omega_180 and phase delay.
TEST(HqStateSpace, SmallAmplitudeCriteriaOfAnEmbeddedAxis) {
  const LagRollAxis axis;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(13, 13), B = Eigen::MatrixXd::Zero(13, 4);
  A(tss::core::kPhi, tss::core::kP) = 1.0;
  A(tss::core::kP, tss::core::kP) = -axis.a;
  A(tss::core::kP, 12) = axis.L;
  A(12, 12) = -1.0 / axis.tau;
  B(12, tss::core::kDeltaA) = -1.0 / axis.tau;  // a negative control sense
  B(tss::core::kVD, tss::core::kDeltaC) = -4.0;  // hdot = 4 t: an integrator
  A(tss::core::kVD, tss::core::kVD) = -0.5;      // now hdot = 8 (1 - e^(-t/2))
  const auto c = tss::hq::small_amplitude_criteria(A, B);
  EXPECT_EQ(c.roll.control_sign, -1.0);
  ASSERT_TRUE(c.roll.bandwidth.omega_180_rad_s && c.roll.bandwidth.phase_delay_s);
  EXPECT_NEAR(*c.roll.bandwidth.omega_180_rad_s / axis.omega_180(), 1.0, 1e-4);
  EXPECT_NEAR(*c.roll.bandwidth.phase_delay_s / axis.tau_p(), 1.0, 1e-4);
  EXPECT_NEAR(c.heave.gain, 8.0, 1e-3);
  EXPECT_NEAR(c.heave.time_constant_s, 2.0, 1e-3);
  EXPECT_NEAR(c.heave.delay_s, 0.0, 1e-3);
  // Pitch and yaw have no control: nothing is defined, nothing throws.
  EXPECT_FALSE(c.pitch.bandwidth.omega_bw_rad_s);
  EXPECT_FALSE(c.yaw.bandwidth.omega_180_rad_s);
}

TEST(HqHeaveFit, RecoversAFirstOrderPlusDelayResponse) {
  const double K = 3.2, T = 1.7, tau = 0.12;
  std::vector<double> t, y;
  for (int i = 0; i <= 500; ++i) {
    t.push_back(0.01 * i);
    y.push_back(t.back() > tau ? K * (1.0 - std::exp(-(t.back() - tau) / T)) : 0.0);
  }
  const auto fit = tss::hq::fit_heave_response(t, y);
  EXPECT_NEAR(fit.gain / K, 1.0, 1e-4);
  EXPECT_NEAR(fit.time_constant_s / T, 1.0, 1e-4);
  EXPECT_NEAR(fit.delay_s / tau, 1.0, 1e-4);
  EXPECT_LT(fit.rms_error, 1e-6 * fit.rms_response);
}

TEST(HqOptions, BadCommandModelsAreRefused) {
  EXPECT_NE(tss::hq::check(tss::hq::RateCommand{.time_constant_s = -0.3}), nullptr);
  EXPECT_NE(tss::hq::check(tss::hq::AttitudeCommand{.damping = 0.0}), nullptr);
  tss::hq::SmallAmplitudeOptions o;
  o.equivalent_delay_s = -0.1;
  EXPECT_NE(o.check(), nullptr);
  o = {};
  o.response_types.roll = tss::hq::AttitudeCommand{.damping = 0.0};
  EXPECT_THROW(tss::hq::small_amplitude_criteria(Eigen::MatrixXd::Zero(12, 12),
                                                 Eigen::MatrixXd::Zero(12, 4), o),
               std::invalid_argument);
}

TEST(HqResponseTypeFile, ReadsEveryAxisAndLocatesItsErrors) {
  const auto s = tss::io::parse_response_type_section(
      "response_type:\n"
      "  equivalent_delay_s: 0.1\n"
      "  roll: {type: attitude, natural_frequency_rad_s: 4.0, damping: 0.707}\n"
      "  pitch: {type: rate, time_constant_s: 0.3}\n"
      "  yaw: {type: rate, time_constant_s: 0.25}\n"
      "  heave: {type: rate, time_constant_s: 2.5}\n",
      "rt.yaml");
  ASSERT_TRUE(s.types.roll && s.types.pitch && s.types.yaw && s.types.heave);
  EXPECT_EQ(std::get<tss::hq::AttitudeCommand>(*s.types.roll).natural_frequency_rad_s, 4.0);
  EXPECT_EQ(std::get<tss::hq::RateCommand>(*s.types.yaw).time_constant_s, 0.25);
  EXPECT_EQ(s.types.heave->time_constant_s, 2.5);
  EXPECT_EQ(*s.equivalent_delay_s, 0.1);
  const auto error_of = [](const std::string& text) {
    try {
      tss::io::parse_response_type_section(text, "rt.yaml");
    } catch (const tss::io::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("response_type:\n  roll: {type: acah}\n").find("rt.yaml:2"),
            std::string::npos);
  EXPECT_NE(error_of("response_type:\n  roll: {type: acah}\n").find("response_type.roll.type"),
            std::string::npos);
  EXPECT_NE(error_of("response_type:\n  pitch:\n    type: rate\n    time_constant_s: -0.3\n")
                .find("rt.yaml:4"),
            std::string::npos);
  EXPECT_NE(error_of("response_type:\n  roll: {type: attitude, natural_frequency_rad_s: 4, "
                     "damping: 0}\n")
                .find("damping"),
            std::string::npos);
  EXPECT_NE(error_of("response_type:\n  yaw: {type: attitude, natural_frequency_rad_s: 4, "
                     "damping: 0.7}\n")
                .find("expected rate"),
            std::string::npos);
  EXPECT_NE(error_of("response_type:\n  collective: {type: rate}\n").find("unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("other: 1\n").find("no response_type section"), std::string::npos);
}

// The model route: the nonlinear Bo-105 trimmed at hover, linearised, its criteria as JSON.
TEST(HqReport, Bo105NonlinearAtHoverGivesItsCriteriaAndADelayLowersEveryOmega180) {
  const auto bare = nlohmann::json::parse(tss::io::hq_report("bo105_nonlinear", 0.0).json);
  ASSERT_EQ(bare["trim"]["status"], "converged");
  tss::hq::SmallAmplitudeOptions o;
  o.equivalent_delay_s = 0.1;
  const auto delayed = nlohmann::json::parse(tss::io::hq_report("bo105_nonlinear", 0.0, o).json);
  for (const char* axis : {"roll", "pitch", "yaw"}) {
    const auto& d = delayed["bandwidth"][axis];
    SCOPED_TRACE(axis);
    ASSERT_FALSE(d["omega_180_rad_s"].is_null());
    ASSERT_FALSE(d["phase_delay_s"].is_null());
    const auto& b = bare["bandwidth"][axis];
    if (!b["omega_180_rad_s"].is_null()) {
      EXPECT_LT(d["omega_180_rad_s"].get<double>(), b["omega_180_rad_s"].get<double>());
    }
    if (!b["omega_bw_phase_rad_s"].is_null()) {
      EXPECT_LE(d["omega_bw_phase_rad_s"].get<double>(), b["omega_bw_phase_rad_s"].get<double>());
    }
  }
  EXPECT_GT(bare["heave"]["K_hdot_mps_per_control_unit"].get<double>(), 0.0);  // collective up, the aircraft climbs
  EXPECT_NEAR(delayed["heave"]["tau_hdot_eq_s"].get<double>() -
                  bare["heave"]["tau_hdot_eq_s"].get<double>(),
              0.1, 0.02);
}

// Identification in a closed loop: y = u1 / (s + 1) + 2 u2 / (s + 3), each input swept in its
// own record while a feedback u = -0.5 y moves the other. The single-input estimate of y / u1
// from the first record counts the feedback's share as u1's; the multi-input estimate over both
// records recovers both responses.
TEST(HqSpectral, MultiInputEstimateRemovesTheFeedbacksShare) {
  tss::hq::SweepOptions chirp;
  chirp.omega_start_rad_s = 0.2;
  chirp.omega_end_rad_s = 20.0;
  const double h = 0.004, dt = 0.02;
  std::vector<tss::hq::MultiInputRecord> records;
  for (int swept = 0; swept < 2; ++swept) {
    tss::hq::MultiInputRecord r{{{}, {}}, {}};
    double x1 = 0.0, x2 = 0.0;
    const auto inputs = [&](double t, double a, double b) {
      const double y = a + b, c = chirp.chirp(t);
      return std::pair{swept == 0 ? c : -0.5 * y, swept == 1 ? c : -0.5 * y};
    };
    const auto f = [&](double t, double a, double b) {
      const auto [u1, u2] = inputs(t, a, b);
      return std::pair{-a + u1, -3.0 * b + 2.0 * u2};
    };
    for (int k = 0; k <= int(chirp.duration_s / h); ++k) {
      const double t = k * h;
      if (k % int(dt / h + 0.5) == 0) {
        const auto [u1, u2] = inputs(t, x1, x2);
        r.inputs[0].push_back(u1);
        r.inputs[1].push_back(u2);
        r.output.push_back(x1 + x2);
      }
      const auto [a1, b1] = f(t, x1, x2);
      const auto [a2, b2] = f(t + h / 2, x1 + h / 2 * a1, x2 + h / 2 * b1);
      const auto [a3, b3] = f(t + h / 2, x1 + h / 2 * a2, x2 + h / 2 * b2);
      const auto [a4, b4] = f(t + h, x1 + h * a3, x2 + h * b3);
      x1 += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
      x2 += h / 6 * (b1 + 2 * b2 + 2 * b3 + b4);
    }
    records.push_back(std::move(r));
  }
  const std::vector<double> omegas{1.0, 2.0, 5.0, 10.0};  // the band docs/hq.md compares
  const auto miso = tss::hq::estimate_multi_input_response(records, dt, omegas);
  const auto siso = tss::hq::estimate_frequency_response(records[0].inputs[0], records[0].output,
                                                         dt, omegas);
  double siso_worst_dB = 0.0;
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    const Complex s(0.0, omegas[i]);
    const Complex h1 = 1.0 / (s + 1.0), h2 = 2.0 / (s + 3.0);
    SCOPED_TRACE(omegas[i]);
    EXPECT_LT(std::abs(tss::hq::gain_dB(miso.response[i][0] / h1)), 0.2);
    EXPECT_LT(std::abs(tss::hq::phase_deg(miso.response[i][0] / h1)), 1.0);
    EXPECT_LT(std::abs(tss::hq::gain_dB(miso.response[i][1] / h2)), 0.2);
    EXPECT_GT(miso.coherence[i], 0.95);
    siso_worst_dB = std::max(siso_worst_dB, std::abs(tss::hq::gain_dB(siso.response[i] / h1)));
  }
  EXPECT_GT(siso_worst_dB, 1.0);  // the bias the multi-input estimate removes
}

// Levels from the shipped boundaries, each case placed by hand on the file's lines (roll,
// target acquisition: Level 1 right of 2.5 rad/s and below 0.12 s; Level 2 right of 1.25 rad/s;
// heave: Level 1 T <= 5 s and tau <= 0.2 s, Level 2 tau <= 0.3 s).
TEST(HqLevels, ShippedBoundariesPlaceValuesWhereTheirLinesSay) {
  const auto charts = tss::io::load_level_charts(tss_test::data_dir() + "/hq/ads33e_small_amplitude.yaml");
  const auto find = [&](const std::string& criterion, const std::string& axis,
                        const std::string& category) -> const tss::hq::LevelChart& {
    for (const auto& c : charts.charts)
      if (c.criterion == criterion && c.mte_category == category &&
          std::find(c.axes.begin(), c.axes.end(), axis) != c.axes.end())
        return c;
    throw std::runtime_error("no chart " + criterion + " " + axis + " " + category);
  };
  const auto& roll = find("attitude_bandwidth", "roll", "target_acquisition_and_tracking");
  EXPECT_EQ(roll.mark, "L");
  const auto level = [](const tss::hq::LevelChart& c, double x, double y) {
    return tss::hq::predict_level(c, x, y).level.value_or(0);
  };
  EXPECT_EQ(level(roll, 3.0, 0.10), 1);
  EXPECT_EQ(level(roll, 2.5, 0.12), 1);   // on the line: the better side
  EXPECT_EQ(level(roll, 1.5, 0.10), 2);   // half the bandwidth: a Level worse
  EXPECT_EQ(level(roll, 3.0, 0.20), 2);   // above the phase-delay cap
  EXPECT_EQ(level(roll, 1.0, 0.05), 3);
  const auto& heave = find("heave", "heave", "all");
  EXPECT_EQ(level(heave, 3.17, 0.10), 1);
  EXPECT_EQ(level(heave, 7.0, 0.10), 2);  // slower than 5 s
  EXPECT_EQ(level(heave, 3.0, 0.35), 3);
  const auto& yaw = find("attitude_bandwidth", "yaw", "target_acquisition_and_tracking");
  EXPECT_EQ(level(yaw, 4.0, 0.5), 1);
  EXPECT_FALSE(tss::hq::predict_level(yaw, 2.0, 0.1).level);  // no Level 2/3 line known
  EXPECT_FALSE(tss::hq::predict_level(roll, std::nullopt, 0.1).level);
}

TEST(HqLevels, BoundaryFileErrorsAreLocated) {
  const std::string good_chart =
      "charts:\n"
      "  - criterion: heave\n"
      "    mte_category: all\n"
      "    better: left_below\n"
      "    boundaries:\n"
      "      level_1: [[0, 0.2], [5, 0.2]]\n"
      "      level_2: null\n"
      "    mark: M\n"
      "    source: test\n";
  EXPECT_EQ(tss::io::parse_level_charts(good_chart, "b.yaml").charts.size(), 1u);
  const auto error_of = [&](const std::string& from, const std::string& to) {
    std::string text = good_chart;
    text.replace(text.find(from), from.size(), to);
    try {
      tss::io::parse_level_charts(text, "b.yaml");
    } catch (const tss::io::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string missing_point = error_of("[[0, 0.2], [5, 0.2]]", "[[0, 0.2]]");
  EXPECT_NE(missing_point.find("b.yaml:6"), std::string::npos) << missing_point;
  EXPECT_NE(missing_point.find("at least two"), std::string::npos) << missing_point;
  EXPECT_NE(error_of("[5, 0.2]", "[5]").find("expected a point [x, y]"), std::string::npos);
  EXPECT_NE(error_of("[5, 0.2]", "[-1, 0.2]").find("must not decrease"), std::string::npos);
  EXPECT_NE(error_of("criterion: heave", "criterion: torque").find("charts[0].criterion"),
            std::string::npos);
  EXPECT_NE(error_of("    mark: M\n", "").find("mark"), std::string::npos);
  EXPECT_NE(error_of("better: left_below", "better: up").find("b.yaml:4"), std::string::npos);
}

// The report's Levels: the nonlinear Bo-105 behind 0.1 s (roll 4.58 rad/s, tau_p 0.068 s) is
// Level 1 in roll; without a delay no phase delay is defined and no Level is predicted.
TEST(HqLevels, ReportGivesEachValueItsLevelAndMark) {
  tss::hq::SmallAmplitudeOptions o;
  o.equivalent_delay_s = 0.1;
  const auto j = nlohmann::json::parse(tss::io::hq_report("bo105_nonlinear", 0.0, o).json);
  ASSERT_EQ(j["levels"]["roll"].size(), 2u);  // tracking and all other MTEs
  for (const auto& e : j["levels"]["roll"]) {
    EXPECT_EQ(e["level"], 1);
    EXPECT_EQ(e["mark"], "L");
  }
  EXPECT_EQ(j["levels"]["heave"][0]["level"], 1);  // T 3.2 s, tau 0.1 s
  const auto bare = nlohmann::json::parse(tss::io::hq_report("bo105_nonlinear", 0.0).json);
  EXPECT_TRUE(bare["levels"]["roll"][0]["level"].is_null());
  EXPECT_NE(bare["levels"]["roll"][0]["note"].get<std::string>().find("undefined"),
            std::string::npos);
}

// The command: the shipped example's ACAH roll behind its 0.03 s delay against the closed
// form written here (-atan2(2 zeta w_n w, w_n^2 - w^2) - w d = -135 deg, by bisection), the
// text output, and located errors.
TEST(HqCommand, ResponseTypeFileGivesTheCommandModelsBandwidthAndErrorsAreLocated) {
  const std::string example = tss_test::data_dir() + "/../examples/hq/acah_response_types.yaml";
  const auto json = tss_test::run("hq bo105_nonlinear --response-type '" + example + "' --json",
                                  "hq_json");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const auto j = nlohmann::json::parse(json.output);
  double lo = 0.1, hi = 50.0;
  for (int i = 0; i < 200; ++i) {
    const double w = 0.5 * (lo + hi);
    const double phase = -std::atan2(2.0 * 0.707 * 4.0 * w, 16.0 - w * w) - w * 0.03;
    (phase > -0.75 * std::numbers::pi ? lo : hi) = w;
  }
  EXPECT_NEAR(j["bandwidth"]["roll"]["omega_bw_rad_s"].get<double>() / lo, 1.0, 1e-6);
  EXPECT_EQ(j["equivalent_delay_s"], 0.03);
  EXPECT_NEAR(j["heave"]["T_hdot_eq_s"].get<double>(), 2.5, 1e-4);
  EXPECT_NEAR(j["heave"]["tau_hdot_eq_s"].get<double>(), 0.03, 1e-4);

  const auto text = tss_test::run("hq bo105 --speed-kt 60 --equivalent-delay 0.1", "hq_text");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("attitude bandwidth and phase delay"), std::string::npos);
  EXPECT_NE(text.output.find("(60.0 kt)"), std::string::npos);

  const tss_test::fs::path bad = tss_test::fs::temp_directory_path() / "tss_hq_bad_response_type.yaml";
  std::ofstream(bad) << "response_type:\n  roll:\n    type: attitude\n"
                        "    natural_frequency_rad_s: 4\n    damping: 0\n";
  const auto error = tss_test::run("hq bo105 --response-type '" + bad.string() + "'", "hq_bad");
  EXPECT_EQ(error.exit_code, 2);
  EXPECT_NE(error.output.find(bad.string() + ":5"), std::string::npos) << error.output;
  EXPECT_NE(error.output.find("response_type.roll.damping"), std::string::npos) << error.output;
  EXPECT_EQ(tss_test::run("hq bo105 --speed 3 --speed-kt 6", "hq_usage").exit_code, 1);
  EXPECT_EQ(tss_test::run("hq no_such_model", "hq_model").exit_code, 2);
}

// Refining the frequency grid does not move the answers (the crossings are bisected to 1e-15;
// the grid only has to be fine enough to see each crossing).
TEST(HqReport, AnswersDoNotMoveWithTheFrequencyGrid) {
  tss::hq::SmallAmplitudeOptions coarse, fine;
  coarse.equivalent_delay_s = fine.equivalent_delay_s = 0.1;
  coarse.bandwidth.points_per_decade = 50;
  fine.bandwidth.points_per_decade = 800;
  const auto a = nlohmann::json::parse(tss::io::hq_report("lynx_nonlinear", 0.0, coarse).json);
  const auto b = nlohmann::json::parse(tss::io::hq_report("lynx_nonlinear", 0.0, fine).json);
  for (const char* axis : {"roll", "pitch", "yaw"})
    for (const char* key : {"omega_bw_rad_s", "omega_180_rad_s", "phase_delay_s"}) {
      SCOPED_TRACE(std::string(axis) + " " + key);
      ASSERT_FALSE(a["bandwidth"][axis][key].is_null());
      EXPECT_NEAR(a["bandwidth"][axis][key].get<double>(), b["bandwidth"][axis][key].get<double>(),
                  1e-9);
    }
}

}  // namespace
