# Helisim-level configuration data for Bo-105, Lynx, SA330 Puma (+ JSBSim AH-1S)
#
# Copied into tss-inverse as the source of data/models/*_nonlinear.yaml (every number in
# those files names its entry here).
#
# Primary source: GitHub Musero45/TFG (MATLAB "HEROES" toolbox), commit
#   10dddfea8777252e00fd551db9567ab7edfe7b5c (the only commit in the stored snapshot).
#   The HEROES authors transcribed G.D. Padfield, "Helicopter Flight Dynamics"
#   (1996 / 2007 2nd ed.), Appendix 4B, into MATLAB structs. All numbers below
#   are copied verbatim from those files unless a line says "derived" or "converted".
# Secondary source: GitHub JSBSim-Team/jsbsim, commit 0b688c801c52d800f75d5c41e5434ce5d7618e88.
#
# Conventions (HEROES):
#   * SI units: m, kg, s, rad, N. Weight is stored as W = M*9.8 [N]; mass below = M.
#   * Geometry is in fuselage axes, origin Of, x forward, y right, z down
#     (practBo105.m: "negative values mean that tr is above the cog"). Aft components
#     therefore have negative x (l*), raised components negative z (h*).
#     Exception: geometry.h (hub height) is a positive distance measured along the
#     shaft from Of to hub A: OfA = MFA*[0;0;h] (heroes/trim/getHeForcesAndMoments.m).
#   * epsilony = shaft tilt about y; HEROES sets epsilony = -gamma_s (Padfield's
#     forward shaft tilt gamma_s is positive).
#   * Padfield's xcg (Appendix 4B) is a fraction of R. HEROES wants metres.
#     rigidBo105 and rigidPuma convert it; rigidLynx does NOT (see lynx notes).
#   * Rotor section drag in HEROES: cddata = [delta0 delta1 delta2], with
#     cd = delta0 + delta1*alpha + delta2*alpha^2 (used in trim/rotor/aerodCoeffs.m etc.).
#     In Padfield's Helisim the lift-dependent profile-drag term is (to my understanding,
#     not checked against the book here) delta2*C_T^2, so Padfield's delta2 (Bo105 38.66,
#     Lynx 37.983) cannot go straight into cddata(3). rigidLynx.m doubts the 37.983
#     value and sets cddata(3) = 0.
#   * Blade data: IBeta = flap inertia about the hinge [kg m^2], bm = mass of one blade
#     [kg], xGB = blade c.g. distance from the hinge [m], kBeta = centre-spring flap
#     stiffness [N m/rad], e = hinge offset [m]. HEROES uses
#     gamma = rho*c0*a*R^4/IBeta and lambdaBeta2 = 1 + xGB*bm*e/IBeta + kBeta/(IBeta*Omega^2)
#     (heroes/heroesDataTools/rigidRotor2ndRotor.m). Values marked "derived" were
#     computed here with those formulae and rho = 1.225 kg/m^3.
#   * Fields are listed as {value, unit, padfield: symbol, heroes: field}.
#     units: "-" means dimensionless.

