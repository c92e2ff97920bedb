#pragma once
// Fuselage, tailplane and fin of Helisim, each in the free stream: no rotor wake, downwash
// or sidewash reaches them (the configuration data have no interference factors).
#include <algorithm>
#include <cmath>

#include "tss/models/helisim/configuration.hpp"

namespace tss::model::helisim {

template <typename Scalar>
struct Loads {
  core::Vector3<Scalar> force_B_N = core::Vector3<Scalar>::Zero();
  core::Vector3<Scalar> moment_B_Nm = core::Vector3<Scalar>::Zero();  // about the c.g.

  void add_at(const core::Vector3<double>& position_B_m, const core::Vector3<Scalar>& force_B) {
    force_B_N += force_B;
    moment_B_Nm += position_B_m.template cast<Scalar>().cross(force_B);
  }
};

namespace detail {
template <typename Scalar>
Scalar cubic(const double (&a)[4], const Scalar& x) {
  return Scalar(a[0]) + x * (Scalar(a[1]) + x * (Scalar(a[2]) + x * Scalar(a[3])));
}
template <typename Scalar>
Scalar clamp_angle(const Scalar& angle, double limit) {
  return std::clamp(angle, Scalar(-limit), Scalar(limit));
}
}  // namespace detail

// Fuselage loads at the c.g. from Padfield's polynomials: incidence alpha_f = atan2(w, u),
// sideslip beta_f = atan2(v, sqrt(u^2 + w^2)), both held at the polynomials' validity limit
// beyond it (a modelling choice: the data are fits within +-20 deg).
template <typename Scalar>
Loads<Scalar> fuselage_loads(const FuselageData& f, double air_density_kgpm3,
                             const core::Vector3<Scalar>& v_B) {
  using std::atan2;
  using std::sqrt;
  Loads<Scalar> loads;
  const Scalar V2 = v_B.squaredNorm();
  if (!(V2 > Scalar(1e-12)) || air_density_kgpm3 == 0.0) return loads;
  const double q_reference =
      0.5 * f.reference_density_kgpm3 * f.reference_speed_mps * f.reference_speed_mps;
  const Scalar q_ratio = Scalar(0.5 * air_density_kgpm3 / q_reference) * V2;
  const Scalar alpha = detail::clamp_angle(Scalar(atan2(v_B(2), v_B(0))), f.valid_angle_rad);
  const Scalar beta = detail::clamp_angle(
      Scalar(atan2(v_B(1), sqrt(v_B(0) * v_B(0) + v_B(2) * v_B(2)))), f.valid_angle_rad);
  loads.force_B_N << q_ratio * detail::cubic(f.X_N, alpha), q_ratio * detail::cubic(f.Y_N, beta),
      q_ratio * detail::cubic(f.Z_N, alpha);
  loads.moment_B_Nm << Scalar(0), q_ratio * Scalar(f.moment_scale) * detail::cubic(f.M_Nm, alpha),
      q_ratio * Scalar(f.moment_scale) * detail::cubic(f.N_Nm, beta);
  return loads;
}

// Lift of a surface, C_L = a alpha clipped at +-max_lift_coefficient, q on the local speed.
template <typename Scalar>
Scalar surface_lift_N(const SurfaceData& s, double air_density_kgpm3, const Scalar& speed2,
                      const Scalar& alpha) {
  const Scalar CL = std::clamp(Scalar(s.lift_slope_per_rad) * alpha,
                               Scalar(-s.max_lift_coefficient), Scalar(s.max_lift_coefficient));
  return Scalar(0.5 * air_density_kgpm3 * s.area_m2) * speed2 * CL;
}

// Tailplane: a normal force along -z body (lift up) at incidence alpha_tp0 + atan2(w, u) of
// its local velocity.
template <typename Scalar>
core::Vector3<Scalar> tailplane_force_B_N(const SurfaceData& s, double air_density_kgpm3,
                                          const core::Vector3<Scalar>& v_local_B) {
  using std::atan2;
  const Scalar speed2 = v_local_B(0) * v_local_B(0) + v_local_B(2) * v_local_B(2);
  const Scalar alpha = Scalar(s.incidence_rad) + atan2(v_local_B(2), v_local_B(0));
  return core::Vector3<Scalar>(Scalar(0), Scalar(0),
                               -surface_lift_N(s, air_density_kgpm3, speed2, alpha));
}

// Fin: a side force along +y body at zero sideslip of its incidence, opposing the local
// sideslip atan2(v, u).
template <typename Scalar>
core::Vector3<Scalar> fin_force_B_N(const SurfaceData& s, double air_density_kgpm3,
                                    const core::Vector3<Scalar>& v_local_B) {
  using std::atan2;
  const Scalar speed2 = v_local_B(0) * v_local_B(0) + v_local_B(1) * v_local_B(1);
  const Scalar alpha = Scalar(s.incidence_rad) - atan2(v_local_B(1), v_local_B(0));
  return core::Vector3<Scalar>(Scalar(0), surface_lift_N(s, air_density_kgpm3, speed2, alpha),
                               Scalar(0));
}

}  // namespace tss::model::helisim
