#!/usr/bin/env python3
"""The docs' table of maneuvers beyond the limits, flown in stop and in hold mode.

Usage: python3 tools/hold_table.py [BUILD_DIR]   (default build/release; standard library only)
Runs `tss_inverse examples/saturation/NAME.yaml --saturation stop|hold --report r.json` for each
example (and the 60 m hop on the nonlinear Bo-105, through a copy of its file naming
bo105_nonlinear) and prints one Markdown row per run from the reports. Every figure is
deterministic and checked in CI (tools/doc_figures.py).
"""
import sys

from _fly import ROOT, command, fly

ARGS = [a for a in sys.argv[1:] if not a.startswith("--")]
EXE = command(ARGS[0] if ARGS else "build/release")
EXAMPLES = ROOT / "examples/saturation"

# (label, file, model override or None)
ROWS = [
    ("`hurdle_hop_60m_10s` (60 m in 10 s, the files' assumed rates)", "hurdle_hop_60m_10s", None),
    ("the same on the nonlinear Bo-105 (`model.builtin: bo105_nonlinear`)", "hurdle_hop_60m_10s",
     "bo105_nonlinear"),
    ("`hurdle_hop_60m_10s_position_limits` (rates 1000 deg/s)", "hurdle_hop_60m_10s_position_limits", None),
    ("`side_step_slow_cyclic` (15 m in 6 s, theta_1c at 2.4 deg/s)", "side_step_slow_cyclic", None),
]


def stop_cell(code, r):
    if code == 0:
        return "ok"
    limit = "" if r.get("saturated_limit") in (None, "position") else f" {r['saturated_limit']}"
    return f"exit {code}, {r['saturated_control']}{limit} at {r['failure_time_s']:.2f} s"


def held_kinds(r):
    kinds = sorted({(s["control"], s["limit"]) for s in r["saturation_intervals"]})
    return ", ".join(f"{c} {k}" for c, k in kinds)


def main():
    print("| example | stop | hold: saturation intervals | max error | back within 1 m after the last | final error |")
    print("|---|---|---|---|---|---|")
    for label, name, model in ROWS:
        path = EXAMPLES / f"{name}.yaml"
        if model:  # a copy naming the other model
            text = path.read_text().replace("builtin: bo105\n", f"builtin: {model}\n")
            flights = [fly(None, "--saturation", mode, exe=EXE, text=text, stem=f"{name}_{model}")
                       for mode in ("stop", "hold")]
        else:
            flights = [fly(path, "--saturation", mode, exe=EXE) for mode in ("stop", "hold")]
        stop = stop_cell(*flights[0][:2])
        code, r = flights[1][:2]
        assert code == 0, (name, r["message"])
        back = r["recovery_time_s"]
        back_text = "never" if back is None else ("at once" if back == 0 else f"{back:.1f} s")
        print(f"| {label} | {stop} | {len(r['saturation_intervals'])} ({held_kinds(r)}) | "
              f"{r['max_position_error_m']:.2f} m | {back_text} | {r['final_position_error_m']:.3f} m |")


if __name__ == "__main__":
    main()
