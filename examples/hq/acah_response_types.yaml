# Response types for a degraded visual environment (UCE 2): attitude command / attitude hold in
# pitch and roll, rate command with heading hold in yaw, vertical rate command in heave, as an
# explicit-model-following flight control system gives them (docs/hq.md).
#
# The numbers are typical command-model parameters of open control-law work, not certification
# data and not any aircraft's: ACAH natural frequency 2.5-4 rad/s with damping 0.7-1.0 (4 rad/s
# and 0.707 are what an open design script uses), yaw rate time constant 0.2-0.4 s, vertical
# rate time constant 2-3 s (below ADS-33's 5 s Level-1 limit on T_hdot_eq), and 20-40 ms of
# actuator and rotor delay. Confidence mark L (ranges quoted without the sources' tables); use
# your own aircraft's command models.
#
#   tss_inverse hq bo105_nonlinear --response-type examples/hq/acah_response_types.yaml
response_type:
  equivalent_delay_s: 0.03
  roll: {type: attitude, natural_frequency_rad_s: 4.0, damping: 0.707}
  pitch: {type: attitude, natural_frequency_rad_s: 3.0, damping: 0.8}
  yaw: {type: rate, time_constant_s: 0.3}
  heave: {type: rate, time_constant_s: 2.5}
