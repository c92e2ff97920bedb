#!/usr/bin/env python3
"""Where a solve's derivative evaluations go, by phase, for the docs (checked in CI).

Usage: python3 tools/cost_split.py [MANEUVER.yaml ...] [-- TSS_INVERSE_ARGS...]
   (default data/maneuvers/hurdle_hop.yaml and data/maneuvers/side_step.yaml; standard library)
One Markdown row per maneuver from the command's JSON report: the evaluations of the slow
problem, the fast problem and the verification, each also in forward-simulation equivalents
(one RK4 flight of the maneuver: 4 x 32 evaluations per simulated second), and the slow
problem's residual evaluations per slow interval. Every figure is deterministic.
"""
import pathlib
import sys

from _fly import ROOT, fly


def main():
    args = sys.argv[1:]
    extra = args[args.index("--") + 1:] if "--" in args else []
    files = [pathlib.Path(a) for a in (args[:args.index("--")] if "--" in args else args)]
    files = files or [ROOT / "data/maneuvers/hurdle_hop.yaml", ROOT / "data/maneuvers/side_step.yaml"]
    print("| maneuver | evaluations (forward simulations) | slow problem | fast problem | verification | "
          "slow residuals per 0.25 s interval |")
    print("|---|---|---|---|---|---|")
    for path in files:
        _, r, _ = fly(ROOT / path, *extra)
        per_sim = 4 * 32 * r["duration_s"]
        intervals = r["duration_s"] / 0.25
        cells = [f"{r[k]} ({r[k] / per_sim:.2f})" for k in
                 ("rhs_evaluations", "rhs_evaluations_slow", "rhs_evaluations_fast", "rhs_evaluations_verification")]
        print(f"| {path.stem} | " + " | ".join(cells) +
              f" | {r['slow_residual_evaluations'] / intervals:.1f} |")


if __name__ == "__main__":
    main()
