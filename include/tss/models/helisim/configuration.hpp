#pragma once
// Physical configuration of a Helisim-level helicopter (Padfield, Helicopter Flight Dynamics,
// Ch. 3 and App. 4B): what the nonlinear model of helisim_model.hpp is built from. Plain
// structs with defaults and one validity check; data/models/*_nonlinear.yaml fill them.
// Units SI, angles rad. Positions are body axes from the centre of gravity (x forward,
// y right, z down), so a part above the c.g. has a negative z.
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "tss/core/state.hpp"
#include "tss/model/control_limits.hpp"
#include "tss/model/mass_properties.hpp"
#include "tss/models/helisim/power.hpp"

namespace tss::model::helisim {

// Which way the main rotor turns, seen from above. The cyclic keeps its meaning relative to
// the rotation (azimuth from the tail in the direction of rotation, Padfield's convention), so
// a clockwise rotor is the mirror image of an anticlockwise one in the x-z plane.
enum class Rotation { kAnticlockwise, kClockwise };

// What every rotor disc has: size, speed, blades, section lift and drag, where its hub is.
struct RotorDisc {
  double radius_m = 0.0;
  double omega_radps = 0.0;
  int blade_count = 0;
  double chord_m = 0.0;
  double lift_slope_per_rad = 0.0;   // a0
  double profile_drag_delta0 = 0.0;  // cd = delta0 (+ delta2 C_T^2 on the main rotor)
  core::Vector3<double> hub_position_B_m = core::Vector3<double>::Zero();

  double solidity() const { return blade_count * chord_m / (M_PI * radius_m); }
  double tip_speed_mps() const { return omega_radps * radius_m; }
  double disc_area_m2() const { return M_PI * radius_m * radius_m; }
};

// Main rotor: rigid blades on a centre spring (the hingeless hub's equivalent), linear twist,
// constant chord.
struct MainRotorData : RotorDisc {
  Rotation rotation = Rotation::kAnticlockwise;
  double twist_rad = 0.0;               // theta_tw, root to tip (negative: washout)
  double profile_drag_delta2 = 0.0;     // Padfield's lift-dependent term
  double flap_spring_Nm_per_rad = 0.0;  // K_beta
  double flap_inertia_kgm2 = 0.0;       // I_beta
  double shaft_tilt_forward_rad = 0.0;  // gamma_s

  // Lock number gamma = rho c a0 R^4 / I_beta.
  double lock_number(double air_density_kgpm3) const {
    return air_density_kgpm3 * chord_m * lift_slope_per_rad * std::pow(radius_m, 4) /
           flap_inertia_kgm2;
  }
  // Flap frequency ratio squared, lambda_beta^2 = 1 + K_beta / (I_beta Omega^2).
  double flap_frequency_ratio_squared() const {
    return 1.0 + flap_spring_Nm_per_rad / (flap_inertia_kgm2 * omega_radps * omega_radps);
  }
};

// Tail rotor: rigid blades, no twist, thrust along +y body for positive collective.
struct TailRotorData : RotorDisc {};

// Fuselage forces and moments as cubic polynomials in incidence alpha_f (X, Z, M) and
// sideslip beta_f (Y, N), in N and N m at a reference speed and density; they scale with the
// dynamic pressure. Held at their value at +-valid_angle_rad beyond it.
struct FuselageData {
  double reference_speed_mps = 0.0;
  double reference_density_kgpm3 = 0.0;
  double valid_angle_rad = 0.0;
  double X_N[4] = {0, 0, 0, 0};  // a0 + a1 alpha + a2 alpha^2 + a3 alpha^3
  double Z_N[4] = {0, 0, 0, 0};
  double M_Nm[4] = {0, 0, 0, 0};
  double Y_N[4] = {0, 0, 0, 0};  // b0 + b1 beta + b2 beta^2 + b3 beta^3
  double N_Nm[4] = {0, 0, 0, 0};
  double moment_scale = 1.0;  // applied to M and N (see the model file's note)
};

// A lifting surface (tailplane or fin): lift = q S a alpha, |C_L| <= max_lift_coefficient.
struct SurfaceData {
  double area_m2 = 0.0;
  double lift_slope_per_rad = 0.0;
  double incidence_rad = 0.0;  // tailplane: nose-up incidence; fin: incidence giving +y force
  double max_lift_coefficient = 0.0;
  core::Vector3<double> position_B_m = core::Vector3<double>::Zero();
};

// Which first-harmonic inflow terms ride on the uniform momentum inflow.
struct InflowHarmonics {
  bool wake_skew = true;       // Coleman: lambda_i0 k_x r cos psi, k_x = tan(chi / 2)
  bool moment_driven = false;  // Pitt-Peters static: inflow in phase with the lift's first harmonic
};

enum class InflowKind {
  kQuasiStatic,  // momentum inflow solved inside every derivative evaluation
  kDynamic,      // first-order (Pitt-Peters) uniform inflow carried as a state
};

struct Configuration {
  std::string name;
  std::string source;
  double gravity_mps2 = 9.81;
  double air_density_kgpm3 = 1.225;
  MassProperties mass;
  MainRotorData main_rotor;
  TailRotorData tail_rotor;
  FuselageData fuselage;
  SurfaceData tailplane;
  SurfaceData fin;
  InflowHarmonics inflow_harmonics;
  ControlLimits limits;            // native: theta_1c, theta_1s, theta_0, theta_0tr in rad
  std::optional<PowerData> power;  // none: ideal rotor power only, no power limit (power.hpp)

