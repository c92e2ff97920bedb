#include "validate_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>

#include "tss/analysis/table_comparison.hpp"
#include "tss/analysis/trim_comparison.hpp"
#include "tss/io/flight_test_file.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/trim_report.hpp"
#include "tss/models/compiled_models.hpp"

namespace tss::app {

namespace {

constexpr double kDerivativeTarget = 0.20;  // issue 13: primary derivatives within 20%
constexpr double kModeTarget = 0.25;        // modes within 25% in frequency and damping
constexpr double kSpiralTarget = 0.03;      // spiral within 0.03 rad/s

struct Tally {
  int met = 0, total = 0;
  void count(bool ok) {
    met += ok;
    ++total;
  }
};

// With the model file's power section: the engines' power (induced-power factor and
// transmission losses, models/helisim/power.hpp) beside the flight test at its speeds.
template <typename Model>
void print_power(const Model& m, const std::vector<analysis::TrimCurve>& curves,
                 const std::vector<analysis::TrimPointCheck>& ideal) {
  if (!m.configuration().power) return;
  constexpr double kTarget = 0.15;  // the "within about 15 %"
  // The power curve only (the other quantities were trimmed for the table before), and the
  // ideal power of those same trims, in the same order.
  std::vector<analysis::TrimCurve> power_curve;
  for (const auto& c : curves)
    if (c.quantity == "power") power_curve.push_back(c);
  std::vector<double> ideal_kW;
  for (const auto& c : ideal)
    if (c.quantity == "power") ideal_kW.push_back(c.model);
  const auto engines = analysis::compare_trim<Model>(
      m, power_curve, [&](const model::StateOf<Model>& x, const core::Control& u) {
        return m.power_demand(x, u, nullptr)->engine_power_W / 1000.0;
      });
  std::printf("### Power beside the flight test\n\n");
  std::printf(
      "| speed (kt) | flight test (kW) | rotors, ideal (kW) | engines (kW) | engines / test "
      "| within 15 %% |\n");
  std::printf("|---:|---:|---:|---:|---:|:---:|\n");
  int met = 0, total = 0;
  for (std::size_t i = 0; i < engines.size() && i < ideal_kW.size(); ++i) {
    const auto& c = engines[i];
    if (!c.converged) continue;
    const double ratio = c.model / c.published;
    const bool within = std::abs(ratio - 1.0) <= kTarget;
    met += within;
    ++total;
    std::printf("| %.1f | %.1f | %.1f | %.1f | %.0f%% | %s |\n", c.speed_kt, c.published,
                ideal_kW[i], c.model, 100.0 * ratio, within ? "yes" : "**no**");
  }
  const auto& p = *m.configuration().power;
  std::printf(
      "\n%d of %d points within 15 %%. Engines: (1 + %.2f) (P_mr + (%.2f - 1) P_i) + (1 + %.2f) "
      "P_tr (the model file's power section).\n\n",
      met, total, p.main_rotor_transmission_loss, p.induced_power_factor,
      p.tail_rotor_transmission_loss);
}

template <typename Model>
void print_trim(const Model& m, const std::vector<analysis::TrimCurve>& curves, Tally& tally) {
  const auto checks = analysis::compare_trim<Model>(
      m, curves, [&](const model::StateOf<Model>& x, const core::Control& u) {
        const auto e = m.evaluate(x, u);
        return (e.main_rotor_power_W + e.tail_rotor_power_W) / 1000.0;
      });
  std::printf("### Level-flight trim beside the flight test\n\n");
  std::printf("| quantity | speed (kt) | flight test | model | model - test | target | met |\n");
  std::printf("|---|---:|---:|---:|---:|---:|:---:|\n");
  for (const auto& c : checks) {
    const bool target = c.tolerance > 0.0;
    if (target) tally.count(c.within() && c.converged);
    char tolerance[16] = "-";
    if (target) std::snprintf(tolerance, sizeof tolerance, "+-%.1f", c.tolerance);
    std::printf("| %s | %.1f | %.2f | %.2f | %+.2f | %s | %s |\n", c.quantity.c_str(), c.speed_kt,
                c.published, c.model, c.difference(), tolerance,
                !c.converged ? "trim failed"
                : !target    ? "-"
                : c.within() ? "yes"
                             : "**no**");
  }
  std::printf(
      "\nAngles in deg, power in kW (model: main + tail rotor, ideal; no transmission "
      "losses).\n\n");
  print_power(m, curves, checks);
}

template <typename Model>
void print_tables(const Model& m, const model::Helicopter& tables, Tally& derivatives,
                  Tally& modes) {
  std::printf("### Derivatives beside Padfield's Helisim tables (model / published, error)\n\n");
  std::vector<std::vector<analysis::ModeCheck>> all_modes;
  bool header = false;
  for (const auto& table : tables.tables) {
    model::TrimRequest request{.speed_mps = table.speed_mps};
    if (table.speed_mps < 1.0) request.condition = core::ExtraCondition::kHeading;
    const auto t = model::trim(m, request);
    const auto lin = model::linearize_body_axes(m, t.state, t.control);
    const auto checks = analysis::primary_derivatives(lin, table);
    if (!header) {
      std::printf("| speed (kt) |");
      for (const auto& c : checks) std::printf(" %s |", c.name.c_str());
      std::printf("\n|---:|");
      for (std::size_t i = 0; i < checks.size(); ++i) std::printf("---:|");
      std::printf("\n");
      header = true;
    }
    std::printf("| %.0f |", core::mps_to_knots(table.speed_mps));
    for (const auto& c : checks) {
      const bool ok = std::abs(c.relative_error()) <= kDerivativeTarget;
      derivatives.count(ok);
      std::printf(" %.4g / %.4g (%s%+.0f%%%s) |", c.model, c.published, ok ? "" : "**",
                  100.0 * c.relative_error(), ok ? "" : "**");
    }
    std::printf("\n");
    all_modes.push_back(analysis::compare_modes(lin.A, table.A));
  }
  std::printf("\nTarget: within %.0f%%; misses in bold.\n\n", 100.0 * kDerivativeTarget);
  std::printf("### Modes beside the published tables' modes\n\n");
  std::printf(
      "| speed (kt) | mode | model | published | frequency error | damping model / "
      "published | met |\n|---:|---|---|---|---:|---|:---:|\n");
  for (std::size_t k = 0; k < all_modes.size(); ++k) {
    for (const auto& mc : all_modes[k]) {
      bool ok = false;
      if (mc.name == "spiral") {
        ok = std::abs(mc.model - mc.published) <= kSpiralTarget;
      } else {
        const double zeta_error =
            (mc.damping_model() - mc.damping_published()) / std::abs(mc.damping_published());
        ok = std::abs(mc.frequency_error()) <= kModeTarget && std::abs(zeta_error) <= kModeTarget;
      }
      modes.count(ok);
      std::printf("| %.0f | %s | %.3f%+.3fi | %.3f%+.3fi | %+.0f%% | %.3f / %.3f | %s |\n",
                  core::mps_to_knots(tables.tables[k].speed_mps), mc.name.c_str(), mc.model.real(),
                  mc.model.imag(), mc.published.real(), mc.published.imag(),
                  100.0 * mc.frequency_error(), mc.damping_model(), mc.damping_published(),
                  ok ? "yes" : "**no**");
    }
  }
  std::printf(
      "\nTargets: frequency |s| and damping ratio within %.0f%%; spiral within %.2f "
      "rad/s.\n\n",
      100.0 * kModeTarget, kSpiralTarget);
}

}  // namespace

int validate_command(int argc, char** argv) {
  CLI::App app{"A nonlinear model beside published tables and flight test", "tss_inverse validate"};
  std::string model_name, tables_name, flight_test_path, flight_test_key;
  app.add_option("model", model_name, "nonlinear built-in model or file")->required();
  app.add_option("--tables", tables_name,
                 "linear model with the published tables (default: the name without _nonlinear)");
  app.add_option(
      "--flight-test", flight_test_path,
      "trim curves file (default: share/tss_inverse/sources/helisim-configuration.yaml)");
  app.add_option("--flight-test-key", flight_test_key,
                 "helicopter block in that file (default: the tables' name)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  try {
    const io::ModelSource source = io::load_named_model(model_name);
    const auto* nonlinear = source.as<io::HelisimFile>();
    if (!nonlinear) {
      std::fprintf(stderr, "error: %s is not a nonlinear model\n", model_name.c_str());
      return 2;
    }
    if (tables_name.empty()) tables_name = model_name.substr(0, model_name.find("_nonlinear"));
    const io::ModelSource tables_source = io::load_named_model(tables_name);
    const auto* published = tables_source.as<model::Helicopter>();
    if (!published) {
      std::fprintf(stderr, "error: %s has no published tables (not a model of linear tables)\n",
                   tables_name.c_str());
      return 2;
    }
    const model::Helicopter& tables = *published;
    if (flight_test_key.empty()) flight_test_key = tables_name;
    if (flight_test_path.empty())
      flight_test_path = io::data_directory() + "/sources/helisim-configuration.yaml";
    const io::NonlinearModel m(nonlinear->configuration);
    std::printf("## %s beside %s\n\n", m.name().c_str(), tables.name.c_str());
    Tally trim, derivatives, modes;
    std::vector<analysis::TrimCurve> curves;
    try {
      curves = io::load_trim_flight_test(flight_test_path, flight_test_key);
    } catch (const io::InputError& e) {
      std::printf("(no flight-test trim: %s)\n\n", e.what());
    }
    if (!curves.empty()) print_trim(m, curves, trim);
    print_tables(m, tables, derivatives, modes);
    std::printf("Targets met: trim %d of %d, derivatives %d of %d, modes %d of %d.\n", trim.met,
                trim.total, derivatives.met, derivatives.total, modes.met, modes.total);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}

}  // namespace tss::app
