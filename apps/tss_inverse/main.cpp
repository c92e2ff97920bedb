// tss_inverse: inverse simulation of rotorcraft maneuvers (see docs in README.md).
//   tss_inverse trim [--model NAME | --model-file F] [--speed V] [--duration T]
#include <cstdio>
#include <string>
#include <string_view>

#include "trim_command.hpp"

int main(int argc, char** argv) {
  const std::string_view first = argc > 1 ? argv[1] : "";
  if (first == "trim") return tss::app::trim_command(argc - 1, argv + 1);
  std::fprintf(stderr,
               "usage: tss_inverse trim [--model bo105|lynx|puma] [--speed M_S] [--duration S]\n");
  return 1;
}
