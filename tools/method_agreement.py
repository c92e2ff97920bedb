#!/usr/bin/env python3
"""Do the methods fly the same controls? Each maneuver on each model by the two-timescale method
(its default, or `--tss-args`) and by a reference (default: the integration method), and per
run: the status of both, the largest difference of each control (deg) over the time both flew,
and each control's peak rate per control step (deg/s) for both, with the derivative evaluations.

  python3 tools/method_agreement.py [--models bo105,lynx,puma] [--maneuvers F,...]
        [--tss-args "--set solver.predictor=helix"] [--reference-args "--method integration"]

Prints a Markdown table (docs/method.md). The controls are the CSV's (rad), the rate of a
cyclic or pedal control its change from one control step to the next over the step (the CSV's
samples are half a step apart), the two-timescale collective's its change between samples.
Standard library only (tools/_fly.py runs the command)."""
import argparse
import csv
import math
import pathlib
import shlex
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from _fly import ROOT, fly  # noqa: E402

CONTROLS = ("delta_A", "delta_B", "delta_C", "delta_P")
COURSES = ["examples/mte/ads33_" + c + ".yaml" for c in (
    "hover", "hovering_turn", "pirouette", "vertical", "lateral_reposition", "sidestep",
    "depart_abort", "acceleration_deceleration", "slalom")]


def read(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    return {k: [float(r[k]) for r in rows] for k in ["t", *CONTROLS]}


def peak_rates(run, step, continuous):
    """deg/s per control: the largest change per control step (per sample where continuous)."""
    t = run["t"]
    out = {}
    for c in CONTROLS:
        if c in continuous:
            idx = list(range(len(t)))
        else:
            idx = [k for k, tk in enumerate(t) if abs(tk / step - round(tk / step)) < 1e-6]
        u = run[c]
        rates = [abs(u[b] - u[a]) / (t[b] - t[a]) for a, b in zip(idx, idx[1:]) if t[b] > t[a]]
        out[c] = math.degrees(max(rates, default=0.0))
    return out


def largest_difference(a, b):
    """deg per control over the samples both runs have (the same times)."""
    times = {round(t, 6): k for k, t in enumerate(b["t"])}
    out = {c: 0.0 for c in CONTROLS}
    for k, t in enumerate(a["t"]):
        j = times.get(round(t, 6))
        if j is None:
            continue
        for c in CONTROLS:
            out[c] = max(out[c], math.degrees(abs(a[c][k] - b[c][j])))
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--models", default="bo105,lynx,puma")
    p.add_argument("--maneuvers", default=",".join(COURSES))
    p.add_argument("--tss-args", default="")
    p.add_argument("--reference-args", default="--method integration")
    a = p.parse_args()
    print("| maneuver | model | tss | reference | largest control difference (deg) A / B / C / P "
          "| peak rate tss (deg/s) A / B / C / P | peak rate reference | agree | "
          "evaluations tss / ref |")
    print("|---|---|---|---|---|---|---|---|---|")
    agreed = flown = 0
    for m in a.maneuvers.split(","):
        for model in a.models.split(","):
            base = ["--set", f"model.builtin={model}"]
            code_t, rep_t, run_t = fly(ROOT / m, *base, *shlex.split(a.tss_args), read_csv=read)
            code_r, rep_r, run_r = fly(ROOT / m, *base, *shlex.split(a.reference_args),
                                       read_csv=read)
            step_t, step_r = rep_t["control_step_s"], rep_r["control_step_s"]
            rt = peak_rates(run_t, step_t, continuous=("delta_C",))
            rr = peak_rates(run_r, step_r, continuous=())
            d = largest_difference(run_t, run_r)
            fmt = lambda v: " / ".join(f"{v[c]:.2f}" for c in CONTROLS)  # noqa: E731
            name = pathlib.Path(m).stem.replace("ads33_", "")
            both = rep_t["status"] == "ok" and rep_r["status"] == "ok"
            # Controls within 0.5 deg, peak rates within 30 % or 1 deg/s of the reference's.
            agree = both and all(d[c] <= 0.5 and abs(rt[c] - rr[c]) <= max(0.3 * rr[c], 1.0)
                                 for c in CONTROLS)
            flown += both
            agreed += agree
            verdict = ("yes" if agree else "no") if both else "-"
            print(f"| {name} | {model} | {rep_t['status']} ({rep_t['end_time_s']:.2f} s) | "
                  f"{rep_r['status']} ({rep_r['end_time_s']:.2f} s) | {fmt(d)} | {fmt(rt)} | "
                  f"{fmt(rr)} | {verdict} | {rep_t['rhs_evaluations']} / "
                  f"{rep_r['rhs_evaluations']} |")
    print()
    print(f"Flown by both: {flown}; agreeing (controls within 0.5 deg, peak rates within 30 % or "
          f"1 deg/s): {agreed}.")


if __name__ == "__main__":
    main()