bo105:
  # ---------------------------------------------------------------------------
  # source: heroes/heroesData/rigidHe/rigidBo105.m   (HEROES "rigidBo105", called
  #   "well documented and trustworthy, Bo-105 S123 as defined by Padfield" in
  #   heroes/heroesData/rigidHe/Contents.m, which also lists the bug "rigidBo105 has
  #   a blade excentricity of e=0")
  # Same numbers also in heroes/heroesData/rigidNLHe/rigidBo105e0.m (differs only in
  #   htr = -1.72+0.0774), addOnsTFGdch2223_2024_04_10/rigidBo105e02223.m (same as
  #   rigidBo105e0); rigidBo105k0.m (e = 0.31, kBeta = 0); rigidBo105e0k0.m (kBeta = 0).
  # heroes/heroesData/rigidHe/PadfieldBo105.m = rigidBo105 + Padfield tail lift curves
  #   (see horizontal_tail / vertical_fin).
  # ---------------------------------------------------------------------------
  source_files:
    main: heroes/heroesData/rigidHe/rigidBo105.m
    padfield_variant: heroes/heroesData/rigidHe/PadfieldBo105.m
    fuselage_polynomials: heroes/heroesData/fuselage/PadBo105Fus.m
    htp_lift: heroes/heroesData/airfoil/HTPBo105Padf.m
    fin_lift: heroes/heroesData/airfoil/vfBo105Padf.m
    trim_flight_test: heroes/heroesData/validationData/Bo105/
    linear_A_B: heroes/heroesData/validationData/Bo105/HelisimBo105StabilityMatrices.m, HelisimBo105ControlMatrices.m

  mass_inertia:
    # source: heroes/heroesData/rigidHe/rigidBo105.m (struct inertia)
    mass:  {value: 2200, unit: kg, padfield: Ma, heroes: "inertia.W = 2200*9.8 N"}
    Ixx:   {value: 1433, unit: kg m^2, padfield: Ixx}
    Iyy:   {value: 4973, unit: kg m^2, padfield: Iyy}
    Izz:   {value: 4099, unit: kg m^2, padfield: Izz}
    Ixz:   {value: 660,  unit: kg m^2, padfield: Ixz}
    Ixy:   {value: 0, unit: kg m^2}
    Iyz:   {value: 0, unit: kg m^2}

  main_rotor:
    # source: heroes/heroesData/rigidHe/rigidBo105.m (struct mainRotor)
    R:          {value: 4.91, unit: m, padfield: R}
    Omega:      {value: 44.4, unit: rad/s, padfield: Omega_idle}
    Nb:         {value: 4, unit: "-", padfield: Nb}
    chord:      {value: 0.27, unit: m, padfield: c, heroes: "c0 (c1 = 0; constant chord)"}
    a0:         {value: 6.113, unit: 1/rad, padfield: a0, heroes: "cldata = [6.113 0]  (comment: Padfield [6.113 0])"}
    twist:      {value: -0.14, unit: rad, padfield: theta_tw, heroes: "theta1 (linear twist root-to-tip)"}
    cddata:     {value: [0.0074, 0.00961, 0.29395], unit: "-", heroes: "cddata = [delta0 delta1 delta2] in cd(alpha)",
                 note: "delta0 = 0.0074 matches Padfield delta0. delta1/delta2 are HEROES alpha-polynomial values, not Padfield's. practBo105.m comment reads 'Padfield [38.66? ? .0074]', i.e. Padfield delta2 (C_T-based) = 38.66 (transcriber put a '?' on it)"}
    hinge_offset_e: {value: 0.0, unit: m, heroes: e, note: "commented alternative 0.31 m (used in practBo105.m, rigidBo105k0.m). Rigid rotor is represented by the centre-spring kBeta"}
    kBeta:      {value: 113330, unit: N m/rad, padfield: K_beta}
    IBeta:      {value: 231.7, unit: kg m^2, padfield: I_beta}
    ITheta:     {value: 7, unit: kg m^2, heroes: "ITheta (blade pitch inertia; HEROES estimate; not a Padfield number)"}
    IZeta:      {value: 238.7, unit: kg m^2, heroes: "IZeta = IBeta+ITheta (comment 'My own')"}
    blade_mass: {value: 40.2, unit: kg, heroes: bm}
    xGB:        {value: 2.445, unit: m, heroes: xGB, note: "comment '(R-0)/2'"}
    k_flag:     {value: 0, heroes: "k (0 main rotor, 1 tail rotor: HEROES rotor-type flag)"}
    profile_model: "@cl1cd2 (cl linear, cd quadratic in alpha)"
    derived:   # computed here with HEROES formulae (rho = 1.225), not in the file
      solidity_sigma: 0.07002
      lock_number_gamma: 5.0717
      lambda_beta_squared: 1.24811
      stiffness_number_S_beta: 0.39137
      tip_speed_OmegaR: {value: 218.004, unit: m/s}

  tail_rotor:
    # source: heroes/heroesData/rigidHe/rigidBo105.m (struct tailRotor)
    R:          {value: 0.95, unit: m, padfield: R_T}
    Omega:      {value: 232.478, unit: rad/s, heroes: "Omega = 2220*2*pi/60 (2220 rpm) - converted"}
    Nb:         {value: 2, unit: "-"}
    chord:      {value: 0.18, unit: m, heroes: c0}
    solidity_derived: {value: 0.1206, unit: "-", note: "derived 2*0.18/(pi*0.95)"}
    a0T:        {value: 5.7, unit: 1/rad, heroes: "cldata = [5.7 0] (comment: Padfield [5.7 0])"}
    twist:      {value: 0, unit: rad}
    cddata:     {value: [0.008, 0.00961, 0.29395], unit: "-", note: "delta0T = 0.008; practBo105.m comment 'Padfield [9.5? ? 0.008]'"}
    hinge_offset_e: {value: 0.0, unit: m}
    kBeta:      {value: 1.0e+100, unit: N m/rad, note: "rigid tail rotor"}
    IBeta:      {value: 1.805, unit: kg m^2, note: "comment bm/3*R^2"}
    ITheta:     {value: 0.0648, unit: kg m^2}
    IZeta:      {value: 1.8698, unit: kg m^2}
    xGB:        {value: 0.475, unit: m, note: "R/2"}
    blade_mass: {value: 6, unit: kg, note: "comment 'main rotor bm/(R*c)*(Rt*ct)'"}
    delta3:     "not given"
    position:   # source: rigidBo105.m geometry
      ltr: {value: -5.9226, unit: m, heroes: "ltr = -6+0.0774", padfield: "l_T = 6.0 aft (HEROES origin shift +0.0774, see geometry note)"}
      dtr: {value: -0.3, unit: m, note: "lateral offset (y), HEROES value"}
      htr: {value: -1.72, unit: m, padfield: "h_T = 1.72 above", note: "rigidBo105e0.m uses -1.72+0.0774"}
      thetatr: {value: 0, unit: rad}

  geometry:
    # source: heroes/heroesData/rigidHe/rigidBo105.m (struct geometry)
    # File comment (ALVARO 2015/02/24): Padfield's Of is the projection of main rotor
    # point A, so Padfield's xcg = 0.0163*R = 0.08033 m becomes HEROES
    # xcg = 0.08033 + h*sin(epsilony) = 0.08033+0.0774; ltr, lvf, llHTP, lrHTP shifted the same way.
    xcg:        {value: 0.15773, unit: m, heroes: "0.08033+0.0774", padfield: "xcg = 0.0163 (fraction of R) = 0.08033 m"}
    ycg:        {value: 0, unit: m}
    zcg:        {value: 0, unit: m}
    shaft_tilt_epsilony: {value: -0.0523, unit: rad, padfield: "gamma_s = 0.0523 (3 deg) forward"}
    epsilonx:   {value: 0, unit: rad}
    hub_height_h: {value: 1.48, unit: m, padfield: h_R}
    hub_ls_ds:  {value: [0, 0], unit: m, note: "hub x,y offset from Of"}

  fuselage:
    # source: heroes/heroesData/rigidHe/rigidBo105.m (struct fuselage) - ACTIVE model is
    #   @generalFus (generic HEROES tables, heroes/heroesData/fuselage/generalFus.m),
    #   the Padfield polynomials @PadBo105Fus are only commented out.
    lf: {value: 8.56, unit: m, note: "reference length for moments"}
    Sp: {value: 7.5, unit: m^2, note: "plan (reference) area for X, Z, M"}
    Ss: {value: 8.3, unit: m^2, note: "side area for Y, L, N"}
    kf: 1
    # CHECK BEFORE USE (independent feasibility check on a Helisim-level model built from this file):
    #   with M_f and N_f exactly as below, the model's M_w at 60 / 100 kt is about 3-5 times the
    #   published Helisim value and N_v about 0.3-0.5 times it, while every rotor-dominated
    #   derivative matches within a few per cent; scaling M_f and N_f by about 0.3 brings M_w, M_u
    #   and N_v within 20%. That factor is close to 0.3048 (foot/metre), so the transcription's
    #   moment units or reference length may be wrong. Not resolved: compare with Padfield's own
    #   table before relying on these moment polynomials, and state the choice made.
    padfield_polynomials:
      # source: heroes/heroesData/fuselage/PadBo105Fus.m
      # The file divides each polynomial by 0.5*1.225*30.48^2*S (and *lf for moments):
      # so the polynomials are forces [N] / moments [N m] at V = 30.48 m/s (100 ft/s),
      # rho = 1.225. alpha_f, beta_f in rad. Valid |alpha_f| < 20 deg, |beta_f| < 20 deg;
      # outside that the file interpolates HEROES generic coefficient tables.
      reference: {V: 30.48 m/s, rho: 1.225 kg/m^3, S_XZM: 7.5 m^2, S_YN: 8.3 m^2, l: 8.56 m}
      X_f: {coeffs_a0_a1_a2_a3: [-580.6, -454, 6.2, 4648.9], unit: N, var: alpha_f}
      Z_f: {coeffs_a0_a1_a2_a3: [-51.1, -1202, 1515.7, -604.2], unit: N, var: alpha_f}
      M_f: {coeffs_a0_a1_a2_a3: [-1191.8, 12752, 8201.3, -5796.7], unit: N m, var: alpha_f}
      Y_f: {coeffs_b0_b1_b2_b3: [-6.9, -2399.0, -1.7, 12.7], unit: N, var: beta_f}
      N_f: {coeffs_b1: -10028, unit: N m, var: beta_f}
      L_f: 0
      large_angle_tables:   # same tables in PadBo105Fus.m and PadPumaFus.m (HEROES generic, not Padfield)
        alpha_X_deg: [-180, -160, -90, -30, 0, 20, 90, 160, 180]
        CX:          [0.1, 0.08, 0.0, -0.07, -0.08, -0.07, 0.0, 0.08, 0.1]
        alpha_Z_deg: [-180, -160, -120, -60, -20, 0, 20, 60, 120, 160, 180]
        CZ:          [0.0, 0.15, 1.3, 1.3, 0.15, 0.0, -0.15, -1.3, -1.3, -0.15, 0]
        alpha_M_deg: [-205, -160, -130, -60, -25, 25, 60, 130, 155, 200]
        CM:          [0.02, -0.03, 0.1, 0.1, -0.04, 0.02, -0.1, -0.1, 0.02, -0.03]
        beta_Y_deg:  [-180, -150, -20, 0, 20, 150, 180]
        CY:          [0, 0.5235, 0.5235, -0.001213, -0.5235, -0.5235, 0]
        beta_N_deg:  [-180, -120, -70, -25, 0, 25, 70, 120, 180]
        CN:          [0, -0.1, -0.1, 0.005, 0, -0.005, 0.1, 0.1, 0]

  horizontal_tail:
    # source: heroes/heroesData/rigidHe/rigidBo105.m (leftHTP, rightHTP: two identical halves)
    S_total: {value: 0.803, unit: m^2, padfield: S_tp, heroes: "2 x S = 2 x 0.4015"}
    chord:   {value: 0.4, unit: m, note: "HEROES value"}
    incidence: {value: 0.0698, unit: rad, padfield: alpha_tp0, heroes: theta}
    position:
      llHTP_lrHTP: {value: -4.4826, unit: m, heroes: "-4.56+0.0774", padfield: "l_tp = 4.56 aft"}
      dlHTP_drHTP: {value: [-0.969, 0.969], unit: m, note: "half-span centres, HEROES value"}
      h: {value: 0, unit: m}
    lift_curve:
      rigidBo105: "@naca0012 2-D airfoil tables (get2DStabilizerActions)"
      PadfieldBo105: {formula: "Cl = 3.262*alpha, |Cl| <= 2, Cd = Cm = 0", a_tp: 3.262, unit: 1/rad,
                      source: heroes/heroesData/airfoil/HTPBo105Padf.m, model: "get1DStabilizerActions (z-force only, 'as Padfield's')"}

  vertical_fin:
    # source: heroes/heroesData/rigidHe/rigidBo105.m (verticalFin)
    S:       {value: 0.805, unit: m^2, padfield: S_fn}
    chord:   {value: 0.3, unit: m, note: "HEROES value"}
    incidence: {value: 0.08116, unit: rad, padfield: beta_fn0, note: "sign per HEROES fin frame (Gammavf = pi/2)"}
    position:
      lvf: {value: -5.3386, unit: m, heroes: "-5.416+0.0774", padfield: "l_fn = 5.416 aft"}
      dvf: {value: 0, unit: m}
      hvf: {value: -0.86, unit: m, note: "HEROES value (practBo105.m uses -2.04)"}
      Gammavf: {value: 1.5708, unit: rad, heroes: "pi/2"}
    lift_curve:
      rigidBo105: "@naca0012 2-D tables"
      PadfieldBo105: {formula: "Cl = 2.704*alpha, |Cl| <= 2, Cd = Cm = 0", a_fn: 2.704, unit: 1/rad,
                      source: heroes/heroesData/airfoil/vfBo105Padf.m}

  transmission:
    # source: rigidBo105.m (HEROES assumption, not Padfield)
    etaTmr: 0.12
    etaTtr: 0.07

  not_in_repo: ["tail-rotor gear ratio gT", "main/tail Lock number and lambda_beta^2 as numbers (derivable; see derived)", "delta3", "ground-effect and wake/downwash factors", "Padfield delta2 as a clean number (only the '38.66?' comment)", "Padfield tailplane/fin heights"]

  variants_with_different_numbers:
    - "heroes/heroesData/rigidHe/practBo105.m (teaching variant): e 0.31 m, theta1 -0.15, cddata [0.01 0 0], xGB 2.1, TR Omega 229 rad/s, TR c 0.179, TR cddata [0.01 0 0], xcg 0.080033 (no origin shift), epsilony -3*pi/180, ltr -6, htr -1.2, lvf -5.416, hvf -2.04, HTP c 0.3, llHTP -4.56, fuselage Sp 10 Ss 12, fuselage/fin/HTP inactive."
    - "heroes/heToolBoxOld/Data/parametrosBo105.m (old toolbox, author: 'many values must be checked'): MTOW 2200, R 4.91, Omega 44.4, c 0.27, Ip 231.7, e_rp 0.14, k_beta 113330, Mp 60, xGB 2.3, theta1 -0.14, h 1.48, eps_y -3 deg, TR R 0.95, TR b 4 (!), TR c 0.12, lRAH -6, dRA -0.3, lRAV 1.2, SP 9, SS 10, HTP S 0.803 c 0.3 theta 0.0698 at -4.96, VF S 0.805 c 0.3 theta 0.08116 at -5.416."
    - "heroes/heroesData/he/mbb_bo_105.m (performance model): R 49.2 as written (wrong scale; 218/49.2 gives Omega), Omega 218/49.2, W 2500*9.8 N."

  trim_flight_test:
    # Digitized by HEROES authors from Padfield figures ("[1] Padfield 1996"):
    #   Theta  : Fig 4.6(a) p198  -> heroes/heroesData/validationData/Bo105/ThetaBo105FlightTest.m
    #   theta1s: Fig 4.10(a) p203 -> .../theta1SBo105FlightTest.m
    #   theta1c: Fig 4.10(b) p203 -> .../theta1CBo105FlightTest.m
    #   theta0 : Fig 4.10(c) p203 -> .../theta0Bo105FlightTest.m
    #   theta0T: Fig 4.10(d) p203 -> .../theta0trBo105FlightTest.m
    #   power  : Fig 4.11 p203    -> .../PowerBo105FlightTest.m
    # Same points: heroes/heroesData/*.dat and validationData/Padfield95/getPadfieldFlightTest.m.
    # Speeds in knots (files multiply by 0.5144444 to get m/s), angles in deg, power in kW.
    # In the .m files the first speed of Theta and theta0 is replaced by 0.1 kn
    # (.dat files: -1.67948 and -0.486322).
    Theta:   {V_kn: [0.1, 4.93535, 7.99823, 15.7215, 17.0566, 26.6451, 38.586, 48.112, 59.3925, 67.0854, 77.8983, 95.7812],
              deg: [2.71375, 2.86011, 2.43131, 2.57816, 3.15231, 3.2283, -0.207649, 0.119242, -0.664335, -1.87968, -2.26915, -4.34026]}
    theta0:  {V_kn: [0.1, 7.78116, 12.6444, 19.9392, 25.7751, 34.0426, 50.0912, 60.304, 70.5167, 80.7295, 100.182],
              deg: [14.2571, 13.8286, 13.4857, 13.0571, 12.6, 12.2857, 12.0857, 12.1429, 12.5714, 13.0571, 14.5143]}
    theta1c: {V_kn: [2.65586, 4.14959, 11.4295, 14.0182, 20.8418, 25.2175, 31.9388, 40.5269, 51.0652, 60.6236, 70.6959, 79.3256, 99.5342],
              deg: [1.09977, 1.31393, 1.54185, 2.34163, 2.68388, 2.85492, 2.74003, 2.35355, 2.06689, 1.70889, 1.4937, 1.29293, 1.14827]}
    theta1s: {V_kn: [1.44441, 8.63416, 14.3662, 16.9059, 24.2143, 35.8069, 44.993, 55.627, 64.8823, 77.4731, 84.6629, 104.854],
              deg: [2.00007, 1.56759, 1.16447, 0.0201166, -0.0695236, -0.504358, -0.823603, -1.20077, -1.32003, -1.69825, -2.13073, -3.17024]}
    theta0T: {V_kn: [2.40206, 3.78385, 12.3656, 15.2251, 22.5264, 31.0155, 39.5844, 70.52, 82.6223, 101.012],
              deg: [10.573, 9.99931, 9.16623, 8.87898, 5.20743, 3.54283, 2.59506, 3.42105, 3.90634, 4.59121]}
    power:   {V_kn: [4.021074, 6.340282, 8.185368, 11.677638, 20.415916, 21.690853, 26.500183, 33.045701, 45.874481, 58.919805, 68.735119, 77.856175, 99.220572],
              kW: [392.962773, 379.615747, 345.218656, 333.268293, 307.953787, 282.682927, 270.724861, 246.826701, 217.277706, 229.833119, 236.09157, 264.810441, 351.703894]}

