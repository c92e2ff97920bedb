"""
Compiled core of tss_inverse (use the tss_inverse package, not this module)
"""

from collections.abc import Sequence
from typing import Annotated

import numpy
from numpy.typing import NDArray


def request_interrupt() -> None:
    """
    Stops every running solve at its next step or model call (solve_many's Ctrl-C).
    """

def clear_interrupt() -> None:
    """Lets solves run again once the stopped ones are done."""

STATE_NAMES: tuple = ...

CONTROL_NAMES: tuple = ('delta_A', 'delta_B', 'delta_C', 'delta_P')

def trajectory_kinds() -> list:
    """
    The built-in maneuver kinds (the registry the YAML reader reads), as dicts.
    """

def set_data_directory(directory: str) -> None:
    """Where the shipped models are (the package's data/)."""

def solve(text: str, label: str, base_directory: str, overrides: Sequence[tuple[str, str]], progress: object | None = None) -> Run:
    """
    Parse a maneuver (YAML text) with (key, YAML value) overrides and solve it.
    """

def check(text: str, label: str, base_directory: str, overrides: Sequence[tuple[str, str]]) -> None:
    """
    Parse a maneuver with overrides without solving it (ValueError on bad input).
    """

def min_time_json(text: str, label: str, base_directory: str, overrides: Sequence[tuple[str, str]], relative_tolerance: float, max_factor: float) -> str:
    """
    The agility boundary of an ADS-33 course as `tss_inverse mte --min-time --json`.
    """

def min_time_json_with_model(text: str, label: str, base_directory: str, overrides: Sequence[tuple[str, str]], relative_tolerance: float, max_factor: float, model: object) -> str:
    """min_time_json with a Python model flown instead of the file's."""

def trim_json(model: str, speed_mps: float, interpolate: bool, environment_yaml: str) -> tuple[str, bool]:
    """
    The level-flight trim as `tss_inverse trim --json` prints it, and whether it converged
    """

def analysis_json(model_or_maneuver: str, speed_mps: float, heading: bool, environment_yaml: str) -> tuple[str, bool]:
    """
    Poles and zeros at trim as `tss_inverse analyze --json` prints them, and convergence
    """

def solve_with_model(text: str, label: str, base_directory: str, overrides: Sequence[tuple[str, str]], model: object, progress: object | None = None) -> Run:
    """
    solve() flying a Python model (the package's checked adapter) instead of the file's.
    """

def check_with_model(text: str, label: str, base_directory: str, overrides: Sequence[tuple[str, str]], model: object) -> None:
    """check() with a Python model in place of the file's."""

def trim_json_with_model(model: object, speed_mps: float, environment_yaml: str) -> tuple[str, bool]:
    """trim_json() of a Python model."""

def analysis_json_with_model(model: object, speed_mps: float, heading: bool, environment_yaml: str) -> tuple[str, bool]:
    """analysis_json() of a Python model."""

def hq_json(model: str, speed_mps: float, response_type_yaml: str, equivalent_delay_s: float, search_floor_rad_s: float, environment_yaml: str, sweep_duration_s: float, boundaries: str) -> tuple[str, bool]:
    """
    The small-amplitude criteria as `tss_inverse hq --json` prints them, and convergence
    """

def hq_json_with_model(model: object, speed_mps: float, response_type_yaml: str, equivalent_delay_s: float, search_floor_rad_s: float, environment_yaml: str, sweep_duration_s: float, boundaries: str) -> tuple[str, bool]:
    """hq_json() of a Python model."""

def python_derivative_seconds(model: object, x: Sequence[float], u: Sequence[float], calls: int) -> float:
    """
    Seconds for `calls` derivatives of a Python model through the library's call path.
    """

def cpp_derivative_seconds(model: str, speed_mps: float, x: Sequence[float], u: Sequence[float], calls: int) -> float:
    """Seconds for `calls` derivatives of a built-in model in C++ alone."""

def cpp_solve_seconds(text: str, label: str, base_directory: str, repetitions: int) -> float:
    """
    Wall time of `repetitions` parses and solves in C++ alone (benchmark reference).
    """

class Air:
    """The air at the aircraft, given to derivative(x, u, air)."""

    @property
    def density_kgpm3(self) -> float: ...

    @property
    def density_ratio(self) -> float:
        """rho / rho_0, rho_0 ISA's sea-level density"""

    @property
    def temperature_K(self) -> float: ...

    @property
    def pressure_Pa(self) -> float: ...

    @property
    def speed_of_sound_mps(self) -> float: ...

    @property
    def wind_ned_mps(self) -> object:
        """the air's velocity over the ground at the c.g., north-east-down"""

    @property
    def height_above_ground_m(self) -> float:
        """of the c.g. (inf without a ground)"""

    @property
    def ground_effect(self) -> bool:
        """whether the model may apply its ground effect"""

    def __repr__(self) -> str: ...

class Run:
    @property
    def ok(self) -> bool: ...

    @property
    def flown(self) -> bool: ...

    @property
    def status(self) -> str: ...

    @property
    def message(self) -> str: ...

    @property
    def name(self) -> str: ...

    @property
    def stem(self) -> str: ...

    @property
    def csv_path(self) -> str: ...

    @property
    def model_name(self) -> str: ...

    @property
    def end_time_s(self) -> float: ...

    @property
    def cpu_seconds(self) -> float: ...

    @property
    def smallest_control_margin(self) -> float: ...

    @property
    def initial_trim_controls(self) -> list[float]: ...

    @property
    def initial_trim_state(self) -> list[float]: ...

    def table(self) -> tuple:
        """(column names, rows x columns array): the CSV's values"""

    def states(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None, None))]:
        """the 12 rigid-body states per sample (STATE_NAMES; SI units, rad)"""

    def model_states(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None, None))]:
        """the model's internal states per sample"""

    def csv_text(self) -> str: ...

    def report_json(self) -> str: ...

    def summary_line(self) -> str: ...
