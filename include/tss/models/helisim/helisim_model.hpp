#pragma once
// A Helisim-level nonlinear helicopter (Padfield, Helicopter Flight Dynamics, Ch. 3): the
// rigid body of rigid_body.hpp driven by a blade-element main rotor with quasi-steady
// flapping and momentum inflow, a tail rotor, the fuselage polynomials, a tailplane and a fin.
// Controls in role order are the blade pitches (theta_1c, theta_1s, theta_0, theta_0tr), rad,
// as in the linear models. With InflowKind::kDynamic the uniform inflow lambda_i0 is the
// 13th state (first-order Pitt-Peters), otherwise it is solved inside every evaluation.
// In an environment (derivative(x, u, air)) every part sees the velocity relative to the air
// at the c.g. (the wind's variation over the airframe is neglected), the density is the file's
// sea-level air_density_kgpm3 times the atmosphere's density ratio (so the Lock number
// follows it), and the main rotor's induced velocity takes Cheeseman and Bennett's ground
// effect from the hub's height (environment/ground_effect.hpp).
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "tss/core/rotation.hpp"
#include "tss/environment/ground_effect.hpp"
#include "tss/environment/local_air.hpp"
#include "tss/model/power_support.hpp"
#include "tss/model/rigid_body.hpp"
#include "tss/model/trim_guess.hpp"
#include "tss/models/helisim/airframe.hpp"
#include "tss/models/helisim/blade_element_rotor.hpp"
#include "tss/models/helisim/configuration.hpp"
#include "tss/models/helisim/tail_rotor.hpp"

namespace tss::model::helisim {

// Everything one evaluation computes: loads for the rigid body and what a user of the trim
// wants to see (flapping, inflow, power).
template <typename Scalar>
struct Evaluation {
  Loads<Scalar> total;  // aerodynamic loads about the c.g., body axes (gravity excluded)
  Loads<Scalar> main_rotor, tail_rotor, fuselage, tailplane, fin;
  DiscSolution<Scalar> disc;                                             // hub-wind axes
  core::Vector3<Scalar> flapping_shaft = core::Vector3<Scalar>::Zero();  // beta_0, 1c, 1s
  Scalar main_rotor_power_W{0}, tail_rotor_power_W{0};  // ideal: blade-element torque x speed
  Scalar main_rotor_induced_power_W{0};                 // its ideal induced part, T v_i
  Scalar tail_rotor_lambda_i{0};
  Scalar dynamic_inflow_rate{0};           // d lambda_i0 / dt, 1/s (kDynamic only)
  double ground_effect_coefficient = 0.0;  // (R / 4z)^2 at the hub, 0 out of ground effect
};

template <InflowKind Inflow = InflowKind::kQuasiStatic>
class HelisimModel {
 public:
  static constexpr bool kDynamicInflow = Inflow == InflowKind::kDynamic;
  static constexpr int kStateSize = core::kRigidBodyStateSize + (kDynamicInflow ? 1 : 0);
  static constexpr int kInflowIndex = core::kRigidBodyStateSize;  // kDynamic only

  explicit HelisimModel(Configuration configuration) : c_(std::move(configuration)) {
    const MainRotorData& mr = c_.main_rotor;
    disc_.lock_number = mr.lock_number(c_.air_density_kgpm3);
    disc_.flap_frequency_squared = mr.flap_frequency_ratio_squared();
    disc_.twist_rad = mr.twist_rad;
    disc_.solidity = mr.solidity();
    disc_.lift_slope_per_rad = mr.lift_slope_per_rad;
    disc_.profile_drag_delta0 = mr.profile_drag_delta0;
    disc_.profile_drag_delta2 = mr.profile_drag_delta2;
    const double ct = std::cos(mr.shaft_tilt_forward_rad), st = std::sin(mr.shaft_tilt_forward_rad);
    // Shaft axes: z_s down the shaft, tilted forward at the top, so z_s points down and aft.
    shaft_from_body_ << ct, 0.0, st,  //
        0.0, 1.0, 0.0,                //
        -st, 0.0, ct;
  }

