#pragma once
// The `kind: table` trajectory file: a CSV with a header naming t, R_N, R_E, R_D (any order,
// other columns ignored) and one row per time, strictly increasing from t = 0.
#include <string>
#include <vector>

namespace tss::io {

struct TrajectoryTable {
  std::vector<double> time_s, north_m, east_m, down_m;
};

// Throws InputError naming the file, the line and the column of the first problem.
TrajectoryTable read_trajectory_table(const std::string& path);

}  // namespace tss::io
