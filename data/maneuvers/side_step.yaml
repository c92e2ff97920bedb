# Side-step of 15 m in 10 s from hover, heading held at its trim value (0 for our trim; the
# paper's -2.6 deg is the AH-1G's). Bo-105 hover stands in for the paper's AH-1G.
name: side-step
model:
  builtin: bo105
  trim_speed: 0
trajectory:
  kind: side_step
  duration: 15
constraint:
  heading_deg: 0
solver:
  method: tss
  slow_step: 0.25
  fast_intervals: 4
  integration_step: 0.03125
  drift_correction: true
