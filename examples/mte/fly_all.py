#!/usr/bin/env python3
"""Each shipped ADS-33 course (examples/mte/ads33_*.yaml) at its default aggressiveness on the
six shipped models: the largest distance from the course (m), or the limit that stops it.
Prints the Markdown table of docs/mte.md ("What flies where").

    .venv/bin/python examples/mte/fly_all.py
"""
import pathlib

import tss_inverse

HERE = pathlib.Path(__file__).resolve().parent
COURSES = ["hover", "hovering_turn", "pirouette", "vertical", "lateral_reposition", "sidestep",
           "acceleration_deceleration", "depart_abort", "slalom"]
MODELS = ["bo105", "bo105_nonlinear", "lynx", "lynx_nonlinear", "puma", "puma_nonlinear"]


def cell(result: tss_inverse.Result) -> str:
    r = result
    if r.ok:
        return f"{r.report['max_position_error_m']:.2f}"
    report = r.report
    control, limit, at = (report.get("saturated_control"), report.get("saturated_limit"),
                          report.get("failure_time_s"))
    if control:
        return f"{control} {limit} at {at:.2f} s"
    return r.status


def main() -> None:
    cases = [(str(HERE / f"ads33_{c}.yaml"), {"model.builtin": m}) for c in COURSES for m in MODELS]
    results = tss_inverse.solve_many(cases, threads=2)
    print("| course | " + " | ".join(MODELS) + " |")
    print("|---|" + "---:|" * len(MODELS))
    for i, course in enumerate(COURSES):
        row = results[i * len(MODELS):(i + 1) * len(MODELS)]
        print(f"| `ads33_{course}` | " + " | ".join(cell(r) for r in row) + " |")


if __name__ == "__main__":
    main()
