# Hurdle-hop on the Helisim-level nonlinear bo105 (data/models/bo105_nonlinear.yaml): the
# paper's 40 m hop over 20 s at 30 m/s, zero sideslip, as data/maneuvers/hurdle_hop.yaml.
# The nonlinear model holds at every speed, so no trim_speed is needed.
name: hurdle-hop-bo105-nonlinear
model:
  builtin: bo105_nonlinear
trajectory:
  kind: hurdle_hop
  duration: 30
constraint:
  sideslip_deg: 0
solver:
  method: tss
  slow_step: 0.25
  fast_intervals: 4
  integration_step: 0.03125
  drift_correction: true
