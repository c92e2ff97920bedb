# ADS-33E-PRF (US Army, 2000): small-amplitude criteria for hover and low speed, as tss-inverse's
# `tss_inverse hq` predicts Levels from them (docs/hq.md).
#
# NOT CERTIFICATION DATA. The standard's text and figures were NOT available when this file was
# written; its Level boundaries are drawn in its figures, which no accessible source reproduces
# as numbers. Each number below is as the project's research notes quote it, with their
# confidence mark:
#   H  consistent in two or more sources;
#   M  one source, or slight disagreement;
#   L  the shape or a remembered value only: not to be relied on.
# Where a source quotes a range, the file takes the value named in the entry's `assumption`.
# Replace this file (`tss_inverse hq --boundaries FILE`, Python `boundaries=`; the same schema)
# with the standard's own lines or a company's.
#
# Schema: `charts`, each with
#   criterion: attitude_bandwidth (x: omega_bw_rad_s, y: phase_delay_s) or
#              heave (x: T_hdot_eq_s, y: tau_hdot_eq_s);
#   axes: for attitude_bandwidth, the axes it applies to (roll, pitch, yaw);
#   mte_category: target_acquisition_and_tracking or all_other_mtes (heave: all);
#   better: right_below (a larger x and a smaller y are better: the bandwidth charts) or
#           left_below (a smaller x and a smaller y: the heave chart);
#   boundaries: `level_1` (the line between Levels 1 and 2) and `level_2` (between 2 and 3),
#     each a list of [x, y] points in order of non-decreasing x (.inf allowed). For right_below
#     a value is on the better side when x >= the first point's x and y <= the line at x (the
#     last point's y beyond it; at a vertical step the higher y); for left_below when
#     x <= the last point's x and y <= the line at x (the first point's y before it). Either
#     level may be null: not known, and the Level is then not predicted past it.
#   mark, source, assumption.
standard: ADS-33E-PRF
charts:
  - criterion: attitude_bandwidth
    axes: [roll]
    mte_category: target_acquisition_and_tracking
    better: right_below
    boundaries:
      level_1: [[2.5, 0.0], [2.5, 0.12], [.inf, 0.12]]
      level_2: [[1.25, 0.0], [1.25, .inf]]
    mark: L
    source: "research notes from memory of ADS-33E's hover and low-speed bandwidth figure"
    assumption: "Level 1/2 about 2.5 rad/s at small tau_p with a tau_p cap of about 0.12-0.15 s:
      2.5 rad/s and 0.12 s taken; Level 2/3 about 1.0-1.5 rad/s: 1.25 taken, no tau_p cap known"
  - criterion: attitude_bandwidth
    axes: [pitch]
    mte_category: target_acquisition_and_tracking
    better: right_below
    boundaries:
      level_1: [[2.0, 0.0], [2.0, 0.12], [.inf, 0.12]]
      level_2: [[1.25, 0.0], [1.25, .inf]]
    mark: L
    source: "research notes from memory of ADS-33E's hover and low-speed bandwidth figure"
    assumption: "Level 1/2 about 2.0 rad/s at small tau_p with a tau_p cap of about 0.12-0.15 s:
      2.0 rad/s and 0.12 s taken; Level 2/3 about 1.0-1.5 rad/s: 1.25 taken, no tau_p cap known"
  - criterion: attitude_bandwidth
    axes: [roll, pitch]
    mte_category: all_other_mtes
    better: right_below
    boundaries:
      level_1: [[2.0, 0.0], [2.0, 0.3], [.inf, 0.3]]
      level_2: [[1.25, 0.0], [1.25, .inf]]
    mark: L
    source: "research notes from memory; NASA's Level-1 ACAH design target (Malpica et al., VFS
      Forum 79, 2023): 2 rad/s, tau_p about 80 ms"
    assumption: "Level 1/2 about 2.0 rad/s with tau_p up to about 0.3 s (UCE 1, fully attended);
      Level 2/3 about 1.0-1.5 rad/s: 1.25 taken, no tau_p cap known"
  - criterion: attitude_bandwidth
    axes: [yaw]
    mte_category: target_acquisition_and_tracking
    better: right_below
    boundaries:
      level_1: [[3.5, 0.0], [3.5, .inf]]
      level_2: null
    mark: M
    source: "Padfield, Helicopter Flight Dynamics, Fig. 6.64 (text reproduced on heli-air.net)"
    assumption: "the Level 1/2 bandwidth alone (3.5 rad/s); its tau_p cap and the Level 2/3 line
      were not found"
  - criterion: heave
    mte_category: all
    better: left_below
    boundaries:
      level_1: [[0.0, 0.20], [5.0, 0.20]]
      level_2: [[0.0, 0.30], [.inf, 0.30]]
    mark: M
    source: "Raol and Singh, Flight Mechanics Modeling and Analysis, ch. 10 (text on heli-air.net)"
    assumption: "Level 1: T_hdot_eq <= 5 s and tau_hdot_eq <= 0.20 s; Level 2: tau_hdot_eq <=
      0.30 s (no T_hdot_eq limit quoted for Level 2)"
