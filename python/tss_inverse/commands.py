"""trim and analyze: the command's subcommands (`tss_inverse trim|analyze ... --json`), run
from the package's own copy of the command and returned as dicts."""

from __future__ import annotations

import json
import os
import subprocess
from typing import Any, Optional

from ._paths import COMMAND


class CommandFailed(RuntimeError):
    """The subcommand ran but its result is a failure (exit 3: the trim did not converge)."""

    def __init__(self, message: str, result: dict[str, Any]):
        super().__init__(message)
        self.result = result


def _run(arguments: list[str]) -> dict[str, Any]:
    completed = subprocess.run([os.fspath(COMMAND), *arguments, "--json"], capture_output=True,
                               text=True, check=False)
    if completed.returncode in (1, 2):  # usage or input error: the command's own words
        raise ValueError(completed.stderr.strip() or f"tss_inverse {' '.join(arguments)} failed")
    result = json.loads(completed.stdout)
    if completed.returncode != 0:
        status = result.get("status") or result.get("trim", {}).get("status")
        raise CommandFailed(f"tss_inverse {' '.join(arguments)}: trim {status}", result)
    return result


def _model_arguments(model: str) -> list[str]:
    """A model file (an existing path), else a built-in name (bo105, puma_nonlinear, ...)."""
    return ["--model-file", model] if os.path.exists(model) else ["--model", model]


def trim(model: str = "bo105", speed_mps: Optional[float] = None, interpolate: bool = False,
         duration_s: Optional[float] = None) -> dict[str, Any]:
    """`tss_inverse trim`: the level-flight trim (attitude, controls and their fractions,
    poles, and the rotor state of a nonlinear model) as the command's --json prints it."""
    arguments = ["trim", *_model_arguments(os.fspath(model))]
    if speed_mps is not None:
        arguments += ["--speed", repr(float(speed_mps))]
    if duration_s is not None:
        arguments += ["--duration", repr(float(duration_s))]
    if interpolate:
        arguments.append("--interpolate")
    return _run(arguments)


def analyze(model_or_maneuver: str = "bo105", speed_mps: Optional[float] = None,
            heading: bool = False) -> dict[str, Any]:
    """`tss_inverse analyze`: poles and transmission zeros at trim of a model (built-in name
    or file) or of a maneuver's model, as the command's --json prints them."""
    arguments = ["analyze", os.fspath(model_or_maneuver)]
    if speed_mps is not None:
        arguments += ["--speed", repr(float(speed_mps))]
    if heading:
        arguments.append("--heading")
    return _run(arguments)
