#include "analyze_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>

#include "number_checks.hpp"
#include "tss/analysis/linear_analysis.hpp"
#include "tss/core/units.hpp"
#include "tss/io/trim_report.hpp"

namespace tss::app {

namespace {

void print_modes(const char* title, const nlohmann::json& modes) {
  std::printf("%s:\n", title);
  for (const auto& m : modes) {
    if (m["zero"].get<bool>()) {  // an integrator: no damping or period to speak of
      std::printf("  %10.4f %+10.4fi   (zero: |s| < %.0e)\n", 0.0, 0.0,
                  analysis::kZeroPoleMagnitude);
      continue;
    }
    std::printf("  %10.4f %+10.4fi   damping %7.3f", m["real"].get<double>(),
                m["imag"].get<double>(), m["damping"].get<double>());
    if (!m["period_s"].is_null()) std::printf("   period %7.2f s", m["period_s"].get<double>());
    std::printf("\n");
  }
}

}  // namespace

int analyze_command(int argc, char** argv) {
  CLI::App app{"Poles and transmission zeros at trim", "tss_inverse analyze"};
  std::string target;
  double speed_mps = -1.0;
  bool heading = false, json = false;
  app.add_option("model_or_maneuver", target, "built-in model name, model file or maneuver file")
      ->required();
  app.add_option("--speed", speed_mps,
                 "ground speed, m/s (the airspeed in calm air; default: the maneuver's initial "
                 "speed, or 60 kt)")
      ->check(non_negative());
  app.add_flag("--heading", heading,
               "outputs (R_N, R_E, R_D, psi) instead of (R_N, R_E, R_D, beta)");
  app.add_flag("--json", json, "machine-readable output");
  std::string environment_file;
  app.add_option("--environment", environment_file,
                 "trim in the steady air of this YAML file's environment section (default: the "
                 "maneuver's own)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  try {
    std::optional<io::EnvironmentFile> file;
    if (!environment_file.empty()) file = io::read_environment_file(environment_file);
    const io::JsonReport report = io::located_at_file(file ? &*file : nullptr, [&] {
      return io::analysis_report(target, speed_mps, heading,
                                 file ? file->environment : env::Environment{});
    });
    if (json) {
      std::printf("%s\n", report.json.c_str());
      return report.converged ? 0 : 3;
    }
    const auto j = nlohmann::json::parse(report.json);
    const auto& trim = j["trim"];
    std::printf("%s at %.2f m/s: trim %s (residual %.1e), phi %.3f deg, theta %.3f deg\n",
                j["model"].get<std::string>().c_str(), j["speed_mps"].get<double>(),
                trim["status"].get<std::string>().c_str(), trim["residual"].get<double>(),
                trim["phi_deg"].get<double>(), trim["theta_deg"].get<double>());
    print_modes("poles (linearisation)", j["poles"]);
    std::printf("outputs (%s)\n", j["outputs"].get<std::string>().c_str());
    print_modes("finite transmission zeros", j["transmission_zeros"]);
    return report.converged ? 0 : 3;
  } catch (const std::exception& e) {  // io::InputError included: its what() is FILE:LINE: ...
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}

}  // namespace tss::app
