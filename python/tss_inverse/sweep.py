"""Parameter sweeps: many overrides of one maneuver, on local threads or a Dask cluster, into
one pandas DataFrame (a row per case)."""

from __future__ import annotations

import itertools
import math
import os
import sys
import time
from concurrent.futures import as_completed
from typing import Any, Callable, Iterable, Mapping, Optional, Sequence

import pandas as pd

from . import _core
from ._maneuver import ManeuverSource, ManeuverText, override_pairs
from .python_model import adapter_of
from .result import Result
from .dask_tasks import StopSignal, each_result, stoppable_run, stoppable_task
from .solving import check_text, solve_text, stoppable_pool

# A Dask task should last seconds, so that scheduling (milliseconds per task) stays small.
TARGET_TASK_SECONDS = 2.0

# The columns of a sweep's table after the overrides' own columns.
RESULT_COLUMNS = [
    "model", "status", "ok", "message", "saturated_control", "saturation_limit",
    "saturation_time_s", "max_error_m",
    "final_error_m", "recovery_time_s", "peak_p_deg_s", "peak_q_deg_s", "peak_r_deg_s",
    "smallest_control_margin", "end_time_s", "cpu_seconds", "rhs_evaluations",
]


def grid_cases(grid: Mapping[str, Sequence[Any]]) -> list[dict[str, Any]]:
    """The Cartesian product of the grid's values, the last key varying fastest."""
    keys = list(grid)
    for key in keys:
        if isinstance(grid[key], (str, bytes)) or not isinstance(grid[key], Iterable):
            raise ValueError(f"grid {key}: expected a list of values")
    return [dict(zip(keys, values)) for values in itertools.product(*(list(grid[k]) for k in keys))]


def _number_or_nan(value: Any) -> float:
    return math.nan if value is None else float(value)


def case_row(result: Result) -> dict[str, Any]:
    """The table's columns of one solved case."""
    report = result.report
    control, at = report.get("saturated_control"), report.get("failure_time_s")
    limit = report.get("saturated_limit")  # stop mode: "position" or "rate"
    if control is None and report.get("saturation_intervals"):  # hold mode: the first held
        first = report["saturation_intervals"][0]
        control, at, limit = first["control"], first["start_s"], first["limit"]
    peaks = report.get("peak_rates_deg_s", [math.nan] * 3)
    return {
        "model": report["model"],
        "status": result.status,
        "ok": result.ok,
        "message": result.message,
        "saturated_control": control,
        "saturation_limit": limit,
        "saturation_time_s": _number_or_nan(at),
        "max_error_m": report["max_position_error_m"],
        "final_error_m": report["final_position_error_m"],
        "recovery_time_s": _number_or_nan(report.get("recovery_time_s")),
        "peak_p_deg_s": peaks[0],
        "peak_q_deg_s": peaks[1],
        "peak_r_deg_s": peaks[2],
        "smallest_control_margin": result.smallest_control_margin if result.flown else math.nan,
        "end_time_s": report["end_time_s"],
        "cpu_seconds": result.cpu_seconds,
        "rhs_evaluations": report["rhs_evaluations"],
    }


def solve_chunk(base: ManeuverText, chunk: list[tuple[int, dict[str, Any]]],
                model: Any = None, stop_name: Optional[str] = None) -> list[tuple[int, dict]]:
    """Runs a chunk of (index, overrides) cases where it is called (a Dask worker, a thread);
    a case is a row whatever its outcome. model: a Python model (or its adapter), or None.
    stop_name: a Dask run's stop Event (dask_tasks.py), looked at before each case."""
    adapter = None if model is None else adapter_of(model)
    stop = StopSignal(stop_name)
    rows = []
    for index, overrides in chunk:
        if stop.requested():
            break
        rows.append((index, case_row(Result(solve_text(base, overrides, adapter)))))
    return rows


def invalid_row(message: str) -> dict[str, Any]:
    """The row of a case the maneuver format refuses (sweep(invalid="row"))."""
    row = {column: math.nan for column in RESULT_COLUMNS}
    row.update(model=None, status="invalid_input", ok=False, message=message,
               saturated_control=None, saturation_limit=None)
    return row


class _Progress:
    """A tqdm bar on a terminal (or when asked), nothing otherwise."""

    def __init__(self, total: int, enabled: Optional[bool]):
        if enabled is None:
            enabled = sys.stderr.isatty()
        self._bar = None
        if enabled:
            from tqdm import tqdm

            self._bar = tqdm(total=total, unit="case", desc="sweep", file=sys.stderr)

    def update(self, n: int) -> None:
        if self._bar is not None:
            self._bar.update(n)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()


