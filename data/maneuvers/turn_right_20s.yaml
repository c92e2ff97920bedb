# 180-deg level right turn accelerating from 30 to 40 m/s in T = 20 s after 2.5 s of steady flight
# (our smooth definition, see include/tss/trajectory/maneuvers.hpp), zero sideslip.
name: turn-right-20s
model:
  builtin: bo105
  trim_speed: 30.87
trajectory:
  kind: turn
  direction: right
  turn_duration: 20
  initial_speed: 30
  final_speed: 40
constraint:
  sideslip_deg: 0
solver:
  method: tss
  slow_step: 0.25
  fast_intervals: 4
  integration_step: 0.03125
  drift_correction: true
  # The 20 s turn is the most aggressive case: a faster attitude-command filter (lag 2 zeta /
  # omega_n = 0.067 s instead of 0.1 s) keeps it within 1 m (docs, filter study).
  attitude_filter_frequency: 30
