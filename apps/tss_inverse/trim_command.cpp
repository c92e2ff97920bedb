#include "trim_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>

#include "number_checks.hpp"
#include "tss/core/units.hpp"
#include "tss/environment/air_field.hpp"
#include "tss/io/trim_report.hpp"
#include "tss/model/linearize.hpp"
#include "tss/model/trim.hpp"
#include "tss/models/compiled_models.hpp"
#include "tss/sim/forward_simulation.hpp"

namespace tss::app {

namespace {

struct TrimSettings {
  double speed_mps = 0.0;
  double duration_s = 30.0;
  bool json = false;
  env::Environment environment;  // --environment FILE; calm ISA sea level by default
};

// The text form of the trim report (io::trim_report), then the trim flown open loop.
template <typename Model>
int report_and_fly(const Model& m, const io::JsonReport& report, const TrimSettings& s) {
  const auto j = nlohmann::json::parse(report.json);
  std::printf("%s, %.2f m/s: trim %s after %d Newton iterations, residual %.1e\n", m.name().c_str(),
              s.speed_mps, j["status"].get<std::string>().c_str(), j["iterations"].get<int>(),
              j["residual"].get<double>());
  const auto& a = j["attitude_deg"];
  std::printf("  attitude  phi %.3f deg  theta %.3f deg  psi %.3f deg\n", a["phi"].get<double>(),
              a["theta"].get<double>(), a["psi"].get<double>());
  for (int i = 0; i < core::kControlSize; ++i) {
    const auto& c = j["controls"][std::string(core::kControlNames[i])];
    const std::string name(core::kControlNames[i]);
    if (c.contains("deg")) {
      std::printf("  %-8s %8.4f rad (%7.3f deg, %+.3f of range)\n", name.c_str(),
                  c["rad"].get<double>(), c["deg"].get<double>(), c["fraction"].get<double>());
    } else {  // a simulator's normalised input: no angle to print
      std::printf("  %-8s %8.4f %s (%+.3f of range)\n", name.c_str(), c["value"].get<double>(),
                  c["unit"].get<std::string>().c_str(), c["fraction"].get<double>());
    }
  }
  if (j.contains("rotor")) {
    const auto& r = j["rotor"];
    std::printf(
        "  rotor     power %.1f kW (main %.1f, tail %.1f), lambda_i0 %.5f, beta_0 %.3f deg, "
        "beta_1c %.3f deg, beta_1s %.3f deg\n",
        r["total_power_kW"].get<double>(), r["main_rotor_power_kW"].get<double>(),
        r["tail_rotor_power_kW"].get<double>(), r["inflow_lambda_i0"].get<double>(),
        r["flapping_deg"]["beta_0"].get<double>(), r["flapping_deg"]["beta_1c"].get<double>(),
        r["flapping_deg"]["beta_1s"].get<double>());
  }
  if (j.contains("power")) {  // the model file's power section
    const auto& p = j["power"];
    std::printf("  engines   power %.1f kW, main-rotor torque %.2f kN m",
                p["engine_power_kW"].get<double>(), p["main_rotor_torque_kNm"].get<double>());
    if (p.contains("available_kW"))
      std::printf(", available %.1f kW (margin %.1f kW)", p["available_kW"].get<double>(),
                  p["margin_kW"].get<double>());
    if (p.contains("torque_limit_kNm"))
      std::printf(", torque limit %.2f kN m", p["torque_limit_kNm"].get<double>());
    std::printf("\n");
  }
  std::printf("  poles:");
  for (const auto& p : j["poles"])
    std::printf(" %.4f%+.4fi", p[0].get<double>(), p[1].get<double>());
  std::printf("\n");
  if (!report.converged) return 3;

  model::TrimRequest request{.speed_mps = s.speed_mps};
  const bool calm = s.environment.is_calm_standard();
  if (!calm) request.air = env::steady_air_at(s.environment, core::Vector3<double>::Zero());
  if (request.airspeed_mps() < 1.0) request.condition = core::ExtraCondition::kHeading;
  const auto t = model::trim(m, request);  // the state the report's numbers came from
  // Flown in the environment's steady air (gusts and turbulence are not part of a trim).
  env::Environment steady = s.environment;
  steady.wind.gusts.clear();
  steady.wind.turbulence.reset();
  const std::optional<env::AirField> air =
      calm ? std::nullopt
           : std::optional<env::AirField>(std::in_place, steady, s.duration_s, 0.0, 0.0);
  sim::SimulationOptions options;
  options.air = air ? &*air : nullptr;
  const auto run =
      sim::simulate(m, t.state, sim::ConstantControl{t.control}, 0.0, s.duration_s, options);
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
  app.add_option("--speed", s.speed_mps,
                 "ground speed, m/s (the airspeed in calm air; default 60 kt)")
      ->check(non_negative());
  app.add_option("--duration", s.duration_s, "open-loop flight time, s")
      ->check(positive());
  app.add_flag("--interpolate", interpolate,
               "linear models: interpolate the tables instead of the nearest speed");
  app.add_flag("--json", s.json, "machine-readable output");
  std::string environment_file;
  app.add_option("--environment", environment_file,
                 "trim in the steady air of this YAML file's environment section (a maneuver "
                 "file, say): atmosphere, wind, ground");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  try {
    const io::ModelSource source =
        io::load_named_model(model_file.empty() ? model_name : model_file);
    const auto selection =
        interpolate ? model::ConditionSelection::kInterpolate : model::ConditionSelection::kNearest;
    std::optional<io::EnvironmentFile> file;
    if (!environment_file.empty()) file = io::read_environment_file(environment_file);
    if (file) s.environment = file->environment;
    const io::JsonReport report = io::located_at_file(file ? &*file : nullptr, [&] {
      return io::trim_report(source, s.speed_mps, selection, s.environment);
    });
    if (s.json) {
      std::printf("%s\n", report.json.c_str());
      return report.converged ? 0 : 3;
    }
    const io::AnyModel m = io::make_any_model(source, s.speed_mps, selection);
    return std::visit([&](const auto& model) { return report_and_fly(model, report, s); }, m);
  } catch (const std::exception& e) {  // io::InputError included: its what() is FILE:LINE: ...
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}

}  // namespace tss::app