  const std::string& name() const { return c_.name; }
  const Configuration& configuration() const { return c_; }
  const ControlLimits& limits() const { return c_.limits; }
  const MassProperties& mass_properties() const { return c_.mass; }
  const DiscConstants& disc_constants() const { return disc_; }

  // Trim starts level, with mid-range cyclic and pedal and the collective at 55% of its range
  // (near the hover trim of the data's helicopters), inflow at the hover momentum value.
  TrimGuess<kStateSize> initial_trim_guess(double /*speed_mps*/) const {
    TrimGuess<kStateSize> g;
    g.controls = 0.5 * (c_.limits.min + c_.limits.max);
    g.controls(core::kDeltaC) =
        c_.limits.min(core::kDeltaC) +
        0.55 * (c_.limits.max(core::kDeltaC) - c_.limits.min(core::kDeltaC));
    if constexpr (kDynamicInflow) g.internal(0) = hover_inflow();
    return g;
  }

  // Uniform hover inflow of momentum theory at the helicopter's weight.
  double hover_inflow() const {
    const double T = c_.mass.mass_kg * c_.gravity_mps2;
    const double rho = c_.air_density_kgpm3 > 0.0 ? c_.air_density_kgpm3 : 1.225;
    const double CT =
        T / (rho * c_.main_rotor.disc_area_m2() * std::pow(c_.main_rotor.tip_speed_mps(), 2));
    return std::sqrt(CT / 2.0);
  }

