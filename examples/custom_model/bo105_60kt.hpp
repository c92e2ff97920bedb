#pragma once
// The MBB Bo-105 about 60 kt as the library's LinearAeroModel, with its numbers written out
// here so that this example needs nothing but tss_inverse::core. Every number is copied from
// the project's data/models/bo105.yaml (Padfield, Helicopter Flight Dynamics, 2nd ed. 2007,
// Helisim Bo-105, App. 4B.1 and 4B.3 for mass, inertia, A and B; the flight-test trim of
// Ch. 4 for the trim controls; the control ranges there are an ASSUMPTION of that file).
#include <tss/core/units.hpp>
#include <tss/model/padfield_table.hpp>
#include <tss/models/linear_aero/linear_aero_model.hpp>

namespace custom {

inline tss::model::LinearAeroModel bo105_at_60_knots() {
  using namespace tss;
  model::padfield::Table table;
  table.speed_mps = core::knots_to_mps(60.0);
  // Padfield's orders: states [u, w, q, theta, v, p, phi, r]; rows [X, Z, M, theta_dot, Y, L,
  // phi_dot, N]; controls [theta_0, theta_1s, theta_1c, theta_0tr].
  table.A << -0.0259, 0.0031, 0.5799, -9.8104, -0.0019, 0.0469, 0.0000, 0.0000,  //
      -0.0681, -0.7526, 30.8197, -0.0352, -0.0124, -0.2691, 0.2558, 0.0000,      //
      0.0331, 0.0155, -3.8998, 0.0000, 0.0118, -0.2152, 0.0000, 0.0000,          //
      0.0000, 0.0000, 0.9997, 0.0000, 0.0000, 0.0000, 0.0000, 0.0261,            //
      0.0022, 0.0099, 0.0520, 0.0009, -0.1041, -0.6331, 9.8070, -30.5612,        //
      -0.0752, 0.2249, 1.1333, 0.0000, -0.2813, -13.7516, 0.0000, 0.3075,        //
      0.0000, 0.0000, -0.0001, 0.0000, 0.0000, 1.0000, 0.0000, 0.0036,           //
      -0.0387, -0.0035, 0.4570, 0.0000, 0.1041, -2.1940, 0.0000, -0.9847;
  table.B << 0.3538, -8.0368, 3.3259, 0.0000,  //
      -108.0952, -22.2694, 0.0000, 0.0000,     //
      12.2033, 45.8401, -17.7685, 0.0000,      //
      0.0000, 0.0000, 0.0000, 0.0000,          //
      0.3505, -3.0808, -8.4369, 5.6547,        //
      16.7547, -61.2387, -169.9602, 6.9482,    //
      0.0000, 0.0000, 0.0000, 0.0000,          //
      13.4132, -11.7472, -28.9891, -17.3339;
  // Trim controls in role order (delta_A = theta_1c, delta_B = theta_1s, delta_C = theta_0,
  // delta_P = theta_0tr), deg.
  core::Control trim_deg(1.7322, -1.2571, 12.1412, 3.1402);
  model::MassProperties mass{2200.0, 1433.0, 4973.0, 4099.0, 660.0};
  model::ControlLimits limits;
  limits.min = core::Control(-8.0, -12.0, 0.0, -10.0) * core::kDegToRad;
  limits.max = core::Control(8.0, 12.0, 24.0, 25.0) * core::kDegToRad;
  return model::LinearAeroModel(
      "MBB Bo-105 (60 kt)", mass, 9.81,
      model::padfield::flight_condition_from_table(table, trim_deg * core::kDegToRad), limits);
}

}  // namespace custom
