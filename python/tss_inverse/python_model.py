"""Models written in Python: the protocol `solve(..., model=obj)`, `trim(obj)`, `analyze(obj)`
and `sweep(..., model=obj)` fly (docs/python-models.md, examples/python_model/).

A model is any object with

    state_size            int: the 12 rigid-body states of STATE_NAMES, in that order (SI units,
                          rad, north-east-down), then the model's own (at most 4 more)
    derivative(x, u)      dx/dt for the state x (a NumPy array of state_size floats) and the
                          controls u (4 floats, CONTROL_NAMES order, the model's native unit):
                          an array-like of state_size floats
    control_limits        {control name: (min, max)} for each of CONTROL_NAMES, native unit

and optionally

    name                  str (default: the class's name): the report's and the CSV's model
    control_rate_limits   {control name: largest |du/dt| per second} (default: none); a
                          maneuver's model.control_rate_limits_deg_s overrides them
    control_unit          "rad" (default: the controls are blade-pitch angles) or
                          "normalised" (a simulator's pilot inputs, no angle behind them):
                          how trim() and the reports label the controls
    initial_trim_guess(speed_mps)
                          {"phi_rad": ..., "theta_rad": ..., "controls": [4 floats],
                           "internal": [state_size - 12 floats]}: where trim starts (default:
                          level, mid-range controls, zero internal states)

The attributes are checked once, here, with errors that name them; derivative() must return
real numbers (no strings, no complex values) and be a pure function of (x, u): its first call
is made twice and two different answers are a ValueError out of the solve.

A model whose derivative takes a third argument, derivative(x, u, air), sees the environment: air
(tss_inverse.Air) is the air at the aircraft, with density_kgpm3, density_ratio, temperature_K,
pressure_Pa, speed_of_sound_mps, wind_ned_mps (the air's velocity over the ground, north-east-
down), height_above_ground_m (inf without a ground) and ground_effect (whether the model may apply
its own); in calm air it is ISA sea level with no wind and no ground. derivative(x, u) sees calm
ISA sea-level air only: a maneuver with an environment is refused for it.
Whatever derivative() does wrong when called, raise, return the wrong number of values or a
NaN, ends the run as status "aborted" with the message (the Python exception's type and text),
never a crash; trim() and analyze() raise CommandFailed with that status and message.
"""

from __future__ import annotations

import inspect
import math
from typing import Any, Callable, Mapping, Optional

from . import _core

CONTROL_NAMES: tuple[str, ...] = _core.CONTROL_NAMES
CONTROL_UNITS: tuple[str, ...] = ("rad", "normalised")
RIGID_BODY_STATES = 12
LARGEST_STATE_SIZE = 16  # the sizes the library is compiled for (tss/models/function)


def _fail(field: str, why: str) -> None:
    raise ValueError(f"error: model.{field}: {why}")


def _number(field: str, value: Any) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        _fail(field, f"expected a number, got {value!r}")
    if math.isnan(number):
        _fail(field, "expected a number, got NaN")
    return number


def _is_integer(value: Any) -> bool:
    """An int, or a float with an integer value; not a bool, a string, a list, NaN or inf."""
    if isinstance(value, (bool, str, bytes)):
        return False
    try:
        number = float(value)
        return math.isfinite(number) and number.is_integer() and int(number) == value
    except (TypeError, ValueError, OverflowError):
        return False


def _per_control(field: str, table: Any, required: bool) -> dict[str, Any]:
    if not isinstance(table, Mapping):
        _fail(field, f"expected a mapping of {', '.join(CONTROL_NAMES)} to values, got {table!r}")
    unknown = [k for k in table if k not in CONTROL_NAMES]
    if unknown:
        _fail(f"{field}.{unknown[0]}", f"not a control (the controls: {', '.join(CONTROL_NAMES)})")
    missing = [c for c in CONTROL_NAMES if c not in table]
    if required and missing:
        _fail(f"{field}.{missing[0]}", "missing: every control needs its (min, max)")
    return dict(table)