lynx:
  # ---------------------------------------------------------------------------
  # source: heroes/heroesData/rigidHe/rigidLynx.m  (DRA research Lynx ZD559, "Information
  #   taken from [1] Padfield 1996"). The file has a checklist mapping every Padfield
  #   Appendix-4B symbol to a HEROES field; the Padfield values are assigned as named
  #   variables at the top of the file (copied below). "At 25/04/2014 this was a
  #   blatant ripoff of practLynx".
  # ---------------------------------------------------------------------------
  source_files:
    main: heroes/heroesData/rigidHe/rigidLynx.m
    teaching_variant: heroes/heroesData/rigidHe/practLynx.m
    trim_figures: heroes/heroesData/validationData/Lynx/padfieldFigure4_*_data.m
    linear_A_B: heroes/heroesData/validationData/Lynx/HelisimLynxStabilityMatrices.m, HelisimLynxControlMatrices.m

  mass_inertia:
    # source: heroes/heroesData/rigidHe/rigidLynx.m
    mass: {value: 4314.7, unit: kg, padfield: Ma, heroes: "W = Ma*g"}
    Ixx:  {value: 2767.1, unit: kg m^2, padfield: Ixx}
    Iyy:  {value: 13904.5, unit: kg m^2, padfield: Iyy}
    Izz:  {value: 12208.8, unit: kg m^2, padfield: Izz}
    Ixz:  {value: 2034.8, unit: kg m^2, padfield: Ixz}

  main_rotor:
    # source: heroes/heroesData/rigidHe/rigidLynx.m
    R:       {value: 6.4, unit: m, padfield: R}
    Omega:   {value: 35.63, unit: rad/s, padfield: Omega_idle}
    Nb:      {value: 4, unit: "-", padfield: Nb}
    chord:   {value: 0.391, unit: m, padfield: c}
    a0:      {value: 6.0, unit: 1/rad, padfield: a0}
    twist:   {value: -0.14, unit: rad, padfield: theta_tw}
    delta0:  {value: 0.009, unit: "-", padfield: delta0}
    delta2_padfield: {value: 37.983, unit: "-", padfield: delta2, note: "in file, then overwritten: 'Because delta2 values provided by Padfield are in doubt we impose a zero value' -> cddata = [0.009 0 0]"}
    kBeta:   {value: 166352, unit: N m/rad, padfield: K_beta}
    IBeta:   {value: 678.14, unit: kg m^2, padfield: I_beta}
    gamma_padfield: {value: 7.12, unit: "-", padfield: gamma, note: "commented out in file ('it is redundant')"}
    lambda_beta2: "Padfield symbol listed in checklist, value NOT transcribed"
    hinge_offset_e: {value: 0, unit: m, note: "'[1] does not seem to use it'; practLynx.m uses 0.52 m"}
    ITheta:  {value: 15, unit: kg m^2, note: "assumption (value of practLynx)"}
    IZeta:   {value: 693.14, unit: kg m^2, note: "IBeta + ITheta"}
    blade_mass: {value: 60.3, unit: kg, heroes: bm, note: "from practLynx, not Padfield"}
    xGB:     {value: 2.51, unit: m, note: "from practLynx, not Padfield"}
    derived:   # computed here, not in file
      solidity_sigma: 0.07779
      lock_number_gamma: 7.1099
      lambda_beta_squared: 1.19323
      stiffness_number_S_beta: 0.21742
      tip_speed_OmegaR: {value: 228.032, unit: m/s}

  tail_rotor:
    # source: heroes/heroesData/rigidHe/rigidLynx.m
    R:       {value: 1.106, unit: m, padfield: R_T}
    gear_ratio_gT: {value: 5.8, unit: "-", padfield: g_T}
    Omega:   {value: 206.654, unit: rad/s, heroes: "Omega_idle*gT", note: "derived 35.63*5.8"}
    Nb:      {value: 4, unit: "-", note: "'Padfield page 261 looking at Lynx drawings'"}
    solidity: {value: 0.208, unit: "-", padfield: s_T}
    chord:   {value: 0.18068, unit: m, heroes: "cT = sT*pi*RT/bT", note: "derived"}
    a0T:     {value: 6.0, unit: 1/rad, padfield: a0T}
    deltaT0: {value: 0.008, unit: "-", padfield: deltaT0}
    deltaT2: {value: 5.334, unit: "-", padfield: deltaT2, note: "put into cddata(3) (alpha^2 coefficient) - not converted"}
    delta3:  {value: -0.7854, unit: rad, note: "line 'delta3 = -45*pi/180; % we do not have this variable' is commented out; checklist says delta3 = atan(k_3)"}
    kBeta:   {value: 1.0e+100, unit: N m/rad, note: "rigid, 'my own'"}
    blade_inertias: "computed by heroes/heroesDataTools/massBlade_mr2inertiaBlade_tr.m (uniform blade, same mass/length as main rotor)"
    position:
      ltr: {value: -7.66, unit: m, padfield: "l_T = 7.66"}
      dtr: {value: 0.0, unit: m}
      htr: {value: -1.146, unit: m, padfield: "h_T = 1.146"}

  geometry:
    # source: heroes/heroesData/rigidHe/rigidLynx.m
    xcg: {value: -0.0198, unit: "as coded: m; Padfield: fraction of R", padfield: xcg,
          note: "INCONSISTENT: Padfield xcg is a fraction of R (cf. Bo105/Puma files); -0.0198*6.4 = -0.12672 m; practLynx.m uses -0.126 m"}
    shaft_tilt: {value: 0.0698, unit: rad, padfield: gamma_s, heroes: "epsilony = -gamma_s"}
    hub_height_h: {value: 1.274, unit: m, padfield: h_R}
    note: "No Of-origin shift applied (unlike rigidBo105)"

  fuselage:
    # source: heroes/heroesData/rigidHe/rigidLynx.m - generic @generalFus, lf 8.56, Sp 10, Ss 12
    # (identical to practBo105 placeholders). NO Lynx-specific fuselage aerodynamics in the repo.
    lf: {value: 8.56, unit: m, note: placeholder}
    Sp: {value: 10, unit: m^2, note: placeholder}
    Ss: {value: 12, unit: m^2, note: placeholder}

  horizontal_tail:
    # source: heroes/heroesData/rigidHe/rigidLynx.m (right-hand tailplane only; left HTP inactive)
    S:         {value: 1.197, unit: m^2, padfield: S_tp}
    span:      {value: 1.776, unit: m, note: "from Padfield p261 drawing"}
    chord:     {value: 0.67399, unit: m, note: "derived Stp/brHTP"}
    incidence: {value: -0.0175, unit: rad, padfield: alpha_tp0}
    position:
      lrHTP: {value: -7.66, unit: m, padfield: "l_tp = 7.66"}
      drHTP: {value: 0.888, unit: m, note: "span/2, 'my own'"}
      hrHTP: {value: 0, unit: m}
    lift_curve: "@naca0012 2-D tables (no Padfield a_tp transcribed)"

  vertical_fin:
    # source: heroes/heroesData/rigidHe/rigidLynx.m
    S:         {value: 1.107, unit: m^2, padfield: S_fn}
    chord:     {value: 0.3, unit: m, note: placeholder}
    incidence: {value: -0.0524, unit: rad, padfield: beta_fn0}
    position:
      lvf: {value: -7.48, unit: m, padfield: "l_fn = 7.48"}
      hvf: {value: -2.04, unit: m, note: "placeholder copied from practBo105"}
    lift_curve: "@naca0012 2-D tables (no Padfield a_fn transcribed)"

  transmission: {etaTmr: 0.12, etaTtr: 0.07, note: "'blatant rip-off from Bo105'"}

  variants_with_different_numbers:
    - "heroes/heroesData/rigidHe/practLynx.m: e 0.52 m, cddata [0.015 0 0], TR a 5.7, TR Omega 206, TR c 0.18, xcg -0.126, epsilony -2*pi/180 (not 0.0698), others as above."
    - "heroes/heroesData/he/lynx.m (performance): Omega 34, W 42300 N, TR Omega 195 ('my own')."

  trim_and_response_figures:
    # Padfield trim figures digitized by HEROES authors (2007 ed.). These are Helisim
    # results/figure curves, not stated to be flight test.
    fig4_6b_pitch_vs_turn_rate:
      source: heroes/heroesData/validationData/Lynx/padfieldFigure4_6b_data.m
      condition: "80 kn, climb angle gammaT = [0, 0.1, 0.15] rad"
      turn_rate_rad_s:
        gammaT_0:    [0.0105717, 0.0476257, 0.0880502, 0.126789, 0.167231, 0.202043, 0.240238, 0.278432, 0.316638, 0.355984, 0.387466, 0.399842]
        gammaT_0.1:  [0.0113313, 0.0441531, 0.07866, 0.1098080, 0.143776, 0.180484, 0.214991, 0.251733, 0.287948, 0.325297, 0.360479, 0.397424]
        gammaT_0.15: [0.0102158, 0.0364033, 0.0625569, 0.0881714, 0.123998, 0.162127, 0.193427, 0.229849, 0.270236, 0.306647, 0.346921, 0.400069]
      Theta_rad:
        gammaT_0:    [0.024527, 0.0256198, 0.026721, 0.027818, 0.0281691, 0.0290063, 0.0293518, 0.0296973, 0.0295428, 0.0286411, 0.0277196, 0.0270005]
        gammaT_0.1:  [0.0307106, 0.0381556, 0.0456092, 0.0527856, 0.0597169, 0.0682212, 0.0756749, 0.0834, 0.0903429, 0.097032, 0.101891, 0.104941]
        gammaT_0.15: [0.0347002, 0.0423199, 0.0491897, 0.0565623, 0.066134, 0.0769442, 0.0857885, 0.0961073, 0.107156, 0.117225, 0.125774, 0.133259]
    fig4_7_beta1C_vs_V:
      source: heroes/heroesData/validationData/Lynx/padfieldFigure4_7_data.m
      V_kn:      [5.21982, 14.5481, 26.0242, 37.7444, 48.7569, 61.4485, 73.1785, 86.8367, 99.5529, 111.791, 125.962, 138.717, 151.009, 162.607]
      beta1C_rad: [0.00677999, 0.00669218, 0.00634885, 0.00623853, 0.0066055, 0.00719199, 0.0075522, 0.00860021, 0.010363, 0.0121304, 0.0148207, 0.0184657, 0.022821, 0.0283593]
    fig4_8a_roll_vs_V:
      source: heroes/heroesData/validationData/Lynx/padfieldFigure4_8a_data.m
      V_kn:    [1.1643, 8.37467, 13.2582, 18.4224, 23.8708, 28.7345, 34.4702, 39.6328, 46.5327, 54.3063, 63.2474, 70.4677, 78.5681, 85.2334, 92.7691, 99.4508, 105.555, 110.796, 116.329, 121.867, 125.955, 129.756, 133.556, 137.648]
      Phi_deg: [-3.14443, -3.08935, -2.98033, -2.84115, -2.68387, -2.50256, -2.33922, -2.19402, -2.06066, -1.95129, -1.88394, -1.865, -1.89415, -1.95961, -2.03701, -2.16271, -2.28848, -2.43243, -2.58237, -2.7564, -2.90651, -3.0687, -3.22487, -3.39305]
    fig4_9_sideslip_trim:
      source: heroes/heroesData/validationData/Lynx/padfieldFigure4_9_data.m
      note: "20 (x, betaf0) pairs each for Phi, CT0tr, beta1C, beta1S (rad per file header); not copied here, read the file"
    table4_1: "heroes/heroesTest/validation/padfieldTable4_1.m reproduces Table 4.1 (trim forces/moments, Lynx 80 kn climbing turn) with HEROES; the Padfield table values are not in the repo"

