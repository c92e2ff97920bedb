// Building the command's models from names and files.
#include "tss/io/any_model.hpp"

#include "tss/io/model_file.hpp"

namespace tss::io {

ModelSource load_builtin_source(const std::string& name) {
  ModelSource source;
  if (is_nonlinear_builtin(name)) {
    source.nonlinear = load_builtin_helisim(name);
  } else {
    source.linear = load_builtin_model(name);
  }
  return source;
}

ModelSource load_model_source_file(const std::string& path) {
  ModelSource source;
  if (is_helisim_file(path)) {
    source.nonlinear = load_helisim_file(path);
  } else {
    source.linear = load_model_file(path);
  }
  return source;
}

AnyModel make_any_model(const ModelSource& source, double speed_mps,
                        model::ConditionSelection selection) {
  if (!source.nonlinear) return model::make_model(*source.linear, speed_mps, selection);
  if (source.nonlinear->inflow == model::helisim::InflowKind::kDynamic) {
    return NonlinearDynamicInflowModel(source.nonlinear->configuration);
  }
  return NonlinearModel(source.nonlinear->configuration);
}

}  // namespace tss::io