  // Names the first field that cannot describe a helicopter.
  bool is_valid(std::string* why = nullptr) const;
};

inline bool Configuration::is_valid(std::string* why) const {
  auto fail = [&](const char* field, const char* reason) {
    if (why) *why = std::string(field) + ": " + reason;
    return false;
  };
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(gravity_mps2)) return fail("gravity_mps2", "must be positive");
  if (!(std::isfinite(air_density_kgpm3) && air_density_kgpm3 >= 0.0))
    return fail("air_density_kgpm3", "must be zero or positive");
  if (!positive(mass.mass_kg)) return fail("mass_kg", "must be positive");
  if (!mass.is_valid())
    return fail("inertia_kgm2", "must be positive with Ixx * Izz > Ixz^2 (a physical inertia)");
  for (const auto& [disc, section_name] :
       {std::pair<const RotorDisc*, const char*>{&main_rotor, "main_rotor"},
        {&tail_rotor, "tail_rotor"}}) {
    const std::string section = section_name;
    if (!positive(disc->radius_m)) return fail((section + ".radius_m").c_str(), "must be positive");
    if (!positive(disc->omega_radps))
      return fail((section + ".omega_radps").c_str(), "must be positive");
    if (disc->blade_count < 2)
      return fail((section + ".blade_count").c_str(), "must be at least 2");
    if (!positive(disc->chord_m)) return fail((section + ".chord_m").c_str(), "must be positive");
    if (!positive(disc->lift_slope_per_rad))
      return fail((section + ".lift_slope_per_rad").c_str(), "must be positive");
    if (!(disc->profile_drag_delta0 >= 0.0))
      return fail((section + ".profile_drag_delta0").c_str(), "must be zero or positive");
  }
  const MainRotorData& mr = main_rotor;
  if (!positive(mr.flap_inertia_kgm2))
    return fail("main_rotor.flap_inertia_kgm2", "must be positive");
  if (!(mr.flap_spring_Nm_per_rad >= 0.0))
    return fail("main_rotor.flap_spring_Nm_per_rad", "must be zero or positive");
  if (!(mr.profile_drag_delta2 >= 0.0))
    return fail("main_rotor.profile_drag_delta2", "must be zero or positive");
  if (!(fuselage.reference_speed_mps > 0.0 && fuselage.reference_density_kgpm3 > 0.0))
    return fail("fuselage.reference", "speed and density must be positive");
  if (!(fuselage.valid_angle_rad > 0.0 && fuselage.valid_angle_rad <= M_PI / 2))
    return fail("fuselage.valid_angle_deg", "must be in (0, 90]");
  for (const SurfaceData* s : {&tailplane, &fin}) {
    const char* which = s == &tailplane ? "tailplane" : "fin";
    if (!(s->area_m2 >= 0.0 && s->lift_slope_per_rad >= 0.0 && s->max_lift_coefficient >= 0.0)) {
      if (why) *why = std::string(which) + ": area, lift slope and max C_L must be >= 0";
      return false;
    }
  }
  if (!limits.is_valid(why)) return false;
  if (power && !power->is_valid(why)) return false;
  return true;
}

}  // namespace tss::model::helisim
