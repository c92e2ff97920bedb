# The ADS-33E vertical MTE (a 25 ft bob-up from a 15 ft hover) on the nonlinear Bo-105 hot and
# high: 4000 m ISA+20 (density ratio 0.62), the ground 15 ft below the start, so the main rotor
# is in ground effect at the bottom of the bob-up and out of most of it at the top.
# The model file's power section leaves the engines short of even the hover there (446 kW
# needed, 389 available): the run stops at once on power, exit 3; bob_up_power_limited.yaml
# flies the same course where the hover fits. docs/environment.md.
#   tss_inverse examples/environment/bob_up_hot_high.yaml --report bob_up.json
name: bob-up-hot-high
model:
  builtin: bo105_nonlinear
trajectory:
  kind: ads33_vertical
environment:
  altitude_m: 4000
  temperature_offset_K: 20
  ground_altitude_m: 4000  # the course starts 4.572 m (15 ft) above the origin
