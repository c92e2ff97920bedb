#pragma once
// Predicted Levels from boundary lines given as data (data/hq/ads33e_small_amplitude.yaml, or
// the user's file of the same schema): a chart has the line between Levels 1 and 2 and the one
// between 2 and 3, each a list of (x, y) points in order of non-decreasing x; a value on the
// better side of the first is Level 1, else on the better side of the second Level 2, else 3.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace tss::hq {

// right_below: a larger x and a smaller y are better (bandwidth against phase delay);
// left_below: a smaller x and a smaller y (the heave fit's time constant against its delay).
enum class BetterSide { kRightBelow, kLeftBelow };

using BoundaryLine = std::vector<std::array<double, 2>>;

struct LevelChart {
  std::string criterion;  // attitude_bandwidth or heave
  std::vector<std::string> axes;
  std::string mte_category;
  BetterSide better = BetterSide::kRightBelow;
  std::optional<BoundaryLine> level_1, level_2;  // none: not known
  std::string mark, source, assumption;
};

struct PredictedLevel {
  std::optional<int> level;  // none: not predicted (the reason in `note`)
  std::string note;
};

// The line's y at x within its x range (the highest where several points or segments meet x,
// as at a vertical step; a segment to x = infinity keeps its first y); outside it none.
inline std::optional<double> boundary_y(const BoundaryLine& line, double x) {
  std::optional<double> y;
  const auto take = [&y](double v) { y = y ? std::max(*y, v) : v; };
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i][0] == x) take(line[i][1]);
    if (i + 1 < line.size() && line[i][0] < x && x < line[i + 1][0]) {
      const auto& a = line[i];
      const auto& b = line[i + 1];
      take(std::isinf(b[0]) ? a[1] : a[1] + (b[1] - a[1]) * (x - a[0]) / (b[0] - a[0]));
    }
  }
  return y;
}

// Whether (x, y) is on the better side of `line`.
inline bool on_better_side(const BoundaryLine& line, BetterSide better, double x, double y) {
  if (line.empty()) return false;
  double probe = x;
  if (better == BetterSide::kRightBelow) {
    if (x < line.front()[0]) return false;
    probe = std::min(x, line.back()[0]);
  } else {
    if (x > line.back()[0]) return false;
    probe = std::max(x, line.front()[0]);
  }
  const auto limit = boundary_y(line, probe);
  return limit && y <= *limit;
}

inline PredictedLevel predict_level(const LevelChart& chart, std::optional<double> x,
                                    std::optional<double> y) {
  if (!x || !y) return {std::nullopt, "the criterion's value is undefined"};
  if (!chart.level_1) return {std::nullopt, "the chart has no Level 1/2 line"};
  if (on_better_side(*chart.level_1, chart.better, *x, *y)) return {1, ""};
  if (!chart.level_2) return {std::nullopt, "worse than Level 1; the Level 2/3 line is not known"};
  return {on_better_side(*chart.level_2, chart.better, *x, *y) ? 2 : 3, ""};
}

}  // namespace tss::hq
