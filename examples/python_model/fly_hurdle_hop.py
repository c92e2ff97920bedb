"""Flies the paper's hurdle-hop with a model written in Python (linear_bo105.py) and with the
same data file's C++ model, and prints how far apart the two CSVs are and what a Python
derivative costs beside the C++ one.

    .venv/bin/python examples/python_model/fly_hurdle_hop.py [-o DIR]

writes DIR/hurdle_hop_python.csv and DIR/hurdle_hop_cpp.csv (default build/python_model).
"""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np

import tss_inverse
from tss_inverse.python_model import derivative_overhead

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from linear_bo105 import LinearBo105  # noqa: E402

MANEUVER = os.path.join(tss_inverse.DATA_DIR, "maneuvers", "hurdle_hop.yaml")
MODEL_FILE = os.path.join(tss_inverse.DATA_DIR, "models", "bo105.yaml")
TRIM_SPEED_MPS = 30.87  # the maneuver's model.trim_speed: the 60 kt table


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="build/python_model")
    args = parser.parse_args(argv)
    os.makedirs(args.output, exist_ok=True)

    model = LinearBo105(TRIM_SPEED_MPS, MODEL_FILE)
    python_run = tss_inverse.solve(MANEUVER, model=model)
    cpp_run = tss_inverse.solve(MANEUVER)
    python_run.to_csv(os.path.join(args.output, "hurdle_hop_python.csv"))
    cpp_run.to_csv(os.path.join(args.output, "hurdle_hop_cpp.csv"))
    print(f"Python model: {python_run.summary}")
    print(f"C++ model:    {cpp_run.summary}")
    if not (python_run.ok and cpp_run.ok):
        return 1
    a, b = python_run.to_dataframe(), cpp_run.to_dataframe()
    numeric = [c for c in b.columns if c in a.columns and np.issubdtype(b[c].dtype, np.number)
               and c != "cpu_seconds"]
    difference = (a[numeric] - b[numeric]).abs().max()
    print(f"largest difference of any CSV column: {difference.max():.2e} ({difference.idxmax()})")

    x = np.array(python_run.initial_trim_state)
    u = np.array(python_run.initial_trim_controls)
    python_s = derivative_overhead(model, x, u, calls=20000)
    cpp_s = tss_inverse._core.cpp_derivative_seconds(MODEL_FILE, TRIM_SPEED_MPS, list(x),
                                                     list(u), 200000) / 200000
    print(f"one derivative: Python {python_s * 1e6:.1f} us, C++ {cpp_s * 1e6:.3f} us "
          f"({python_s / cpp_s:.0f} x); the solve: Python {python_run.cpu_seconds:.2f} s, "
          f"C++ {cpp_run.cpu_seconds:.3f} s ({python_run.cpu_seconds / cpp_run.cpu_seconds:.0f} x)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