def sweep(base: ManeuverSource, grid: Optional[Mapping[str, Sequence[Any]]] = None,
          cases: Optional[Sequence[Mapping[str, Any]]] = None, client: Any = None,
          chunk_size: Optional[int] = None, threads: Optional[int] = None,
          overrides: Optional[Mapping[str, Any]] = None, invalid: str = "raise",
          progress: Optional[bool] = None, model: Any = None) -> pd.DataFrame:
    """Solves the maneuver `base` once per case and tabulates the outcomes.

    grid: {dotted key: values}, every combination (the last key varies fastest); or
    cases: a list of override dicts. overrides: applied to every case, before its own.
    client: a dask.distributed Client (a LocalCluster's, or dask-jobqueue's on Slurm/PBS):
        cases go to its workers in chunks of chunk_size (default: about TARGET_TASK_SECONDS
        of work each, from the time of the first case, and at least four chunks per worker).
        Without a client, local threads (default: one per core) run the chunks.
        Ctrl-C, or KeyboardInterrupt / SystemExit / MemoryError raised by a model, stops the
        sweep and is raised: local threads stop at their next step, Dask chunks not started
        are cancelled and running ones stop at their next case.

    Every case's overrides are checked before anything is solved: bad input (an unknown key,
    a wrong type, a value out of range) raises ValueError naming the case and the key. With
    invalid="row", a case the maneuver format refuses is a row instead (status
    "invalid_input", the error as its message): for grids that cross the edge of what a
    trajectory kind can describe (a hurdle-hop too high for its duration at its speed). After
    that, every case is a row, saturated, diverged or failed: the sweep never stops on one.

    model: a Python model (tss_inverse.python_model) flown in every case instead of the file's.
    Its derivatives take the GIL, so local threads do not run them at once: give a Dask client
    with worker processes for parallel cases (the model is sent to them, so it must pickle).

    Returns a DataFrame in the order of the cases: one column per override key, then
    RESULT_COLUMNS (status, saturation time and control, max and final position error, peak
    body rates, smallest control margin as a fraction of range, CPU seconds and derivative
    evaluations).
    """
    if (grid is None) == (cases is None):
        raise ValueError("give grid or cases (one of them)")
    case_list = grid_cases(grid) if grid is not None else [dict(c) for c in cases]
    if not case_list:
        raise ValueError("the sweep has no cases")
    common = dict(overrides or {})
    case_list = [{**common, **c} for c in case_list]
    if invalid not in ("raise", "row"):
        raise ValueError(f"invalid: expected 'raise' or 'row', got {invalid!r}")
    text = ManeuverText.of(base)
    adapter = None if model is None else adapter_of(model)  # checked once, here
    rows: dict[int, dict] = {}
    valid = []
    for index, case in enumerate(case_list):
        try:
            check_text(text, case, adapter)
            valid.append((index, case))
        except ValueError as e:
            if invalid == "raise":
                raise ValueError(f"sweep case {index} {case}: {e}") from None
            rows[index] = invalid_row(str(e))

    workers = _worker_count(client, threads)
    first: list = []
    if valid:  # the first case alone: its time sets the chunk size (it is also a row)
        t0 = time.perf_counter()
        first = solve_chunk(text, valid[:1], adapter)
        case_seconds = max(time.perf_counter() - t0, 1e-4)
        if chunk_size is None:
            rest = len(valid) - 1
            chunk_size = max(1, min(math.ceil(TARGET_TASK_SECONDS / case_seconds),
                                    math.ceil(rest / (4 * workers)) if rest else 1))
    if chunk_size is not None and chunk_size < 1:
        raise ValueError(f"chunk_size: must be at least 1, got {chunk_size}")
    chunks = [valid[i:i + chunk_size] for i in range(1, len(valid), chunk_size)] if valid else []

    rows.update(first)
    bar = _Progress(len(case_list), progress)
    bar.update(len(case_list) - len(valid) + len(first))
    try:
        if client is not None:
            _run_on_dask(client, text, chunks, rows, bar.update, model)
        else:
            with stoppable_pool(workers) as pool:
                futures = [pool.submit(solve_chunk, text, chunk, adapter) for chunk in chunks]
                for future in as_completed(futures):
                    done = future.result()
                    rows.update(done)
                    bar.update(len(done))
    finally:
        bar.close()

    keys = list(dict.fromkeys(k for c in case_list for k in c))
    table = [{**{k: case_list[i].get(k) for k in keys}, **rows[i]} for i in range(len(case_list))]
    return pd.DataFrame(table, columns=keys + RESULT_COLUMNS)


def _worker_count(client: Any, threads: Optional[int]) -> int:
    if client is not None:
        return max(1, sum(client.nthreads().values()))
    count = threads if threads is not None else (os.cpu_count() or 1)
    if count < 1:
        raise ValueError(f"threads: must be at least 1, got {count}")
    return count


def _run_on_dask(client: Any, text: ManeuverText, chunks: list, rows: dict,
                 advance: Callable[[int], None], model: Any = None) -> None:
    # Each sweep's data under keys of its own (hash=False): with Dask's default content-hash
    # keys, two sweeps of the same maneuver share one key, and the first one releasing it can
    # race the next one's use of it ("lost dependencies").
    base = client.scatter(text, broadcast=True, hash=False)
    # The user's model itself travels (each worker checks it again): it must pickle.
    shipped = None if model is None else client.scatter(model, broadcast=True, hash=False)
    n = len(chunks)
    with stoppable_run(client) as run:  # Ctrl-C or a model's stop: the rest cancelled
        futures = run.watch(client.map(stoppable_task, [solve_chunk] * n, [base] * n, chunks,
                                       [shipped] * n, [run.stop_name] * n, pure=False))
        for _, done in each_result(futures):
            rows.update(done)
            advance(len(done))
