# MBB Bo-105: Helisim-level nonlinear model for tss-inverse (include/tss/models/helisim/).
# Every number comes from data/sources/helisim-configuration.yaml, block `bo105`
# (Padfield, Helicopter Flight Dynamics, App. 4B, as transcribed in the public HEROES
# toolbox, heroes/heroesData/rigidHe/rigidBo105.m and PadBo105Fus.m). Units SI, angles
# rad unless a key says _deg. Positions are body axes from the c.g. (x forward, y right,
# z down): above the c.g. is negative z.
#
# ASSUMPTIONS (stated, no source gives them):
#  - Rotation (main_rotor.rotation): the main rotor turns anticlockwise seen from above and
#    the tail rotor pushes to the right (+y). Evidence: Padfield's published Helisim Bo-105 tables, which this model
#    is validated against, have N_theta0 = +19.7 (more collective yaws the nose right: torque
#    reaction of an anticlockwise rotor), Y_theta0tr = +5.04 and a positive hover trim
#    theta_0tr (tail-rotor thrust to the right).
#  - Lengths: Padfield's l_T, l_tp, l_fn are read, as the HEROES transcription reads them,
#    from the rotor hub's vertical projection; the c.g. is x_cg = 0.0163 R = 0.0803 m ahead of
#    it, so the distances from the c.g. below are Padfield's + 0.0803 m.
#  - Fin height 0.86 m above the c.g. and tailplane at the c.g. height: HEROES values, not
#    Padfield's (his heights are not in the source). Tail-rotor lateral offset: 0 (HEROES has
#    -0.3 m; Padfield gives none).
#  - Fin incidence sign: positive incidence pushes the fin to +y at zero sideslip, with the
#    tail rotor, unloading it in forward flight (the flight-test tail-rotor collective falls
#    from 10.6 deg in hover to 2.6 deg at 40 kt).
#  - Profile drag: Padfield's form delta = delta0 + delta2 C_T^2 with delta2 = 38.66, a value
#    the transcriber marked with '?'; HEROES's alpha-polynomial terms are not used.
#  - No rotor-wake interference on fuselage, tailplane, fin or tail rotor; no tail-rotor
#    delta3 or fin blockage; no tip loss, reverse flow, stall or compressibility; constant
#    rotor speed (the yaw rate does not change it).
#  - Fuselage moments (moment_scale): see the note at fuselage.
#  - Control ranges: the same ASSUMED blade-pitch ranges as data/models/bo105.yaml.
#  - Control rate limits: the same ASSUMED rates as data/models/bo105.yaml (each control's
#    full range per second).
name: "MBB Bo-105 (Helisim-level nonlinear)"
source: "Padfield 2007, App. 4B configuration data (HEROES transcription); see header"
model: helisim
gravity_mps2: 9.81
air_density_kgpm3: 1.225
mass_kg: 2200.0
inertia_kgm2: {Ixx: 1433.0, Iyy: 4973.0, Izz: 4099.0, Ixz: 660.0}
control_limits_deg:  # [min, max], ASSUMED (see header)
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
  model: quasi_static      # quasi_static | dynamic (Pitt-Peters uniform inflow as a 13th state)
  wake_skew_gradient: true  # Coleman, k_x = tan(chi/2) (HEROES default)
  moment_driven_harmonics: false  # Pitt-Peters static first harmonic; off: Helisim has none
main_rotor:
  rotation: anticlockwise  # seen from above; evidence: N_theta0 = +19.7, L_theta1c = -170 in the published hover table
  radius_m: 4.91
  omega_radps: 44.4
  blade_count: 4
  chord_m: 0.27
  lift_slope_per_rad: 6.113
  twist_rad: -0.14
  profile_drag_delta0: 0.0074
  profile_drag_delta2: 38.66        # Padfield's '38.66?' (see header)
  flap_spring_Nm_per_rad: 113330.0  # K_beta (centre spring, hinge offset 0)
  flap_inertia_kgm2: 231.7          # I_beta
  shaft_tilt_forward_rad: 0.0523    # gamma_s, 3 deg
  hub_position_m: [-0.0803, 0.0, -1.48]  # x_cg = 0.0163 R behind the c.g., h_R = 1.48 above
