# Hurdle-hop envelope of the three helicopters: hop height x hop duration, 20 x 20 each, on
# the shipped hurdle-hop (60 kt, Padfield's linear models about the 60 kt trim), stop mode:
# a hop is feasible when the two-timescale solution flies it inside every control's position
# and rate limits; otherwise the table says which control saturated first, and when.
#   .venv/bin/python -m tss_inverse sweep examples/agility/hurdle_hop_envelope.yaml -o envelope.csv
# or, with the figure, examples/agility/envelope.py.
maneuver: ../../data/maneuvers/hurdle_hop.yaml
overrides:
  solver.saturation: stop
# A hop higher than its duration allows at 30 m/s (climb rate above the speed) is a row with
# status invalid_input: the edge of what the trajectory can describe, not a sweep error.
invalid: row
grid:
  model.builtin: [bo105, lynx, puma]
  trajectory.height: {start: 5, stop: 100, num: 20}        # m
  trajectory.hop_duration: {start: 4, stop: 23, num: 20}   # s (starts at 1 s of 30)
