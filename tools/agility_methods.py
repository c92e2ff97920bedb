#!/usr/bin/env python3
"""The agility boundary by each method (docs/mte.md): `tss_inverse mte COURSE --min-time --json`
per course, model and method, in the courses' own saturation mode (stop).

  python3 tools/agility_methods.py --matrix [--models M,...] [--courses C,...]
      the boundary (completion time, s) by TSS, the integration method and LO at their
      defaults, the binding control and limit (or the method's failure), and the spread;
  python3 tools/agility_methods.py --refinement [--models M] [--courses C]
      how each method's boundary moves as its steps are refined: the slow step (TSS; the
      control step is a quarter of it), the control step (integration, LO) and LO's look-ahead.

Standard library only; the command of build/release."""
import argparse
import json
import pathlib
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from _fly import ROOT, command  # noqa: E402

COURSES = ["hover", "hovering_turn", "pirouette", "vertical", "lateral_reposition", "sidestep",
           "depart_abort", "acceleration_deceleration", "slalom"]
METHODS = [("tss", []), ("integration", ["--set", "solver.method=integration"]),
           ("lo", ["--set", "solver.method=lo"])]


def boundary(course, model, args):
    """(text, completion time or None) of one search."""
    path = ROOT / "examples" / "mte" / f"ads33_{course}.yaml"
    done = subprocess.run([str(command()), "mte", str(path), "--min-time", "--json",
                           "--set", f"model.builtin={model}", *args],
                          capture_output=True, text=True, cwd=ROOT)
    if done.returncode not in (0, 3):
        return "error: " + done.stderr.strip().splitlines()[-1], None
    b = json.loads(done.stdout)
    if b["status"] == "infeasible_throughout":
        return "infeasible throughout", None
    if b["status"] == "feasible_throughout":
        return f"< {b['feasible']['completion_time_s']:.2f}", None
    t = b["feasible"]["completion_time_s"]
    i = b["infeasible"]
    message = i["message"]
    if message.startswith("within every limit, but off the course") or not message:
        message = "off the course"
    elif len(message) > 60:
        message = message[:57].rstrip() + "..."
    why = (f"{i['limit']['control']} {i['limit']['kind']} at {i['limit']['time_s']:.2f} s"
           if i.get("limit") else message)
    return f"{t:.2f} ({why})", t


def matrix(models, courses):
    print("| course | model | tss | integration | lo | spread |")
    print("|---|---|---:|---:|---:|---:|")
    shortest = {name: 0 for name, _ in METHODS}
    within_3 = 0
    for c in courses:
        for m in models:
            cells, times = [], {}
            for name, args in METHODS:
                text, t = boundary(c, m, args)
                cells.append(text)
                if t is not None:
                    times[name] = t
            spread = (f"{100 * (max(times.values()) / min(times.values()) - 1):.0f} %"
                      if len(times) > 1 else "-")
            if times:
                best = min(times.values())
                for name, t in times.items():
                    shortest[name] += t <= best * (1 + 1e-9)
                within_3 += len(times) == len(METHODS) and max(times.values()) <= 1.03 * best
            print(f"| {c} | {m} | " + " | ".join(cells) + f" | {spread} |")
    print()
    print(f"Shortest boundary (ties counted for each): "
          + ", ".join(f"{name} {n}" for name, n in shortest.items())
          + f" of {len(courses) * len(models)}; all three within 3 %: {within_3}.")


def refinement(models, courses):
    variants = [("tss", f"slow step {s} s", ["--set", f"solver.slow_step={s}"])
                for s in ("0.5", "0.25", "0.125")]
    variants += [("integration", f"control step {s / 4:g} s", ["--set", "solver.method=integration",
                                                               "--set", f"solver.slow_step={s}"])
                 for s in (0.5, 0.25, 0.125)]
    variants += [("lo", f"control step {s / 4:g} s, look-ahead {d} s",
                  ["--set", "solver.method=lo", "--set", f"solver.slow_step={s}",
                   "--set", f"solver.lo_delay={d}"])
                 for s, d in ((0.5, 0.5), (0.25, 0.5), (0.125, 0.5), (0.25, 0.25), (0.25, 1.0))]
    print("| course | model | method | steps | boundary (s) |")
    print("|---|---|---|---|---:|")
    for c in courses:
        for m in models:
            for method, label, args in variants:
                text, _ = boundary(c, m, args)
                print(f"| {c} | {m} | {method} | {label} | {text} |")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--matrix", action="store_true")
    p.add_argument("--refinement", action="store_true")
    p.add_argument("--models", default="bo105,lynx,puma")
    p.add_argument("--courses", default=",".join(COURSES))
    a = p.parse_args()
    models, courses = a.models.split(","), a.courses.split(",")
    if a.refinement:
        refinement(models, courses)
    else:
        matrix(models, courses)


if __name__ == "__main__":
    main()
