// Shipped models and where the data directory is.
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

#include "tss/io/input_error.hpp"
#include "tss/io/model_file.hpp"

namespace tss::io {

namespace {
std::mutex& data_mutex() {
  static std::mutex m;
  return m;
}
std::string& data_override() {
  static std::string dir;
  return dir;
}

// share/tss_inverse beside the running executable's bin/ (an installed tree, or the build
// tree, where CMake links it to the source's data/).
std::string next_to_executable() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path dir = exe.parent_path().parent_path() / "share" / "tss_inverse";
  return fs::exists(dir / "models", ec) ? dir.string() : "";
}
}  // namespace

std::vector<std::string> builtin_model_names() {
  return {"bo105", "lynx", "puma", "bo105_nonlinear", "lynx_nonlinear", "puma_nonlinear"};
}

bool is_nonlinear_builtin(const std::string& name) {
  const std::string suffix = "_nonlinear";
  return name.size() > suffix.size() &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string builtin_model_list() {
  std::string list;
  for (const auto& n : builtin_model_names()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

void set_data_directory(const std::string& directory) {
  const std::lock_guard<std::mutex> lock(data_mutex());
  data_override() = directory;
}

std::string data_directory() {
  {
    const std::lock_guard<std::mutex> lock(data_mutex());
    if (!data_override().empty()) return data_override();
  }
  if (const char* env = std::getenv("TSS_DATA_DIR"); env && *env) return env;
  if (std::string beside = next_to_executable(); !beside.empty()) return beside;
  return TSS_INSTALLED_DATA_DIR;
}

model::Helicopter load_builtin_model(const std::string& name) {
  const auto names = builtin_model_names();
  if (std::find(names.begin(), names.end(), name) == names.end() || is_nonlinear_builtin(name)) {
    throw InputError(name, 0,
                     "unknown built-in linear model '" + name + "' (known: bo105, lynx, puma)");
  }
  // Parsed once per file and process: every maneuver names one, and parsing the tables is most
  // of the cost of reading a maneuver (the fuzzer reads thousands).
  static std::mutex mutex;
  static std::map<std::string, model::Helicopter> parsed;
  const std::string path = data_directory() + "/models/" + name + ".yaml";
  const std::lock_guard<std::mutex> lock(mutex);
  const auto found = parsed.find(path);
  if (found != parsed.end()) return found->second;
  return parsed.emplace(path, load_model_file(path)).first->second;
}

HelisimFile load_builtin_helisim(const std::string& name) {
  const auto names = builtin_model_names();
  if (std::find(names.begin(), names.end(), name) == names.end() || !is_nonlinear_builtin(name)) {
    throw InputError(name, 0,
                     "unknown built-in nonlinear model '" + name +
                         "' (known: bo105_nonlinear, lynx_nonlinear, puma_nonlinear)");
  }
  return load_helisim_file(data_directory() + "/models/" + name + ".yaml");
}

}  // namespace tss::io
