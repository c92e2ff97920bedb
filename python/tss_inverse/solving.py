"""solve and solve_many: one maneuver, or many on threads (the solves release the GIL)."""

from __future__ import annotations

import contextlib
import sys
from concurrent.futures import ThreadPoolExecutor
from typing import Any, Callable, Iterable, Iterator, Mapping, Optional

from . import _core
from ._maneuver import ManeuverSource, ManeuverText, override_pairs
from .python_model import adapter_of
from .result import Result


# Exceptions that stop a script, not one case: raised by a model, they leave solve() as they
# are (not an "aborted" result), and a pool of solves stops all of them.
STOP_EXCEPTIONS = (KeyboardInterrupt, SystemExit, MemoryError)


@contextlib.contextmanager
def stoppable_pool(workers: int) -> Iterator[ThreadPoolExecutor]:
    """A thread pool whose solves all stop, at their next step or model call, when the waiting
    thread meets a STOP_EXCEPTIONS (Ctrl-C, or one raised by a case's model); no thread is left
    running when it is re-raised."""
    pool = ThreadPoolExecutor(max_workers=workers)
    try:
        yield pool
    except STOP_EXCEPTIONS:
        _core.request_interrupt()
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)
        _core.clear_interrupt()


def stop_exception(outcome: tuple[str, str, str]) -> BaseException:
    """The exception a Dask task reported as ("stopped", type name, text) (dask_tasks.py)."""
    kinds = {kind.__name__: kind for kind in STOP_EXCEPTIONS}
    return kinds.get(outcome[1], KeyboardInterrupt)(outcome[2])


def solve(maneuver: ManeuverSource, overrides: Optional[Mapping[str, Any]] = None, *,
          model: Any = None, progress: Any = None, **keyword_overrides: Any) -> Result:
    """Inverse simulation of a maneuver, as `tss_inverse MANEUVER.yaml` runs it.

    maneuver: a path to a maneuver YAML, or a dict of the same shape (docs/maneuver-format.md).
    overrides: dotted keys and values, {"solver.method": "lo", "trajectory.height": 30}, as a
        mapping or unpacked as keywords (solve(m, **{"solver.method": "lo"})); a keyword may
        spell the dots as double underscores (solver__method="lo"). Applied in order, each
        checked exactly as if the file said it.
    model: a model written in Python (tss_inverse.python_model's protocol) flown instead of
        the file's model.builtin or model.file; the file's other model keys (trim_speed,
        control_rate_limits_deg_s) apply to it. Its failures are a result with status
        "aborted" and the Python exception's message, with the flight up to the failure;
        KeyboardInterrupt, SystemExit and MemoryError raised by it leave solve() as raised.

    progress: True shows a bar of the flown seconds on stderr (tqdm), a callable(t_s,
        duration_s) is called as the solve advances (each slow interval or step); default none.

    Returns a Result whatever the run's outcome (status "saturated", "diverged", ...). Raises
    ValueError for bad input: the command's message ("error: FILE:LINE: field: ...") or, for a
    bad override, "error: FILE:0: override KEY=VALUE: ...".
    """
    text = ManeuverText.of(maneuver)
    merged = dict(overrides or {})
    merged.update({k.replace("__", "."): v for k, v in keyword_overrides.items()})
    adapter = None if model is None else adapter_of(model)
    with progress_hook(progress) as hook:
        return Result(solve_text(text, merged, adapter, hook))


def solve_text(text: ManeuverText, overrides: Mapping[str, Any], model: Any = None,
               progress: Optional[Callable[[float, float], None]] = None) -> "_core.Run":
    """The core's run of a maneuver text, with the file's model or a checked Python model;
    progress(t_s, duration_s) called as the solve advances."""
    pairs = override_pairs(overrides)
    if model is None:
        return _core.solve(text.text, text.label, text.base_directory, pairs, progress)
    return _core.solve_with_model(text.text, text.label, text.base_directory, pairs, model,
                                  progress)


@contextlib.contextmanager
def progress_hook(progress: Any) -> Iterator[Optional[Callable[[float, float], None]]]:
    """solve()'s progress argument as the core's hook: None or False, none; True, a tqdm bar of
    the flown seconds on stderr; a callable(t_s, duration_s), itself."""
    if progress is None or progress is False:
        yield None
    elif progress is True:
        from tqdm import tqdm
        bars = []  # made at the first call, when the duration is known

        def update(t_s: float, duration_s: float) -> None:
            if not bars:
                bars.append(tqdm(total=duration_s, unit="s", desc="solve", file=sys.stderr,
                                 bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.2f}/{total:.2f}"
                                            " s [{elapsed}<{remaining}]"))
            bars[0].n = t_s
            bars[0].refresh()

        try:
            yield update
        finally:
            if bars:
                bars[0].close()
    elif callable(progress):
        yield progress
    else:
        raise ValueError(f"progress: expected True, False or a callable(t_s, duration_s), "
                         f"got {progress!r}")


def check_text(text: ManeuverText, overrides: Mapping[str, Any], model: Any = None) -> None:
    """Parses without solving: ValueError as solve's."""
    pairs = override_pairs(overrides)
    if model is None:
        _core.check(text.text, text.label, text.base_directory, pairs)
    else:
        _core.check_with_model(text.text, text.label, text.base_directory, pairs, model)


def _solve_text(text: ManeuverText, overrides: Mapping[str, Any], model: Any) -> Result:
    return Result(solve_text(text, overrides, model))


def solve_many(cases: Iterable[tuple[ManeuverSource, Mapping[str, Any]] | ManeuverSource],
               threads: int = 1, model: Any = None) -> list[Result]:
    """Solves every case on `threads` threads; results in the order of the cases.

    A case is a maneuver (path or dict) or a (maneuver, overrides) pair. A case with bad input
    raises its ValueError here, after the others have finished. model: a Python model flown in
    every case (as solve's); its derivatives take the GIL, so threads do not run them at once.
    Ctrl-C, or a KeyboardInterrupt, SystemExit or MemoryError from a case's model, stops every
    case (at its next step or model call) and is raised once no thread is running.
    """
    adapter = None if model is None else adapter_of(model)
    prepared = []
    for case in cases:
        maneuver, overrides = case if isinstance(case, tuple) else (case, {})
        prepared.append((ManeuverText.of(maneuver), dict(overrides)))
    if threads < 1:
        raise ValueError(f"threads: must be at least 1, got {threads}")
    if threads == 1:
        return [_solve_text(t, o, adapter) for t, o in prepared]
    with stoppable_pool(threads) as pool:
        return list(pool.map(lambda case: _solve_text(*case, adapter), prepared))