puma:
  # ---------------------------------------------------------------------------
  # source: heroes/heroesData/rigidHe/rigidPuma.m (label 'practPuma'; listed as
  #   "Puma SA330 helicopter as defined by [1]" in rigidHe/Contents.m). The tail rotor
  #   block is preceded by "Non corresponding values from now on to. Not used by this
  #   moment". No per-line Padfield checklist as in rigidLynx.
  # Cross-check: heroes/heroesData/rigidHe/Puma.m marks several lines "%Padfield" /
  #   "%Padfield pdf"; values agree with rigidPuma except where noted.
  # ---------------------------------------------------------------------------
  source_files:
    main: heroes/heroesData/rigidHe/rigidPuma.m
    annotated_variant: heroes/heroesData/rigidHe/Puma.m
    teaching_variant: heroes/heroesData/rigidHe/practPuma.m
    fuselage_polynomials: heroes/heroesData/fuselage/PadPumaFus.m
    htp_lift: heroes/heroesData/rigidHe/HTPPumaPadf.m
    fin_lift: heroes/heroesData/rigidHe/vfPumaPadf.m
    linear_A_B: heroes/heroesData/validationData/Puma/HelisimPumaStabilityMatrices.m, HelisimPumaControlMatrices.m

  mass_inertia:
    # source: rigidPuma.m (identical in Puma.m, practPuma.m)
    mass: {value: 5805, unit: kg, heroes: "W = 5805*9.8 N"}
    Ixx:  {value: 9638, unit: kg m^2}
    Iyy:  {value: 33240, unit: kg m^2}
    Izz:  {value: 25889, unit: kg m^2}
    Ixz:  {value: 2226, unit: kg m^2}

  main_rotor:
    # source: heroes/heroesData/rigidHe/rigidPuma.m
    R:       {value: 7.5, unit: m}
    Omega:   {value: 27, unit: rad/s}
    Nb:      {value: 4, unit: "-"}
    chord:   {value: 0.5401, unit: m}
    a0:      {value: 5.73, unit: 1/rad, note: "comment 'Padfield [6.113 0]' is a leftover from Bo105; Puma.m marks 5.73 as '% Padfield'"}
    twist:   {value: -0.14, unit: rad, note: "practPuma.m: -0.1"}
    cddata:  {value: [0.008, 0.00961, 0.29395], unit: "-", note: "delta0 = 0.008; delta1/delta2 are the HEROES Bo105 alpha-polynomial values"}
    hinge_offset_e: {value: 0.0, unit: m, note: "commented '.64'; Puma.m and practPuma.m use e = 0.64 m TOGETHER with kBeta (double counting risk)"}
    kBeta:   {value: 48149, unit: N m/rad}
    IBeta:   {value: 1280, unit: kg m^2}
    ITheta:  {value: 30, unit: kg m^2}
    IZeta:   {value: 1310, unit: kg m^2, note: "IBeta+ITheta"}
    blade_mass: {value: 65.2, unit: kg}
    xGB:     {value: 3.75, unit: m, note: "commented alternative 3.22 (used in Puma.m, practPuma.m)"}
    derived:   # computed here (e = 0), not in file
      solidity_sigma: 0.09169
      lock_number_gamma: 9.3713
      lambda_beta_squared: 1.05160
      lambda_beta_squared_if_e_0.64_xGB_3.22: 1.15657
      stiffness_number_S_beta: 0.04405
      tip_speed_OmegaR: {value: 202.5, unit: m/s}

  tail_rotor:
    # source: rigidPuma.m ("Non corresponding values ... Will be update when needed")
    R:       {value: 1.56, unit: m}
    Nb:      {value: 5, unit: "-"}
    Omega:   {value: 130.14, unit: rad/s, heroes: "27*4.82", note: "derived; implies gear ratio gT = 4.82. practPuma: 129.8; Puma.m: 44.4*4.91/.95 = 229.48 (Bo105 tip speed - wrong)"}
    chord:   {value: 0.1176, unit: m, note: "sigma_T = 0.120 (derived). Puma.m/practPuma.m: 0.186 m -> sigma_T = 0.190"}
    a0T:     {value: 5.73, unit: 1/rad, note: "comment 'Padfield [5.7 0]'; practPuma uses 5.7"}
    cddata:  {value: [0.008, 0.00961, 0.29395], unit: "-"}
    IBeta:   {value: 2.395, unit: kg m^2}
    ITheta:  {value: 0.014, unit: kg m^2}
    IZeta:   {value: 2.409, unit: kg m^2}
    xGB:     {value: 0.78, unit: m}
    blade_mass: {value: 2.95, unit: kg, note: "'my own'"}
    kBeta:   {value: 1.0e+100, unit: N m/rad}
    delta3:  "not given"
    position:
      ltr: {value: -9, unit: m, note: "Puma.m '%Padfield'"}
      dtr: {value: 0.0, unit: m, note: "Puma.m: 0.66 ('my own pdf based')"}
      htr: {value: -1.587, unit: m, note: "Puma.m '%Padfield'"}

  geometry:
    # source: rigidPuma.m
    xcg: {value: 0.0375, unit: m, note: "= 0.005*R; Puma.m has 0.005 marked '%Padfield' (Padfield fraction of R)"}
    shaft_tilt_epsilony: {value: -0.0873, unit: rad, note: "5 deg forward; practPuma -4 deg"}
    hub_height_h: {value: 2.157, unit: m}

  fuselage:
    # source: rigidPuma.m - active model generic @generalFus; Padfield polynomials in PadPumaFus.m
    lf: {value: 14.06, unit: m, note: "Puma.m: 14 ('Padfield pdf')"}
    Sp: {value: 24.6, unit: m^2}
    Ss: {value: 30.6, unit: m^2}
    padfield_polynomials:
      # source: heroes/heroesData/fuselage/PadPumaFus.m ; same conventions as Bo105 block
      # (N or N m at V = 30.48 m/s, rho 1.225, alpha/beta in rad, |angle| < 20 deg)
      reference: {V: 30.48 m/s, rho: 1.225 kg/m^3, S_XZM: 24.6 m^2, S_YN: 30.6 m^2, l: 14.06 m}
      X_f: {coeffs_a0_a1_a2_a3: [-822.9, 44.5, 911.9, 1663.6], unit: N}
      Z_f: {coeffs_a0_a1_a2_a3: [-458.2, -5693.7, 2077.3, -3958.9], unit: N}
      M_f: {coeffs_a0_a1_a2_a3: [-1065.7, 8745.0, 12473.5, -10033.0], unit: N m}
      Y_f: {coeffs_b1: -11672.0, unit: N}
      N_f: {coeffs_b1_b3: [-24269.2, 97619.0], unit: N m, form: "N = b1*beta + b3*beta^3"}
      L_f: 0
      large_angle_tables: "same as bo105.fuselage.padfield_polynomials.large_angle_tables"

  horizontal_tail:
    # source: rigidPuma.m (rightHTP; leftHTP S = 0). Puma.m puts the same surface on the left.
    S:         {value: 1.34, unit: m^2, note: "Puma.m '%Padfield'"}
    chord:     {value: 0.635, unit: m, note: "S/b per Puma.m -> span 2.11 m"}
    incidence: {value: -0.0262, unit: rad, note: "Puma.m '%Padfield'"}
    position:
      lrHTP: {value: -9, unit: m}
      drHTP: {value: 1.055, unit: m}
      hrHTP: {value: -1.587, unit: m}
    lift_curve_padfield:
      # source: heroes/heroesData/rigidHe/HTPPumaPadf.m (file not wired into rigidPuma; naca0012 used)
      formula: "Cl = 3.7*(alpha - 3.92*alpha^3), |Cl| <= 2, Cd = Cm = 0"

  vertical_fin:
    # source: rigidPuma.m
    S:         {value: 1.395, unit: m^2, note: "Puma.m '%Padfield'"}
    chord:     {value: 0.635, unit: m}
    incidence: {value: 0.0175, unit: rad, note: "Puma.m: -0.0175 '%Padfield' (sign differs)"}
    position:
      lvf: {value: -9, unit: m}
      hvf: {value: -0.79, unit: m, note: "commented -1.587; Puma.m -1 ('???????')"}
    lift_curve_padfield:
      # source: heroes/heroesData/rigidHe/vfPumaPadf.m (used by rigidPuma with get2DStabilizerActions)
      formula: "Cl = 3.5*(11.143*alpha^3 - 85.714*alpha^5), |Cl| <= 2, Cd = Cm = 0"
      caution: "no linear term - looks like a garbled transcription, check against book"

  transmission: {etaTmr: 0.12, etaTtr: 0.07}

  trim_figures:
    fig4_7_beta1C_vs_V:
      source: heroes/heroesData/validationData/Lynx/padfieldFigure4_7_data.m (Puma part)
      V_kn:      [2.63747, 12.4262, 21.2591, 30.5669, 40.5894, 51.088, 62.3063, 74.4816, 86.422, 99.0783, 111.502, 123.211, 134.211, 144.734, 152.872, 160.776]
      beta1C_rad: [-0.0576254, -0.0569344, -0.0564792, -0.0565014, -0.0567634, -0.0572645, -0.0570532, -0.0563679, -0.0549678, -0.0535693, -0.0509799, -0.0481507, -0.0438912, -0.0396307, -0.0351263, -0.029669]
    flight_test: "none for Puma in repo"