  // Everything at (x, u) in calm ISA sea-level air (air == nullptr) or in the given air.
  template <typename Scalar>
  Evaluation<Scalar> evaluate(const core::StateVector<Scalar, kStateSize>& x,
                              const core::ControlVector<Scalar>& u,
                              const env::LocalAir* air = nullptr) const {
    using std::atan2;
    using std::cos;
    using std::sin;
    using std::sqrt;
    Evaluation<Scalar> e;
    const core::AttitudeMatrices<Scalar> attitude = attitude_of(x);
    const core::Vector3<Scalar> v_B =
        air ? core::Vector3<Scalar>(attitude.R_IB.transpose() *
                                    (core::velocity_I(x) - air->wind_I_mps.template cast<Scalar>()))
            : core::Vector3<Scalar>(attitude.R_IB.transpose() * core::velocity_I(x));
    const core::Vector3<Scalar> omega_B = core::rates_B(x);
    auto velocity_at = [&](const core::Vector3<double>& r_B) -> core::Vector3<Scalar> {
      return v_B + omega_B.cross(r_B.template cast<Scalar>());
    };
    const double rho = air ? c_.air_density_kgpm3 * air->air.density_ratio : c_.air_density_kgpm3;
    DiscConstants disc = disc_;
    if (air) disc.lock_number = disc_.lock_number * air->air.density_ratio;

    // Main rotor: body -> shaft -> hub-wind axes.
    const MainRotorData& mr = c_.main_rotor;
    if (air && air->ground_effect) {
      // The hub's height: the c.g.'s less the hub's offset rotated to the vertical.
      const double hub_down_m =
          (attitude.R_IB.row(2).template cast<double>() * mr.hub_position_B_m)(0);
      e.ground_effect_coefficient =
          env::cheeseman_bennett_coefficient(air->height_above_ground_m - hub_down_m, mr.radius_m);
    }
    const double tip = mr.tip_speed_mps();
    const core::Matrix3<Scalar> S = shaft_from_body_.template cast<Scalar>();
    // A clockwise rotor is computed as the anticlockwise one of the mirror image (y -> -y;
    // the angular velocity, a pseudo-vector, keeps q and changes p and r).
    const bool mirrored = mr.rotation == Rotation::kClockwise;
    core::Vector3<Scalar> v_hub_s = S * velocity_at(mr.hub_position_B_m);
    core::Vector3<Scalar> omega_s = S * omega_B;
    if (mirrored) {
      v_hub_s(1) = -v_hub_s(1);
      omega_s(0) = -omega_s(0);
      omega_s(2) = -omega_s(2);
    }
    const Scalar psi_w = atan2(v_hub_s(1), v_hub_s(0));
    const Scalar cw = cos(psi_w), sw = sin(psi_w);
    DiscInput<Scalar> in;
    in.mu = sqrt(v_hub_s(0) * v_hub_s(0) + v_hub_s(1) * v_hub_s(1)) / tip;
    in.mu_z = v_hub_s(2) / tip;
    in.p_bar = (omega_s(0) * cw + omega_s(1) * sw) / mr.omega_radps;
    in.q_bar = (-omega_s(0) * sw + omega_s(1) * cw) / mr.omega_radps;
    const Scalar theta1c = u(core::kDeltaA), theta1s = u(core::kDeltaB);
    in.theta0 = u(core::kDeltaC);
    // Azimuth in hub-wind axes is the shaft azimuth plus psi_w.
    in.theta1c = theta1c * cw - theta1s * sw;
    in.theta1s = theta1s * cw + theta1c * sw;
    if (rho == 0.0) {
      e.disc = DiscSolution<Scalar>{};  // no air: no loads, no flapping
    } else if constexpr (kDynamicInflow) {
      const Scalar lambda_i0 = x(kInflowIndex);
      e.disc = solve_disc_at_inflow(disc, in, lambda_i0, c_.inflow_harmonics);
      // Pitt-Peters, uniform term: (8 / 3 pi) d lambda / d psi = C_T - 2 lambda_i0 V, whose
      // equilibrium is the Glauert inflow of the quasi-static model (in ground effect, of the
      // inflow lambda_i0 / k_G out of it, so that the equilibrium is Cheeseman and Bennett's).
      Scalar momentum_inflow = lambda_i0;
      if (e.ground_effect_coefficient > 0.0)
        momentum_inflow = lambda_i0 / env::cheeseman_bennett_factor(e.ground_effect_coefficient,
                                                                    in.mu, lambda_i0);
      const Scalar lam = momentum_inflow - in.mu_z;
      const Scalar V = sqrt(in.mu * in.mu + lam * lam);
      e.dynamic_inflow_rate = Scalar(mr.omega_radps * 3.0 * M_PI / 8.0) *
                              (e.disc.C_T - Scalar(2) * momentum_inflow * V);
    } else {
      e.disc = solve_disc(disc, in, c_.inflow_harmonics, e.ground_effect_coefficient);
    }
    const double force_scale = rho * mr.disc_area_m2() * tip * tip;
    const Scalar b1c_w = e.disc.flapping(1), b1s_w = e.disc.flapping(2);
    e.flapping_shaft << e.disc.flapping(0), b1c_w * cw + b1s_w * sw, b1s_w * cw - b1c_w * sw;
    // Forces: hub-wind -> shaft; the spring moment of the tilted disc, -(Nb/2) K_beta beta.
    const Scalar X_w = Scalar(force_scale) * e.disc.C_X, Y_w = Scalar(force_scale) * e.disc.C_Y;
    core::Vector3<Scalar> force_s(X_w * cw - Y_w * sw, X_w * sw + Y_w * cw,
                                  Scalar(-force_scale) * e.disc.C_T);
    const Scalar spring = Scalar(-0.5 * mr.blade_count * mr.flap_spring_Nm_per_rad);
    const Scalar torque = Scalar(force_scale * mr.radius_m) * e.disc.C_Q;
    // Anticlockwise seen from above: the torque reaction on the fuselage is about +z_s.
    core::Vector3<Scalar> hub_moment_s(spring * e.flapping_shaft(2), spring * e.flapping_shaft(1),
                                       torque);
    if (mirrored) {  // back from the mirror image: Y, L and N change sign
      force_s(1) = -force_s(1);
      hub_moment_s(0) = -hub_moment_s(0);
      hub_moment_s(2) = -hub_moment_s(2);
    }
    const core::Matrix3<Scalar> body_from_shaft = S.transpose();
    e.main_rotor.add_at(mr.hub_position_B_m, body_from_shaft * force_s);
    e.main_rotor.moment_B_Nm += body_from_shaft * hub_moment_s;
    e.main_rotor_power_W = torque * Scalar(mr.omega_radps);
    e.main_rotor_induced_power_W = Scalar(force_scale * tip) * e.disc.C_T * e.disc.lambda_i0;

    // Tail rotor.
    const TailRotorData& tr = c_.tail_rotor;
    if (rho > 0.0) {
      const auto t = tail_rotor_loads(tr, rho, velocity_at(tr.hub_position_B_m), u(core::kDeltaP));
      e.tail_rotor.add_at(tr.hub_position_B_m,
                          core::Vector3<Scalar>(Scalar(0), t.thrust_N, Scalar(0)));
      e.tail_rotor_power_W = t.power_W;
      e.tail_rotor_lambda_i = t.lambda_i;
    }

    // Airframe in the free stream.
    e.fuselage = fuselage_loads(c_.fuselage, rho, v_B);
    e.tailplane.add_at(
        c_.tailplane.position_B_m,
        tailplane_force_B_N(c_.tailplane, rho, velocity_at(c_.tailplane.position_B_m)));
    e.fin.add_at(c_.fin.position_B_m, fin_force_B_N(c_.fin, rho, velocity_at(c_.fin.position_B_m)));

    for (const Loads<Scalar>* part :
         {&e.main_rotor, &e.tail_rotor, &e.fuselage, &e.tailplane, &e.fin}) {
      e.total.force_B_N += part->force_B_N;
      e.total.moment_B_Nm += part->moment_B_Nm;
    }
    return e;
  }

