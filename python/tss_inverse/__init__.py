"""tss_inverse: inverse simulation of rotorcraft maneuvers by the two-timescale method.

    import tss_inverse
    r = tss_inverse.solve("data/maneuvers/hurdle_hop.yaml", {"trajectory.height": 30})
    r.ok, r.status, r.report["max_position_error_m"], r.controls
    r.to_csv("hop.csv")            # the file `tss_inverse hurdle_hop.yaml` writes

    results = tss_inverse.solve_many([(path, {"solver.method": m}) for m in ("tss", "lo")],
                                     threads=2)
    table = tss_inverse.sweep(path, grid={"trajectory.height": [10, 20, 40]})
    [k.name for k in tss_inverse.trajectory_kinds()]   # the maneuver kinds and their keys
    tss_inverse.min_time(ads33_course)["feasible"]      # the agility boundary (docs/mte.md)

The solves run in the C++ library (the command's own code) with the GIL released.
"""

from . import _core
from ._core import Air
from ._paths import DATA_DIR
from .commands import CommandFailed, analyze, hq, trim
from .hq_report import hq_report
from .kinds import KindParameter, TrajectoryKind, trajectory_kinds
from .mte import agility_study, min_time
from .result import CONTROL_NAMES, STATE_NAMES, Result
from .solving import solve, solve_many
from .sweep import sweep

# The shipped models (model.builtin) are the package's copy of the repository's data/.
_core.set_data_directory(str(DATA_DIR))

__all__ = [
    "Air", "CONTROL_NAMES", "CommandFailed", "DATA_DIR", "KindParameter", "Result", "STATE_NAMES",
    "TrajectoryKind", "agility_study", "analyze", "hq", "hq_report", "min_time", "solve",
    "solve_many", "sweep",
    "trajectory_kinds", "trim",
]
__version__ = "0.1.0"