inflow_and_interference_models:
  # HEROES modelling options, not helicopter data. source: heroes/heroesOptions/setHeroesRigidOptions.m
  default: "linearInflow = @wakeEqs, uniformInflowModel = @Cuerva, armonicInflowModel = @Coleman, interference = @noneInterf for fuselage, tail rotor, fin, HTPs"
  Cuerva_uniform:   # heroes/inducedVelocity/Cuerva.m
    equation: "CT + 2*A*lambda0*sqrt(mux^2 + muy^2 + (lambda0+muz')^2 + B^2*muz'^2) = 0"
    A: 0.745
    B: 0.447
  Glauert_uniform: "heroes/inducedVelocity/Glauert.m: CT + 2*lambda0*sqrt(mux^2+muy^2+(lambda0+muz')^2) = 0 (A = 1, B = 0)"
  harmonic_inflow:  # lambda1C = lambda0*(kx*cos psi_w + ky*sin psi_w) etc., wakeEqs.m
    Coleman: "kx = tan(xi/2) (1/tan(xi/2) for xi > pi/2), ky = 0"
    Drees:   "kx = 4/3*(1-1.8*mu^2)*tan(xi/2), ky = -2*mu"
    Pitt:    "kx = 15*pi/32*tan(xi/2)"
    White:   "kx = sqrt(2)*sin(xi)"
    Howlett: "kx = sin(xi)^2"
    Payne:   "kx = 4/3*tan(xi)/(1.2+tan(xi))"
  interference_options: "noneInterf, unitInterf, stepInterf, linearInterf, cosInterf = 0.5*(1-cos(pi*S)); HTP wake-immersion fraction S from wake skew xi and geometry (trim/stabilizer/leftHTPInterf.m); fuselage S = cos(xi) for |xi| < pi/2; fin and tail rotor S = 1"
  ground_effect: "none in the HEROES rigid model"

