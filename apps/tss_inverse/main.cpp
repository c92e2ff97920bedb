// tss_inverse: inverse simulation of rotorcraft maneuvers.
//   tss_inverse MANEUVER.yaml [-o OUT.csv] [--method tss] [--report R.json] [--quiet]
//   tss_inverse trim [--model NAME | --model-file F] [--speed V] [--duration T] [--json]
//   tss_inverse analyze MODEL_OR_MANEUVER [--speed V] [--heading] [--json]
//   tss_inverse validate NONLINEAR_MODEL [--tables LINEAR] [--flight-test FILE]
#include <string_view>

#include "analyze_command.hpp"
#include "run_command.hpp"
#include "trim_command.hpp"
#include "validate_command.hpp"

int main(int argc, char** argv) {
  const std::string_view first = argc > 1 ? argv[1] : "";
  if (first == "trim") return tss::app::trim_command(argc - 1, argv + 1);
  if (first == "validate") return tss::app::validate_command(argc - 1, argv + 1);
  if (first == "analyze") return tss::app::analyze_command(argc - 1, argv + 1);
  return tss::app::run_command(argc, argv);
}
