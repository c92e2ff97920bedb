"""ADS-33 mission task elements: the agility boundary of a course (min_time) and a fleet study
of it over models and courses (agility_study), locally on threads or on a Dask cluster.

    import tss_inverse
    b = tss_inverse.min_time({"model": {"builtin": "bo105"},
                              "trajectory": {"kind": "ads33_hovering_turn"}})
    b["status"], b["feasible"]["completion_time_s"], b["infeasible"]["limit"]
    r = tss_inverse.solve(...)            # any ads33_* course
    r.mte["items"], r.hq_metrics["control_margins"]

Definitions, the standard's data and its confidence marks: docs/mte.md.
"""

from __future__ import annotations

import json
import math
import os
from typing import Any, Mapping, Optional, Sequence

import pandas as pd

from . import _core
from ._maneuver import ManeuverSource, ManeuverText, override_pairs
from .python_model import adapter_of
from .dask_tasks import each_result, stoppable_run, stoppable_task
from .solving import stoppable_pool

# The columns of agility_study's table.
STUDY_COLUMNS = [
    "mte", "model", "status", "boundary_time_s", "infeasible_time_s", "factor",
    "binding_control", "binding_limit", "binding_time_s", "infeasible_message", "flights",
    "overall_rating",
]


def min_time(maneuver: ManeuverSource, overrides: Optional[Mapping[str, Any]] = None,
             tolerance: float = 0.01, max_factor: float = 8.0, *, model: Any = None,
             **keyword_overrides: Any) -> dict:
    """The agility boundary of an ADS-33 course, as `tss_inverse mte FILE --min-time --json`:
    the most aggressive version (shortest completion time; the slalom: highest speed) still
    flown to the end within every control limit and within the standard's adequate band of every
    tracked item (docs/mte.md: what the boundary is), by bisection on the course's
    aggressiveness parameters until the bracket is `tolerance` wide (relative), searching up to
    `max_factor` either way. Each flight is flown in the maneuver's saturation mode (stop unless
    an override says `solver.saturation: hold`).

    Returns the search as a dict: status ("found", "feasible_throughout",
    "infeasible_throughout"), the feasible and infeasible points (completion_time_s, factor,
    values, limit: control, kind, time_s), every flight, and the MTE assessment at the
    boundary. Raises ValueError for bad input or a maneuver that is not an ads33_* course.
    model: a model written in Python (as solve's) flown in every flight instead of the file's.
    """
    text = ManeuverText.of(maneuver)
    merged = dict(overrides or {})
    merged.update({k.replace("__", "."): v for k, v in keyword_overrides.items()})
    return _boundary(text, merged, tolerance, max_factor, model)


def _boundary(text: ManeuverText, overrides: Mapping[str, Any], tolerance: float,
              max_factor: float, model: Any = None) -> dict:
    """The search's JSON as a dict, with the file's model or a Python model."""
    pairs = override_pairs(overrides)
    if model is None:
        return json.loads(_core.min_time_json(text.text, text.label, text.base_directory, pairs,
                                              tolerance, max_factor))
    return json.loads(_core.min_time_json_with_model(text.text, text.label, text.base_directory,
                                                     pairs, tolerance, max_factor,
                                                     adapter_of(model)))


def _study_row(mte: str, model: str, boundary: dict) -> dict[str, Any]:
    feasible, infeasible = boundary.get("feasible"), boundary.get("infeasible")
    limit = (infeasible or {}).get("limit") or {}
    return {
        "mte": mte,
        "model": model,
        "status": boundary["status"],
        "boundary_time_s": feasible["completion_time_s"] if feasible else math.nan,
        "infeasible_time_s": infeasible["completion_time_s"] if infeasible else math.nan,
        "factor": feasible["factor"] if feasible else math.nan,
        "binding_control": limit.get("control"),
        "binding_limit": limit.get("kind"),
        "binding_time_s": math.nan if limit.get("time_s") is None else limit["time_s"],
        # Where no limit binds: why the least aggressive infeasible flight failed (a method's
        # failure to converge, or a flight off the course).
        "infeasible_message": (infeasible or {}).get("message", ""),
        "flights": len(boundary["flights"]),
        "overall_rating": (boundary.get("assessment") or {}).get("overall"),
        "search": boundary["flights"],
    }


def _one_boundary(case: tuple) -> dict[str, Any]:
    text, model, overrides, tolerance, max_factor = case
    if isinstance(model, str):  # a built-in name
        boundary = _boundary(text, {**overrides, "model.builtin": model}, tolerance, max_factor)
        name = model
    else:  # a Python model
        boundary = _boundary(text, overrides, tolerance, max_factor, model)
        name = adapter_of(model).name
    mte = (boundary.get("assessment") or {}).get("mte") or text.label
    return _study_row(mte, name, boundary)


def agility_study(maneuvers: Sequence[ManeuverSource], models: Sequence[Any], client: Any = None,
                  threads: Optional[int] = None, tolerance: float = 0.02,
                  max_factor: float = 8.0,
                  overrides: Optional[Mapping[str, Any]] = None) -> pd.DataFrame:
    """The agility boundary of every maneuver (ads33_* courses: paths or dicts, with
    `overrides`) on every model (model.builtin names, or models written in Python as solve's
    `model`, sent to Dask's workers by pickling), one search per task: on the Dask
    `client`'s workers when given, else on `threads` local threads (default: one per core).

    Returns a DataFrame, a row per (maneuver, model) in that order, with STUDY_COLUMNS: the
    boundary's completion time, the infeasible one just past it, the factor against the
    file's aggressiveness, the binding control, limit and time, the number of flights and the
    overall rating at the boundary; `search` holds every flight of the search (dicts as
    min_time's).
    """
    texts = [ManeuverText.of(m) for m in maneuvers]
    cases = [(t, m, dict(overrides or {}), tolerance, max_factor) for t in texts for m in models]
    if client is not None:  # Ctrl-C or a model's stop: the searches not started cancelled
        with stoppable_run(client) as run:
            futures = run.watch(client.map(stoppable_task, [_one_boundary] * len(cases), cases,
                                           pure=False))
            rows = [None] * len(cases)
            for i, row in each_result(futures):
                rows[i] = row
    else:
        workers = threads if threads is not None else (os.cpu_count() or 1)
        if workers < 1:
            raise ValueError(f"threads: must be at least 1, got {workers}")
        with stoppable_pool(workers) as pool:
            rows = list(pool.map(_one_boundary, cases))
    return pd.DataFrame(rows, columns=STUDY_COLUMNS + ["search"])
