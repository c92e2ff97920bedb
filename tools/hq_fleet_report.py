"""The fleet's HQ report in the docs (docs/hq-fleet/index.md and its figures): the six shipped
models, bare airframe behind 0.1 s of equivalent delay, at hover and 60 kt, with the ADS-33
courses flown at their files' aggressiveness (tss_inverse.hq_report, docs/hq.md).

    .venv/bin/python tools/hq_fleet_report.py [--out docs/hq-fleet]

About a minute on 2 cores. The figures are PNG (matplotlib's rendering varies with its
version, so CI rebuilds the page in the docs pass rather than comparing the files)."""

import argparse
import sys

import tss_inverse
from tss_inverse.hq_report import KNOT_MPS

MODELS = ["bo105", "lynx", "puma", "bo105_nonlinear", "lynx_nonlinear", "puma_nonlinear"]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="docs/hq-fleet")
    args = parser.parse_args(argv)
    page = tss_inverse.hq_report(MODELS, args.out, speeds_mps=[0.0, 60.0 * KNOT_MPS],
                                 sweep=False)
    print(f"wrote {page}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
