"""What a model written in Python costs, measured in one run (docs/python-models.md):

1. per derivative: the Python Bo-105 (examples/python_model/linear_bo105.py) through the
   library's call path (the GIL taken, the arrays made, the result checked), a Python model that
   only returns zeros (the call path alone), and the C++ model of the same data file;
2. per solve: the paper's hurdle-hop with the Python Bo-105 and with the C++ model (CPU seconds
   of the solving thread, and the derivative evaluations, the same to a fraction of a percent).

    .venv/bin/python python/bench/bench_python_model.py [--json out.json]

Each time is the best of three rounds (the machine's other load only adds time).
"""

import argparse
import json
import os
import sys

import numpy as np

import tss_inverse
from tss_inverse import _core
from tss_inverse.python_model import derivative_overhead

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "examples", "python_model"))
from linear_bo105 import LinearBo105  # noqa: E402

HOP = os.path.join(ROOT, "data", "maneuvers", "hurdle_hop.yaml")
MODEL_FILE = os.path.join(ROOT, "data", "models", "bo105.yaml")
TRIM_SPEED_MPS = 30.87


class Zeros:
    """The cheapest model: the call path's own cost."""

    state_size = 12
    control_limits = {c: (-1.0, 1.0) for c in tss_inverse.CONTROL_NAMES}

    def derivative(self, x, u):
        return np.zeros(12)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", help="write the figures here too")
    args = parser.parse_args(argv)
    model = LinearBo105(TRIM_SPEED_MPS, MODEL_FILE)
    trimmed = tss_inverse.solve(HOP, model=model)
    x, u = list(trimmed.initial_trim_state), list(trimmed.initial_trim_controls)

    python_s = min(derivative_overhead(model, x, u, 20000) for _ in range(3))
    zeros_s = min(derivative_overhead(Zeros(), x, u, 20000) for _ in range(3))
    cpp_s = min(_core.cpp_derivative_seconds(MODEL_FILE, TRIM_SPEED_MPS, x, u, 1000000)
                for _ in range(3)) / 1000000
    python_solve = min((tss_inverse.solve(HOP, model=model) for _ in range(3)),
                       key=lambda r: r.cpu_seconds)
    cpp_solve = min((tss_inverse.solve(HOP) for _ in range(3)), key=lambda r: r.cpu_seconds)
    figures = {
        "python_bo105_us_per_derivative": python_s * 1e6,
        "call_path_us_per_derivative": zeros_s * 1e6,
        "cpp_bo105_us_per_derivative": cpp_s * 1e6,
        "derivative_ratio": python_s / cpp_s,
        "hurdle_hop_python_rhs_evaluations": python_solve.report["rhs_evaluations"],
        "hurdle_hop_cpp_rhs_evaluations": cpp_solve.report["rhs_evaluations"],
        "hurdle_hop_python_cpu_s": python_solve.cpu_seconds,
        "hurdle_hop_cpp_cpu_s": cpp_solve.cpu_seconds,
        "solve_ratio": python_solve.cpu_seconds / cpp_solve.cpu_seconds,
    }
    print("| | per derivative (us) | hurdle-hop solve (CPU s) |")
    print("|---|---|---|")
    print(f"| C++ Bo-105 (data/models/bo105.yaml) | {cpp_s * 1e6:.3f} | "
          f"{cpp_solve.cpu_seconds:.4f} |")
    print(f"| Python Bo-105 (examples/python_model) | {python_s * 1e6:.1f} | "
          f"{python_solve.cpu_seconds:.2f} |")
    print(f"| of which the call path (a model returning zeros) | {zeros_s * 1e6:.1f} | |")
    print(f"| Python / C++ | {python_s / cpp_s:.0f} x | {figures['solve_ratio']:.0f} x |")
    print(f"derivative evaluations of the solve: Python {figures['hurdle_hop_python_rhs_evaluations']}"
          f", C++ {figures['hurdle_hop_cpp_rhs_evaluations']}")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(figures, f, indent=2)


if __name__ == "__main__":
    main()
