#!/usr/bin/env python3
"""The docs' benchmark tables, from one run of build/release/bench/tss_bench.

Usage: python3 tools/bench_tables.py [--nonlinear] [--min-time SECONDS]
Prints the Markdown table of the linear-aero Bo-105's benchmarks (or, with --nonlinear, the
nonlinear Bo-105's): CPU time per iteration, the solve's derivative evaluations and their
forward-simulation equivalents (evaluations / (4 x 32 per simulated second), the cost of one
RK4 flight of the same maneuver). The evaluation columns are deterministic and checked in CI
(tools/doc_figures.py); the CPU column is this machine's. TSS_FIGURES_QUICK=1 (set by the
check) runs each benchmark for the shortest time, since only the counts are compared then.
"""
import argparse
import json
import os
import pathlib
import subprocess

ROOT = pathlib.Path(__file__).resolve().parent.parent
BENCH = ROOT / "build/release/bench/tss_bench"

# (benchmark, label); a None label marks a row without a forward-simulation column.
LINEAR = [
    ("BM_ModelDerivative", "model derivative (Bo-105, 60 kt)"),
    ("BM_ForwardSimulation30sRk4", "30 s RK4 forward simulation, delta_eta = 1/32 s"),
    ("BM_TssDrift_HurdleHop", "TSS drift-corrected, hurdle-hop (30 s)"),
    ("BM_TssPaper_HurdleHop", "TSS paper scheme, hurdle-hop"),
    ("BM_Lo_HurdleHop", "LO (delta_tau = 0.5 s, Newton), hurdle-hop"),
    ("BM_PaperLo_HurdleHop", "LO as published (SLSQP, fresh differences), hurdle-hop"),
    ("BM_TssFresh_HurdleHop", "TSS with fresh Jacobians, hurdle-hop"),
    ("BM_TssDrift_SideStep", "TSS drift-corrected, side-step (15 s)"),
    ("BM_TssPaper_SideStep", "TSS paper scheme, side-step"),
    ("BM_Lo_SideStep", "LO (Newton), side-step"),
    ("BM_PaperLo_SideStep", "LO as published, side-step"),
    ("BM_TssFresh_SideStep", "TSS with fresh Jacobians, side-step"),
    ("BM_Integration_SideStep", "integration method, side-step"),
    ("BM_TssDrift_HurdleHop_SlowStep0125", "TSS hurdle-hop, Delta_t = 0.125 s (N = 2)"),
    ("BM_TssDrift_HurdleHop_SlowStep0250", "TSS hurdle-hop, Delta_t = 0.25 s (N = 4)"),
    ("BM_TssDrift_HurdleHop_SlowStep0500", "TSS hurdle-hop, Delta_t = 0.5 s (N = 8)"),
    ("BM_TssDrift_HurdleHop_Stretch2", "TSS hurdle-hop stretched 2x (60 s)"),
    ("BM_TssDrift_HurdleHop_Stretch4", "TSS hurdle-hop stretched 4x (120 s)"),
]
NONLINEAR = [
    ("BM_NonlinearDerivative60kt", "model derivative, 60 kt (quasi-static inflow: 2-3 passes over the disc)"),
    ("BM_NonlinearDerivativeHover", "model derivative, hover"),
    ("BM_NonlinearDynamicInflowDerivative60kt", "model derivative, dynamic inflow (one pass, inflow a state)"),
    ("BM_NonlinearForwardSimulation30sRk4", "30 s RK4 forward simulation"),
    ("BM_Nonlinear_TssDrift_HurdleHop", "TSS drift-corrected, hurdle-hop"),
    ("BM_Nonlinear_TssPaper_HurdleHop", "TSS paper scheme, hurdle-hop"),
    ("BM_Nonlinear_Lo_HurdleHop", "LO (delta_tau = 0.5 s, Newton), hurdle-hop"),
    ("BM_Nonlinear_PaperLo_HurdleHop", "LO as published (SLSQP, fresh differences), hurdle-hop"),
]


def cpu_text(b):
    """CPU time per iteration in the unit that reads best."""
    seconds = b["cpu_time"] * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
    for unit, scale in (("ns", 1e-9), ("us", 1e-6), ("ms", 1e-3)):
        if seconds < 1000 * scale:
            value = seconds / scale
            return f"{value:.3g} {unit}" if value < 100 else f"{value:.0f} {unit}"
    return f"{seconds:.2f} s"


def run(rows, min_time):
    names = [name for name, _ in rows]
    done = subprocess.run([str(BENCH), "--benchmark_filter=^(" + "|".join(names) + ")$",
                           f"--benchmark_min_time={min_time}", "--benchmark_format=json"],
                          capture_output=True, text=True, check=True)
    return {b["name"]: b for b in json.loads(done.stdout)["benchmarks"]}


def table(rows, results):
    lines = ["| benchmark | CPU time | derivative evaluations | forward simulations |",
             "|---|---|---|---|"]
    for name, label in rows:
        b = results[name]
        evaluations = b.get("rhs_evaluations")
        sims = b.get("forward_sims")
        if evaluations is None:  # a single derivative
            lines.append(f"| {label} | {cpu_text(b)} | 1 | |")
        elif sims is None:  # the forward simulation itself
            lines.append(f"| {label} | {cpu_text(b)} | {evaluations:.0f} | 1 |")
        else:
            lines.append(f"| {label} | {cpu_text(b)} | {evaluations:.0f} | {sims:.2f} |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--nonlinear", action="store_true", help="the nonlinear Bo-105's table")
    parser.add_argument("--min-time", type=float, default=0.5, help="seconds per benchmark")
    args = parser.parse_args()
    min_time = 0.001 if os.environ.get("TSS_FIGURES_QUICK") else args.min_time
    rows = NONLINEAR if args.nonlinear else LINEAR
    print(table(rows, run(rows, min_time)))


if __name__ == "__main__":
    main()
