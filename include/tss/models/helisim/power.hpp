#pragma once
// Power of a Helisim-level helicopter beyond the rotors' ideal aerodynamic power (the model
// file's optional `power` section, data/models/bo105_nonlinear.yaml):
//  - an induced-power factor kappa on the main rotor's induced power C_T lambda_i0 (momentum
//    theory's ideal uniform inflow under-predicts it: non-uniform inflow, tip losses);
//  - transmission losses as fractions of each rotor's power, so the engines deliver
//      P_engines = (1 + eta_mr) (P_mr + (kappa - 1) P_i) + (1 + eta_tr) P_tr;
//  - the power available: the engines' sea-level rating times the density ratio to an
//    exponent (the lapse with altitude and temperature), and a main-rotor transmission torque
//    limit, each optional.
// These are accounting: the rotor torque the airframe feels stays the blade-element torque
// of the ideal inflow, so the trim, the derivatives and every flight are unchanged by them.
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>

namespace tss::model::helisim {

struct PowerAvailableData {
  double sea_level_power_W = 0.0;                                    // all engines, their rating
  double density_ratio_exponent = 1.0;                               // P_a = P_SL sigma^n
  double torque_limit_Nm = std::numeric_limits<double>::infinity();  // main-rotor mast

  double power_W(double density_ratio) const {
    return sea_level_power_W * std::pow(density_ratio, density_ratio_exponent);
  }
};

struct PowerData {
  double induced_power_factor = 1.0;          // kappa >= 1
  double main_rotor_transmission_loss = 0.0;  // eta_mr, fraction of the rotor's power
  double tail_rotor_transmission_loss = 0.0;  // eta_tr
  std::optional<PowerAvailableData> available;

  // Main-rotor mast power from the rotor's ideal power and its ideal induced power.
  double main_rotor_power_W(double ideal_power_W, double ideal_induced_power_W) const {
    return ideal_power_W + (induced_power_factor - 1.0) * ideal_induced_power_W;
  }
  double engine_power_W(double main_rotor_power_W, double tail_rotor_power_W) const {
    return (1.0 + main_rotor_transmission_loss) * main_rotor_power_W +
           (1.0 + tail_rotor_transmission_loss) * tail_rotor_power_W;
  }

  // Names the first field that is not a power description ("power.induced_power_factor: ...").
  bool is_valid(std::string* why = nullptr) const {
    auto fail = [&](const char* field, const char* reason) {
      if (why) *why = std::string("power.") + field + ": " + reason;
      return false;
    };
    if (!(std::isfinite(induced_power_factor) && induced_power_factor >= 1.0))
      return fail("induced_power_factor", "must be at least 1 (ideal momentum theory)");
    for (const auto& [eta, field] :
         {std::pair{main_rotor_transmission_loss, "transmission_loss.main_rotor"},
          std::pair{tail_rotor_transmission_loss, "transmission_loss.tail_rotor"}}) {
      if (!(eta >= 0.0 && eta < 1.0)) return fail(field, "must be in [0, 1)");
    }
    if (available) {
      if (!(std::isfinite(available->sea_level_power_W) && available->sea_level_power_W > 0.0))
        return fail("available.sea_level_power_kW", "must be positive");
      if (!(std::isfinite(available->density_ratio_exponent) &&
            available->density_ratio_exponent >= 0.0))
        return fail("available.density_ratio_exponent", "must be zero or positive");
      if (!(available->torque_limit_Nm > 0.0))
        return fail("available.torque_limit_kNm", "must be positive");
    }
    return true;
  }
};

}  // namespace tss::model::helisim