heroes_nonlinear_model_code:
  # Musero45/TFG. Paths of the key functions; summary only, no code copied.
  files:
    - heroes/trim/getHeForcesAndMoments.m        # sums gravity, main/tail rotor, fuselage, fin, L/R HTP forces and moments about the c.g.
    - heroes/trim/velocities.m                   # local velocities at each component, wake skew angle, interference factors
    - heroes/trim/rotor/thrustF.m                # rotor force coefficients (thrust + H/Y from tilt of the thrust vector), inertial and gravity terms
    - heroes/trim/rotor/completeF.m              # alternative: full blade-element H and Y forces including profile drag
    - heroes/trim/rotor/elasticM.m               # hub moments: centre-spring (S_beta), hinge-offset, inertial, gravity, aerodynamic torque
    - heroes/trim/rotor/aerodynamicM.m           # alternative hub-moment model
    - heroes/trim/rotor/flapping.m, flappingMatricesTaper.m   # quasi-steady multiblade flapping [beta0 beta1C beta1S] from a linear 3x3 solve
    - heroes/trim/rotor/aerodCoeffs.m            # closed-form (symbolically generated) blade-element coefficients
    - heroes/inducedVelocity/wakeEqs.m, Cuerva.m, Glauert.m, Coleman.m, Drees.m, Pitt.m   # inflow
    - heroes/trim/fuselage/getFuselageActions.m  # fuselage: 0.5*rho*V^2*S*K(alpha_f, beta_f)
    - heroes/trim/stabilizer/get1DStabilizerActions.m, get2DStabilizerActions.m   # tailplane/fin lift (1-D: normal force only)
    - heroes/trim/getNdHeTrimState.m, helicopterTrim.m    # nonlinear trim solve
    - heroes/stability/getStabilityEquations.m, getndHeLinearStabilityState.m   # 6-DOF equations, numerical linearisation to A, B
    - heroes/flightDynamics/getNonLinearDynamicsEquations.m, getndHeNonLinearDynamics.m   # time integration of the 9-state nonlinear model (+ trajectory)
    - heroes/trim/rotorNL/aeromechanicsNL.m, completeFNL.m    # optional numerical blade-element rotor on an (r, psi) grid (rigidNL* helicopters)
    - heroes/heroesDataTools/rigidHe2ndHe.m, rigidRotor2ndRotor.m   # non-dimensionalisation (gamma, lambda_beta^2, S_beta, mu_P, ...)
  assumptions:
    - "Rigid 6-DOF body. States (u,w,q,Theta,v,p,phi,r,psi), controls (theta0, theta1S, theta1C, theta0T). Everything non-dimensional on Omega*R, R, rho*pi*R^2*(Omega*R)^2"
    - "Rotor: rigid blades with quasi-steady first-harmonic multiblade flapping (no flap dynamics as states), centre-spring kBeta plus optional hinge offset e, linear twist and taper, linear lift (a0), drag polynomial delta0+delta1*alpha+delta2*alpha^2, closed-form integration over the disc (no stall, no reverse-flow or compressibility); optional numerical blade-element version (aeromechanicsNL)"
    - "Inflow: quasi-static uniform inflow (default Cuerva momentum variant A=0.745, B=0.447, or Glauert) plus a first-harmonic wake-skew distribution (default Coleman); no dynamic inflow states, no ground effect"
    - "Tail rotor: same analytic rotor model with a rigid hub (kBeta = 1e100), no delta3, no interference by default"
    - "Fuselage: look-up/polynomial coefficients in alpha_f and beta_f (generic table by default, Padfield polynomials optional); stabilisers: strip lift (1-D Padfield-style normal force, or 2-D airfoil polar); rotor-wake interference on fuselage/tail off by default (step, linear or cos options)"
    - "Rotor speed constant (EngineOn) unless the autorotation options are set; simplified transmission loss factors etaTmr/etaTtr"

