"""The sweep's two backends on this machine: wall time, identical numbers, a killed Ray worker.

Part 1 (``--part time``): ``draggn reproduce`` (Table 3, 27 runs) through the process pool and
through a local Ray of the same number of CPUs, each into a fresh folder; prints both wall
times, their ratio (target: Ray within 10% of the pool) and whether every number of the two
``table3.json`` is the same.

Part 2 (``--part kill``): the default ``data-efficiency`` sweep on a local Ray; once some runs
are finished, one Ray worker in the middle of a job is killed (SIGKILL). Ray retries that job;
the benchmark prints which runs were finished before the kill, checks that every one of them
is still there untouched (same file, same modification time), and that the sweep completes
with every run. ``--compare`` also runs the same sweep on the process pool and checks that the
numbers are the same.

    .venv/bin/python benchmarks/bench_sweep.py --data ../shared/data/draggn2017 [--epochs 125]
        [--jobs 2] [--part time|kill|both] [--compare] [--keep DIR]

Defaults are the real settings (125 epochs, 2 processes); ``--epochs 10`` gives the figures
in a few minutes. Each part prints its figures; nothing is asserted, so a slow machine still
gets its numbers.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

os.environ.setdefault("OMP_NUM_THREADS", "1")

from draggn.models.backends import ProcessPoolBackend, RayBackend
from draggn.models.reproduce import reproduce
from draggn.models.sweep import data_efficiency_grid, numbers_of, plan_specs, sweep

DEFAULT_DATA = Path(__file__).resolve().parents[2] / "shared" / "data" / "draggn2017"


def table_numbers(summary: dict[str, Any]) -> dict[str, Any]:
    """Every number of a Table 3 summary that training produced (timings left out)."""
    return {
        "per_seed": {arch: row["per_seed"] for arch, row in summary["table"].items()},
        "curve": summary["curve"],
        "test_counts": summary["test_counts"],
    }


def part_time(data: Path, work: Path, epochs: int, jobs: int) -> None:
    timings: dict[str, float] = {}
    numbers: dict[str, Any] = {}
    backends = {"process pool": ProcessPoolBackend(jobs), "Ray (local)": RayBackend(None, jobs)}
    for name, backend in backends.items():
        out = work / name.split()[0].lower()
        started = time.perf_counter()
        summary = reproduce(data, out, epochs=epochs, jobs=jobs, backend=backend, progress=False)
        timings[name] = time.perf_counter() - started
        numbers[name] = table_numbers(summary)
        print(f"reproduce on {name}: {timings[name]:.1f} s wall ({backend.describe()})")
    pool, ray = timings["process pool"], timings["Ray (local)"]
    same = numbers["process pool"] == numbers["Ray (local)"]
    print(f"Ray / pool wall time: {ray / pool:.3f} (target <= 1.10)")
    print(f"identical numbers (every seed, column and curve point): {same}")


def _parent(pid: int) -> int:
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return 0
    return int(next(line.split()[1] for line in status.splitlines() if line.startswith("PPid:")))


def _descends_from_us(pid: int) -> bool:
    """Whether ``pid`` was started by this process (the local Ray this benchmark started)."""
    while pid > 1:
        pid = _parent(pid)
        if pid == os.getpid():
            return True
    return False


def _busy_ray_workers() -> list[int]:
    """Process ids of our own Ray's workers that are running a job right now.

    Only descendants of this process count: another Ray on the machine (someone's test run)
    is never touched.
    """
    pids = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            command = (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode()
        except OSError:
            continue
        if command.startswith("ray::execute_job") and _descends_from_us(int(entry.name)):
            pids.append(int(entry.name))
    return pids


def _results(out: Path) -> dict[str, int]:
    return {str(p.relative_to(out)): p.stat().st_mtime_ns for p in out.glob("runs/**/result.json")}


def _kill_when_ready(out: Path, minimum: int, report: dict[str, Any], stop: threading.Event):
    """Once ``minimum`` runs are finished and a worker is busy, SIGKILL that worker."""
    while not stop.is_set():
        finished = _results(out)
        busy = _busy_ray_workers()
        if len(finished) >= minimum and busy:
            report["before"] = finished
            report["killed"] = busy[0]
            report["at"] = time.perf_counter()
            os.kill(busy[0], signal.SIGKILL)
            return
        time.sleep(0.2)


def part_kill(data: Path, work: Path, epochs: int, jobs: int, compare: bool) -> None:
    grid = data_efficiency_grid(epochs=epochs)
    total = len(plan_specs([grid]))
    out = work / "kill"
    report: dict[str, Any] = {}
    stop = threading.Event()
    killer = threading.Thread(target=_kill_when_ready, args=(out, 3, report, stop), daemon=True)
    killer.start()
    started = time.perf_counter()
    try:
        summary = sweep(data, out, [grid], backend=RayBackend(None, jobs), progress=False)
    finally:
        stop.set()
    seconds = time.perf_counter() - started
    after = _results(out)
    print(f"data-efficiency sweep on Ray, {epochs} epochs: {seconds:.1f} s wall, {total} runs")
    if "killed" not in report:
        print("no worker was killed (the sweep ended before one was busy after 3 runs)")
    else:
        before = report["before"]
        kept = [name for name, stamp in before.items() if after.get(name) == stamp]
        print(
            f"killed Ray worker pid {report['killed']} at {report['at'] - started:.1f} s, "
            f"with {len(before)} runs finished"
        )
        print(f"runs finished before the kill still there, untouched: {len(kept)} of {len(before)}")
    print(
        f"runs finished at the end: {len(after)} of {total}; in sweep.json: {len(summary['runs'])}"
    )
    if compare:
        pool = sweep(data, work / "pool", [grid], backend=ProcessPoolBackend(jobs), progress=False)
        print(f"same numbers as the process pool: {numbers_of(pool) == numbers_of(summary)}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", type=Path, default=DEFAULT_DATA)
    parser.add_argument("--epochs", type=int, default=125)
    parser.add_argument("--jobs", type=int, default=2, help="processes, or CPUs of Ray")
    parser.add_argument("--part", choices=("time", "kill", "both"), default="both")
    parser.add_argument("--compare", action="store_true", help="kill part: also run the pool")
    parser.add_argument("--keep", type=Path, help="write the outputs here instead of a temp dir")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench-sweep-") as temp:
        work = args.keep or Path(temp)
        print(json.dumps({"epochs": args.epochs, "jobs": args.jobs, "cpus": os.cpu_count(),
                          "load_average": os.getloadavg()}))  # fmt: skip
        if args.part in ("time", "both"):
            part_time(args.data, work, args.epochs, args.jobs)
        if args.part in ("kill", "both"):
            part_kill(args.data, work, args.epochs, args.jobs, args.compare)


if __name__ == "__main__":
    main()
