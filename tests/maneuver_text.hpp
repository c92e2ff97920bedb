#pragma once
// A valid maneuver file's text, and edits of it, for the tests of bad input (line numbers in
// those tests refer to this text).
#include <string>
#include <vector>

#include "tss/io/input_error.hpp"
#include "tss/io/maneuver_file.hpp"

namespace tss::test {

inline const char* kValidManeuver = R"(name: test
model:
  builtin: bo105
trajectory:
  kind: expression
  duration: 10
  speed: "30"
  east: "0"
  down: "-100"
solver:
  slow_step: 0.25
)";

// kValidManeuver with the first `from` replaced by `to`. A `from` that is not there gives text
// that is not valid YAML, so the test using it fails rather than testing the valid file.
inline std::string valid_maneuver_with(const std::string& from, const std::string& to) {
  std::string t = kValidManeuver;
  const auto at = t.find(from);
  return at == std::string::npos ? "replacement not found: " + from
                                 : t.replace(at, from.size(), to);
}

// The message of the InputError parsing `text` (as m.yaml, with overrides) gives, or "".
inline std::string parse_error_of(const std::string& text,
                                  const std::vector<io::Override>& overrides = {}) {
  try {
    io::parse_maneuver(text, "m.yaml", ".", overrides);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace tss::test
