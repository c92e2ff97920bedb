// tss_inverse: inverse simulation of rotorcraft maneuvers.
//   tss_inverse [run] MANEUVER.yaml [-o OUT.csv] [--method tss] [--report R.json] [--quiet]
//   tss_inverse trim [--model NAME | --model-file F] [--speed V] [--duration T] [--json]
//   tss_inverse analyze MODEL_OR_MANEUVER [--speed V] [--heading] [--json]
//   tss_inverse validate NONLINEAR_MODEL [--tables LINEAR] [--flight-test FILE]
//   tss_inverse kinds [--markdown]
//   tss_inverse mte MANEUVER.yaml [--min-time] [--tolerance R] [--json]
//   tss_inverse hq MODEL [--speed V] [--response-type FILE] [--equivalent-delay S] [--json]
#include <CLI/CLI.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "analyze_command.hpp"
#include "hq_command.hpp"
#include "kinds_command.hpp"
#include "mte_command.hpp"
#include "run_command.hpp"
#include "trim_command.hpp"
#include "validate_command.hpp"

namespace {

using Command = int (*)(int, char**);

struct Subcommand {
  const char* name;
  const char* description;
  Command command;
};

const Subcommand kSubcommands[] = {
    {"run", "fly a maneuver file (the default: `tss_inverse FILE` is `tss_inverse run FILE`)",
     tss::app::run_command},
    {"trim", "trim a helicopter in level flight and fly the trim open loop",
     tss::app::trim_command},
    {"analyze", "poles and transmission zeros at trim", tss::app::analyze_command},
    {"validate", "a nonlinear model beside published tables and flight test",
     tss::app::validate_command},
    {"kinds", "the built-in maneuver kinds and their parameters", tss::app::kinds_command},
    {"mte", "an ADS-33 course's assessment, or its agility boundary (--min-time)",
     tss::app::mte_command},
    {"hq", "ADS-33's small-amplitude criteria at trim (bandwidth, phase delay, heave)",
     tss::app::hq_command},
};

// The subcommand's own parser sees "tss_inverse NAME" and what follows, as if run alone.
int run_subcommand(const Subcommand& s, const std::vector<std::string>& rest) {
  std::string program = std::string("tss_inverse ") + s.name;
  std::vector<std::string> words = rest;
  std::vector<char*> argv = {program.data()};
  for (auto& w : words) argv.push_back(w.data());
  return s.command(static_cast<int>(argv.size()), argv.data());
}

}  // namespace

int main(int argc, char** argv) {
  // The bare form: anything but a subcommand name or the top-level help is a run.
  const std::string_view first = argc > 1 ? argv[1] : "";
  bool named = first == "-h" || first == "--help";
  for (const auto& s : kSubcommands) named = named || first == s.name;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!named && argc > 1) args.insert(args.begin(), "run");

  CLI::App app{"Inverse simulation of rotorcraft maneuvers: which controls fly this path",
               "tss_inverse"};
  app.require_subcommand(1);
  app.footer(
      "Each subcommand has its own --help. `tss_inverse FILE ...` is `tss_inverse run FILE ...`.");
  int exit_code = 0;
  for (const auto& s : kSubcommands) {
    CLI::App* sub = app.add_subcommand(s.name, s.description);
    sub->prefix_command();  // its options are its own parser's (run_subcommand)
    sub->set_help_flag();   // so is its --help
    sub->callback([&exit_code, &s, sub] { exit_code = run_subcommand(s, sub->remaining()); });
  }
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them so
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  return exit_code;
}
