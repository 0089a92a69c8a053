"""Where a sweep's jobs run: the local process pool (default) or Ray (optional, ``draggn[ray]``).

Both backends call the same :func:`draggn.models.sweep.execute_job` on the same jobs; the job
function does no I/O and seeds everything from the run's spec, so the backend decides only
where and when a job runs, never what it computes. The driver (the calling process) records
every finished job, so a backend hands results back and needs no shared file system.

Losing a worker:

- Ray retries a task whose worker died (``max_retries`` times, default 3); only that job's
  runs are trained again. Errors raised by the job itself are not retried.
- The process pool cannot tell which job killed a worker: all jobs in flight fail with
  ``BrokenProcessPool``. The pool is then started again and the unfinished jobs resubmitted,
  at most ``max_restarts`` times; finished jobs are already recorded.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from multiprocessing import get_context
from typing import Any

from draggn.errors import DataError
from draggn.models.sweep import Job, JobData, RunOutput, execute_job

Finished = Callable[[Job, list[RunOutput]], None]
#: how often a Ray task is tried again after its worker died
DEFAULT_RAY_RETRIES = 3
#: the niceness of the workers of a local Ray this backend starts (Ray's own default: 15)
LOCAL_WORKER_NICENESS = 0
#: seconds between checks of the Ray tasks (Ctrl-C is seen at least this often)
_RAY_POLL_SECONDS = 0.5


@dataclass(frozen=True)
class ProcessPoolBackend:
    """``jobs`` spawned processes (one torch thread each); 1 runs in the calling process."""

    jobs: int = 1
    max_restarts: int = 3

    def __post_init__(self) -> None:
        if self.jobs < 1:
            raise DataError(f"jobs must be at least 1, got {self.jobs}")

    def describe(self) -> str:
        return f"{self.jobs} at a time"

    def run(self, jobs: Sequence[Job], data: JobData, finished: Finished) -> None:
        if self.jobs == 1:
            for job in jobs:
                finished(job, execute_job(job, data.splits[job.split], data.source))
            return
        todo = list(jobs)
        for restart in range(self.max_restarts + 1):
            try:
                self._run_pool(todo, data, finished)
                return
            except BrokenProcessPool:
                if restart == self.max_restarts:
                    raise DataError(
                        f"the process pool broke {restart + 1} times (a worker died); "
                        "finished runs are kept, run the same command again to resume"
                    ) from None

    def _run_pool(self, todo: list[Job], data: JobData, finished: Finished) -> None:
        """Run ``todo`` in one pool; each finished job is removed from it before reporting."""
        executor = ProcessPoolExecutor(max_workers=self.jobs, mp_context=get_context("spawn"))
        try:
            pending: dict[Future[list[RunOutput]], Job] = {
                executor.submit(execute_job, job, data.splits[job.split], data.source): job
                for job in todo
            }
            while pending:
                done, _ = wait(pending, return_when=FIRST_COMPLETED)
                for future in done:
                    job = pending.pop(future)
                    outputs = future.result()  # BrokenProcessPool: the job stays in todo
                    todo.remove(job)
                    finished(job, outputs)
        finally:
            executor.shutdown(wait=True, cancel_futures=True)


@dataclass(frozen=True)
class RayBackend:
    """Ray tasks of one CPU each: a local Ray (``address`` None; ``cpus`` of them, None for
    every CPU of the machine) or a cluster.

    ``address`` is what ``ray.init`` takes: ``"auto"`` (the cluster this machine belongs to),
    ``"HOST:6379"``, or ``"ray://HOST:10001"`` (Ray Client). A Ray that is already initialised
    in this process is used as it is and left running.
    """

    address: str | None = None
    cpus: int | None = None
    max_retries: int = DEFAULT_RAY_RETRIES

    def describe(self) -> str:
        where = "local" if self.address is None else self.address
        cpus = ""
        if self.address is None:
            cpus = f", {self.cpus} CPUs" if self.cpus else ", all CPUs"
        return f"on Ray ({where}{cpus}, {self.max_retries} retries per task)"

    def run(self, jobs: Sequence[Job], data: JobData, finished: Finished) -> None:
        ray = import_ray()
        started = not ray.is_initialized()
        if started:
            _init_ray(ray, self.address, self.cpus)
        try:
            self._run_tasks(ray, jobs, data, finished)
        finally:
            if started:
                ray.shutdown()

    def _run_tasks(self, ray: Any, jobs: Sequence[Job], data: JobData, finished: Finished) -> None:
        remote = ray.remote(num_cpus=1, max_retries=self.max_retries, retry_exceptions=False)(
            execute_job
        )
        split_refs = {name: ray.put(split) for name, split in data.splits.items()}
        pending: dict[Any, Job] = {
            remote.remote(job, split_refs[job.split], data.source): job for job in jobs
        }  # fmt: skip
        try:
            while pending:
                done, _ = ray.wait(list(pending), num_returns=1, timeout=_RAY_POLL_SECONDS)
                for ref in done:
                    job = pending.pop(ref)
                    finished(job, _ray_result(ray, ref, job))
        except BaseException:
            for ref in pending:
                ray.cancel(ref, force=True)
            raise


def import_ray() -> Any:
    """The ``ray`` module, or a message saying how to install it."""
    try:
        import ray
    except ImportError:
        raise DataError(
            "the Ray backend needs Ray: pip install 'draggn[ray]' (or pip install 'ray>=2.9')"
        ) from None
    return ray


def _init_ray(ray: Any, address: str | None, cpus: int | None) -> None:
    """Start a local Ray of ``cpus`` CPUs, or connect to the cluster at ``address``."""
    # a cluster takes its CPUs and dashboard from `ray start`; only a local Ray is configured
    options: dict[str, Any] = {"log_to_driver": False}
    if address is None:
        options.update(num_cpus=cpus, include_dashboard=False, configure_logging=False)
        # Ray runs task workers at niceness 15 so that its own daemons stay responsive on a
        # shared node; on a Ray started just for this sweep the workers are the work, and at
        # 15 every other process on the cores comes first (Table 3 at 125 epochs: 1578 s at
        # 15, the process pool's 1224 s; the first jobs at 0 train as fast as the pool's)
        options["_system_config"] = {"worker_niceness": LOCAL_WORKER_NICENESS}
    try:
        # "local" starts a Ray of our own even when `ray start` left a cluster on this machine
        # (ray.init() alone would join that one, CPUs, other users' tasks and all)
        ray.init(address=address or "local", **options)
    except (ConnectionError, ValueError, RuntimeError) as error:
        raise DataError(f"cannot start or reach Ray at {address or 'local'}: {error}") from None


def _ray_result(ray: Any, ref: Any, job: Job) -> list[RunOutput]:
    """A task's outputs; the job's own exception as raised; lost retries as one line."""
    try:
        outputs: list[RunOutput] = ray.get(ref)
    except ray.exceptions.RayTaskError as error:
        cause = error.cause
        raise cause if isinstance(cause, BaseException) else error from None
    except ray.exceptions.RayError as error:
        first = job.runs[0]
        raise DataError(
            f"job {first.arch} {first.split} {first.data_label} failed on Ray after its "
            f"retries: {type(error).__name__}; finished runs are kept, run again to resume"
        ) from None
    return outputs
