// The model registry: names and files to models, for every plug-in in ModelPlugins.
#include "tss/io/model_registry.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <optional>

#include "tss/io/input_error.hpp"
#include "tss/io/model_file.hpp"
#ifdef TSS_WITH_JSBSIM
#include <cstdlib>

#include "tss/models/jsbsim/jsbsim_model.hpp"
#endif

namespace tss::io {

namespace {

// Calls f(Plugin{}) for every plug-in, in order.
template <typename F>
void for_each_plugin(F&& f) {
  std::apply([&](auto... plugin) { (f(plugin), ...); }, ModelPlugins{});
}

struct FileKind {
  bool readable_map = false;
  bool kind_given = false;  // a scalar top-level `model:` (a maneuver's `model:` is a mapping)
  std::string kind;
  int line = 1;
};

FileKind file_kind(const std::string& path) {
  FileKind k;
  // Only regular files: yaml-cpp leaks its buffers when reading a directory fails.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return k;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    k.readable_map = root.IsMap();
    if (k.readable_map && root["model"] && root["model"].IsScalar()) {
      k.kind_given = true;
      k.kind = root["model"].Scalar();
      k.line = root["model"].Mark().line + 1;
    }
  } catch (const std::exception&) {  // YAML errors, a directory or unreadable file
  }                                  // (std::ios_failure): the loaders report those
  return k;
}

// A plug-in whose models are built in the program (kFileKind nullptr) reads no files.
template <typename P>
constexpr bool reads_files() {
  return P::kFileKind != nullptr;
}

std::string known_kinds() {
  std::string list;
  for_each_plugin([&](auto plugin) {
    using P = decltype(plugin);
    if constexpr (reads_files<P>()) {
      const std::string kind = P::kFileKind;
      if (!kind.empty()) list += (list.empty() ? "" : ", ") + kind;
    }
  });
  return list;
}

}  // namespace

const std::string& ModelSource::name() const {
  return std::visit(
      [](const auto& s) -> const std::string& {
        using P = typename detail::PluginOfSource<std::decay_t<decltype(s)>, ModelPlugins>::type;
        return P::name(s);
      },
      description);
}

model::ControlLimits& ModelSource::limits() {
  return std::visit(
      [](auto& s) -> model::ControlLimits& {
        using P = typename detail::PluginOfSource<std::decay_t<decltype(s)>, ModelPlugins>::type;
        return P::limits(s);
      },
      description);
}

std::string ModelSource::trim_speed_problem(double trim_speed_mps, bool trim_speed_given,
                                            double initial_speed_mps,
                                            model::ConditionSelection selection) const {
  return std::visit(
      [&](const auto& s) {
        using P = typename detail::PluginOfSource<std::decay_t<decltype(s)>, ModelPlugins>::type;
        return P::trim_speed_problem(s, trim_speed_mps, trim_speed_given, initial_speed_mps,
                                     selection);
      },
      description);
}

std::vector<std::string> builtin_model_names() {
  std::vector<std::string> names;
  for_each_plugin([&](auto plugin) {
    for (auto& n : decltype(plugin)::builtin_names()) names.push_back(n);
  });
  return names;
}

