#pragma once
// Running the tss_inverse command from tests, and reading the CSV it writes.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "test_paths.hpp"

namespace tss_test {

namespace fs = std::filesystem;

struct Csv {
  std::map<std::string, std::vector<double>> columns;
  const std::vector<double>& operator[](const std::string& name) const { return columns.at(name); }
  std::size_t rows() const { return columns.begin()->second.size(); }
};

inline Csv read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  Csv csv;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (const auto& name : names) {
      std::getline(row, cell, ',');
      csv.columns[name].push_back(std::stod(cell));
    }
  }
  return csv;
}

struct CommandRun {
  int exit_code;
  std::string output;
  fs::path dir;
};

// Runs tss_inverse with `args` in a fresh directory; stdout and stderr go to out.txt.
inline CommandRun run(const std::string& args, const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("tss_cli_" + tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cmd =
      "cd '" + dir.string() + "' && '" + inverse_exe() + "' " + args + " > out.txt 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(dir / "out.txt");
  std::stringstream s;
  s << in.rdbuf();
  return {WEXITSTATUS(status), s.str(), dir};
}

inline std::string maneuver(const std::string& name) {
  return tss_test::data_dir() + "/maneuvers/" + name + ".yaml";
}

}  // namespace tss_test
