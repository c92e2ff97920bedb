#pragma once
// The one-line summary of a run that the command prints (and a library user can print too).
#include <cmath>
#include <cstdio>
#include <string>

#include "tss/inverse/result.hpp"

namespace tss::inverse {

// "drift-corrected" or "paper" for the two-timescale method; "look-ahead" (LO) or "end of
// step" (integration) for the baselines.
inline const char* scheme_name(const InverseResult& r) {
  if (r.method == Method::kLo) return "look-ahead";
  if (r.method == Method::kIntegration) return "end of step";
  return r.tss() && !r.tss()->drift_correction ? "paper" : "drift-corrected";
}

// "ok", or the status name of a run that is not ok.
inline std::string status_name(const InverseResult& r) {
  return r.ok() ? "ok" : std::string(core::to_string(r.status));
}

// " (N intervals, first delta_C position at 3.250 s, back within 1 m 4.1 s after the last)".
inline std::string held_summary(const InverseResult& r) {
  const SaturationInterval* first = &r.saturations.front();
  for (const auto& s : r.saturations)
    if (s.start_s < first->start_s) first = &s;
  char text[256];
  std::snprintf(text, sizeof text, " (%zu interval%s, first %s %s at %.3f s", r.saturations.size(),
                r.saturations.size() == 1 ? "" : "s",
                std::string(core::kControlNames[first->control]).c_str(), to_string(first->kind),
                first->start_s);
  std::string out = text;
  if (std::isfinite(r.metrics.recovery_time_s)) {
    std::snprintf(text, sizeof text, "; within 1 m %.2f s after the last)",
                  r.metrics.recovery_time_s);
  } else {
    std::snprintf(text, sizeof text, "; not back within 1 m by the end)");
  }
  return out + text;
}

inline std::string summary_line(const InverseResult& r, const std::string& maneuver_name,
                                const std::string& model_name, double cpu_seconds) {
  char line[512];
  std::snprintf(
      line, sizeof line,
      "%s (%s) %s on %s: %s; CPU %.4f s, %llu derivative evaluations; position error max %.3f m, "
      "final %.3f m; saturated: %s",
      to_string(r.method), scheme_name(r), maneuver_name.c_str(), model_name.c_str(),
      status_name(r).c_str(), cpu_seconds, static_cast<unsigned long long>(r.stats.rhs_total()),
      r.metrics.max_position_error_m, r.metrics.final_position_error_m,
      r.failed_control >= 0   ? "yes"
      : r.saturations.empty() ? "no"
                              : "held");
  std::string text = line;
  if (!r.saturations.empty()) text += held_summary(r);
  return text;
}

}  // namespace tss::inverse
