name: expression
model: {builtin: puma, trim_speed: 30}
trajectory:
  kind: expression
  duration: 20
  speed: "30 + 5*sin(0.1*pi*t)"
  track_deg: "t < 5 ? 0 : 10*(1 - cos(0.2*pi*(t-5)))"
  down: "-100 - 2*max(0, min(t-3, 4))"
solver: {method: lo, slow_step: 0.25, fast_intervals: 4, integration_step: 0.03125, lo_delay: 0.5, integrator: cvode, predictor: rk4}
output: {csv: out.csv}
