# The ADS-33E bob-up (25 ft in 4 s from a 15 ft hover) on the nonlinear Bo-105 where its engines
# just hover it: 2500 m ISA+20 (density ratio 0.73), out of ground effect (no ground given).
# The model file's power section (data/models/bo105_nonlinear.yaml) leaves 19 kW to spare in
# the hover; the climb needs more. docs/environment.md, "Power".
#   stop (the default) ends the run where the power runs out, exit 3, `limit: power`:
#     tss_inverse examples/environment/bob_up_power_limited.yaml --report stop.json
#   hold gives up collective, and so height, instead, and flies on:
#     tss_inverse examples/environment/bob_up_power_limited.yaml --set solver.saturation=hold
name: bob-up-power-limited
model:
  builtin: bo105_nonlinear
trajectory:
  kind: ads33_vertical
environment:
  altitude_m: 2500
  temperature_offset_K: 20
