# Slalom with the heading held at its trim value (0 for our trim; the paper's 0.1 deg is the AH-1G's).
# Paper: Avanzini and de Matteis, two-timescale inverse simulation, Sec. IV. The Bo-105 at
# 60 kt stands in for the paper's AH-1G at 30 m/s; steps are the paper's.
name: slalom-heading
model:
  builtin: bo105
  trim_speed: 30.87
trajectory:
  kind: slalom
  duration: 40
constraint:
  heading_deg: 0
solver:
  method: tss
  slow_step: 0.25
  fast_intervals: 4
  integration_step: 0.03125
  drift_correction: true
