#!/usr/bin/env python3
"""docs/jsbsim.md's table of the paper's maneuvers on JSBSim's AH-1S.

Usage: python3 tools/jsbsim_maneuvers.py [--jobs N]
Needs the JSBSim adapter (scripts/setup --jsbsim). Flies each of the paper's maneuvers (the
shipped data/maneuvers files with model.builtin=jsbsim:ah1s, and the 40 m and a 30 m
hurdle-hop of examples/jsbsim) by TSS with build/release/tests/tss_jsbsim_fly_and_replay,
which also replays the controls through JSBSim's own time stepping (the aircraft loaded at the
replay's 1/120 s), open loop and closed loop (the tracking feedback's default weights), and
prints the Markdown table: outcome, derivative evaluations, CPU seconds, the inverse
simulation's largest position error and each replay's largest distance from the path. About
4 min on 2 cores.
"""
import argparse
import concurrent.futures
import pathlib
import re
import subprocess

ROOT = pathlib.Path(__file__).resolve().parent.parent
TOOL = ROOT / "build/release/tests/tss_jsbsim_fly_and_replay"
AH1S = "model.builtin=jsbsim:ah1s"

# (label, maneuver file, overrides)
CASES = [
    ("hurdle-hop, 40 m (the paper's)", "examples/jsbsim/hurdle_hop_ah1s.yaml", []),
    ("hurdle-hop, 30 m", "examples/jsbsim/hurdle_hop_ah1s.yaml", ["trajectory.height=30"]),
    ("slalom, sideslip 0", "data/maneuvers/slalom_sideslip.yaml", [AH1S]),
    ("slalom, heading held", "data/maneuvers/slalom_heading.yaml", [AH1S]),
    ("side-step from hover", "data/maneuvers/side_step.yaml", [AH1S]),
    ("side-step from hover, the paper's scheme", "data/maneuvers/side_step.yaml",
     [AH1S, "solver.drift_correction=false"]),
    ("turn left, 20 s", "data/maneuvers/turn_left_20s.yaml", [AH1S]),
    ("turn right, 20 s", "data/maneuvers/turn_right_20s.yaml", [AH1S]),
    ("turn left, 40 s", "data/maneuvers/turn_left_40s.yaml", [AH1S]),
    ("turn right, 40 s", "data/maneuvers/turn_right_40s.yaml", [AH1S]),
]

SUMMARY = re.compile(
    r": (?P<outcome>\w+); CPU (?P<cpu>[\d.]+) s, (?P<evals>\d+) derivative evaluations; "
    r"position error max (?P<error>[\d.]+) m")
REPLAY = re.compile(r"^replay through.*?largest distance from the desired path (?P<d>[\d.]+) m\s+"
                    r"\(at (?P<t>[\d.]+) s\)", re.M)
CLOSED = re.compile(r"^closed-loop replay.*?largest distance from the desired path (?P<d>[\d.]+) m\s+"
                    r"\(at (?P<t>[\d.]+) s\).*?beyond their limits by at most (?P<x>[\d.]+)", re.M)
STOP = re.compile(r"(?:control (?P<control>\w+) saturates )?at t = (?P<t>[\d.]+) s")


def fly(case):
    label, file, overrides = case
    run = subprocess.run([str(TOOL), str(ROOT / file), *overrides], capture_output=True,
                         text=True, cwd=ROOT)
    out = run.stdout + run.stderr
    s = SUMMARY.search(out)
    if not s:
        return f"| {label} | {out.strip()} | | | | | |"
    outcome = s["outcome"]
    if outcome != "ok":
        stop = STOP.search(out)
        if stop:
            outcome += f" at {float(stop['t']):.2f} s"
            outcome += f" ({stop['control']})" if stop["control"] else ""
    r = REPLAY.search(out)
    replay = f"{float(r['d']):.2f} (at {float(r['t']):.2f} s)" if r else "not replayed"
    c = CLOSED.search(out)
    closed = "not replayed"
    if c:
        closed = f"{float(c['d']):.2f} (at {float(c['t']):.2f} s)"
        if float(c["x"]) > 0.0:
            closed += f", inputs beyond their limits by {float(c['x']):.3f}"
    command = " ".join([f"`{file}`", *overrides])
    return (f"| {label} ({command}) | {outcome} | {s['evals']} | {float(s['cpu']):.1f} | "
            f"{float(s['error']):.2f} | {replay} | {closed} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2)
    jobs = parser.parse_args().jobs
    print("| maneuver | TSS outcome | derivatives | CPU s | max position error (m) | "
          "replay through JSBSim, open loop: largest distance from the path (m) | "
          "closed loop (m) |")
    print("|---|---|---|---|---|---|---|")
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        for row in pool.map(fly, CASES):
            print(row, flush=True)


if __name__ == "__main__":
    main()
