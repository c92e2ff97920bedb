# Westland Lynx: Helisim-level nonlinear model for tss-inverse, AS FAR AS THE DATA ALLOW.
# Numbers from data/sources/helisim-configuration.yaml, block `lynx` (Padfield App. 4B as
# transcribed in HEROES heroes/heroesData/rigidHe/rigidLynx.m). Conventions and the
# modelling assumptions common to all three helicopters: see bo105_nonlinear.yaml's header
# (anticlockwise main rotor, tail-rotor thrust to +y, free-stream airframe, no interference).
#
# ASSUMPTIONS specific to the Lynx (no source gives these numbers):
#  - NO FUSELAGE AERODYNAMICS: the source has none for the Lynx (HEROES uses generic tables
#    with placeholder areas). The fuselage polynomials below are zero, so the model has no
#    parasite drag: forward-flight trim power, pitch attitude and the speed derivatives
#    X_u, M_u are not those of a Lynx.
#  - x_cg = -0.0198 is Padfield's fraction of R (the HEROES file uses it as metres): the c.g.
#    is 0.1267 m aft of the hub, and tail lengths are from the hub's projection as for the
#    Bo-105, so from the c.g. they are Padfield's - 0.1267 m.
#  - delta2 = 0: the transcribed 37.983 "is in doubt" (HEROES sets 0); we follow.
#  - Tailplane lift slope 3.12/rad: Helmbold's low-aspect-ratio formula
#    a = 2 pi A / (2 + sqrt(A^2 + 4)) with the source's span 1.776 m and chord 0.674 m (A 2.64).
#  - Fin lift slope 2.704/rad (the Bo-105's Padfield value); fin height 2.04 m above the c.g.
#    (the source's placeholder); fin incidence as transcribed (-0.0524 rad, same frame as the
#    Bo-105's +0.08116).
#  - Mass 4314.7 kg as in the configuration source (the linear tables' file has 4313.7 kg).
#  - Control ranges: the same ASSUMED blade-pitch ranges as data/models/lynx.yaml.
#  - Control rate limits: the same ASSUMED rates as data/models/bo105.yaml (each control's
#    full range per second).
name: "Westland Lynx (Helisim-level nonlinear)"
source: "Padfield 2007, App. 4B configuration data (HEROES transcription); see header"
model: helisim
gravity_mps2: 9.81
air_density_kgpm3: 1.225
mass_kg: 4314.7
inertia_kgm2: {Ixx: 2767.1, Iyy: 13904.5, Izz: 12208.8, Ixz: 2034.8}
control_limits_deg:  # [min, max], ASSUMED
  theta_0: [0.0, 24.0]
  theta_1s: [-12.0, 12.0]
  theta_1c: [-8.0, 8.0]
  theta_0tr: [-10.0, 25.0]
control_rate_limits_deg_s:  # largest |d/dt| per control, ASSUMED (see header)
  theta_0: 24.0
  theta_1s: 24.0
  theta_1c: 16.0
  theta_0tr: 35.0
inflow:
  model: quasi_static
  wake_skew_gradient: true
  moment_driven_harmonics: false
main_rotor:
  rotation: anticlockwise  # seen from above; evidence: N_theta0 = +17.3, L_theta1c = -153 in the published hover table
  radius_m: 6.4
  omega_radps: 35.63
  blade_count: 4
  chord_m: 0.391
  lift_slope_per_rad: 6.0
  twist_rad: -0.14
  profile_drag_delta0: 0.009
  profile_drag_delta2: 0.0          # see header
  flap_spring_Nm_per_rad: 166352.0
  flap_inertia_kgm2: 678.14
  shaft_tilt_forward_rad: 0.0698
  hub_position_m: [0.1267, 0.0, -1.274]
tail_rotor:
  radius_m: 1.106
  omega_radps: 206.654              # Omega_idle * g_T = 35.63 * 5.8
  blade_count: 4
  chord_m: 0.18068                  # s_T pi R_T / b_T with s_T = 0.208
  lift_slope_per_rad: 6.0
  profile_drag_delta0: 0.008
  hub_position_m: [-7.5333, 0.0, -1.146]  # l_T = 7.66, h_T = 1.146
fuselage:  # NONE in the source (see header): zero loads
  reference_speed_mps: 30.48
  reference_density_kgpm3: 1.225
  valid_angle_deg: 20.0
  X_N: [0.0, 0.0, 0.0, 0.0]
  Z_N: [0.0, 0.0, 0.0, 0.0]
  M_Nm: [0.0, 0.0, 0.0, 0.0]
  Y_N: [0.0, 0.0, 0.0, 0.0]
  N_Nm: [0.0, 0.0, 0.0, 0.0]
  moment_scale: 1.0
tailplane:
  area_m2: 1.197
  lift_slope_per_rad: 3.12          # ASSUMED (Helmbold, see header)
  incidence_rad: -0.0175
  max_lift_coefficient: 2.0
  position_m: [-7.5333, 0.0, 0.0]   # l_tp = 7.66
fin:
  area_m2: 1.107
  lift_slope_per_rad: 2.704         # ASSUMED (Bo-105 value)
  incidence_rad: -0.0524
  max_lift_coefficient: 2.0
  position_m: [-7.3533, 0.0, -2.04] # l_fn = 7.48; height: placeholder
