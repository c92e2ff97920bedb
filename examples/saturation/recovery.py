"""Does the held hurdle-hop come back to the path? The family of hops around
hurdle_hop_60m_10s.yaml (heights 30-60 m x hop durations 8-14 s, 25 s of flight, the model
files' assumed rate limits, and again with position limits only; solver.saturation: hold)
flown on four helicopters with the hold's settings of before and now, and (--sensitivity)
with the assumed rates and one default moved at a time.

    .venv/bin/python examples/saturation/recovery.py [--sensitivity] [--threads N] [-o CSV]

A case that saturates "comes back" when its position error is under 1 m within 10 s of the
end of its last saturation and stays there to the end (the report's recovery_time_s <= 10 s).
Prints, per setting and helicopter: cases that come back / that saturate (the rest never
saturate, or are no such hop at 30 m/s: climb rate above the speed).
"""

import argparse
import os
import sys

import pandas as pd

import tss_inverse

HERE = os.path.dirname(os.path.abspath(__file__))
BASE = os.path.join(HERE, "hurdle_hop_60m_10s.yaml")
GRID = {"trajectory.height": [30, 40, 45, 50, 55, 60],
        "trajectory.hop_duration": [8, 9, 10, 11, 12, 14]}
HELICOPTERS = ["bo105", "bo105_nonlinear", "lynx", "puma"]
# The hold's look-ahead and braked fast problem against what came before them: a horizon up
# to one slow interval is the objective at the interval's end; a rate time of 0.1 s is the
# fast problem's own condition (solver.fast_rate_time).
SETTINGS = {
    "before (horizon 0, rate time 0.1 s)": {"solver.saturation_horizon": 0,
                                            "solver.saturation_rate_time": 0.1},
    "braked fast problem only (horizon 0)": {"solver.saturation_horizon": 0},
    "look-ahead only (rate time 0.1 s)": {"solver.saturation_rate_time": 0.1},
    "defaults (horizon 1.5 s, rate time 0.7 s)": {},
}
# One default moved at a time.
SENSITIVITY = {
    "saturation_horizon 1 s": {"solver.saturation_horizon": 1.0},
    "saturation_horizon 2 s": {"solver.saturation_horizon": 2.0},
    "saturation_horizon 3 s": {"solver.saturation_horizon": 3.0},
    "saturation_rate_time 0.5 s": {"solver.saturation_rate_time": 0.5},
    "saturation_rate_time 1 s": {"solver.saturation_rate_time": 1.0},
    "drift_bandwidth 0.7 rad/s": {"solver.drift_bandwidth": 0.7},
    "drift_bandwidth 1.5 rad/s": {"solver.drift_bandwidth": 1.5},
    "saturation_attitude_rate 20 deg/s": {"solver.saturation_attitude_rate": 20},
    "saturation_attitude_rate 45 deg/s": {"solver.saturation_attitude_rate": 45},
    "attitude_filter_frequency 10 rad/s": {"solver.attitude_filter_frequency": 10},
}
# Rates so high that only the position limits bind (deg/s, every control).
POSITION_LIMITS_ONLY = {"model.control_rate_limits_deg_s": {
    "theta_0": 1e4, "theta_1s": 1e4, "theta_1c": 1e4, "theta_0tr": 1e4}}


def fly(settings, helicopters, threads):
    tables = []
    for name, overrides in settings.items():
        grid = dict(GRID, **{"model.builtin": helicopters})
        table = tss_inverse.sweep(BASE, grid=grid, overrides=overrides, threads=threads,
                                  invalid="row")
        tables.append(table.assign(setting=name))
    return pd.concat(tables, ignore_index=True)


def counts(table):
    saturated = table[table["saturated_control"].notna()]
    back = saturated[saturated["recovery_time_s"] <= 10.0]
    out = pd.DataFrame({"back": back.groupby(["setting", "model.builtin"], sort=False).size(),
                        "saturated": saturated.groupby(["setting", "model.builtin"],
                                                       sort=False).size()})
    out["back"] = out["back"].fillna(0).astype(int)
    cells = out.apply(lambda r: f"{r['back']}/{r['saturated']}", axis=1).unstack()
    return cells.reindex(index=list(dict.fromkeys(table["setting"])),
                         columns=list(dict.fromkeys(table["model.builtin"])))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sensitivity", action="store_true",
                        help="also with one default moved at a time")
    parser.add_argument("--threads", type=int, default=None)
    parser.add_argument("-o", "--output", help="write every case's row to this CSV")
    args = parser.parse_args(argv)
    table = fly(SETTINGS, HELICOPTERS, args.threads)
    only_positions = {f"{name}, position limits only": dict(overrides, **POSITION_LIMITS_ONLY)
                      for name, overrides in SETTINGS.items()}
    table = pd.concat([table, fly(only_positions, HELICOPTERS, args.threads)],
                      ignore_index=True)
    if args.sensitivity:
        table = pd.concat([table, fly(SENSITIVITY, HELICOPTERS, args.threads)],
                          ignore_index=True)
    with pd.option_context("display.width", 200, "display.max_columns", 10):
        print(counts(table).to_string())
    if args.output:
        table.to_csv(args.output, index=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
