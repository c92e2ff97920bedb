# A hurdle-hop beyond the Bo-105's collective: 60 m in 10 s at 60 kt (the shipped hop is 40 m
# in 20 s). With solver.saturation: stop (the default) the run ends where the collective
# reaches its 24 deg limit (exit 3); with hold (set here) it runs to the end with every control
# inside its position and rate limits (the model file's assumed rates), reports the intervals
# it held, and comes back to the path: under 1 m within 10 s of the last saturation, on the
# linear and the nonlinear Bo-105 (docs, actuator limits; examples/saturation/recovery.py
# flies the family of hops around it). Nothing here is tuned: the solver keys are defaults.
# Flown by tests/test_cli_saturation.cpp.
name: hurdle-hop-60m-10s
model:
  builtin: bo105
  trim_speed: 30.87
trajectory:
  kind: hurdle_hop
  height: 60
  hop_duration: 10
  duration: 25
constraint:
  sideslip_deg: 0
solver:
  method: tss
  saturation: hold
