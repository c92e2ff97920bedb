#pragma once
// The Level boundaries of the small-amplitude criteria as data (the schema is the shipped
// file's header, data/hq/ads33e_small_amplitude.yaml; docs/hq.md).
#include <string>
#include <vector>

#include "tss/hq/levels.hpp"

namespace tss::io {

struct LevelCharts {
  std::string standard;
  std::string path;
  std::vector<hq::LevelChart> charts;
};

// InputError at the file, line and field: an unknown criterion, axis, category or side, a line
// with fewer than two points, a point that is not two numbers, x decreasing along a line, a
// missing mark or source.
LevelCharts parse_level_charts(const std::string& yaml_text, const std::string& file_label);
LevelCharts load_level_charts(const std::string& path);
// data/hq/ads33e_small_amplitude.yaml of the data directory (model_file.hpp).
std::string default_level_charts_path();

}  // namespace tss::io
