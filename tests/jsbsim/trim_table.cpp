// The AH-1S trimmed by the library beside the aircraft's own trim tables, as the markdown table
// of docs/jsbsim.md: build/jsbsim-release/tests/tss_jsbsim_trim_table (scripts/setup-jsbsim).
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
      "| tail rotor | largest difference (rad) |\n|---|---|---|---|---|---|---|---|---|\n");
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
    std::printf(" | %.1e |\n", largest);
  }
}
