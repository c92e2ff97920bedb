"""trim, analyze and hq: the reports of the command's `tss_inverse trim|analyze|hq ... --json`,
computed by the compiled library in this process (the same C++ function the command prints)
and returned as dicts."""

from __future__ import annotations

import json
import math
import os
from typing import Any, Optional

from . import _core
from .python_model import adapter_of

# The command's default speed for a trim: 60 kt.
_DEFAULT_TRIM_SPEED_MPS = 60.0 * 1852.0 / 3600.0


class CommandFailed(RuntimeError):
    """The report was made but it is a failure (the trim did not converge)."""

    def __init__(self, message: str, result: dict[str, Any]):
        super().__init__(message)
        self.result = result


def _checked(what: str, text_and_converged: tuple[str, bool]) -> dict[str, Any]:
    text, converged = text_and_converged
    result = json.loads(text)
    if not converged:
        trim_part = result if "status" in result else result.get("trim", {})
        message = f"tss_inverse {what}: trim {trim_part.get('status')}"
        if trim_part.get("message"):  # a Python model's failure
            message += f": {trim_part['message']}"
        raise CommandFailed(message, result)
    return result


def _is_named(model: Any) -> bool:
    """A built-in name or a file's path, not a Python model."""
    return isinstance(model, (str, os.PathLike))


def _speed(speed_mps: Optional[float], default: float) -> float:
    if speed_mps is None:
        return default
    speed = float(speed_mps)
    if not math.isfinite(speed) or speed < 0.0:
        raise ValueError(f"error: speed_mps: expected a finite speed, not negative, got {speed_mps}")
    return speed


def _environment_yaml(environment: Optional[dict[str, Any]]) -> str:
    """A maneuver file's `environment` section as the dict of its keys ({"altitude_m": 4000,
    "wind": {"speed_mps": 10, "from_deg": 0}}), as YAML text (JSON is YAML) for the reader that
    reads the files; None: calm ISA sea-level air."""
    if environment is None:
        return ""
    if not isinstance(environment, dict):
        raise ValueError("error: environment: expected a dict of the environment section's keys")
    return json.dumps({"environment": environment})


def trim(model: Any = "bo105", speed_mps: Optional[float] = None, interpolate: bool = False,
         duration_s: Optional[float] = None,
         environment: Optional[dict[str, Any]] = None) -> dict[str, Any]:
    """`tss_inverse trim --json`: the level-flight trim (attitude, controls and their fractions,
    poles, and the rotor state of a nonlinear model) of a built-in model, a model file or a
    Python model (tss_inverse.python_model), in calm ISA sea-level air or in the steady air of
    `environment` (the keys of a maneuver's environment section: atmosphere, wind, ground).
    duration_s (the command's open-loop flight) is not part of the report and is ignored."""
    del duration_s
    speed = _speed(speed_mps, _DEFAULT_TRIM_SPEED_MPS)
    if not _is_named(model):
        adapter = adapter_of(model)
        return _checked(f"trim {adapter.name}", _core.trim_json_with_model(
            adapter, speed, _environment_yaml(environment)))
    model = os.fspath(model)
    return _checked(f"trim {model}", _core.trim_json(model, speed, bool(interpolate),
                                                     _environment_yaml(environment)))


def analyze(model_or_maneuver: Any = "bo105", speed_mps: Optional[float] = None,
            heading: bool = False,
            environment: Optional[dict[str, Any]] = None) -> dict[str, Any]:
    """`tss_inverse analyze --json`: poles and transmission zeros at trim of a model (built-in
    name, file or Python model; at 60 kt unless speed_mps is given) or of a maneuver's model
    (at its initial speed unless speed_mps is given), in the maneuver's environment or in
    `environment` (as for trim)."""
    speed = -1.0 if speed_mps is None else _speed(speed_mps, 0.0)
    if not _is_named(model_or_maneuver):
        adapter = adapter_of(model_or_maneuver)
        return _checked(f"analyze {adapter.name}", _core.analysis_json_with_model(
            adapter, speed, bool(heading), _environment_yaml(environment)))
    target = os.fspath(model_or_maneuver)
    return _checked(f"analyze {target}", _core.analysis_json(target, speed, bool(heading),
                                                             _environment_yaml(environment)))


def _response_type_yaml(response_type: Any) -> str:
    """The response_type section as YAML text: a dict of its keys ({"roll": {"type":
    "attitude", "natural_frequency_rad_s": 4.0, "damping": 0.707}}), or a YAML file's path."""
    if response_type is None:
        return ""
    if isinstance(response_type, (str, os.PathLike)):
        with open(response_type, encoding="utf-8") as f:
            return f.read()
    if not isinstance(response_type, dict):
        raise ValueError("error: response_type: expected a dict of the response_type section's "
                         "keys or a YAML file's path")
    return json.dumps({"response_type": response_type})


def _optional_non_negative(name: str, value: Optional[float]) -> float:
    if value is None:
        return -1.0
    number = float(value)
    if not math.isfinite(number) or number < 0.0:
        raise ValueError(f"error: {name}: expected a finite number, not negative, got {value}")
    return number


def hq(model: Any = "bo105", speed_mps: float = 0.0, response_type: Any = None,
       equivalent_delay_s: Optional[float] = None, search_floor_rad_s: Optional[float] = None,
       environment: Optional[dict[str, Any]] = None, sweep: bool = False,
       sweep_duration_s: float = 120.0, boundaries: Any = None) -> dict[str, Any]:
    """`tss_inverse hq --json`: ADS-33's small-amplitude criteria at a trimmed flight condition
    (level flight at speed_mps; hover by default) of a built-in model, a model file or a Python
    model: per axis the attitude bandwidths, omega_180 and phase delay, the heave fit, the
    couplings (docs/hq.md). response_type: the command model per axis (a dict of the
    response_type section's keys, or a YAML file with that section); equivalent_delay_s: the
    delay of actuators and rotor added to every axis (default: the section's, else 0);
    search_floor_rad_s: the lowest frequency searched for phase crossings (default 0.01).
    sweep: also identify each axis's response from simulated frequency sweeps of the model
    (one of sweep_duration_s per control) and compare it with the linearisation's (the
    report's "sweep" entry). boundaries: a Level boundaries file (default: the shipped
    data/hq/ads33e_small_amplitude.yaml, whose lines carry confidence marks; the report's
    "levels")."""
    speed = _speed(speed_mps, 0.0)
    delay = _optional_non_negative("equivalent_delay_s", equivalent_delay_s)
    floor = _optional_non_negative("search_floor_rad_s", search_floor_rad_s)
    if floor == 0.0:
        raise ValueError("error: search_floor_rad_s: must be positive")
    rt = _response_type_yaml(response_type)
    duration = float(sweep_duration_s)
    if sweep and (not math.isfinite(duration) or duration <= 0.0):
        raise ValueError(f"error: sweep_duration_s: expected a positive duration, got "
                         f"{sweep_duration_s}")
    sweep_s = duration if sweep else -1.0
    bounds = "" if boundaries is None else os.fspath(boundaries)
    if not _is_named(model):
        adapter = adapter_of(model)
        return _checked(f"hq {adapter.name}", _core.hq_json_with_model(
            adapter, speed, rt, delay, floor, _environment_yaml(environment), sweep_s, bounds))
    model = os.fspath(model)
    return _checked(f"hq {model}", _core.hq_json(model, speed, rt, delay, floor,
                                                 _environment_yaml(environment), sweep_s, bounds))
