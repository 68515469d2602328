"""Independent tasks run one after another, or on a Dask cluster, with the same results.

A command that has many independent pieces of work (the trace files of a fleet, the seeds of an
evaluation) hands them to an ``Engine``: ``engine.map(task, items)`` returns the results in the
order of ``items``, whatever order they finished in, so that a caller that combines them in that
order gets the same bytes serially and on any number of workers. ``engine.map_then(task, items,
then, follows)`` is a graph of two stages (a sweep: per value its learning, then per seed an
evaluation that needs it), each follow-up a task that waits for its own item only.

* ``engine()`` (no workers, no scheduler): the serial engine, a plain loop in this process.
* ``engine(workers=N)``: a Dask ``LocalCluster`` of N worker processes (one thread each) on this
  machine, started for the command and closed after it.
* ``engine(scheduler="tcp://HOST:PORT")``: an existing Dask cluster (``dask scheduler`` and
  ``dask worker`` processes); its workers must have autocop installed and see the input files
  at the same paths.

Dask is an optional extra (``pip install 'autocop[dask]'``) imported only here, only when asked
for. Fault tolerance is Dask's: the tasks of a worker that dies are run again elsewhere, and as
every task is a pure function of its item the result does not change.
"""

from __future__ import annotations

import logging
import os
import sys
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from functools import partial
from typing import Any, TypeVar

from autocop_cli.errors import AutocopError

Item = TypeVar("Item")
Result = TypeVar("Result")
Follow = TypeVar("Follow")
FollowResult = TypeVar("FollowResult")
# on_done(finished, total): called as each task finishes
Progress = Callable[[int, int], None]


WARNING_TOPIC = "autocop-warning"  # what a task on a worker says to the command, as it runs


def tell_command(text: str) -> bool:
    """Say ``text`` to the command that submitted the running task, when it runs on a Dask
    worker (``Engine.hear`` passes it on as it comes); False elsewhere (a task in the command's
    own process has the command's callbacks)."""
    if "distributed" not in sys.modules:  # (a process that imported nothing of Dask is no worker)
        return False
    from distributed import get_worker

    try:
        worker = get_worker()
    except ValueError:  # not in a worker
        return False
    worker.log_event(WARNING_TOPIC, text)
    return True


class Engine:
    """The serial engine: each task in turn, in this process."""

    description = "serial (this process)"
    dashboard: str | None = None
    slots = 1  # tasks that run at once
    in_process = True  # tasks run here: they may call back into the caller

    def located(self, path: str | os.PathLike[str]) -> str:
        """``path`` as a task of this engine opens it: as it is, here."""
        return os.fspath(path)

    def hear(self, on_warning: Callable[[str], None]) -> None:
        """Pass on to ``on_warning`` what the tasks say as they run (``tell_command``). A task
        here calls the command's own callbacks instead."""

    def map(self, task: Callable[[Item], Result], items: Sequence[Item], on_done: Progress | None = None) -> list[Result]:
        results = []
        for item in items:
            results.append(task(item))
            if on_done is not None:
                on_done(len(results), len(items))
        return results

    def map_then(
        self,
        task: Callable[[Item], Result],
        items: Sequence[Item],
        then: Callable[[Result, Follow], FollowResult],
        follows: Sequence[Sequence[Follow]],
        on_done: Progress | None = None,
    ) -> list[tuple[Result, list[FollowResult]]]:
        """A graph of two stages: ``task(items[i])``, then ``then(its result, f)`` for each ``f``
        of ``follows[i]``, each a task of its own that waits only for its ``items[i]``. Returns
        per item its result and its follow-ups' results, in order; serially, in that order."""
        total = len(items) + sum(len(fan) for fan in follows)
        done = 0
        results = []
        for item, fan in zip(items, follows, strict=True):
            first = task(item)
            done += 1
            if on_done is not None:
                on_done(done, total)
            after = []
            for follow in fan:
                after.append(then(first, follow))
                done += 1
                if on_done is not None:
                    on_done(done, total)
            results.append((first, after))
        return results


