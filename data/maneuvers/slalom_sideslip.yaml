# Two-sided slalom at 30 m/s with zero sideslip (banked turns).
# Paper: Avanzini and de Matteis, two-timescale inverse simulation, Sec. IV. The Bo-105 at
# 60 kt stands in for the paper's AH-1G at 30 m/s; steps are the paper's.
name: slalom-sideslip
model:
  builtin: bo105
  trim_speed: 30.87
trajectory:
  kind: slalom
  duration: 40
constraint:
  sideslip_deg: 0
solver:
  method: tss
  slow_step: 0.25
  fast_intervals: 4
  integration_step: 0.03125
  drift_correction: true
