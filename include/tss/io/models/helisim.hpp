#pragma once
// The Helisim-level nonlinear model's plug-in: a configuration file that says
// `model: helisim` (data/models/bo105_nonlinear.yaml), flown at every speed.
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include "tss/io/helisim_file.hpp"
#include "tss/model/flight_condition.hpp"
#include "tss/models/helisim/helisim_model.hpp"

namespace tss::io {

using NonlinearModel = model::helisim::HelisimModel<model::helisim::InflowKind::kQuasiStatic>;
using NonlinearDynamicInflowModel =
    model::helisim::HelisimModel<model::helisim::InflowKind::kDynamic>;

struct HelisimPlugin {
  using Source = HelisimFile;
  using Models = std::tuple<NonlinearModel, NonlinearDynamicInflowModel>;
  static constexpr const char* kFileKind = "helisim";
  static std::vector<std::string> builtin_names() {
    return {"bo105_nonlinear", "lynx_nonlinear", "puma_nonlinear"};
  }
  static Source load_file(const std::string& path) { return load_helisim_file(path); }
  static const std::string& name(const Source& s) { return s.configuration.name; }
  static model::ControlLimits& limits(Source& s) { return s.configuration.limits; }
  static std::variant<NonlinearModel, NonlinearDynamicInflowModel> make(
      const Source& s, double /*trim_speed_mps: holds at every speed*/,
      model::ConditionSelection /*no tables*/) {
    if (s.inflow == model::helisim::InflowKind::kDynamic) {
      return NonlinearDynamicInflowModel(s.configuration);
    }
    return NonlinearModel(s.configuration);
  }
  static std::string trim_speed_problem(const Source&, double, bool, double,
                                        model::ConditionSelection) {
    return "";
  }
};

}  // namespace tss::io
