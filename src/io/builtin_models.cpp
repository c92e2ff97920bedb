// Shipped models and where the data directory is.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

#include "tss/io/input_error.hpp"
#include "tss/io/model_file.hpp"

namespace tss::io {

std::vector<std::string> builtin_model_names() { return {"bo105", "lynx", "puma"}; }

std::string data_directory() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("TSS_DATA_DIR"); env && *env) return env;
  if (fs::exists(fs::path(TSS_SOURCE_DATA_DIR) / "models")) return TSS_SOURCE_DATA_DIR;
  return TSS_INSTALLED_DATA_DIR;
}

model::Helicopter load_builtin_model(const std::string& name) {
  const auto names = builtin_model_names();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    throw InputError(name, 0, "unknown built-in model '" + name + "' (known: bo105, lynx, puma)");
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

}  // namespace tss::io