class ModelAdapter:
    """A user's model, its protocol checked: what the compiled core reads (name, state_size,
    the limits as lists in CONTROL_NAMES order, control_unit, derivative, initial_trim_guess or
    None)."""

    def __init__(self, model: Any):
        self.model = model
        self.name = str(getattr(model, "name", type(model).__name__))
        size = getattr(model, "state_size", None)
        if size is None:
            _fail("state_size", "missing: the model's number of states (12 rigid-body, then its own)")
        if not _is_integer(size):
            _fail("state_size", f"expected an integer, got {size!r}")
        self.state_size = int(size)
        if not RIGID_BODY_STATES <= self.state_size <= LARGEST_STATE_SIZE:
            _fail("state_size", f"{self.state_size} is not between {RIGID_BODY_STATES} (the rigid "
                                f"body) and {LARGEST_STATE_SIZE} (four states of the model's own)")
        derivative = getattr(model, "derivative", None)
        if not callable(derivative):
            _fail("derivative", "missing: derivative(x, u) returning dx/dt")
        self.derivative: Callable = derivative
        self.derivative_sees_air = _takes_air(derivative)

        limits = _per_control("control_limits", getattr(model, "control_limits", None), True)
        self.control_min, self.control_max = [], []
        for control in CONTROL_NAMES:
            field = f"control_limits.{control}"
            try:
                low, high = limits[control]
            except (TypeError, ValueError):
                _fail(field, f"expected (min, max), got {limits[control]!r}")
            low, high = _number(field, low), _number(field, high)
            if not (math.isfinite(low) and math.isfinite(high) and low < high):
                _fail(field, f"expected finite min < max, got ({low}, {high})")
            self.control_min.append(low)
            self.control_max.append(high)

        rates = _per_control("control_rate_limits", getattr(model, "control_rate_limits", {}), False)
        self.control_rate_per_s = []
        for control in CONTROL_NAMES:
            rate = _number(f"control_rate_limits.{control}", rates.get(control, math.inf))
            if not rate > 0.0:
                _fail(f"control_rate_limits.{control}", f"expected a positive rate, got {rate}")
            self.control_rate_per_s.append(rate)

        self.control_unit = getattr(model, "control_unit", "rad")
        if self.control_unit not in CONTROL_UNITS:
            _fail("control_unit", f"expected one of {', '.join(CONTROL_UNITS)}, "
                                  f"got {self.control_unit!r}")

        guess = getattr(model, "initial_trim_guess", None)
        if guess is not None and not callable(guess):
            _fail("initial_trim_guess", "expected initial_trim_guess(speed_mps) returning a dict")
        self._guess: Optional[Callable] = guess
        self.initial_trim_guess = self._checked_guess if guess is not None else None

    def _checked_guess(self, speed_mps: float) -> tuple[float, float, list[float], list[float]]:
        """The model's guess as (phi_rad, theta_rad, controls, internal) for the core."""
        guess = self._guess(speed_mps)
        field = "initial_trim_guess"
        if not isinstance(guess, Mapping):
            _fail(field, f"expected a dict (phi_rad, theta_rad, controls, internal), got {guess!r}")
        controls = [_number(f"{field}.controls", c) for c in guess.get("controls", [])]
        if len(controls) != len(CONTROL_NAMES):
            _fail(f"{field}.controls", f"expected {len(CONTROL_NAMES)} values, got {len(controls)}")
        internal = [_number(f"{field}.internal", v) for v in guess.get("internal", [])]
        if len(internal) != self.state_size - RIGID_BODY_STATES:
            _fail(f"{field}.internal", f"expected {self.state_size - RIGID_BODY_STATES} values "
                                       f"(state_size - 12), got {len(internal)}")
        return (_number(f"{field}.phi_rad", guess.get("phi_rad", 0.0)),
                _number(f"{field}.theta_rad", guess.get("theta_rad", 0.0)), controls, internal)


def _takes_air(derivative: Callable) -> bool:
    """Whether derivative is derivative(x, u, air): a third positional parameter. A signature
    that cannot be read (a builtin) or *args alone is taken as derivative(x, u)."""
    try:
        parameters = list(inspect.signature(derivative).parameters.values())
    except (TypeError, ValueError):
        return False
    kinds = (inspect.Parameter.POSITIONAL_ONLY, inspect.Parameter.POSITIONAL_OR_KEYWORD)
    positional = [p for p in parameters if p.kind in kinds]
    required = [p for p in positional if p.default is inspect.Parameter.empty]
    varargs = any(p.kind == inspect.Parameter.VAR_POSITIONAL for p in parameters)
    if len(required) > 3 or (len(positional) < 2 and not varargs):
        _fail("derivative", f"expected derivative(x, u) or derivative(x, u, air), got "
                            f"derivative{inspect.signature(derivative)}")
    return len(positional) >= 3


def adapter_of(model: Any) -> ModelAdapter:
    """The checked adapter of a user's model (ValueError naming the attribute)."""
    return model if isinstance(model, ModelAdapter) else ModelAdapter(model)


def derivative_overhead(model: Any, x, u, calls: int = 20000) -> float:
    """Seconds per derivative of `model` through the library's call path (the GIL taken, the
    arrays made and checked): what a solve pays per call (python/bench/bench_python_model.py)."""
    return _core.python_derivative_seconds(adapter_of(model), [float(v) for v in x],
                                           [float(v) for v in u], int(calls)) / calls
