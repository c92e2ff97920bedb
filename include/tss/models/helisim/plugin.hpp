#pragma once
// The Helisim-level nonlinear model's plug-in: a configuration file that says
// `model: helisim` (data/models/bo105_nonlinear.yaml), flown at every speed.
#include <cmath>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include "tss/core/units.hpp"
#include "tss/io/helisim_file.hpp"
#include "tss/io/model_plugin.hpp"
#include "tss/model/flight_condition.hpp"
#include "tss/models/helisim/compiled.hpp"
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
  // What only the nonlinear model knows about its trim: rotor power, inflow, flapping (in the
  // trim's air, or calm ISA sea-level air).
  template <model::helisim::InflowKind K>
  static std::vector<ReportValue> trim_details(
      const model::helisim::HelisimModel<K>& m,
      const model::StateOf<model::helisim::HelisimModel<K>>& x, const core::Control& u,
      const env::LocalAir* air) {
    const auto e = m.evaluate(x, u, air);
    std::vector<ReportValue> details = {
        {"rotor.main_rotor_power_kW", e.main_rotor_power_W / 1000.0},
        {"rotor.tail_rotor_power_kW", e.tail_rotor_power_W / 1000.0},
        {"rotor.total_power_kW", (e.main_rotor_power_W + e.tail_rotor_power_W) / 1000.0},
        {"rotor.thrust_coefficient", e.disc.C_T},
        {"rotor.inflow_lambda_i0", e.disc.lambda_i0},
        {"rotor.inflow_gradient_kx", e.disc.k_x},
        {"rotor.tail_rotor_inflow_lambda_i", e.tail_rotor_lambda_i},
        {"rotor.flapping_deg.beta_0", core::rad_to_deg(e.flapping_shaft(0))},
        {"rotor.flapping_deg.beta_1c", core::rad_to_deg(e.flapping_shaft(1))},
        {"rotor.flapping_deg.beta_1s", core::rad_to_deg(e.flapping_shaft(2))}};
    if (const auto demand = m.power_demand(x, u, air)) {  // the file's power section
      details.push_back({"power.engine_power_kW", demand->engine_power_W / 1000.0});
      details.push_back({"power.main_rotor_torque_kNm", demand->main_rotor_torque_Nm / 1000.0});
      const auto available = m.power_available(air);
      if (std::isfinite(available->engine_power_W)) {
        details.push_back({"power.available_kW", available->engine_power_W / 1000.0});
        details.push_back(
            {"power.margin_kW", (available->engine_power_W - demand->engine_power_W) / 1000.0});
      }
      if (std::isfinite(available->main_rotor_torque_Nm))
        details.push_back({"power.torque_limit_kNm", available->main_rotor_torque_Nm / 1000.0});
    }
    if (e.ground_effect_coefficient > 0.0)  // in ground effect: Cheeseman and Bennett's (R/4z)^2
      details.push_back({"rotor.ground_effect_R_over_4z_squared", e.ground_effect_coefficient});
    return details;
  }
};

}  // namespace tss::io