class DaskEngine(Engine):
    """Tasks submitted to a Dask client; results gathered in the order of the items."""

    def __init__(self, client: Any, description: str) -> None:
        self.client = client
        self.description = description
        self.dashboard = _dashboard_link(client)
        self.slots = max(1, sum(w.get("nthreads", 1) for w in client.scheduler_info().get("workers", {}).values()))
        self.in_process = False

    def located(self, path: str | os.PathLike[str]) -> str:
        """``path`` as a worker opens it: absolute, since a worker's working folder may be
        another than this command's (a ``dask worker`` started elsewhere)."""
        return os.path.abspath(path)

    def hear(self, on_warning: Callable[[str], None]) -> None:
        self.client.subscribe_topic(WARNING_TOPIC, lambda event: on_warning(event[1]))  # event: (time, text)

    def map(self, task: Callable[[Item], Result], items: Sequence[Item], on_done: Progress | None = None) -> list[Result]:
        return self._results(self.client.map(_portable(task), list(items), pure=False), on_done)

    def map_then(
        self,
        task: Callable[[Item], Result],
        items: Sequence[Item],
        then: Callable[[Result, Follow], FollowResult],
        follows: Sequence[Sequence[Follow]],
        on_done: Progress | None = None,
    ) -> list[tuple[Result, list[FollowResult]]]:
        # a follow-up gets its item's future as argument: Dask runs it once that one is done,
        # on any worker (the result moves to it), while the other items are still running
        task, then = _portable(task), _portable(then)
        firsts = self.client.map(task, list(items), pure=False)
        afters = [[self.client.submit(then, first, follow, pure=False) for follow in fan]
                  for first, fan in zip(firsts, follows, strict=True)]
        results = iter(self._results(firsts + [future for fan in afters for future in fan], on_done))
        first_results = [next(results) for _ in firsts]
        return [(first, [next(results) for _ in fan]) for first, fan in zip(first_results, afters)]

    @staticmethod
    def _results(futures: list[Any], on_done: Progress | None) -> list[Any]:
        """The futures' results in their order, each fetched as soon as it is done: the transfer of
        one (pickled by its worker, unpickled here) overlaps the tasks still running, rather than
        all of them coming at the end. A task's exception is raised here."""
        from dask.distributed import as_completed

        place = {future.key: index for index, future in enumerate(futures)}
        results: list[Any] = [None] * len(futures)
        try:
            finished = as_completed(futures, with_results=True, raise_errors=True)
            for done, (future, result) in enumerate(finished, 1):
                results[place[future.key]] = result
                future.release()  # the worker may forget it
                if on_done is not None:
                    on_done(done, len(futures))
            return results
        finally:
            for future in futures:
                future.release()


def _portable(task: Callable[..., Result]) -> Callable[..., Result]:
    """``task`` as a worker runs it: the classes of your own this command imported (``--sim
    package.module:Class``) imported there first. A worker is another process, which knows only
    what it imports, and a file naming the class never makes it import one."""
    from autocop_cli.sims import IMPORTED

    return partial(_with_classes, tuple(IMPORTED), task) if IMPORTED else task


def _with_classes(specs: tuple[str, ...], task: Callable[..., Result], *args: Any) -> Result:
    from autocop_cli.sims import import_class

    for spec in specs:  # (once a process: a class imported before is registered)
        import_class(spec)
    return task(*args)


def runner_of(given: Engine | None) -> Engine:
    """The engine a function's ``engine=`` argument names (None: serial). ``engine(...)`` itself
    is a context manager, not one: a program enters it (``with engine(workers=2) as runner``)
    and passes ``runner``."""
    if given is None:
        return Engine()
    if not isinstance(given, Engine):
        hint = " (enter it first: with parallel.engine(...) as runner, then engine=runner)" if hasattr(given, "__enter__") else ""
        raise AutocopError(f"engine: expected a parallel.Engine{hint}, got {type(given).__name__}")
    return given