std::string builtin_model_list() {
  std::string list;
  for (const auto& n : builtin_model_names()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

namespace {
// `jsbsim:NAME`: a JSBSim aircraft (the optional adapter, tss/models/jsbsim).
constexpr const char* kJsbsimPrefix = "jsbsim:";
bool is_jsbsim_name(const std::string& name) { return name.rfind(kJsbsimPrefix, 0) == 0; }

#ifdef TSS_WITH_JSBSIM
// The JSBSim tree the aircraft come from: TSS_JSBSIM_ROOT, else the one this was built with.
std::string jsbsim_root() {
  const char* root = std::getenv("TSS_JSBSIM_ROOT");
  return root && *root ? root : TSS_JSBSIM_DEFAULT_ROOT;
}
model::jsbsim::JsbsimOptions jsbsim_options(const std::string& name) {
  model::jsbsim::JsbsimOptions o;
  o.root_dir = jsbsim_root();
  o.aircraft = name.substr(std::string(kJsbsimPrefix).size());
  return o;
}
#endif

// Whether `name` is a JSBSim aircraft this build can load.
bool is_jsbsim_model(const std::string& name) {
#ifdef TSS_WITH_JSBSIM
  return is_jsbsim_name(name) && jsbsim_options(name).is_valid();
#else
  (void)name;
  return false;
#endif
}
}  // namespace

bool is_builtin_model(const std::string& name) {
  if (is_jsbsim_model(name)) return true;
  for (const auto& n : builtin_model_names()) {
    if (n == name) return true;
  }
  return false;
}

ModelSource load_model_source_file(const std::string& path) {
  const FileKind k = file_kind(path);
  std::optional<ModelSource> source;
  for_each_plugin([&](auto plugin) {
    using P = decltype(plugin);
    if constexpr (reads_files<P>()) {
      if (!source && k.kind == P::kFileKind) source = ModelSource{P::load_file(path)};
    }
  });
  if (!source) {
    throw InputError(path, k.line,
                     "model: unknown model kind '" + k.kind + "' (known: " + known_kinds() +
                         "; a file of linear tables has no model key)");
  }
  return *source;
}

bool is_model_source_file(const std::string& path) {
  const FileKind k = file_kind(path);
  if (!k.readable_map) return false;
  // Without a `model:` key, a file is the original format of tables, or not a model at all.
  return k.kind_given ? true : is_model_file(path);
}

bool names_builtin_model(const std::string& name) {
  return is_jsbsim_name(name) || is_builtin_model(name);
}

std::string builtin_model_problem(const std::string& name) {
  if (is_builtin_model(name)) return "";
  if (is_jsbsim_name(name)) {
#ifdef TSS_WITH_JSBSIM
    std::string why;
    jsbsim_options(name).is_valid(&why);
    return "JSBSim aircraft '" + name + "': " + why + " (TSS_JSBSIM_ROOT)";
#else
    return "'" + name +
           "' is a JSBSim aircraft: this build has no JSBSim adapter (scripts/setup-jsbsim, then "
           "configure with -DTSS_WITH_JSBSIM=ON)";
#endif
  }
  return "unknown built-in model '" + name + "' (known: " + builtin_model_list() + ")";
}

ModelSource load_builtin_source(const std::string& name) {
  const std::string problem = builtin_model_problem(name);
  if (!problem.empty()) throw InputError(name, 0, problem);
  // Parsed once per file and process: every maneuver names one, and parsing the tables is most
  // of the cost of reading a maneuver (the fuzzer reads thousands).
  static std::mutex mutex;
  static std::map<std::string, ModelSource> parsed;
  const std::string path =
      is_jsbsim_name(name) ? name : data_directory() + "/models/" + name + ".yaml";
  const std::lock_guard<std::mutex> lock(mutex);
  const auto found = parsed.find(path);
  if (found != parsed.end()) return found->second;
#ifdef TSS_WITH_JSBSIM
  if (is_jsbsim_name(name)) {  // loaded once per process: its copies share one FGFDMExec
    return parsed
        .emplace(path, ModelSource{FunctionModelSource{
                           model::jsbsim::make_jsbsim_model(jsbsim_options(name))}})
        .first->second;
  }
#endif
  return parsed.emplace(path, load_model_source_file(path)).first->second;
}

AnyModel make_any_model(const ModelSource& source, double speed_mps,
                        model::ConditionSelection selection) {
  return std::visit(
      [&](const auto& s) -> AnyModel {
        using P = typename detail::PluginOfSource<std::decay_t<decltype(s)>, ModelPlugins>::type;
        return std::visit([](auto&& m) -> AnyModel { return AnyModel(std::move(m)); },
                          P::make(s, speed_mps, selection));
      },
      source.description);
}

}  // namespace tss::io