tail_rotor:
  radius_m: 0.95
  omega_radps: 232.478              # 2220 rpm
  blade_count: 2
  chord_m: 0.18
  lift_slope_per_rad: 5.7
  profile_drag_delta0: 0.008
  hub_position_m: [-6.0803, 0.0, -1.72]  # l_T = 6.0, h_T = 1.72
fuselage:
  # Padfield's Bo-105 polynomials (PadBo105Fus.m): forces in N and moments at V = 30.48 m/s,
  # rho = 1.225, in alpha_f (X, Z, M) and beta_f (Y, N), rad, valid within +-20 deg (held at
  # the +-20 deg value beyond). Coefficients [c0, c1, c2, c3] of c0 + c1 x + c2 x^2 + c3 x^3.
  reference_speed_mps: 30.48
  reference_density_kgpm3: 1.225
  valid_angle_deg: 20.0
  X_N: [-580.6, -454.0, 6.2, 4648.9]
  Z_N: [-51.1, -1202.0, 1515.7, -604.2]
  M_Nm: [-1191.8, 12752.0, 8201.3, -5796.7]
  Y_N: [-6.9, -2399.0, -1.7, 12.7]
  N_Nm: [0.0, -10028.0, 0.0, 0.0]
  # CHOICE, made from the published tables (not from the book, which we do not have): with
  # the moment polynomials as transcribed (moment_scale 1), this model's M_w at 40-100 kt is
  # 3.7-5.0 times Padfield's Helisim value and N_v 0.29-0.40 times it, while every
  # rotor-dominated derivative agrees within a few per cent. Multiplying M and N by one foot
  # in metres (0.3048) brings M_w, M_u and N_v at 20-100 kt within 1-19% of the table (M_w 26% and 51% low at
  # 120 and 140 kt): we read
  # the transcribed moments as N ft. docs "Nonlinear Bo-105: validation" shows both; the
  # comparison test (tests/test_helisim_validation.cpp) uses this file as shipped.
  moment_scale: 0.3048
tailplane:
  area_m2: 0.803
  lift_slope_per_rad: 3.262
  incidence_rad: 0.0698
  max_lift_coefficient: 2.0
  position_m: [-4.6403, 0.0, 0.0]   # l_tp = 4.56
fin:
  area_m2: 0.805
  lift_slope_per_rad: 2.704
  incidence_rad: 0.08116            # sign: see header
  max_lift_coefficient: 2.0
  position_m: [-5.4963, 0.0, -0.86] # l_fn = 5.416; height: HEROES
power:
  # What the engines deliver beyond the rotors' ideal aerodynamic power, and what they can
  # deliver (include/tss/models/helisim/power.hpp). Accounting only: the rotor torque the
  # airframe feels is unchanged, so trims, derivatives and flights are as without it.
  # ASSUMED (a typical value, not a Bo-105 measurement): kappa = 1.15, the induced-power
  # factor Leishman (Principles of Helicopter Aerodynamics, 2nd ed., 2006, Ch. 3) gives as
  # typical of real rotors in hover; applied at every speed.
  induced_power_factor: 1.15
  # Source: data/sources/helisim-configuration.yaml, bo105.transmission (etaTmr 0.12, etaTtr
  # 0.07, marked there "HEROES assumption, not Padfield"). ASSUMED form: a fraction of each
  # rotor's power, P_engines = (1 + eta_mr) P_mr + (1 + eta_tr) P_tr.
  transmission_loss: {main_rotor: 0.12, tail_rotor: 0.07}
  available:
    # ASSUMED from secondary sources (no primary source is in this repository): two Allison
    # 250-C20B at their 313 kW (420 shp) take-off rating each. The type certificate data
    # sheet (EASA.R.011) and the flight manual's transmission limits were not transcribed,
    # so no transmission torque limit is set (torque_limit_kNm) and the engines' rating is
    # the only limit: it is likely optimistic at sea level, where the Bo-105's transmission,
    # not its engines, limits it.
    sea_level_power_kW: 626.0
    # ASSUMED: power available proportional to the density ratio (sigma^1), the usual
    # first estimate of a turboshaft's lapse with altitude and temperature.
    density_ratio_exponent: 1.0
