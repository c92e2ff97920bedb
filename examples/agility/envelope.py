"""The hurdle-hop envelope study: hurdle_hop_envelope.yaml (3 helicopters x 20 heights x 20
hop durations) flown twice, with the model files' assumed actuator rate limits and with
position limits only, and a figure of which control saturates first, and where.

    .venv/bin/python examples/agility/envelope.py [--scheduler ADDRESS] [-o DIR]

Writes DIR/agility_envelope.csv (both sweeps' tables, column `actuators`) and
DIR/agility_envelope.{png,svg} (default DIR: docs/figures), and prints the counts per
helicopter.
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

import tss_inverse  # noqa: E402
from tss_inverse.__main__ import load_sweep_file  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
# Rates so high that only the position limits bind (deg/s, every control).
NO_RATE_LIMITS = {"theta_0": 1e4, "theta_1s": 1e4, "theta_1c": 1e4, "theta_0tr": 1e4}
ACTUATORS = {"assumed rate limits (model files)": {},
             "position limits only": {"model.control_rate_limits_deg_s": NO_RATE_LIMITS}}
# Outcome categories of a case, in the figure's colour order.
OUTCOMES = ["feasible", "delta_C", "delta_B", "delta_A", "delta_P", "geometry", "other"]
COLOURS = ["#4daf4a", "#e41a1c", "#377eb8", "#ff7f00", "#984ea3", "#dddddd", "#555555"]
LABELS = {"feasible": "feasible (inside every limit)", "delta_C": "collective saturates first",
          "delta_B": "longitudinal cyclic first", "delta_A": "lateral cyclic first",
          "delta_P": "pedals first",
          "geometry": "no such hop at 30 m/s (climb rate above the speed)",
          "other": "slow problem does not converge"}


def outcome(row):
    if row["ok"]:
        return "feasible"
    if row["status"] == "saturated" and row["saturated_control"] in OUTCOMES:
        return row["saturated_control"]
    return "geometry" if row["status"] == "invalid_input" else "other"


def draw(table, path_stem):
    models = list(dict.fromkeys(table["model.builtin"]))
    rows = list(ACTUATORS)
    fig, axes = plt.subplots(len(rows), len(models), figsize=(4.2 * len(models), 3.6 * len(rows)),
                             sharex=True, sharey=True, squeeze=False)
    cmap = ListedColormap(COLOURS)
    table = table.assign(outcome=[outcome(r) for _, r in table.iterrows()])
    for i, actuators in enumerate(rows):
        for j, model in enumerate(models):
            ax = axes[i][j]
            part = table[(table["model.builtin"] == model) & (table["actuators"] == actuators)]
            grid = part.pivot(index="trajectory.height", columns="trajectory.hop_duration",
                              values="outcome").map(OUTCOMES.index)
            ax.pcolormesh(grid.columns, grid.index, grid.to_numpy(dtype=float), cmap=cmap,
                          vmin=-0.5, vmax=len(OUTCOMES) - 0.5, shading="nearest")
            name = part.loc[part["model"].notna(), "model"].iloc[0]
            ax.set_title(f"{name}\n{actuators}", fontsize="medium")
            if i == len(rows) - 1:
                ax.set_xlabel("hop duration (s)")
            if j == 0:
                ax.set_ylabel("hop height (m)")
    present = [o for o in OUTCOMES if (table["outcome"] == o).any()]
    fig.legend([Patch(color=COLOURS[OUTCOMES.index(o)]) for o in present],
               [LABELS[o] for o in present], loc="lower center", ncol=min(4, len(present)),
               fontsize="small", frameon=False)
    fig.suptitle("Hurdle-hop envelope at 30 m/s (60 kt aerodynamics): which control saturates "
                 "first")
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    for ext in ("png", "svg"):
        fig.savefig(f"{path_stem}.{ext}", dpi=100, metadata={"Date": None} if ext == "svg" else None)
    plt.close(fig)


def run_study(client=None):
    """Both sweeps in one table, column `actuators` saying which."""
    arguments = load_sweep_file(os.path.join(HERE, "hurdle_hop_envelope.yaml"))
    tables = []
    for actuators, extra in ACTUATORS.items():
        overrides = {**arguments["overrides"], **extra}
        table = tss_inverse.sweep(**{**arguments, "overrides": overrides}, client=client)
        tables.append(table.drop(columns=list(extra)).assign(actuators=actuators))
    return pd.concat(tables, ignore_index=True)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scheduler", help="Dask scheduler address (default: local threads)")
    parser.add_argument("-o", "--output-dir", default=os.path.join(ROOT, "docs", "figures"))
    args = parser.parse_args(argv)
    client = None
    if args.scheduler:
        from dask.distributed import Client

        client = Client(args.scheduler)
    try:
        table = run_study(client)
    finally:
        if client is not None:
            client.close()
    os.makedirs(args.output_dir, exist_ok=True)
    stem = os.path.join(args.output_dir, "agility_envelope")
    table.to_csv(stem + ".csv", index=False)
    draw(table, stem)
    for (actuators, model), part in table.groupby(["actuators", "model.builtin"], sort=False):
        flown = part[part["status"] != "invalid_input"]
        first = flown[flown["status"] == "saturated"]
        by_control = first["saturated_control"].value_counts().to_dict()
        rate = int((first["saturation_limit"] == "rate").sum())
        print(f"{model}, {actuators}: {int(part['ok'].sum())} of {len(flown)} describable hops "
              f"feasible ({len(part) - len(flown)} beyond the geometry); saturating first: "
              f"{by_control} ({rate} on a rate limit); CPU {part['cpu_seconds'].sum():.2f} s")
    print(f"wrote {stem}.csv, {stem}.png, {stem}.svg")
    return 0


if __name__ == "__main__":
    sys.exit(main())
