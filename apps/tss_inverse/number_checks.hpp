#pragma once
// The checks of the command's numeric options, with messages that say what is wanted
// ("--duration: must be a number > 0, got 0"): CLI11's own range checks print their range up
// to 1.8e308, which reads as if 0 were allowed.
#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace tss::app {

namespace detail {
inline CLI::Validator finite_number_check(bool zero_allowed) {
  const std::string wanted = zero_allowed ? "a number >= 0" : "a number > 0";
  return CLI::Validator(
      [zero_allowed, wanted](std::string& text) -> std::string {
        double value = 0.0;
        const bool number = CLI::detail::lexical_cast(text, value) && std::isfinite(value);
        if (number && (zero_allowed ? value >= 0.0 : value > 0.0)) return "";
        return "must be " + wanted + ", got " + text;
      },
      zero_allowed ? "NUMBER >= 0" : "NUMBER > 0");
}
}  // namespace detail

inline CLI::Validator non_negative() { return detail::finite_number_check(true); }
inline CLI::Validator positive() { return detail::finite_number_check(false); }

}  // namespace tss::app
