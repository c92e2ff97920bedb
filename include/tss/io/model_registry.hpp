#pragma once
// The models the command, the Python package and the tests can build from a file or a
// built-in name: the one list of them (ModelPlugins) and what is derived from it. Library
// users build their model directly; this is for the layers that only know a name.
#include <optional>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include "tss/io/model_plugin.hpp"
#include "tss/model/control_limits.hpp"
#include "tss/model/environment_support.hpp"
#include "tss/models/model_plugins.hpp"

namespace tss::io {

// ModelPlugins, every model plug-in, is the list in tss/models/model_plugins.hpp.

// Any model a plug-in builds, and any description a plug-in reads.
using AnyModel = detail::PluginVariants<ModelPlugins>::Models;
using ModelDescription = detail::PluginVariants<ModelPlugins>::Sources;

// A helicopter as a file or a built-in name describes it, before a trim speed is chosen.
struct ModelSource {
  ModelDescription description;

  template <typename S>
  const S* as() const {
    return std::get_if<S>(&description);
  }
  const std::string& name() const;
  model::ControlLimits& limits();
  // Why the model cannot be flown about trim_speed_mps from initial_speed_mps, or "".
  std::string trim_speed_problem(double trim_speed_mps, bool trim_speed_given,
                                 double initial_speed_mps,
                                 model::ConditionSelection selection) const;
};

// Every built-in name, in the plug-ins' order ("bo105, lynx, ..." for messages).
std::vector<std::string> builtin_model_names();
std::string builtin_model_list();
// Whether this build can load `name` as a built-in model.
bool is_builtin_model(const std::string& name);
// Whether `name` means a built-in model: one of the names above, or jsbsim:NAME (a JSBSim
// aircraft, loadable or not), as opposed to a file.
bool names_builtin_model(const std::string& name);
// Why `name` cannot be loaded as a built-in model ("unknown built-in model ...", "this build has
// no JSBSim adapter", "no aircraft/NAME under ..."), or "" when it can.
std::string builtin_model_problem(const std::string& name);
// The shipped data/models/NAME.yaml or the JSBSim aircraft (loaded once per process);
// InputError (builtin_model_problem's words) if it cannot be loaded.
ModelSource load_builtin_source(const std::string& name);
// A model file of any plug-in's kind, told apart by its top-level `model:` key.
ModelSource load_model_source_file(const std::string& path);
// True when the file is a model file of some plug-in (not a maneuver).
bool is_model_source_file(const std::string& path);

// The model to fly about speed_mps (a model without tables holds at every speed).
AnyModel make_any_model(const ModelSource& source, double speed_mps,
                        model::ConditionSelection selection = model::ConditionSelection::kNearest);

inline const std::string& model_name(const AnyModel& m) {
  return std::visit([](const auto& model) -> const std::string& { return model.name(); }, m);
}
// Why the model cannot fly in the environment, or nothing (model/environment_support.hpp).
inline std::optional<std::string> environment_problem(const AnyModel& m,
                                                      const env::Environment& e) {
  return std::visit([&](const auto& model) { return model::environment_problem(model, e); }, m);
}
inline const model::ControlLimits& model_limits(const AnyModel& m) {
  return std::visit([](const auto& model) -> const model::ControlLimits& { return model.limits(); },
                    m);
}

}  // namespace tss::io
