#include "hq_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>

#include "exit_codes.hpp"
#include "hq_report_page.hpp"
#include "number_checks.hpp"
#include "tss/core/units.hpp"
#include "tss/io/hq_report.hpp"
#include "tss/io/response_type_file.hpp"
#include "tss/io/trim_report.hpp"

namespace tss::app {

namespace {

std::string value_text(const nlohmann::json& v, const char* format) {
  if (v.is_null()) return "undefined";
  char text[64];
  std::snprintf(text, sizeof text, format, v.get<double>());
  return text;
}

void print_axis(const char* name, const nlohmann::json& a) {
  std::printf("  %-5s %-30s bw %s (gain %s, phase %s)  omega_180 %s  tau_p %s\n", name,
              a["response"].get<std::string>().c_str(),
              value_text(a["omega_bw_rad_s"], "%.3f rad/s").c_str(),
              value_text(a["omega_bw_gain_rad_s"], "%.3f").c_str(),
              value_text(a["omega_bw_phase_rad_s"], "%.3f").c_str(),
              value_text(a["omega_180_rad_s"], "%.3f rad/s").c_str(),
              value_text(a["phase_delay_s"], "%.4f s").c_str());
  if (a.contains("undefined_because"))
    std::printf("        (%s)\n", a["undefined_because"].get<std::string>().c_str());
}

void print_levels(const nlohmann::json& l) {
  std::printf("predicted Levels (%s; boundary confidence H/M/L, not certification data):\n",
              l["boundaries"].get<std::string>().c_str());
  for (const char* axis : {"roll", "pitch", "yaw", "heave"}) {
    for (const auto& e : l[axis]) {
      const std::string level = e["level"].is_null() ? "none" : std::to_string(e["level"].get<int>());
      std::printf("  %-5s %-32s Level %s (mark %s)%s%s\n", axis,
                  e["mte_category"].get<std::string>().c_str(), level.c_str(),
                  e["mark"].get<std::string>().c_str(), e.contains("note") ? ": " : "",
                  e.value("note", std::string()).c_str());
    }
  }
}

void print_sweep(const nlohmann::json& s) {
  if (s.contains("message")) {
    std::printf("sweep: %s\n", s["message"].get<std::string>().c_str());
    return;
  }
  std::printf("sweep (%.0f s, %.3g-%.3g rad/s) beside the linearisation, %.3g-%.3g rad/s where "
              "the coherence is at least %.2f:\n",
              s["duration_s"].get<double>(), s["omega_rad_s"][0].get<double>(),
              s["omega_rad_s"][1].get<double>(), s["compare_band_rad_s"][0].get<double>(),
              s["compare_band_rad_s"][1].get<double>(), s["coherence_needed"].get<double>());
  for (const char* axis : {"roll", "pitch", "yaw"}) {
    const auto& a = s[axis];
    if (a.contains("message")) {
      std::printf("  %-5s %s\n", axis, a["message"].get<std::string>().c_str());
      continue;
    }
    std::printf("  %-5s %d points: gain within %s dB, phase within %s deg\n", axis,
                a["compared_points"].get<int>(),
                value_text(a["largest_gain_difference_dB"], "%.2f").c_str(),
                value_text(a["largest_phase_difference_deg"], "%.2f").c_str());
  }
  std::printf("  (attitudes within %.3f deg of trim in every sweep)\n",
              s["largest_attitude_excursion_deg"].get<double>());
}

}  // namespace

int hq_command(int argc, char** argv) {
  CLI::App app{"ADS-33's small-amplitude criteria at trim: attitude bandwidth and phase delay, "
               "the heave fit, the couplings",
               "tss_inverse hq"};
  std::string model, response_type_file, environment_file, boundaries_file;
  double speed_mps = 0.0, speed_kt = -1.0, delay_s = -1.0, floor_rad_s = -1.0;
  bool json = false, sweep = false;
  double sweep_duration_s = 120.0;
  app.add_option("model", model, "built-in model name or model file")->required();
  auto* speed = app.add_option("--speed", speed_mps, "ground speed, m/s (default 0: hover)")
                    ->check(non_negative());
  app.add_option("--speed-kt", speed_kt, "ground speed, knots")
      ->check(non_negative())
      ->excludes(speed);
  app.add_option("--response-type", response_type_file,
                 "a YAML file with a response_type section: the command model per axis");
  app.add_option("--equivalent-delay", delay_s,
                 "delay of actuators and rotor added to every axis, s (default 0, or the "
                 "response-type file's)")
      ->check(non_negative());
  app.add_option("--search-floor", floor_rad_s,
                 "lowest frequency searched for phase crossings, rad/s (default 0.01)")
      ->check(positive());
  app.add_option("--environment", environment_file,
                 "trim in the steady air of this YAML file's environment section");
  app.add_option("--boundaries", boundaries_file,
                 "a Level boundaries file (default: the shipped data/hq/ads33e_small_amplitude.yaml)");
  app.add_flag("--sweep", sweep,
               "also identify each axis's response from a simulated frequency sweep of the "
               "model and compare it with the linearisation's");
  app.add_option("--sweep-duration", sweep_duration_s, "the sweep's length, s (default 120)")
      ->check(positive());
  app.add_flag("--json", json, "machine-readable output");
  std::string report_dir;
  app.add_option("--report-dir", report_dir,
                 "write the HQ report page here (index.md, index.html, PNG figures: the bare "
                 "airframe and the response type, the charts, Bode plots, the ADS-33 courses; "
                 "drawn by the Python package, docs/hq.md)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kUsage;
  }
  if (!report_dir.empty()) {
    if (!environment_file.empty() || json || floor_rad_s > 0.0) {
      std::fprintf(stderr, "error: --report-dir: takes no --environment, --json or "
                           "--search-floor (the report is of calm ISA sea-level air)\n");
      return kInvalidInput;
    }
    HqReportRequest request{model, report_dir, response_type_file, boundaries_file, {}, {}, true};
    if (speed_kt >= 0.0) request.speed_kt = speed_kt;
    if (speed_mps > 0.0) request.speed_kt = speed_mps / core::knots_to_mps(1.0);
    if (delay_s >= 0.0) request.equivalent_delay_s = delay_s;
    return hq_report_page(request);
  }
  try {
    hq::SmallAmplitudeOptions options;
    if (!response_type_file.empty()) {
      const io::ResponseTypeSection s = io::load_response_type_file(response_type_file);
      options.response_types = s.types;
      if (s.equivalent_delay_s) options.equivalent_delay_s = *s.equivalent_delay_s;
    }
    if (delay_s >= 0.0) options.equivalent_delay_s = delay_s;
    if (floor_rad_s > 0.0) options.bandwidth.search_floor_rad_s = floor_rad_s;
    if (speed_kt >= 0.0) speed_mps = core::knots_to_mps(speed_kt);
    std::optional<io::EnvironmentFile> file;
    if (!environment_file.empty()) file = io::read_environment_file(environment_file);
    std::optional<hq::SweepOptions> sweep_options;
    if (sweep) {
      sweep_options.emplace();
      sweep_options->duration_s = sweep_duration_s;
    }
    const io::JsonReport report = io::located_at_file(file ? &*file : nullptr, [&] {
      return io::hq_report(model, speed_mps, options, file ? file->environment : env::Environment{},
                           sweep_options, boundaries_file);
    });
    if (json) {
      std::printf("%s\n", report.json.c_str());
      return report.converged ? kOk : kInverseFailed;
    }
    const auto j = nlohmann::json::parse(report.json);
    const auto& trim = j["trim"];
    std::printf("%s at %.2f m/s (%.1f kt): trim %s", j["model"].get<std::string>().c_str(),
                j["speed_mps"].get<double>(), j["speed_kt"].get<double>(),
                trim["status"].get<std::string>().c_str());
    if (!j.contains("bandwidth")) {
      std::printf(": %s\n", trim.value("message", std::string()).c_str());
      return kInverseFailed;
    }
    std::printf(", equivalent delay %.3f s, crossings searched above %.3g rad/s\n",
                j["equivalent_delay_s"].get<double>(), j["search_floor_rad_s"].get<double>());
    std::printf("attitude bandwidth and phase delay:\n");
    for (const char* axis : {"roll", "pitch", "yaw"}) print_axis(axis, j["bandwidth"][axis]);
    const auto& h = j["heave"];
    std::printf("heave (%s, first-order fit over %.0f s): T_hdot_eq %.3f s, tau_hdot_eq %.3f s\n",
                h["response"].get<std::string>().c_str(), h["fit_duration_s"].get<double>(),
                h["T_hdot_eq_s"].get<double>(), h["tau_hdot_eq_s"].get<double>());
    const auto& c = j["coupling"];
    std::printf("coupling: pitch due to roll %s, roll due to pitch %s, yaw rate per collective "
                "at %.0f s %s\n",
                value_text(c["pitch_due_to_roll"], "%.3f").c_str(),
                value_text(c["roll_due_to_pitch"], "%.3f").c_str(),
                c["yaw_rate_time_s"].get<double>(),
                value_text(c["yaw_rate_per_collective_rad_s_per_control_unit"], "%.3f (rad/s) per control unit").c_str());
    if (c.contains("note")) std::printf("  (%s)\n", c["note"].get<std::string>().c_str());
    if (h.contains("note")) std::printf("  (heave: %s)\n", h["note"].get<std::string>().c_str());
    print_levels(j["levels"]);
    if (j.contains("sweep")) print_sweep(j["sweep"]);
    return report.converged ? kOk : kInverseFailed;
  } catch (const std::exception& e) {  // io::InputError included: its what() is FILE:LINE: ...
    std::fprintf(stderr, "error: %s\n", e.what());
    return kInvalidInput;
  }
}

}  // namespace tss::app
