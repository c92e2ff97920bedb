#!/usr/bin/env python3
"""Timing report: each method on the shipped maneuvers, several repetitions, medians.

Usage: python3 tools/timing_report.py [--repeat N] [--out DIR] [MANEUVER.yaml ...]
Writes DIR/timing.md and DIR/timing.csv (default DIR: current directory) and prints the
Markdown table. CPU time is the command's own report (solve + verification, process CPU).
"""
import argparse
import json
import pathlib
import statistics
import subprocess
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
EXE = ROOT / "build/release/apps/tss_inverse/tss_inverse"


def measure(maneuver, method, repeat):
    cpu, report = [], None
    with tempfile.TemporaryDirectory() as d:
        for _ in range(repeat):
            subprocess.run([str(EXE), str(maneuver), "--method", method, "--report", "r.json", "-o", "out.csv",
                            "--quiet"], cwd=d, capture_output=True)
            report = json.loads((pathlib.Path(d) / "r.json").read_text())
            cpu.append(report["cpu_seconds"])
    return statistics.median(cpu), report


def fmt_ratio(row):
    return "" if row["lo_over_tss"] is None else f"{row['lo_over_tss']:.2f}"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--out", default=".")
    parser.add_argument("maneuvers", nargs="*")
    args = parser.parse_args()
    maneuvers = [pathlib.Path(m) for m in args.maneuvers] or sorted((ROOT / "data/maneuvers").glob("*.yaml"))
    rows = []
    for m in maneuvers:
        results = {method: measure(m, method, args.repeat) for method in ["tss", "lo", "integration"]}
        for method, (cpu, r) in results.items():
            ratio = results["lo"][0] / results["tss"][0] if method == "lo" else None
            rows.append({"maneuver": m.stem, "method": method, "status": r["status"], "median_cpu_s": cpu,
                         "rhs_evaluations": r["rhs_evaluations"], "duration_s": r["duration_s"],
                         "real_time_factor": r["duration_s"] / cpu if cpu > 0 else float("inf"),
                         "lo_over_tss": ratio})
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "timing.csv", "w") as f:
        f.write("maneuver,method,status,median_cpu_s,rhs_evaluations,duration_s,real_time_factor,lo_over_tss\n")
        for r in rows:
            f.write(f"{r['maneuver']},{r['method']},{r['status']},{r['median_cpu_s']:.6f},{r['rhs_evaluations']},"
                    f"{r['duration_s']},{r['real_time_factor']:.1f},{fmt_ratio(r)}\n")
    lines = [f"Median of {args.repeat} runs, CPU time from the JSON report.", "",
             "| maneuver | method | status | median CPU (ms) | derivative evaluations | real-time factor | LO/TSS |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        ratio = fmt_ratio(r)
        lines.append(f"| {r['maneuver']} | {r['method']} | {r['status']} | {r['median_cpu_s'] * 1e3:.1f} | "
                     f"{r['rhs_evaluations']} | {r['real_time_factor']:.0f} | {ratio} |")
    (out / "timing.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
