# Aerospatiale SA330 Puma: Helisim-level nonlinear model for tss-inverse, AS FAR AS THE DATA
# ALLOW. Numbers from data/sources/helisim-configuration.yaml, block `puma` (HEROES
# heroes/heroesData/rigidHe/rigidPuma.m and PadPumaFus.m; the source itself calls part of its
# tail-rotor block "non corresponding values"). Conventions and the assumptions common to all
# three helicopters: see bo105_nonlinear.yaml's header.
#
# ASSUMPTIONS specific to the Puma:
#  - The main rotor turns CLOCKWISE seen from above (the real SA330's sense), unlike the
#    Bo-105 and Lynx: Padfield's Puma tables have N_theta0 = -12.1 and L_theta1c = +23.1 in
#    hover, the mirror image of the other two. The tail-rotor thrust keeps +y for positive
#    theta_0tr (the tables' Y_theta0tr = +3.85 like the others), so its trim theta_0tr is
#    negative.
#  - Hinge offset 0 with the centre spring K_beta (rigidPuma.m; its variants combine e = 0.64 m
#    with the same spring, which would count the stiffness twice).
#  - delta2 = 0 (not given); delta0 = 0.008.
#  - Tail-rotor data as in rigidPuma.m (solidity 0.120; Puma.m's chord gives 0.190).
#  - Tail lengths from the hub's projection as for the Bo-105 (x_cg = 0.005 R = 0.0375 m).
#  - Tailplane: the linear part 3.7/rad of the source's C_L = 3.7 (alpha - 3.92 alpha^3).
#  - Fin: the source's polar "3.5 (11.143 alpha^3 - 85.714 alpha^5)" has no linear term and
#    looks garbled; ASSUMED lift slope 3.5/rad, incidence +0.0175 rad as in rigidPuma.m
#    (Puma.m has -0.0175).
#  - Fuselage moments read as N ft like the Bo-105's (moment_scale 0.3048; see
#    bo105_nonlinear.yaml); not checked against the Puma's own tables.
#  - Control ranges: the same ASSUMED blade-pitch ranges as data/models/puma.yaml except the
#    tail rotor's, mirrored to -25..10 deg: with the clockwise rotor the hover trim needs
#    theta_0tr = -9.9 deg, at the edge of the linear file's -10..25 (whose absolute trim is the
#    Bo-105's stand-in).
#  - Control rate limits: the same ASSUMED rates as data/models/bo105.yaml (each control's
#    full range per second).
name: "SA330 Puma (Helisim-level nonlinear)"
source: "Padfield 2007, App. 4B configuration data (HEROES transcription); see header"
model: helisim
gravity_mps2: 9.81
air_density_kgpm3: 1.225
mass_kg: 5805.0
inertia_kgm2: {Ixx: 9638.0, Iyy: 33240.0, Izz: 25889.0, Ixz: 2226.0}
control_limits_deg:  # [min, max], ASSUMED
  theta_0: [0.0, 24.0]
  theta_1s: [-12.0, 12.0]
  theta_1c: [-8.0, 8.0]
  theta_0tr: [-25.0, 10.0]   # the mirror image of the others' assumed -10..25 (see header)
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
  rotation: clockwise  # seen from above; evidence: N_theta0 = -12.1 (more collective yaws the nose left) and L_theta1c = +23.1 in the published hover table
  radius_m: 7.5
  omega_radps: 27.0
  blade_count: 4
  chord_m: 0.5401
  lift_slope_per_rad: 5.73
  twist_rad: -0.14
  profile_drag_delta0: 0.008
  profile_drag_delta2: 0.0
  flap_spring_Nm_per_rad: 48149.0
  flap_inertia_kgm2: 1280.0
  shaft_tilt_forward_rad: 0.0873
  hub_position_m: [-0.0375, 0.0, -2.157]
tail_rotor:
  radius_m: 1.56
  omega_radps: 130.14
  blade_count: 5
  chord_m: 0.1176
  lift_slope_per_rad: 5.73
  profile_drag_delta0: 0.008
  hub_position_m: [-9.0375, 0.0, -1.587]
fuselage:
  # PadPumaFus.m: N and N m at V = 30.48 m/s, rho 1.225, rad, valid within +-20 deg.
  reference_speed_mps: 30.48
  reference_density_kgpm3: 1.225
  valid_angle_deg: 20.0
  X_N: [-822.9, 44.5, 911.9, 1663.6]
  Z_N: [-458.2, -5693.7, 2077.3, -3958.9]
  M_Nm: [-1065.7, 8745.0, 12473.5, -10033.0]
  Y_N: [0.0, -11672.0, 0.0, 0.0]
  N_Nm: [0.0, -24269.2, 0.0, 97619.0]
  moment_scale: 0.3048              # see header
tailplane:
  area_m2: 1.34
  lift_slope_per_rad: 3.7
  incidence_rad: -0.0262
  max_lift_coefficient: 2.0
  position_m: [-9.0375, 0.0, -1.587]
fin:
  area_m2: 1.395
  lift_slope_per_rad: 3.5           # ASSUMED (see header)
  incidence_rad: 0.0175
  max_lift_coefficient: 2.0
  position_m: [-9.0375, 0.0, -0.79]
