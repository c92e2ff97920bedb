// Shipped models and where the data directory is.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "tss/io/input_error.hpp"
#include "tss/io/model_file.hpp"
#include "tss/io/model_registry.hpp"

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
  const ModelSource source = load_builtin_source(name);
  if (const auto* tables = source.as<model::Helicopter>()) return *tables;
  throw InputError(name, 0, "'" + name + "' is not a built-in model of linear tables");
}

HelisimFile load_builtin_helisim(const std::string& name) {
  const ModelSource source = load_builtin_source(name);
  if (const auto* configuration = source.as<HelisimFile>()) return *configuration;
  throw InputError(name, 0, "'" + name + "' is not a built-in nonlinear model");
}

}  // namespace tss::io
