"""Running independent jobs in worker processes: OMPL holds the GIL while it plans and Drake's checkers are
not shared across threads, so the benchmark, data generation and scripts parallelise over processes."""

from __future__ import annotations

import signal
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from typing import Any, TypeVar

T = TypeVar("T")


def _ignore_interrupts() -> None:
    """Workers leave Ctrl-C to the driver, which stops them."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def run_in_processes(
    fn: Callable[..., T], tasks: Iterable[tuple[Any, ...]], workers: int
) -> Iterator[tuple[tuple[Any, ...], T]]:
    """Yield (task, fn(*task)) as each finishes, ``workers`` processes at a time, each process running one
    task (a fresh process per task: no state leaks between them). On Ctrl-C the workers are stopped at once;
    on an error (a task's exception, or ``BrokenProcessPool`` when a worker died, as when Drake aborts) the
    tasks not started are cancelled. The exception goes on to the caller; results already yielded are the
    caller's to keep."""
    pool = ProcessPoolExecutor(workers, max_tasks_per_child=1, initializer=_ignore_interrupts)
    try:
        pending = {pool.submit(fn, *task): task for task in tasks}
        while pending:
            finished, _ = wait(pending, return_when=FIRST_COMPLETED)
            for future in finished:
                yield pending.pop(future), future.result()
    except KeyboardInterrupt:
        for process in list((getattr(pool, "_processes", None) or {}).values()):
            process.terminate()
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    except BaseException:
        pool.shutdown(cancel_futures=True)
        raise
    pool.shutdown()
