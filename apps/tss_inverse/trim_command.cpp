#include "trim_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "model_argument.hpp"
#include "tss/core/units.hpp"
#include "tss/model/linearize.hpp"
#include "tss/model/trim.hpp"
#include "tss/sim/forward_simulation.hpp"

namespace tss::app {

namespace {

struct TrimSettings {
  double speed_mps = 0.0;
  double duration_s = 30.0;
  bool json = false;
};

// What only the nonlinear model knows about its trim: rotor power, inflow, flapping.
template <typename Model>
void add_rotor_state(const Model&, const model::StateOf<Model>&, const core::Control&,
                     nlohmann::json&) {}
template <model::helisim::InflowKind K>
void add_rotor_state(const model::helisim::HelisimModel<K>& m,
                     const model::StateOf<model::helisim::HelisimModel<K>>& x,
                     const core::Control& u, nlohmann::json& j) {
  const auto e = m.evaluate(x, u);
  j["rotor"] = {{"main_rotor_power_kW", e.main_rotor_power_W / 1000.0},
                {"tail_rotor_power_kW", e.tail_rotor_power_W / 1000.0},
                {"total_power_kW", (e.main_rotor_power_W + e.tail_rotor_power_W) / 1000.0},
                {"thrust_coefficient", e.disc.C_T},
                {"inflow_lambda_i0", e.disc.lambda_i0},
                {"inflow_gradient_kx", e.disc.k_x},
                {"tail_rotor_inflow_lambda_i", e.tail_rotor_lambda_i},
                {"flapping_deg",
                 {{"beta_0", core::rad_to_deg(e.flapping_shaft(0))},
                  {"beta_1c", core::rad_to_deg(e.flapping_shaft(1))},
                  {"beta_1s", core::rad_to_deg(e.flapping_shaft(2))}}}};
}

template <typename Model>
int trim_and_report(const Model& m, const TrimSettings& s) {
  model::TrimRequest request{.speed_mps = s.speed_mps};
  if (s.speed_mps < 1.0) request.condition = core::ExtraCondition::kHeading;
  const auto t = model::trim(m, request);
  const bool converged = t.status == core::SolverStatus::kConverged;
  const auto poles = model::eigenvalues(model::linearize(m, t.state, t.control).A);
  if (s.json) {
    nlohmann::json j;
    j["model"] = m.name();
    j["speed_mps"] = s.speed_mps;
    j["status"] = std::string(core::to_string(t.status));
    j["iterations"] = t.iterations;
    j["residual"] = t.residual_norm;
    j["attitude_deg"] = {{"phi", core::rad_to_deg(t.state(core::kPhi))},
                         {"theta", core::rad_to_deg(t.state(core::kTheta))},
                         {"psi", core::rad_to_deg(t.state(core::kPsi))}};
    for (int i = 0; i < core::kControlSize; ++i) {
      j["controls"][std::string(core::kControlNames[i])] = {
          {"rad", t.control(i)},
          {"deg", core::rad_to_deg(t.control(i))},
          {"fraction", m.limits().fraction(i, t.control(i))}};
    }
    for (int i = 0; i < poles.size(); ++i) j["poles"].push_back({poles(i).real(), poles(i).imag()});
    if (converged) add_rotor_state(m, t.state, t.control, j);
    std::printf("%s\n", j.dump(2).c_str());
    return converged ? 0 : 3;
  }
  std::printf("%s, %.2f m/s: trim %s after %d Newton iterations, residual %.1e\n", m.name().c_str(),
              s.speed_mps, std::string(core::to_string(t.status)).c_str(), t.iterations,
              t.residual_norm);
  std::printf("  attitude  phi %.3f deg  theta %.3f deg  psi %.3f deg\n",
              core::rad_to_deg(t.state(core::kPhi)), core::rad_to_deg(t.state(core::kTheta)),
              core::rad_to_deg(t.state(core::kPsi)));
  for (int i = 0; i < core::kControlSize; ++i) {
    std::printf("  %-8s %8.4f rad (%7.3f deg, %+.3f of range)\n",
                std::string(core::kControlNames[i]).c_str(), t.control(i),
                core::rad_to_deg(t.control(i)), m.limits().fraction(i, t.control(i)));
  }
  if (converged) {
    nlohmann::json rotor;
    add_rotor_state(m, t.state, t.control, rotor);
    if (rotor.contains("rotor")) {
      const auto& r = rotor["rotor"];
      std::printf(
          "  rotor     power %.1f kW (main %.1f, tail %.1f), lambda_i0 %.5f, beta_0 %.3f deg, "
          "beta_1c %.3f deg, beta_1s %.3f deg\n",
          r["total_power_kW"].get<double>(), r["main_rotor_power_kW"].get<double>(),
          r["tail_rotor_power_kW"].get<double>(), r["inflow_lambda_i0"].get<double>(),
          r["flapping_deg"]["beta_0"].get<double>(), r["flapping_deg"]["beta_1c"].get<double>(),
          r["flapping_deg"]["beta_1s"].get<double>());
    }
  }
  std::printf("  poles:");
  for (int i = 0; i < poles.size(); ++i)
    std::printf(" %.4f%+.4fi", poles(i).real(), poles(i).imag());
  std::printf("\n");
  if (!converged) return 3;

  const auto run = sim::simulate(m, t.state, sim::ConstantControl{t.control}, 0.0, s.duration_s);
  const core::Vector3<double> expected =
      core::position_I(t.state) + s.duration_s * core::velocity_I(t.state);
  std::printf("  open-loop RK4 flight of %.1f s (%llu derivative evaluations): drift %.2e m\n",
              s.duration_s, static_cast<unsigned long long>(run.rhs_evaluations),
              (core::position_I(run.state.back()) - expected).norm());
  return run.ok ? 0 : 3;
}

}  // namespace

int trim_command(int argc, char** argv) {
  CLI::App app{"Trim a helicopter in level flight and fly the trim open loop", "tss_inverse trim"};
  std::string model_name = "bo105", model_file;
  TrimSettings s;
  s.speed_mps = core::knots_to_mps(60.0);
  bool interpolate = false;
  app.add_option("--model", model_name, "built-in model: " + io::builtin_model_list());
  app.add_option("--model-file", model_file, "model file, linear or nonlinear (overrides --model)");
  app.add_option("--speed", s.speed_mps, "airspeed, m/s (default 60 kt)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--duration", s.duration_s, "open-loop flight time, s")
      ->check(CLI::PositiveNumber);
  app.add_flag("--interpolate", interpolate,
               "linear models: interpolate the tables instead of the nearest speed");
  app.add_flag("--json", s.json, "machine-readable output");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  try {
    const io::ModelSource source =
        load_model_argument(model_file.empty() ? model_name : model_file);
    const auto selection =
        interpolate ? model::ConditionSelection::kInterpolate : model::ConditionSelection::kNearest;
    const io::AnyModel m = io::make_any_model(source, s.speed_mps, selection);
    return std::visit([&](const auto& model) { return trim_and_report(model, s); }, m);
  } catch (const std::exception& e) {  // io::InputError included: its what() is FILE:LINE: ...
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}

}  // namespace tss::app
