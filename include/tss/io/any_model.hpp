#pragma once
// The models the command and the I/O layer can build from a file or a built-in name: the
// linear-aero model about a tabulated trim, or the Helisim-level nonlinear model (with
// quasi-static or dynamic inflow). Library users build their model directly; this is for
// the layers that only know a name.
#include <optional>
#include <string>
#include <variant>

#include "tss/io/helisim_file.hpp"
#include "tss/model/helicopter.hpp"
#include "tss/model/helisim/helisim_model.hpp"
#include "tss/model/linear_aero_model.hpp"

namespace tss::io {

using NonlinearModel = model::helisim::HelisimModel<model::helisim::InflowKind::kQuasiStatic>;
using NonlinearDynamicInflowModel =
    model::helisim::HelisimModel<model::helisim::InflowKind::kDynamic>;
using AnyModel = std::variant<model::LinearAeroModel, NonlinearModel, NonlinearDynamicInflowModel>;

// A helicopter as a file or a built-in name describes it: tables, or a configuration.
struct ModelSource {
  std::optional<model::Helicopter> linear;
  std::optional<HelisimFile> nonlinear;

  bool is_nonlinear() const { return nonlinear.has_value(); }
  const std::string& name() const {
    return nonlinear ? nonlinear->configuration.name : linear->name;
  }
};

// bo105, lynx, puma (linear tables) and bo105_nonlinear, lynx_nonlinear, puma_nonlinear.
ModelSource load_builtin_source(const std::string& name);
// A model file of either kind (a nonlinear file says `model: helisim`).
ModelSource load_model_source_file(const std::string& path);

// The model to fly at speed_mps: the linear model about its selected table, or the nonlinear
// model (which holds at every speed).
AnyModel make_any_model(const ModelSource& source, double speed_mps,
                        model::ConditionSelection selection = model::ConditionSelection::kNearest);

inline const std::string& model_name(const AnyModel& m) {
  return std::visit([](const auto& model) -> const std::string& { return model.name(); }, m);
}
inline const model::ControlLimits& model_limits(const AnyModel& m) {
  return std::visit([](const auto& model) -> const model::ControlLimits& { return model.limits(); },
                    m);
}

}  // namespace tss::io
