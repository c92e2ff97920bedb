#pragma once
// ADS-33's attitude bandwidth and phase delay of one axis, from its frequency response:
//   omega_180      the frequency where the phase is -180 deg;
//   omega_bw_phase where it is -135 deg (45 deg of phase margin);
//   omega_bw_gain  where the gain is 6 dB above its value at omega_180 (6 dB of gain margin),
//                  the highest such frequency below omega_180;
//   omega_bw       the lesser of the two for rate response types, the phase bandwidth for
//                  attitude-command types;
//   tau_p          -(phase(2 omega_180) + 180 deg) / (2 omega_180), the phase in rad.
// Which crossing counts (docs/hq.md): the highest. Bandwidth is the highest frequency at which
// the pilot can close the loop with 45 deg of phase margin and 6 dB of gain margin, so the
// crossings that count are those above which the phase stays below the level up to the search
// ceiling; lower ones, where the bare airframe's low-frequency modes (the unstable hover
// oscillation) swing the phase, do not. The phase is unwrapped continuously and pinned by a
// PhaseAnchor (frequency_response.hpp). What has no crossing between the search floor and
// ceiling is undefined (std::nullopt), with the reason in `undefined_because`.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>

#include "tss/hq/frequency_response.hpp"

namespace tss::hq {

enum class ResponseType { kRate, kAttitude };

struct BandwidthOptions {
  ResponseType response_type = ResponseType::kRate;
  double search_floor_rad_s = 0.01;  // the band searched for crossings
  double search_ceiling_rad_s = 100.0;
  int points_per_decade = 200;       // of the grid (the phase is followed on 4x as many)

