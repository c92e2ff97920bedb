"""python -m tss_inverse sweep SWEEP.yaml [--scheduler ADDRESS] [-o table.csv|.parquet]
python -m tss_inverse hq-report MODEL --report-dir DIR [...]   (tss_inverse/hq_report.py)

A sweep file names a maneuver (relative to the sweep file) and its cases:

    maneuver: ../../data/maneuvers/hurdle_hop.yaml
    overrides: {solver.saturation: stop}       # every case (optional)
    grid:                                      # or `cases:` a list of override mappings
      model.builtin: [bo105, lynx, puma]
      trajectory.height: {start: 5, stop: 100, num: 20}    # or a list of values
    chunk_size: 50                             # optional
    invalid: row        # optional: a case the format refuses is a row (default: raise)

Exit 0 when the table is written (whatever the cases' outcomes), 2 on bad input.
"""

from __future__ import annotations

import argparse
import os
import sys
from typing import Any

import numpy as np
import yaml

from .sweep import sweep


class SweepFileError(ValueError):
    pass


def _values(key: str, spec: Any) -> list[Any]:
    if isinstance(spec, dict):
        unknown = set(spec) - {"start", "stop", "num"}
        if unknown or not {"start", "stop", "num"} <= set(spec):
            raise SweepFileError(f"grid.{key}: expected a list or {{start, stop, num}}")
        return [float(v) for v in np.linspace(spec["start"], spec["stop"], int(spec["num"]))]
    if isinstance(spec, list):
        return spec
    raise SweepFileError(f"grid.{key}: expected a list or {{start, stop, num}}")


class _OneValuePerKey(yaml.SafeLoader):
    """PyYAML keeps the last of a key given twice; a sweep file, as every file the project
    reads, must give each key once (a second YAML document is already an error)."""

    def construct_mapping(self, node: Any, deep: bool = False) -> Any:
        first: dict[Any, int] = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            line = key_node.start_mark.line + 1
            if key in first:
                raise SweepFileError(f"{self.name}:{line}: {key}: given twice (first at line "
                                     f"{first[key]}): a key may appear once")
            first[key] = line
        return super().construct_mapping(node, deep=deep)


def load_sweep_file(path: str) -> dict[str, Any]:
    """The sweep() arguments a sweep file gives."""
    try:
        with open(path, encoding="utf-8") as f:
            spec = yaml.load(f, Loader=_OneValuePerKey)
    except OSError as e:
        raise SweepFileError(f"{path}: cannot read: {e.strerror}") from None
    except yaml.YAMLError as e:
        raise SweepFileError(f"{path}: not YAML: {e}") from None
    if not isinstance(spec, dict):
        raise SweepFileError(f"{path}: expected a mapping")
    unknown = set(spec) - {"maneuver", "overrides", "grid", "cases", "chunk_size", "invalid"}
    if unknown:
        raise SweepFileError(f"{path}: unknown key(s) {', '.join(sorted(unknown))}")
    if "maneuver" not in spec:
        raise SweepFileError(f"{path}: missing required field 'maneuver'")
    arguments: dict[str, Any] = {
        "base": os.path.join(os.path.dirname(path), str(spec["maneuver"])),
        "overrides": spec.get("overrides") or {},
        "chunk_size": spec.get("chunk_size"),
        "invalid": spec.get("invalid", "raise"),
    }
    if "grid" in spec:
        if not isinstance(spec["grid"], dict):
            raise SweepFileError(f"{path}: grid: expected a mapping of dotted keys")
        arguments["grid"] = {k: _values(k, v) for k, v in spec["grid"].items()}
    if "cases" in spec:
        arguments["cases"] = spec["cases"]
    return arguments


def write_table(table, path: str) -> None:
    if path.endswith(".parquet"):
        table.to_parquet(path, index=False)
    else:
        table.to_csv(path, index=False)


def _hq_report(args: argparse.Namespace) -> int:
    from .commands import CommandFailed
    from .hq_report import KNOT_MPS, hq_report

    try:
        page = hq_report(args.model, args.report_dir,
                         speeds_mps=[kt * KNOT_MPS for kt in (args.speed_kt or [0.0])],
                         response_types=args.response_type,
                         equivalent_delay_s=args.equivalent_delay, boundaries=args.boundaries,
                         sweep=not args.no_sweep, courses=not args.no_courses)
    except (ValueError, OSError, CommandFailed) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"wrote {page}")
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tss_inverse")
    commands = parser.add_subparsers(dest="command", required=True)
    sweep_parser = commands.add_parser("sweep", help="run a parameter sweep file")
    sweep_parser.add_argument("sweep_file")
    sweep_parser.add_argument("--scheduler", help="Dask scheduler address (default: local threads)")
    sweep_parser.add_argument("--threads", type=int, help="local threads (default: one per core)")
    sweep_parser.add_argument("-o", "--output", help="table.csv or table.parquet "
                                                     "(default: the sweep file's stem + .csv)")
    report_parser = commands.add_parser("hq-report", help="an aircraft's HQ report page")
    report_parser.add_argument("model", help="a built-in model name or a model file")
    report_parser.add_argument("--report-dir", required=True, help="where index.html goes")
    report_parser.add_argument("--speed-kt", type=float, action="append",
                               help="a flight condition (repeatable; default hover)")
    report_parser.add_argument("--response-type", action="append", default=[],
                               help="a response-type file, a configuration (repeatable)")
    report_parser.add_argument("--equivalent-delay", type=float, default=0.1,
                               help="s of actuators and rotor (default 0.1)")
    report_parser.add_argument("--boundaries", help="a Level boundaries file")
    report_parser.add_argument("--no-sweep", action="store_true", help="no Bode plots")
    report_parser.add_argument("--no-courses", action="store_true", help="no ADS-33 courses")
    args = parser.parse_args(argv)
    if args.command == "hq-report":
        return _hq_report(args)
    output = args.output or os.path.splitext(os.path.basename(args.sweep_file))[0] + ".csv"
    client = None
    try:
        arguments = load_sweep_file(args.sweep_file)
        if args.scheduler:
            from dask.distributed import Client

            client = Client(args.scheduler)
        table = sweep(**arguments, client=client, threads=args.threads)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    finally:
        if client is not None:
            client.close()
    write_table(table, output)
    counts = table["status"].value_counts().to_dict()
    print(f"{len(table)} cases: " + ", ".join(f"{n} {s}" for s, n in counts.items())
          + f"; wrote {output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
