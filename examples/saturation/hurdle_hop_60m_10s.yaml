# A hurdle-hop beyond the Bo-105's collective: 60 m in 10 s at 60 kt (the shipped hop is 40 m
# in 20 s). With solver.saturation: stop (the default) the run ends where the collective
# reaches its 24 deg limit (exit 3); with hold (set here) it runs to the end with every control
# inside its position and rate limits, and reports the intervals it held. With the model file's
# assumed rate limits it does NOT come back to the path: after the collective is held, the
# rate-limited cyclic and pedals cannot follow the recovery and the helicopter departs
# (README, actuator limits: the open part of the hold). With position limits only
# (hurdle_hop_60m_10s_position_limits.yaml) it does. Flown by tests/test_cli_saturation.cpp.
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
