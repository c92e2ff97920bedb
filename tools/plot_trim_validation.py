#!/usr/bin/env python3
"""The nonlinear Bo-105's level-flight trim beside the flight test (docs figure).

Usage: /usr/bin/python3 tools/plot_trim_validation.py [BUILD_DIR] [-o docs/figures]
Model curves: `tss_inverse trim --model bo105_nonlinear --speed V --json` from 0 to 110 kt;
flight-test points: the trim table of `tss_inverse validate bo105_nonlinear` (the digitised
Padfield figures in data/sources/helisim-configuration.yaml). Needs matplotlib.
"""
import argparse
import json
import pathlib
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
PANELS = [("theta0", "delta_C", "collective theta_0 (deg)", 1.5),
          ("theta1s", "delta_B", "longitudinal cyclic theta_1s (deg)", 1.5),
          ("theta1c", "delta_A", "lateral cyclic theta_1c (deg)", 3.0),
          ("theta0T", "delta_P", "tail-rotor collective theta_0tr (deg)", 3.0),
          ("Theta", None, "pitch attitude (deg)", 2.0),
          ("power", None, "power (kW)", None)]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", nargs="?", default="build/release")
    parser.add_argument("-o", "--out", default="docs/figures")
    args = parser.parse_args()
    exe = ROOT / args.build / "apps/tss_inverse/tss_inverse"
    points = {}
    table = subprocess.run([str(exe), "validate", "bo105_nonlinear"], capture_output=True, text=True,
                           check=True).stdout
    for line in table.splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if len(cells) == 7 and cells[0] in {p[0] for p in PANELS}:
            points.setdefault(cells[0], []).append((float(cells[1]), float(cells[2])))
    speeds = list(range(0, 112, 4))
    model = {p[0]: [] for p in PANELS}
    engines = []
    for kt in speeds:
        out = subprocess.run([str(exe), "trim", "--model", "bo105_nonlinear", "--speed",
                              str(kt * 0.5144444), "--json"], capture_output=True, text=True, check=True)
        j = json.loads(out.stdout)
        for quantity, role, _, _ in PANELS:
            if role:
                model[quantity].append(j["controls"][role]["deg"])
        model["Theta"].append(j["attitude_deg"]["theta"])
        model["power"].append(j["rotor"]["total_power_kW"])
        engines.append(j["power"]["engine_power_kW"])  # the model file's power section
    fig, axes = plt.subplots(2, 3, figsize=(13, 7), sharex=True)
    for ax, (quantity, _, title, tolerance) in zip(axes.flat, PANELS):
        ax.plot(speeds, model[quantity], "-", label="bo105_nonlinear")
        if tolerance:
            lo = [v - tolerance for v in model[quantity]]
            hi = [v + tolerance for v in model[quantity]]
            ax.fill_between(speeds, lo, hi, alpha=0.15, label=f"model +-{tolerance} deg (target)")
        if quantity == "power":
            ax.lines[-1].set_label("rotors, ideal")
            ax.plot(speeds, engines, "-", label="engines (kappa, losses)")
            ax.fill_between(speeds, [0.85 * v for v in engines], [1.15 * v for v in engines],
                            alpha=0.15, label="engines +-15 % (target)")
        xs, ys = zip(*points[quantity])
        ax.plot(xs, ys, "o", label="flight test (Padfield Ch. 4)")
        ax.set_title(title)
        ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("airspeed (kt)")
    axes[0][0].legend(fontsize=8)
    axes[1][2].legend(fontsize=8)
    fig.tight_layout()
    out = ROOT / args.out / "bo105_nonlinear_trim.png"
    fig.savefig(out, dpi=90)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
