#!/usr/bin/env python3
"""Timing report: each method on the shipped maneuvers, several repetitions, medians.

Usage: python3 tools/timing_report.py [--repeat N] [--out DIR] [--pairs] [MANEUVER.yaml ...]
Prints the Markdown table and, with --out DIR, writes DIR/timing.md and DIR/timing.csv. CPU
time is the command's own report (solve + verification, process CPU). --pairs instead prints
the LO/TSS comparison of the paper in three pairs (the paper's, the accelerated and the cross
pair), from one run of build/release/bench/tss_bench: medians of N repetitions in the same
process. The evaluation counts are deterministic and checked in CI (tools/doc_figures.py);
with TSS_FIGURES_QUICK=1 (set by that check) every timing is measured once, briefly.
"""
import os
import argparse
import json
import pathlib
import statistics
import subprocess

from _fly import ROOT, fly


def measure(maneuver, method, repeat):
    cpu, report = [], None
    for _ in range(repeat):
        _, report, _ = fly(maneuver, "--method", method)
        cpu.append(report["cpu_seconds"])
    return statistics.median(cpu), report


BENCH = ROOT / "build/release/bench/tss_bench"
# (label, LO benchmark, TSS benchmark, what it compares)
PAIRS = [
    ("paper's pair", "BM_PaperLo", "BM_TssFresh", "LO as published (SLSQP, forward differences) vs TSS with fresh Jacobians"),
    ("accelerated pair", "BM_Lo", "BM_TssDrift", "Newton LO vs TSS, both with carried Broyden-updated Jacobians"),
    ("cross pair", "BM_PaperLo", "BM_TssDrift", "LO as published vs the accelerated TSS"),
]
QUICK = bool(os.environ.get("TSS_FIGURES_QUICK"))
REPEAT_SHOWN = None
PAPER = {"HurdleHop": (38.1, 3.0), "SideStep": (23.6, 1.7)}  # the paper's LO and TSS CPU, s


def pairs(repeat):
    names = sorted({n for _, lo, tss, _ in PAIRS for n in (lo, tss)})
    filt = "^(" + "|".join(f"{n}_(HurdleHop|SideStep)" for n in names) + ")$"
    quick = ["--benchmark_min_time=0.001"] if QUICK else []
    out = subprocess.run([str(BENCH), f"--benchmark_filter={filt}", f"--benchmark_repetitions={repeat}",
                          "--benchmark_report_aggregates_only=true", "--benchmark_format=json", *quick],
                         capture_output=True, text=True, check=True)
    data = json.loads(out.stdout)
    median = {}
    for b in data["benchmarks"]:
        # One repetition reports the run itself, more their aggregates.
        if b.get("aggregate_name", "median") == "median":
            median[b["run_name"]] = (b["cpu_time"], b.get("rhs_evaluations", float("nan")),
                                     b.get("forward_sims", float("nan")))
    shown = REPEAT_SHOWN or repeat
    lines = [f"Median of {shown} repetitions in one run of tss_bench (CPU ms; derivative evaluations; forward-simulation equivalents).", "",
             "| pair | maneuver | LO CPU (ms) | LO evaluations | TSS CPU (ms) | TSS evaluations | LO/TSS CPU | LO/TSS evaluations | paper LO/TSS |",
             "|---|---|---|---|---|---|---|---|---|"]
    for label, lo, tss, _ in PAIRS:
        for m, (p_lo, p_tss) in PAPER.items():
            a, b = median[f"{lo}_{m}"], median[f"{tss}_{m}"]
            lines.append(f"| {label} | {m} | {a[0]:.2f} | {a[1]:.0f} ({a[2]:.1f}) | {b[0]:.2f} | {b[1]:.0f} ({b[2]:.1f}) | "
                         f"{a[0] / b[0]:.1f} | {a[1] / b[1]:.1f} | {p_lo / p_tss:.1f} |")
    print("\n".join(lines))


def fmt_ratio(row):
    return "" if row["lo_over_tss"] is None else f"{row['lo_over_tss']:.2f}"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--out", help="also write timing.md and timing.csv there")
    parser.add_argument("--pairs", action="store_true", help="the LO/TSS pairs from tss_bench")
    parser.add_argument("maneuvers", nargs="*")
    args = parser.parse_args()
    global REPEAT_SHOWN
    if QUICK:  # the text says what was asked; the check compares counts, not timings
        REPEAT_SHOWN, args.repeat = args.repeat, 1
    if args.pairs:
        pairs(args.repeat)
        return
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
    lines = [f"Median of {REPEAT_SHOWN or args.repeat} runs, CPU time from the JSON report.", "",
             "| maneuver | method | status | median CPU (ms) | derivative evaluations | real-time factor | LO/TSS CPU |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        ratio = fmt_ratio(r)
        lines.append(f"| {r['maneuver']} | {r['method']} | {r['status']} | {r['median_cpu_s'] * 1e3:.1f} | "
                     f"{r['rhs_evaluations']} | {r['real_time_factor']:.0f} | {ratio} |")
    print("\n".join(lines))
    if not args.out:
        return
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "timing.md").write_text("\n".join(lines) + "\n")
    with open(out / "timing.csv", "w") as f:
        f.write("maneuver,method,status,median_cpu_s,rhs_evaluations,duration_s,real_time_factor,lo_over_tss\n")
        for r in rows:
            f.write(f"{r['maneuver']},{r['method']},{r['status']},{r['median_cpu_s']:.6f},{r['rhs_evaluations']},"
                    f"{r['duration_s']},{r['real_time_factor']:.1f},{fmt_ratio(r)}\n")


if __name__ == "__main__":
    main()