  // What the engines deliver at (x, u) with the file's power section (power.hpp); empty
  // without one.
  std::optional<PowerDemand> power_demand(const core::StateVector<double, kStateSize>& x,
                                          const core::Control& u, const env::LocalAir* air) const {
    if (!c_.power) return std::nullopt;
    const Evaluation<double> e = evaluate(x, u, air);
    PowerDemand d;
    d.main_rotor_power_W =
        c_.power->main_rotor_power_W(e.main_rotor_power_W, e.main_rotor_induced_power_W);
    d.main_rotor_torque_Nm = d.main_rotor_power_W / c_.main_rotor.omega_radps;
    d.engine_power_W = c_.power->engine_power_W(d.main_rotor_power_W, e.tail_rotor_power_W);
    return d;
  }
  // The engines' power and the transmission's torque in the given air; empty without a
  // power section, unlimited without its `available` part.
  std::optional<PowerAvailable> power_available(const env::LocalAir* air) const {
    if (!c_.power) return std::nullopt;
    PowerAvailable a;
    if (const auto& av = c_.power->available) {
      a.engine_power_W = av->power_W(air ? air->air.density_ratio : 1.0);
      a.main_rotor_torque_Nm = av->torque_limit_Nm;
    }
    return a;
  }

  // x_dot = f(x, u): eqs. 1-4 of the rigid body with the loads above, and the inflow state;
  // in calm ISA sea-level air, or in the given air.
  template <typename Scalar>
  core::StateVector<Scalar, kStateSize> derivative(const core::StateVector<Scalar, kStateSize>& x,
                                                   const core::ControlVector<Scalar>& u) const {
    return derivative_from(x, evaluate(x, u));
  }
  template <typename Scalar>
  core::StateVector<Scalar, kStateSize> derivative(const core::StateVector<Scalar, kStateSize>& x,
                                                   const core::ControlVector<Scalar>& u,
                                                   const env::LocalAir& air) const {
    return derivative_from(x, evaluate(x, u, &air));
  }

 private:
  template <typename Scalar>
  core::StateVector<Scalar, kStateSize> derivative_from(
      const core::StateVector<Scalar, kStateSize>& x, const Evaluation<Scalar>& e) const {
    const core::StateVector<Scalar> rigid = x.template head<core::kRigidBodyStateSize>();
    core::StateVector<Scalar, kStateSize> xdot;
    xdot.template head<core::kRigidBodyStateSize>() = rigid_body_derivative(
        rigid, attitude_of(x), e.total.force_B_N, e.total.moment_B_Nm, c_.mass, c_.gravity_mps2);
    if constexpr (kDynamicInflow) xdot(kInflowIndex) = e.dynamic_inflow_rate;
    return xdot;
  }

  Configuration c_;
  DiscConstants disc_;
  core::Matrix3<double> shaft_from_body_;
};

}  // namespace tss::model::helisim
