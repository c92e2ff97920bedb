#include "kinds_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "tss/core/number_text.hpp"
#include "tss/trajectory/builtin_kinds.hpp"

namespace tss::app {

namespace {

std::string default_text(const trajectory::KindParameter& p) {
  if (!p.choices.empty()) return p.choices[static_cast<std::size_t>(p.default_value)];
  return core::number_text(p.default_value);
}

}  // namespace

int kinds_command(int argc, char** argv) {
  CLI::App app{"The built-in maneuver kinds and their parameters", "tss_inverse kinds"};
  bool markdown = false;
  app.add_flag("--markdown", markdown, "one Markdown table per kind");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  for (const auto& k : trajectory::builtin_kinds()) {
    if (markdown) {
      std::printf(
          "#### `kind: %s`\n\n%s.\n\n| key | unit | default | valid | meaning |\n"
          "|---|---|---|---|---|\n",
          k.name.c_str(), k.description.c_str());
      for (const auto& p : k.parameters) {
        std::printf("| `%s` | %s | %s | %s | %s |\n", p.key.c_str(),
                    p.unit.empty() ? "" : p.unit.c_str(), default_text(p).c_str(),
                    trajectory::valid_text(p).c_str(), p.description.c_str());
      }
      std::printf("\n");
      continue;
    }
    std::printf("%s: %s\n", k.name.c_str(), k.description.c_str());
    for (const auto& p : k.parameters) {
      std::printf("  %-16s %-4s default %-8s (%s) %s\n", p.key.c_str(), p.unit.c_str(),
                  default_text(p).c_str(), trajectory::valid_text(p).c_str(),
                  p.description.c_str());
    }
  }
  return 0;
}

}  // namespace tss::app