@contextmanager
def engine(workers: int | None = None, scheduler: str | None = None) -> Iterator[Engine]:
    """The engine for ``--workers N`` / ``--scheduler ADDRESS`` (neither: serial)."""
    if workers is not None and scheduler is not None:
        raise AutocopError("give --workers (a local cluster) or --scheduler (an existing one), not both")
    if workers is None and scheduler is None:
        yield Engine()
        return
    if workers is not None and (isinstance(workers, bool) or workers < 1):
        raise AutocopError(f"--workers: expected an integer >= 1, got {workers!r}")
    try:
        from dask.distributed import Client
    except ImportError:
        raise AutocopError(
            "--workers and --scheduler run on Dask, which is not installed: pip install 'autocop[dask]'"
        ) from None
    if scheduler is not None:
        _check_reachable(scheduler)
        try:
            client = Client(scheduler, timeout="10s")
        except (OSError, TimeoutError) as exc:
            raise AutocopError(f"--scheduler {scheduler}: cannot reach a Dask scheduler there ({exc})") from None
        with client:
            workers_seen = len(client.scheduler_info().get("workers", {}))
            yield DaskEngine(client, f"Dask cluster at {scheduler} ({workers_seen} workers)")
        return
    with _local_cluster(workers) as cluster, Client(cluster) as client:
        yield DaskEngine(client, f"Dask local cluster ({workers} worker process{'es' if workers > 1 else ''})")


# What the workers of a local cluster change from Dask's defaults: each wakes the worker's event
# loop thread, which then takes the GIL from the task (benchmarks/fleet_overhead.py measures the
# CPU that a worker's other threads spend while it mines: at a load average of 3, 4.8 % of the
# task's with Dask's defaults less the profiler, 0.8 % with these; 2.1 % and 1.4 % when quiet).
LOCAL_WORKER_SETTINGS = {
    # the statistical profiler samples the task's stack every 10 ms, for a dashboard page that a
    # command of a few seconds is not watched on (with it, mining ran 15-20 % slower in a worker)
    "distributed.worker.profile.enabled": False,
    # the event loop's health check, 50 times a second by default: it warns of a loop blocked
    # for more than 3 s (admin.tick.limit), which a check every second still sees
    "distributed.admin.tick.interval": "1s",
    # the memory check (pause, spill, and the nanny's restart of a worker past 95 % of its
    # limit), 10 times a second by default: a task's memory does not grow by gigabytes a second
    "distributed.worker.memory.monitor-interval": "1s",
}


def _local_cluster(workers: int) -> Any:
    """A ``LocalCluster`` of ``workers`` processes of one thread each, with
    ``LOCAL_WORKER_SETTINGS`` (the nannies keep them for the workers they start again after a
    crash)."""
    import dask
    from dask.distributed import LocalCluster

    with dask.config.set(LOCAL_WORKER_SETTINGS):
        return LocalCluster(
            n_workers=workers, threads_per_worker=1, processes=True,
            dashboard_address=":0",  # any free port: another cluster may hold 8787
            silence_logs=logging.CRITICAL,  # a task's exception reaches the user as its error line, once
        )


def _check_reachable(address: str) -> None:
    """Refuse at once a tcp:// address where nothing listens (Dask's client would keep retrying
    until its timeout)."""
    import socket
    from urllib.parse import urlsplit

    parts = urlsplit(address if "://" in address else f"tcp://{address}")
    try:
        port = parts.port
    except ValueError:
        port = None
    if parts.scheme != "tcp" or not parts.hostname or port is None:
        if parts.scheme == "tcp":
            raise AutocopError(f"--scheduler {address}: expected tcp://HOST:PORT")
        return  # another of Dask's protocols: let Dask connect
    try:
        socket.create_connection((parts.hostname, port), timeout=5).close()
    except OSError as exc:
        raise AutocopError(f"--scheduler {address}: cannot reach a Dask scheduler there ({exc.strerror or exc})") from None


def _has_dashboard() -> bool:
    try:
        import bokeh  # noqa: F401  (Dask's dashboard needs it)
    except ImportError:
        return False
    return True


def _dashboard_link(client: Any) -> str | None:
    """The cluster's dashboard address, when its scheduler serves one (its pages need bokeh,
    without which the scheduler still serves an HTTP endpoint that shows none of them)."""
    try:
        if not _has_dashboard() or "dashboard" not in client.scheduler_info().get("services", {}):
            return None
        return client.dashboard_link or None
    except Exception:  # a scheduler that does not say
        return None
