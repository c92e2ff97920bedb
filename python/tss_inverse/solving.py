"""solve and solve_many: one maneuver, or many on threads (the solves release the GIL)."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from typing import Any, Iterable, Mapping, Optional

from . import _core
from ._maneuver import ManeuverSource, ManeuverText, override_pairs
from .result import Result


def solve(maneuver: ManeuverSource, overrides: Optional[Mapping[str, Any]] = None,
          **keyword_overrides: Any) -> Result:
    """Inverse simulation of a maneuver, as `tss_inverse MANEUVER.yaml` runs it.

    maneuver: a path to a maneuver YAML, or a dict of the same shape (docs/maneuver-format.md).
    overrides: dotted keys and values, {"solver.method": "lo", "trajectory.height": 30}, as a
        mapping or unpacked as keywords (solve(m, **{"solver.method": "lo"})); a keyword may
        spell the dots as double underscores (solver__method="lo"). Applied in order, each
        checked exactly as if the file said it.

    Returns a Result whatever the run's outcome (status "saturated", "diverged", ...). Raises
    ValueError for bad input: the command's message ("error: FILE:LINE: field: ...") or, for a
    bad override, "error: FILE:0: override KEY=VALUE: ...".
    """
    text = ManeuverText.of(maneuver)
    merged = dict(overrides or {})
    merged.update({k.replace("__", "."): v for k, v in keyword_overrides.items()})
    return _solve_text(text, merged)


def _solve_text(text: ManeuverText, overrides: Mapping[str, Any]) -> Result:
    run = _core.solve(text.text, text.label, text.base_directory, override_pairs(overrides))
    return Result(run)


def solve_many(cases: Iterable[tuple[ManeuverSource, Mapping[str, Any]] | ManeuverSource],
               threads: int = 1) -> list[Result]:
    """Solves every case on `threads` threads; results in the order of the cases.

    A case is a maneuver (path or dict) or a (maneuver, overrides) pair. A case with bad input
    raises its ValueError here, after the others have finished.
    """
    prepared = []
    for case in cases:
        maneuver, overrides = case if isinstance(case, tuple) else (case, {})
        prepared.append((ManeuverText.of(maneuver), dict(overrides)))
    if threads < 1:
        raise ValueError(f"threads: must be at least 1, got {threads}")
    if threads == 1:
        return [_solve_text(t, o) for t, o in prepared]
    with ThreadPoolExecutor(max_workers=threads) as pool:
        return list(pool.map(lambda case: _solve_text(*case), prepared))