  // nullptr when usable, else what is wrong.
  const char* check() const {
    if (!(search_floor_rad_s > 0.0) || !std::isfinite(search_floor_rad_s))
      return "search_floor_rad_s must be positive";
    if (!(search_ceiling_rad_s > search_floor_rad_s) || !std::isfinite(search_ceiling_rad_s))
      return "search_ceiling_rad_s must be finite and above search_floor_rad_s";
    if (points_per_decade < 10) return "points_per_decade must be at least 10";
    return nullptr;
  }
};

struct Bandwidth {
  std::optional<double> omega_bw_gain_rad_s;
  std::optional<double> omega_bw_phase_rad_s;
  std::optional<double> omega_bw_rad_s;
  std::optional<double> omega_180_rad_s;
  std::optional<double> phase_delay_s;
  std::optional<double> gain_at_omega_180_dB;
  // The phase is below -135 deg over the whole band searched: the phase bandwidth lies below
  // the search floor (an upper bound on it, which can still place it on a chart).
  bool phase_bandwidth_below_floor = false;
  std::string undefined_because;  // empty when every value is defined
};

namespace detail {

// The highest frequency on the grid at which the phase comes down through level_deg (above it
// just below, at or below it just above), refined by bisection on a log scale.
inline std::optional<double> highest_phase_crossing(const Response& h, const BodeData& d,
                                                    double level_deg) {
  // Above the crossing that counts the phase stays below the level up to the ceiling: with
  // the phase above it at the ceiling, every crossing is a low-frequency mode's.
  if (d.phase_deg.back() > level_deg) return std::nullopt;
  for (std::size_t i = d.omega_rad_s.size() - 1; i-- > 0;) {
    if (!(d.phase_deg[i] > level_deg && d.phase_deg[i + 1] <= level_deg)) continue;
    const double w0 = d.omega_rad_s[i], p0 = d.phase_deg[i];
    double a = w0, b = d.omega_rad_s[i + 1];
    for (int k = 0; k < 60; ++k) {  // to about 1e-15 relative
      const double m = std::sqrt(a * b);
      (continued_phase_deg(h, w0, p0, m, 1) > level_deg ? a : b) = m;
    }
    return std::sqrt(a * b);
  }
  return std::nullopt;
}

// The highest frequency in [omega_lo, omega_hi) at which the gain is level_dB, searched down
// from omega_hi (where the gain is below it).
inline std::optional<double> gain_crossing_below(const Response& h, double omega_lo,
                                                 double omega_hi, double level_dB,
                                                 int per_decade) {
  const double ratio = std::pow(10.0, 1.0 / per_decade);
  double w = omega_hi;
  while (w > omega_lo) {
    const double w_next = std::max(w / ratio, omega_lo);
    if (gain_dB(h(w_next)) >= level_dB) {
      double a = w_next, b = w;  // gain(a) >= level > gain(b)
      for (int i = 0; i < 60; ++i) {
        const double m = std::sqrt(a * b);
        (gain_dB(h(m)) >= level_dB ? a : b) = m;
      }
      return std::sqrt(a * b);
    }
    w = w_next;
  }
  return std::nullopt;
}

inline std::string no_crossing_reason(const BodeData& d, double level_deg) {
  std::size_t top = 0;  // where the phase is highest
  for (std::size_t i = 1; i < d.phase_deg.size(); ++i)
    if (d.phase_deg[i] > d.phase_deg[top]) top = i;
  char text[200];
  if (d.phase_deg[top] <= level_deg) {
    std::snprintf(text, sizeof text,
                  "the phase is below %.0f deg everywhere between %.3g and %.3g rad/s (at most "
                  "%.1f deg, at %.3g rad/s)",
                  level_deg, d.omega_rad_s.front(), d.omega_rad_s.back(), d.phase_deg[top],
                  d.omega_rad_s[top]);
  } else {
    std::snprintf(text, sizeof text,
                  "the phase is above %.0f deg at %.3g rad/s (%.1f deg): no crossing above which "
                  "it stays below",
                  level_deg, d.omega_rad_s.back(), d.phase_deg.back());
  }
  return text;
}

}  // namespace detail

// The bandwidths of h; anchor: where its phase is pinned (none: at the search floor, within
// 180 deg of -90 deg).
inline Bandwidth bandwidth(const Response& h, const BandwidthOptions& options = {},
                           std::optional<PhaseAnchor> anchor = {}) {
  Bandwidth r;
  const BodeData d = sample_bode(h, options.search_floor_rad_s, options.search_ceiling_rad_s,
                                 options.points_per_decade, anchor);
  auto because = [&r](const std::string& why) {
    r.undefined_because += (r.undefined_because.empty() ? "" : "; ") + why;
  };
  r.omega_bw_phase_rad_s = detail::highest_phase_crossing(h, d, -135.0);
  if (!r.omega_bw_phase_rad_s) {
    because(detail::no_crossing_reason(d, -135.0));
    r.phase_bandwidth_below_floor =
        *std::max_element(d.phase_deg.begin(), d.phase_deg.end()) <= -135.0;
  }
  r.omega_180_rad_s = detail::highest_phase_crossing(h, d, -180.0);
  if (r.omega_180_rad_s) {
    const double w180 = *r.omega_180_rad_s;
    r.gain_at_omega_180_dB = gain_dB(h(w180));
    r.omega_bw_gain_rad_s =
        detail::gain_crossing_below(h, options.search_floor_rad_s, w180,
                                    *r.gain_at_omega_180_dB + 6.0, options.points_per_decade);
    const double phase_2w = continued_phase_deg(h, w180, -180.0, 2.0 * w180, 800);
    r.phase_delay_s = -(phase_2w + 180.0) * std::numbers::pi / 180.0 / (2.0 * w180);
    if (!r.omega_bw_gain_rad_s)
      because("the gain is nowhere 6 dB above its value at omega_180 between the search floor "
              "and omega_180");
  } else {
    because(detail::no_crossing_reason(d, -180.0) +
            ": no omega_180, so no gain bandwidth and no phase delay");
  }
  if (options.response_type == ResponseType::kAttitude || !r.omega_bw_gain_rad_s) {
    // Attitude types: the phase bandwidth. A rate response without a gain bandwidth (no
    // omega_180: its gain margin is unlimited) is limited by its phase bandwidth alone.
    r.omega_bw_rad_s = r.omega_bw_phase_rad_s;
  } else if (r.omega_bw_phase_rad_s) {
    r.omega_bw_rad_s = std::min(*r.omega_bw_phase_rad_s, *r.omega_bw_gain_rad_s);
  }
  return r;
}

}  // namespace tss::hq
