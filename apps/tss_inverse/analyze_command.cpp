#include "analyze_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "model_argument.hpp"
#include "tss/analysis/linear_analysis.hpp"
#include "tss/core/units.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/model_file.hpp"

namespace tss::app {

namespace {

nlohmann::json modes_json(const std::vector<analysis::Mode>& modes) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& m : modes) {
    list.push_back({{"real", m.value.real()},
                    {"imag", m.value.imag()},
                    {"zero", m.is_zero},
                    {"damping", m.is_zero ? nlohmann::json(nullptr) : nlohmann::json(m.damping)},
                    {"frequency_rad_s", m.frequency_rad_s},
                    {"period_s", std::isinf(m.period_s) ? nlohmann::json(nullptr)
                                                        : nlohmann::json(m.period_s)}});
  }
  return list;
}

void print_modes(const char* title, const std::vector<analysis::Mode>& modes) {
  std::printf("%s:\n", title);
  for (const auto& m : modes) {
    if (m.is_zero) {  // an integrator: no damping or period to speak of
      std::printf("  %10.4f %+10.4fi   (zero: |s| < %.0e)\n", 0.0, 0.0,
                  analysis::kZeroPoleMagnitude);
      continue;
    }
    std::printf("  %10.4f %+10.4fi   damping %7.3f", m.value.real(), m.value.imag(), m.damping);
    if (!std::isinf(m.period_s)) std::printf("   period %7.2f s", m.period_s);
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
                 "airspeed, m/s (default: the maneuver's initial speed, or 60 kt)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--heading", heading,
               "outputs (R_N, R_E, R_D, psi) instead of (R_N, R_E, R_D, beta)");
  app.add_flag("--json", json, "machine-readable output");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  try {
    io::ModelSource source;
    double default_speed = core::knots_to_mps(60.0);
    if (is_builtin_name(target) || io::is_model_file(target) || io::is_helisim_file(target)) {
      source = load_model_argument(target);
    } else {
      const io::Maneuver m = io::load_maneuver_file(target);
      if (m.nonlinear)
        source.nonlinear = m.nonlinear;
      else
        source.linear = m.helicopter;
      default_speed = m.trajectory->at(0.0).velocity.norm();
      heading = heading || m.constraint.kind == inverse::ExtraCondition::kHeading;
    }
    const double V = speed_mps >= 0.0 ? speed_mps : default_speed;
    if (!heading && V < 1.0) heading = true;  // sideslip is undefined at hover
    const auto extra =
        heading ? inverse::ExtraCondition::kHeading : inverse::ExtraCondition::kSideslip;
    const io::AnyModel any = io::make_any_model(source, V);
    const auto a = std::visit(
        [&](const auto& model) {
          return analysis::analyze_trim(model, model::TrimRequest{.speed_mps = V}, extra);
        },
        any);
    const std::string& name = source.name();
    const char* outputs = heading ? "R_N, R_E, R_D, psi" : "R_N, R_E, R_D, beta";
    if (json) {
      nlohmann::json j;
      j["model"] = name;
      j["speed_mps"] = V;
      j["trim"] = {{"status", std::string(core::to_string(a.trim.status))},
                   {"residual", a.trim.residual_norm},
                   {"phi_deg", core::rad_to_deg(a.trim.state(core::kPhi))},
                   {"theta_deg", core::rad_to_deg(a.trim.state(core::kTheta))},
                   {"psi_deg", core::rad_to_deg(a.trim.state(core::kPsi))},
                   {"controls",
                    {a.trim.control(0), a.trim.control(1), a.trim.control(2), a.trim.control(3)}}};
      j["outputs"] = outputs;
      j["poles"] = modes_json(a.poles);
      j["transmission_zeros"] = modes_json(a.zeros);
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      std::printf("%s at %.2f m/s: trim %s (residual %.1e), phi %.3f deg, theta %.3f deg\n",
                  name.c_str(), V, std::string(core::to_string(a.trim.status)).c_str(),
                  a.trim.residual_norm, core::rad_to_deg(a.trim.state(core::kPhi)),
                  core::rad_to_deg(a.trim.state(core::kTheta)));
      print_modes("poles (linearisation)", a.poles);
      std::printf("outputs (%s)\n", outputs);
      print_modes("finite transmission zeros", a.zeros);
    }
    return a.trim.status == core::SolverStatus::kConverged ? 0 : 3;
  } catch (const std::exception& e) {  // io::InputError included: its what() is FILE:LINE: ...
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}

}  // namespace tss::app
