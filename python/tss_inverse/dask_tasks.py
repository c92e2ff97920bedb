"""Dask runs that stop as local ones do: Ctrl-C while the client waits, or a KeyboardInterrupt,
SystemExit or MemoryError raised by a model on a worker, cancels the tasks not started and makes
the running ones stop at their next case (a sweep's chunk, about TARGET_TASK_SECONDS of work);
the client then re-raises it. Dask cannot stop a task mid-call, so a stop reaches a running
task through a distributed Event it looks at between cases."""

from __future__ import annotations

import contextlib
import uuid
from typing import Any, Callable, Iterator, Optional

from .solving import STOP_EXCEPTIONS, stop_exception


class StopSignal:
    """The worker's side: whether the client asked the run to stop (the Event's name travels
    with each task; the Event itself is looked up on the worker)."""

    def __init__(self, event_name: Optional[str]):
        self.event_name = event_name
        self._event: Any = None

    def requested(self) -> bool:
        if self.event_name is None:
            return False
        if self._event is None:
            from dask.distributed import Event
            self._event = Event(self.event_name)
        return bool(self._event.is_set())


def stoppable_task(function: Callable, *args: Any) -> tuple:
    """Runs function(*args) on a worker: ("done", value), or ("stopped", type, text) for a
    STOP_EXCEPTIONS, which Dask would otherwise treat as the worker's own end."""
    try:
        return ("done", function(*args))
    except STOP_EXCEPTIONS as e:
        return ("stopped", type(e).__name__, str(e))


def each_result(futures: list) -> Iterator[tuple[int, Any]]:
    """(index in futures, value) of stoppable_task futures as they complete; the first stop
    reported is raised here (inside stoppable_run, which then cancels the rest)."""
    from dask.distributed import as_completed
    index = {future.key: i for i, future in enumerate(futures)}
    for future in as_completed(futures):
        outcome = future.result()
        if outcome[0] == "stopped":
            raise stop_exception(outcome)
        yield index[future.key], outcome[1]


class DaskRun:
    """The client's side of one run: the name of its stop Event (for the tasks' StopSignal) and
    the futures to cancel if it stops."""

    def __init__(self, client: Any):
        from dask.distributed import Event
        self.client = client
        self.event = Event(f"tss_inverse-stop-{uuid.uuid4().hex}", client=client)
        self.stop_name: str = self.event.name
        self.futures: list = []

    def watch(self, futures: list) -> list:
        self.futures.extend(futures)
        return futures

    def stop(self) -> None:
        self.event.set()
        if self.futures:
            self.client.cancel(self.futures)


@contextlib.contextmanager
def stoppable_run(client: Any) -> Iterator[DaskRun]:
    """A DaskRun stopped (Event set, its futures cancelled) when a STOP_EXCEPTIONS leaves the
    block, which re-raises it."""
    run = DaskRun(client)
    try:
        yield run
    except STOP_EXCEPTIONS:
        run.stop()
        raise
