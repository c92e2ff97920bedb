#!/usr/bin/env python3
"""docs/figures/jsbsim_hurdle_hop.png: the paper's 40 m hurdle-hop and a 30 m one on JSBSim's
AH-1S by TSS, height and collective against time, the collective's lower stop marked.

Usage: .venv/bin/python tools/plot_jsbsim_hurdle_hop.py [OUTPUT.png]
Needs the JSBSim adapter (scripts/setup --jsbsim): flies examples/jsbsim/hurdle_hop_ah1s.yaml
with the command of build/release (the 30 m one with --set trajectory.height=30). About
30 s.
"""
import csv
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from _fly import ROOT, command, fly  # noqa: E402

MANEUVER = ROOT / "examples/jsbsim/hurdle_hop_ah1s.yaml"


def read_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in ("t", "R_D", "R_D_des", "delta_C")}


def main():
    out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "docs/figures/jsbsim_hurdle_hop.png"
    exe = command("build/release")
    flights = []
    for height, label in ((40, "40 m (the paper's)"), (30, "30 m")):
        _, report, c = fly(MANEUVER, "--set", f"trajectory.height={height}", exe=exe,
                           read_csv=read_columns)
        flights.append((label, report, c))

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7.5, 6), sharex=True)
    for (label, report, c), colour in zip(flights, ("tab:red", "tab:blue")):
        if report["saturated"]:
            status = (f"{report['saturated_control']} saturates at {report['end_time_s']:.2f} s, "
                      f"error to then {report['max_position_error_m']:.3f} m")
        else:
            status = f"{report['status']}, largest error {report['max_position_error_m']:.3f} m"
        top.plot(c["t"], [-d for d in c["R_D_des"]], color=colour, ls=":", lw=1)
        top.plot(c["t"], [-d for d in c["R_D"]], color=colour, label=f"{label}: {status}")
        bottom.plot(c["t"], c["delta_C"], color=colour, label=label)
    top.set_ylabel("height above the origin (m)\n(dotted: desired)")
    top.legend(loc="center right", fontsize=8)
    bottom.axhline(0.0, color="k", lw=0.8, ls="--")
    bottom.text(0.5, 0.01, "lower stop: pilot input 0, 0.14 rad at the rotor", fontsize=8,
                va="bottom")
    bottom.set_ylabel("collective, pilot input (0..1)")
    bottom.set_xlabel("t (s)")
    bottom.legend(loc="upper right", fontsize=8)
    fig.suptitle("Hurdle-hop at 30 m/s on JSBSim's AH-1S by TSS", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
