# The same hurdle-hop beyond the collective (60 m in 10 s at 60 kt), held at the limits, with
# the actuators' rate limits made 1000 deg/s so that only the position limits bind: the
# collective is held at its 24 deg limit, the helicopter falls up to 20 m behind the hop, and
# the drift-corrected scheme brings it back within 1 m 6.9 s after the collective is free
# again (hurdle_hop_60m_10s.yaml flies it with the model file's assumed rates). Flown by
# tests/test_cli_saturation.cpp and tools/readme_figures.sh.
name: hurdle-hop-60m-10s-position-limits
model:
  builtin: bo105
  trim_speed: 30.87
  control_rate_limits_deg_s: {theta_0: 1000, theta_1s: 1000, theta_1c: 1000, theta_0tr: 1000}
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
