// The AH-1S trimmed by the library beside the aircraft's own trim tables, as the markdown table
// of docs/jsbsim.md: build/release/tests/tss_jsbsim_trim_table (scripts/setup-jsbsim).
// The last column is the engine's derivative at the tables' own point (their attitude, their
// trim commands as the pilot's inputs, level at the speed): how far it is from an equilibrium.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "tss/core/units.hpp"
#include "tss/models/compiled_models.hpp"
#include "tss/models/jsbsim/jsbsim_model.hpp"

using namespace tss;

int main() {
  model::jsbsim::JsbsimOptions options;
  options.root_dir = TSS_JSBSIM_DEFAULT_ROOT;
  const auto ah1s = model::jsbsim::make_jsbsim_model(options);
  std::printf(
      "| kt | trim | phi table / library (deg) | theta | lateral (rad) | longitudinal | collective "
      "| tail rotor | largest difference (rad) | the tables' point: largest acceleration "
      "(ft/s^2; rad/s^2) |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const double kt : {0.0, 20.0, 40.0, 60.0, 80.0, 100.0, 120.0, 140.0}) {
    const auto table = model::jsbsim::table_trim(options, kt);
    model::TrimRequest request{.speed_mps = core::knots_to_mps(kt)};
    if (kt < 2.0) request.condition = core::ExtraCondition::kHeading;
    const auto t = model::trim(ah1s, request);
    const auto rotor = model::jsbsim::rotor_controls_rad(options, t.state, t.control);
    double largest = std::max(std::abs(t.state(core::kPhi) - table.phi_rad),
                              std::abs(t.state(core::kTheta) - table.theta_rad));
    std::printf("| %.0f | %s, residual %.0e | %.3f / %.3f | %.3f / %.3f", kt,
                std::string(core::to_string(t.status)).c_str(), t.residual_norm,
                core::rad_to_deg(table.phi_rad), core::rad_to_deg(t.state(core::kPhi)),
                core::rad_to_deg(table.theta_rad), core::rad_to_deg(t.state(core::kTheta)));
    for (int i = 0; i < core::kControlSize; ++i) {
      std::printf(" | %.4f / %.4f", table.rotor_controls_rad(i), rotor(i));
      largest = std::max(largest, std::abs(rotor(i) - table.rotor_controls_rad(i)));
    }
    core::StateVector<double, 12> at_table = t.state;
    at_table(core::kPhi) = table.phi_rad;
    at_table(core::kTheta) = table.theta_rad;
    const auto x_dot = ah1s.derivative(at_table, table.controls);
    const double linear_ft_s2 = x_dot.segment<3>(core::kVN).cwiseAbs().maxCoeff() / 0.3048;  // ft
    const double angular_rad_s2 = x_dot.segment<3>(core::kP).cwiseAbs().maxCoeff();
    std::printf(" | %.1e | %.3f; %.1e |\n", largest, linear_ft_s2, angular_rad_s2);
  }
}