consistency_checks:
  # Run here (derived). Quasi-steady hover estimates
  #   L_p ~ -(Nb*kBeta/2 + M*g*h_R) * 16/(gamma*Omega) / (1+S_beta^2) / (Ixx - Ixz^2/Izz),
  #   M_q ~ same / Iyy,
  # compared with the hover Helisim A matrices in heroes/heroesData/validationData/*/Helisim*StabilityMatrices.m.
  # The ratio L_p/M_q depends only on inertia, so it tests Ixx, Iyy, Izz, Ixz directly.
  bo105: {Lp_est: -12.01, Lp_A: -14.1949, Mq_est: -3.205, Mq_A: -3.7472, ratio_est: 3.748, ratio_A: 3.788}
  lynx:  {Lp_est: -9.60, Lp_A: -10.9759, Mq_est: -1.677, Mq_A: -1.8954, ratio_est: 5.727, ratio_A: 5.791}
  puma:  {Lp_est: -1.464, Lp_A: -1.6119, Mq_est: -0.416, Mq_A: -0.4506, ratio_est: 3.519, ratio_A: 3.577}
  lock_numbers_derived_vs_padfield_comment: "lynx derived 7.110 vs 7.12 in rigidLynx.m comment"
  validation_file_bug: "HelisimLynx*/HelisimPuma* files compute VOR with the Bo105 R=4.91 and Omega=44.4; use V (knots x 0.5144444) instead"

