"""Cost of the Python layer, measured in one run (docs, Python package):

1. overhead: the shipped hurdle-hop solved N times through tss_inverse.solve (path in, Result
   out, report parsed) against the same parse-and-solve N times in C++ alone
   (_core.cpp_solve_seconds: io::parse_maneuver, make_any_model, inverse::solve);
2. threads: solve_many of 200 hurdle-hop cases (20 heights 2-40 m x 10 hop durations 10-19 s) on 1 and 2
   threads.

    .venv/bin/python python/bench/bench_python.py [--repetitions N] [--json out.json]

Each figure is the best of three rounds (the machine's other load only adds time).
"""

import argparse
import json
import os
import time

import tss_inverse
from tss_inverse import _core

HOP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data", "maneuvers",
                   "hurdle_hop.yaml")


def best_of(rounds, function):
    times = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        function()
        times.append(time.perf_counter() - t0)
    return min(times)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repetitions", type=int, default=200)
    parser.add_argument("--json", help="write the figures here too")
    args = parser.parse_args(argv)
    n = args.repetitions
    with open(HOP, encoding="utf-8") as f:
        text = f.read()
    base = os.path.dirname(HOP)

    def python_solves():
        for _ in range(n):
            tss_inverse.solve(HOP).report  # noqa: B018 (the report is part of what users read)

    tss_inverse.solve(HOP)  # warm: the model file is in the page cache for both
    cpp = min(_core.cpp_solve_seconds(text, HOP, base, n) for _ in range(3))
    python = best_of(3, python_solves)
    overhead = python / cpp - 1.0

    cases = [(HOP, {"trajectory.height": 2.0 + 2.0 * i, "trajectory.hop_duration": 10.0 + j})
             for i in range(20) for j in range(10)]
    one = best_of(3, lambda: tss_inverse.solve_many(cases, threads=1))
    two = best_of(3, lambda: tss_inverse.solve_many(cases, threads=2))
    figures = {
        "hurdle_hop_solves": n,
        "cpp_seconds_per_solve": cpp / n,
        "python_seconds_per_solve": python / n,
        "python_overhead_fraction": overhead,
        "solve_many_cases": len(cases),
        "solve_many_1_thread_s": one,
        "solve_many_2_threads_s": two,
        "solve_many_speedup_2_threads": one / two,
        "cpu_count": os.cpu_count(),
    }
    print(f"hurdle-hop, {n} solves: C++ {1e3 * cpp / n:.3f} ms, Python {1e3 * python / n:.3f} ms "
          f"per solve: overhead {100 * overhead:+.1f} % (target <= 5 %)")
    print(f"solve_many, {len(cases)} cases: 1 thread {one:.3f} s, 2 threads {two:.3f} s: "
          f"speed-up {one / two:.2f}x (target >= 1.7x)")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(figures, f, indent=2)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
