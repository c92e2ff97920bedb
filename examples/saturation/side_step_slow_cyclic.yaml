# A side-step of 15 m in 6 s from hover (the shipped one takes 10 s) with a lateral cyclic
# that moves at most 2.4 deg/s, 15 % of the model file's assumed 16 deg/s (full range per
# second). With the file's rates the step flies without saturation; the two-timescale method
# (its default Taylor predictor) asks for 2.5 deg/s at its peak, so at 2.4 deg/s the lateral
# cyclic is held on its rate limit from 3.0 s, the roll is taken out late and the other
# controls are held in turn, and the helicopter still ends within 1 m of the target. In stop
# mode (--saturation stop) the run ends there (exit 3). Flown by tests/test_cli_saturation.cpp.
# CHANGED: the rate was 4 deg/s until the predictor became the Taylor expansion: the paper's
# helix predictor asked 4.2 deg/s of this step (its hover-branch switch), the Taylor one asks
# 2.5, and at 4 deg/s nothing would bind.
name: side-step-slow-cyclic
model:
  builtin: bo105
  trim_speed: 0
  control_rate_limits_deg_s: {theta_1c: 2.4}
trajectory:
  kind: side_step
  step_duration: 6
  duration: 14
constraint:
  heading_deg: 0
solver:
  method: tss
  saturation: hold
