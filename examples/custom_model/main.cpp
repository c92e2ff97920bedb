// Plug in your own model: the Bo-105 at 60 kt flown through first-order actuators (four
// internal states beyond the 12 rigid-body ones), on the shipped hurdle-hop, through the one
// entry point tss::inverse::solve. Prints the command's summary line; exit 0 when the run is
// ok and within 1 m of the path.
#include <cstdio>
#include <ctime>
#include <tss/inverse/solve.hpp>
#include <tss/inverse/summary.hpp>
#include <tss/trajectory/maneuvers.hpp>

#include "actuator_lag_model.hpp"
#include "bo105_60kt.hpp"

int main() {
  using namespace tss;
  // ASSUMPTION (no source for the Bo-105): 0.05 s actuator time constants, a 20 rad/s
  // bandwidth typical of helicopter flight-control hydraulics.
  const custom::ActuatorLagModel model(custom::bo105_at_60_knots(), core::Control::Constant(0.05));

  // data/maneuvers/hurdle_hop.yaml: a 40 m hop over 20 s at 30 m/s, zero sideslip, the
  // paper's steps (Delta_t 0.25 s, N = 4, delta_eta 1/32 s), drift-corrected scheme.
  const auto desired = trajectory::make_trajectory(trajectory::HurdleHop{});
  const inverse::Constraint zero_sideslip{core::ExtraCondition::kSideslip, 0.0};
  inverse::SolveOptions options;  // the defaults are the paper's settings

  const std::clock_t c0 = std::clock();
  const inverse::InverseResult result = inverse::solve(model, *desired, zero_sideslip, options);
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;

  std::printf("%s\n", inverse::summary_line(result, "hurdle-hop",
                                            "MBB Bo-105 (60 kt) with actuator lag", cpu)
                          .c_str());
  if (!result.ok()) std::printf("  %s\n", result.message.c_str());
  const bool within = result.metrics.max_position_error_m < 1.0;
  return result.ok() && within ? 0 : 1;
}
