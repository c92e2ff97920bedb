#pragma once
// The JSBSim page's tools take the command's --set overrides as bare KEY=VALUE arguments.
#include <optional>
#include <string>

#include "tss/io/maneuver_file.hpp"

namespace tss::jsbsim_tools {

// KEY=VALUE as an override, or nothing when the argument has no '='.
inline std::optional<io::Override> override_of(const std::string& argument) {
  const auto eq = argument.find('=');
  if (eq == std::string::npos) return std::nullopt;
  return io::Override{argument.substr(0, eq), argument.substr(eq + 1)};
}

}  // namespace tss::jsbsim_tools
