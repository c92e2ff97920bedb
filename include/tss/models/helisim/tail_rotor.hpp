#pragma once
// Tail rotor of Helisim: rigid, untwisted blades with uniform momentum inflow, closed form
// (Padfield Ch. 3; the main rotor's blade element with beta = 0, theta_tw = 0 and no cyclic):
//   C_T = (a sigma / 2) (theta_0 (1/3 + mu^2/2) - lambda/2),
//   C_Q = (a sigma / 2) (theta_0 lambda / 3 - lambda^2 / 2) + (sigma delta / 8)(1 + mu^2),
// lambda = lambda_i - mu_z. Thrust along +y body; its in-plane forces and its torque (a
// pitching moment) are neglected.
#include <cmath>

#include "tss/models/helisim/configuration.hpp"
#include "tss/models/helisim/momentum_inflow.hpp"

namespace tss::model::helisim {

template <typename Scalar>
struct TailRotorLoads {
  Scalar thrust_N{0};  // along +y body
  Scalar power_W{0};
  Scalar lambda_i{0};
};

// velocity_hub_B: the tail-rotor hub's velocity relative to the air, body axes, m/s.
template <typename Scalar>
TailRotorLoads<Scalar> tail_rotor_loads(const TailRotorData& tr, double air_density_kgpm3,
                                        const core::Vector3<Scalar>& velocity_hub_B,
                                        const Scalar& theta0_rad) {
  using std::sqrt;
  const double tip = tr.tip_speed_mps();
  const double sigma = tr.solidity(), a = tr.lift_slope_per_rad;
  // Thrust axis +y; its "shaft down" direction is -y, so moving along +y is a climb.
  const Scalar mu_z = -velocity_hub_B(1) / tip;
  const Scalar mu = sqrt(velocity_hub_B(0) * velocity_hub_B(0) +
                         velocity_hub_B(2) * velocity_hub_B(2) + Scalar(1e-30)) /
                    tip;
  const Scalar blade = theta0_rad * (Scalar(1.0 / 3.0) + Scalar(0.5) * mu * mu);
  // C_T = c0 + c1 lambda_i with lambda = lambda_i - mu_z.
  const Scalar c0 = Scalar(0.5 * a * sigma) * (blade + Scalar(0.5) * mu_z);
  const Scalar c1 = Scalar(-0.25 * a * sigma);
  TailRotorLoads<Scalar> loads;
  loads.lambda_i = air_density_kgpm3 > 0.0 ? solve_glauert_inflow(c0, c1, mu, mu_z) : Scalar(0);
  const Scalar lambda = loads.lambda_i - mu_z;
  const Scalar CT = c0 + c1 * loads.lambda_i;
  const Scalar CQ =
      Scalar(0.5 * a * sigma) * (theta0_rad * lambda / Scalar(3) - Scalar(0.5) * lambda * lambda) +
      Scalar(sigma * tr.profile_drag_delta0 / 8.0) * (Scalar(1) + mu * mu);
  const double force_scale = air_density_kgpm3 * tr.disc_area_m2() * tip * tip;
  loads.thrust_N = Scalar(force_scale) * CT;
  loads.power_W = Scalar(force_scale * tip) * CQ;
  return loads;
}

}  // namespace tss::model::helisim
