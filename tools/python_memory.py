#!/usr/bin/env python3
"""Memory over many solves with Python models that keep their own Results.

Usage: .venv/bin/python tools/python_memory.py
Prints the resident memory after 5 warm-up solves and after 40 more, each with a fresh model
that keeps its Result and is dropped, and how many of those models are still alive
(docs/python-models.md quotes it).
"""
import gc
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "examples" / "python_model"))

import tss_inverse  # noqa: E402
from linear_bo105 import LinearBo105  # noqa: E402

MODEL_FILE = str(ROOT / "data" / "models" / "bo105.yaml")
HOP = str(ROOT / "data" / "maneuvers" / "hurdle_hop.yaml")


def rss_mib() -> float:
    for line in open("/proc/self/status"):
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


class Keeping(LinearBo105):
    """The Bo-105 that keeps its own Results: model -> Result -> run, a cycle."""

    def __init__(self):
        super().__init__(30.87, MODEL_FILE)
        self.results = []


def once() -> None:
    model = Keeping()
    model.results.append(tss_inverse.solve(HOP, model=model))


def main() -> None:
    for _ in range(5):
        once()
    gc.collect()
    start = rss_mib()
    for _ in range(40):
        once()
    gc.collect()
    end = rss_mib()
    alive = sum(1 for o in gc.get_objects() if isinstance(o, Keeping))
    print(f"RSS after 5 warm-up solves {start:.1f} MiB, after 40 more {end:.1f} MiB "
          f"({(end - start) * 1024 / 40:.0f} KiB per solve); models still alive {alive}")


if __name__ == "__main__":
    main()
