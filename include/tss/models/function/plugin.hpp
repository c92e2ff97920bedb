#pragma once
// The function model's plug-in: models built in the program (the Python package's model=obj),
// never read from a file or named. Registered so that everything that flies a named model (a
// maneuver, trim, analysis, the reports) flies a function model the same way.
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "tss/environment/local_air.hpp"
#include "tss/io/model_plugin.hpp"
#include "tss/model/control_limits.hpp"
#include "tss/model/flight_condition.hpp"
#include "tss/models/function/compiled.hpp"

namespace tss::io {

// A function model of any compiled size, as a maneuver or a trim holds it.
struct FunctionModelSource {
  detail::VariantOf<model::CompiledFunctionModels>::type model;
};

struct FunctionModelPlugin {
  using Source = FunctionModelSource;
  using Models = model::CompiledFunctionModels;
  static constexpr const char* kFileKind = nullptr;  // no files
  static std::vector<std::string> builtin_names() { return {}; }
  static Source load_file(const std::string& path) {  // not called: the registry skips it
    throw std::logic_error(path + ": function models are not read from files");
  }
  static const std::string& name(const Source& s) {
    return std::visit([](const auto& m) -> const std::string& { return m.name(); }, s.model);
  }
  // The limits the maneuver's control_rate_limits_deg_s may override.
  static model::ControlLimits& limits(Source& s) {
    return std::visit([](auto& m) -> model::ControlLimits& { return m.mutable_limits(); }, s.model);
  }
  static auto make(const Source& s, double /*the function holds at every speed*/,
                   model::ConditionSelection /*no tables*/) {
    return s.model;
  }
  static std::string trim_speed_problem(const Source&, double, bool, double,
                                        model::ConditionSelection) {
    return "";
  }
  // Nothing beyond the common trim report: the function gives only x_dot.
  template <int N>
  static std::vector<ReportValue> trim_details(const model::FunctionModel<N>&,
                                               const model::StateOf<model::FunctionModel<N>>&,
                                               const core::Control&, const env::LocalAir*) {
    return {};
  }
};

}  // namespace tss::io
