#include "trajectory_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "text_file.hpp"
#include "tss/io/input_error.hpp"

namespace tss::io {

namespace {

constexpr std::array<const char*, 4> kColumns = {"t", "R_N", "R_E", "R_D"};

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) {
    const auto first = cell.find_first_not_of(" \t\r");
    const auto last = cell.find_last_not_of(" \t\r");
    cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

}  // namespace

TrajectoryTable read_trajectory_table(const std::string& path) {
  std::stringstream in(read_text_file(path, "trajectory table"));
  std::string line;
  if (!std::getline(in, line) || blank(line))
    throw InputError(path, 1, "expected a header row naming the columns t,R_N,R_E,R_D");
  const std::vector<std::string> header = split_cells(line);
  std::array<std::size_t, 4> index{};
  std::string missing;
  for (std::size_t c = 0; c < kColumns.size(); ++c) {
    const auto at = std::find(header.begin(), header.end(), kColumns[c]);
    if (at == header.end()) missing += (missing.empty() ? "" : ", ") + std::string(kColumns[c]);
    index[c] = static_cast<std::size_t>(at - header.begin());
  }
  if (!missing.empty())
    throw InputError(path, 1,
                     "missing column(s) " + missing + " (the header must name t,R_N,R_E,R_D)");

  TrajectoryTable table;
  std::array<std::vector<double>*, 4> column = {&table.time_s, &table.north_m, &table.east_m,
                                                &table.down_m};
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (blank(line)) continue;
    const std::vector<std::string> cells = split_cells(line);
    if (cells.size() != header.size())
      throw InputError(
          path, row,
          std::to_string(cells.size()) + " cells, the header has " + std::to_string(header.size()));
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
      const std::string& cell = cells[index[c]];
      std::size_t used = 0;
      double v = NAN;
      try {
        v = std::stod(cell, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != cell.size() || !std::isfinite(v))
        throw InputError(path, row,
                         std::string("column ") + kColumns[c] +
                             ": expected a finite number, got '" + cell + "'");
      column[c]->push_back(v);
    }
    const auto& t = table.time_s;
    if (t.size() > 1 && !(t.back() > t[t.size() - 2]))
      throw InputError(path, row, "times must increase (t = " + cells[index[0]] + ")");
  }
  if (table.time_s.size() < 2) throw InputError(path, row, "a table needs at least two rows");
  if (std::abs(table.time_s.front()) > 1e-12)
    throw InputError(path, 2, "the table must start at t = 0");
  return table;
}

}  // namespace tss::io
