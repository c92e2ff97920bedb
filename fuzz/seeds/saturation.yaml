# A side-step of 15 m in 6 s from hover (the shipped one takes 10 s) with a lateral cyclic
# that moves at most 4 deg/s, a quarter of the model file's assumed 16 deg/s (full range per
# second). With the file's rates the step flies without saturation; at 4 deg/s the lateral
# cyclic is held on its rate limit while the roll is taken out (about 2.8 to 3.9 s), and the
# helicopter still ends within 1 m of the target. In stop mode (--saturation stop) the run
# ends there (exit 3). Flown by tests/test_cli_saturation.cpp.
name: side-step-slow-cyclic
model:
  builtin: bo105
  trim_speed: 0
  control_rate_limits_deg_s: {theta_1c: 4.0}
trajectory:
  kind: side_step
  step_duration: 6
  duration: 14
constraint:
  heading_deg: 0
solver:
  method: tss
  saturation: hold
