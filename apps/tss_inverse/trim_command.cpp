#include "trim_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>

#include "tss/core/units.hpp"
#include "tss/io/model_file.hpp"
#include "tss/model/linearize.hpp"
#include "tss/model/trim.hpp"
#include "tss/sim/forward_simulation.hpp"

namespace tss::app {

int trim_command(int argc, char** argv) {
  CLI::App app{"Trim a helicopter in level flight and fly the trim open loop", "tss_inverse trim"};
  std::string model_name = "bo105", model_file;
  double speed_mps = core::knots_to_mps(60.0), duration_s = 30.0;
  bool interpolate = false;
  app.add_option("--model", model_name, "built-in model: bo105, lynx, puma");
  app.add_option("--model-file", model_file, "model file (overrides --model)");
  app.add_option("--speed", speed_mps, "airspeed, m/s (default 60 kt)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--duration", duration_s, "open-loop flight time, s")->check(CLI::PositiveNumber);
  app.add_flag("--interpolate", interpolate, "interpolate the tables instead of the nearest speed");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  try {
    const model::Helicopter heli =
        model_file.empty() ? io::load_builtin_model(model_name) : io::load_model_file(model_file);
    const auto selection =
        interpolate ? model::ConditionSelection::kInterpolate : model::ConditionSelection::kNearest;
    const model::LinearAeroModel m = model::make_model(heli, speed_mps, selection);
    const model::TrimResult t = model::trim(m, model::TrimRequest{.speed_mps = speed_mps});
    std::printf(
        "%s, %.2f m/s (aerodynamics about %.2f m/s): trim %s after %d Newton iterations, "
        "residual %.1e\n",
        heli.name.c_str(), speed_mps, m.reference().speed_mps,
        std::string(core::to_string(t.status)).c_str(), t.iterations, t.residual_norm);
    std::printf("  attitude  phi %.3f deg  theta %.3f deg  psi %.3f deg\n",
                core::rad_to_deg(t.state(core::kPhi)), core::rad_to_deg(t.state(core::kTheta)),
                core::rad_to_deg(t.state(core::kPsi)));
    for (int i = 0; i < core::kControlSize; ++i) {
      std::printf("  %-8s %8.4f rad (%7.3f deg, %+.3f of range)\n",
                  std::string(core::kControlNames[i]).c_str(), t.control(i),
                  core::rad_to_deg(t.control(i)), m.limits().fraction(i, t.control(i)));
    }
    std::printf("  poles:");
    const auto poles = model::eigenvalues(model::linearize(m, t.state, t.control).A);
    for (int i = 0; i < poles.size(); ++i) {
      std::printf(" %.4f%+.4fi", poles(i).real(), poles(i).imag());
    }
    std::printf("\n");
    if (t.status != core::SolverStatus::kConverged) return 3;

    const auto run = sim::simulate(m, t.state, sim::ConstantControl{t.control}, 0.0, duration_s);
    const core::Vector3<double> expected =
        core::position_I(t.state) + duration_s * core::velocity_I(t.state);
    std::printf("  open-loop RK4 flight of %.1f s (%llu derivative evaluations): drift %.2e m\n",
                duration_s, static_cast<unsigned long long>(run.rhs_evaluations),
                (core::position_I(run.state.back()) - expected).norm());
    return run.ok ? 0 : 3;
  } catch (const std::exception& e) {  // io::InputError included: its what() is FILE:LINE: ...
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}

}  // namespace tss::app
