#!/usr/bin/env python3
"""The agility boundary of four ADS-33 courses on the three shipped helicopters, linear and
nonlinear (docs/mte.md, "The fleet study"): one bisection per (course, model) on the sweep
engine's threads, or on a Dask cluster with --dask (a LocalCluster of two workers).

    .venv/bin/python examples/mte/agility_study.py --table            # the docs' table
    .venv/bin/python examples/mte/agility_study.py --figure FILE.png  # the docs' figure
"""
import argparse
import pathlib

import tss_inverse

HERE = pathlib.Path(__file__).resolve().parent
COURSES = ["hovering_turn", "pirouette", "vertical", "lateral_reposition"]
MODELS = ["bo105", "bo105_nonlinear", "lynx", "lynx_nonlinear", "puma", "puma_nonlinear"]
TOLERANCE = 0.02


def study(client=None):
    files = [str(HERE / f"ads33_{c}.yaml") for c in COURSES]
    return tss_inverse.agility_study(files, MODELS, client=client, threads=2,
                                     tolerance=TOLERANCE)


def binding(row) -> str:
    if not isinstance(row["binding_control"], str):  # no limit binds: the method's message
        message = row["infeasible_message"] or "-"
        return message if len(message) <= 60 else message[:57].rstrip() + "..."
    return f"{row['binding_control']} {row['binding_limit']} at {row['binding_time_s']:.2f} s"


def print_table(table) -> None:
    print("| course | model | default (s) | boundary (s) | infeasible at (s) | binding limit | "
          "flights |")
    print("|---|---|---:|---:|---:|---|---:|")
    for _, row in table.iterrows():
        default = row["search"][0]["completion_time_s"]  # the first flight: the file's own
        status = "" if row["status"] == "found" else f" ({row['status']})"
        print(f"| {row['mte']} | {row['model']} | {default:.1f} | {row['boundary_time_s']:.2f}"
              f"{status} | {row['infeasible_time_s']:.2f} | {binding(row)} | {row['flights']} |")


def plot(table, path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(COURSES), figsize=(4 * len(COURSES), 3.6), sharey=False)
    markers = dict(zip(MODELS, "o^sv<>"))
    for ax, course in zip(axes, COURSES):
        rows = table[table["mte"] == course]
        for _, row in rows.iterrows():
            flights = sorted(row["search"], key=lambda f: f["factor"])
            xs = [f["factor"] for f in flights]
            ys = [f["completion_time_s"] for f in flights]
            line, = ax.plot(xs, ys, lw=0.8, marker=markers[row["model"]], ms=3,
                            label=row["model"], fillstyle="none")
            for f in flights:
                if f["feasible"]:
                    ax.plot(f["factor"], f["completion_time_s"], markers[row["model"]],
                            color=line.get_color(), ms=3)
            if row["status"] == "found":
                ax.plot(row["factor"], row["boundary_time_s"], "*", color=line.get_color(),
                        ms=10)
                label = (row["binding_control"] if isinstance(row["binding_control"], str)
                         else "no limit: the method")  # its failure just past the boundary
                ax.annotate(label, (row["factor"], row["boundary_time_s"]),
                            fontsize=6, xytext=(3, 3), textcoords="offset points")
        ax.set_xscale("log", base=2)
        ax.set_title(course.replace("_", " "))
        ax.set_xlabel("aggressiveness (x the course's default)")
        ax.set_ylabel("completion time (s)")
        ax.grid(True, lw=0.3)
    axes[0].legend(fontsize=6)
    fig.suptitle("Agility boundary: filled = within every limit, open = a limit reached, "
                 "star = boundary (binding control)", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--table", action="store_true")
    parser.add_argument("--figure")
    parser.add_argument("--dask", action="store_true", help="on a local Dask cluster")
    args = parser.parse_args()
    client = None
    if args.dask:
        from dask.distributed import Client, LocalCluster

        client = Client(LocalCluster(n_workers=2, threads_per_worker=1))
    table = study(client)
    if args.table or not args.figure:
        print_table(table)
    if args.figure:
        plot(table, args.figure)


if __name__ == "__main__":
    main()