ah1s:
  # ---------------------------------------------------------------------------
  # source: JSBSim-Team/jsbsim, aircraft/ah1s/ah1s.xml, aircraft/ah1s/Engines/ah1s_rotor.xml,
  #   aircraft/ah1s/Engines/ah1s_tail_rotor.xml (author T. Kreitler, 2010; "created using
  #   publicly available data ... and guesses"; refs Bramwell R&M 3104, NASA TP-1285,
  #   TM-73254 (UH-1H), TM-84281).
  # Units as in the files (ft, slug, lbs, in, rpm); SI values are converted here with
  #   1 ft = 0.3048 m, 1 in = 0.0254 m, 1 lb = 0.45359237 kg, 1 slug ft^2 = 1.35581795 kg m^2,
  #   1 slug ft = 4.44822 kg m.
  # JSBSim structural frame: x aft, y right, z up, inches.
  # ---------------------------------------------------------------------------
  mass_inertia:
    # source: aircraft/ah1s/ah1s.xml <mass_balance>
    emptywt: {value: 8500.0, unit: lbs, SI: 3855.54 kg, note: "fuel tanks empty; comment 'grossweight: 6000 to 10000 lbs'"}
    Ixx: {value: 2593.0, unit: slug ft^2, SI: 3515.6 kg m^2}
    Iyy: {value: 14320.0, unit: slug ft^2, SI: 19415.3 kg m^2}
    Izz: {value: 12330.0, unit: slug ft^2, SI: 16717.2 kg m^2}
    Ixz: {value: 0.0, unit: slug ft^2}
    CG:  {x: 172.0, y: 0.0, z: 75.0, unit: in, note: "'allowed' range ~ 167 - 177"}
  main_rotor:
    # source: aircraft/ah1s/Engines/ah1s_rotor.xml ; location/orientation from ah1s.xml <propulsion>
    diameter:   {value: 44.0, unit: ft, SI: 13.4112 m, R_SI: 6.7056 m}
    numblades:  2
    chord:      {value: 2.25, unit: ft, SI: 0.6858 m}
    nominalrpm: {value: 324.0, unit: rpm, SI: 33.929 rad/s, note: "engine 6600 rpm / 20.37"}
    gearratio:  20.37
    liftcurveslope: {value: 6.0, unit: 1/rad}
    twist:      {value: -0.175, unit: rad, note: "no unit attribute; FGRotor.cpp default unit RAD"}
    hingeoffset: {value: 3.30, unit: ft, SI: 1.00584 m, note: "'hingeless 15%' (real AH-1S rotor is teetering)"}
    flappingmoment: {value: 1382.0, unit: slug ft^2, SI: 1873.74 kg m^2, note: "blade flap inertia; 'mass approx. 8.57 slug'"}
    massmoment: {value: 85.0, unit: slug ft, SI: 378.10 kg m, note: "blade mass x cg distance, 'estimated from mass'"}
    polarmoment: {value: 2900.0, unit: slug ft^2, SI: 3931.87 kg m^2}
    tiplossfactor: 1.0
    inflowlag:  {value: 0.09, unit: s}
    groundeffectexp: {value: 0.19, note: "ground-effect factor exp(-0.19*(height+shift)); comment: ~20% less hover torque near ground, vanishes ~50 ft AGL"}
    groundeffectshift: {value: 10, unit: ft, SI: 3.048 m}
    solidity:   {value: 0.06511, source: ah1s.xml metrics/rotor/solidity}
    tip_speed:  {value: 746.44, unit: ft/s, SI: 227.52 m/s, source: ah1s.xml aero/ref/vtip-fps}
    hub_location: {x: 176.0, y: 0.0, z: 153.0, unit: in, orient: "pitch 90 deg (shaft vertical, no tilt)"}
    hub_rel_cg: {dx_aft: 4.0 in, dz_up: 78.0 in, SI: "0.1016 m aft, 1.9812 m above c.g."}
    derived_lock_number: 5.44
  tail_rotor:
    # source: aircraft/ah1s/Engines/ah1s_tail_rotor.xml ; location from ah1s.xml
    diameter:   {value: 8.5, unit: ft, SI: 2.5908 m, R_SI: 1.2954 m}
    numblades:  2
    chord:      {value: 0.7, unit: ft, SI: 0.21336 m}
    nominalrpm: {value: 1660.0, unit: rpm, SI: 173.83 rad/s}
    gearratio:  {value: 3.9759, note: "relative to engine rpm (6600/1660)"}
    liftcurveslope: {value: 6.0, unit: 1/rad}
    twist: {value: 0.0, unit: rad}
    flappingmoment: {value: 1.45, unit: slug ft^2, SI: 1.966 kg m^2, note: "'guessed from ah1g lock number 2.23'"}
    massmoment: {value: 0.46, unit: slug ft, SI: 2.046 kg m}
    hingeoffset: {value: 0.015, unit: ft, SI: 0.004572 m}
    tiplossfactor: 1.0
    inflowlag: {value: 0.09, unit: s}
    derived_solidity: 0.1049
    derived_lock_number: 2.246
    location: {x: 496.67, y: 16.0, z: 119.0, unit: in, orient: "yaw 90 deg"}
    rel_cg: {dx_aft: 324.67 in, dy_right: 16.0 in, dz_up: 44.0 in, SI: "8.2466 m aft, 0.4064 m right, 1.1176 m above c.g."}
  airframe_aero:
    # source: aircraft/ah1s/ah1s.xml <metrics>, <aerodynamics>
    AERORP: {x: 176.0, y: 0.0, z: 55.0, unit: in}
    wing:   {area: 16.60 ft^2, span: 10.75 ft, chord: 1.54 ft, incidence: 8.50 deg, lift_slope: 5.5 /rad, CLmax: 1.92, SI: "1.542 m^2, 3.277 m, 0.469 m"}
    htail:  {area: 12.00 ft^2, arm: 16.50 ft, lift_slope: 3.5 /rad, CLmax: 1.83, SI: "1.115 m^2, 5.029 m", incidence: "varies with longitudinal cyclic (fcs/var-incidence-ht-rad table, 'experimental')"}
    vtail:  {area: 17.85 ft^2, arm: 25.00 ft, lift_slope: 3.5 /rad, CLmax: 1.83, SI: "1.658 m^2, 7.62 m"}
    fuselage: {ref_area: 99.00 ft^2, ref_area_SI: 9.197 m^2, ref_area_note: "solidity x disc area (aero/ref/area-ft2)", CD0_fus: 0.105, CDa90_fus: 0.600, CDb90_fus: 1.826}
    rotor_derivative_terms: "CMw_ht, CMq_ht, CNv_vt, CNr_vt linear in mu: 0 at mu 0 to -0.07/-0.09/0.07/-0.09 at mu 0.45"
