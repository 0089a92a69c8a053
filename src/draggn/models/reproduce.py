"""Reproduce the paper's Table 3: every model x split x seed, resumable and parallel.

Layout of the output directory::

    OUT/runs/<arch>/<split>/seed<N>/result.json     one finished run (written last, atomically)
    OUT/runs/<arch>/<split>/seed<N>/model/          its model directory
    OUT/runs/<arch>/curve/n<size>-seed<N>/...       learning-curve runs (standard split subsets)
    OUT/table3.md, OUT/table3.json, OUT/table3.png, OUT/learning_curve.png

A run counts as finished when its ``result.json`` exists, so a rerun after an interruption
(Ctrl-C, a crash, a killed machine) trains only what is missing. Runs are independent
processes (``jobs`` at a time, one torch thread each), longest first.

Training rows whose label only parses through the alias table (the released data's one
``West 3`` row) are left out: in the authors' code ``West`` was a unit of its own that no test
label uses, whereas mapped to ``Left 3`` it would put one of the unseen split's held-out
pairs into training (and Single-RNN could then emit it).

Columns follow the paper: ``action`` and ``goal`` are the standard split's test sets,
``unseen`` the unseen split's action test set; ``overall`` is the mean weighted by test
counts over those three, per seed. ``unseen_goal`` is reported too (the paper does not).
Mean ± std over seeds; std is the sample standard deviation (n - 1).
"""

from __future__ import annotations

import json
import math
import os
import sys
import time
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import asdict, dataclass, replace
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import torch
from tqdm import tqdm

from draggn.errors import DataError
from draggn.fileio import parse_json, write_text_atomic
from draggn.language.readers import load_split
from draggn.models.config import (
    ACTION_TEXT_CHARACTERS,
    Architecture,
    config_for_action_text,
    reads_characters,
)
from draggn.models.evaluation import evaluate_split
from draggn.models.table3 import (
    PAPER_ARCHITECTURES,
    PAPER_TABLE3,
    TABLE_COLUMNS,
    plot_learning_curve,
    plot_table3,
    render_markdown,
    within_target,
)
from draggn.models.training import RELEASED_CODE_LEARNING_RATE, TrainingConfig, train_models

SPLITS = ("standard", "unseen")
#: learning-curve subset sizes (standard split), as the authors' curve (every 400 examples)
DEFAULT_CURVE_SIZES = (400, 800, 1600)
#: relative cost of one epoch per architecture, to start the longest runs first
#: (H-DRAGGN: a seed's epoch costs ~2.8 I-DRAGGN ones, and its seeds train one after another)
_ARCH_COST = {
    Architecture.H_DRAGGN: 6.0,
    Architecture.I_DRAGGN: 2.0,
    Architecture.J_DRAGGN: 1.1,
    Architecture.SINGLE_RNN: 1.0,
}


@dataclass(frozen=True)
class RunSpec:
    """One trained model; ``train_size`` None means the whole training set."""

    arch: str
    split: str
    seed: int
    epochs: int
    learning_rate: float
    train_size: int | None = None
    action_text: str = ACTION_TEXT_CHARACTERS

    def directory(self, out: Path) -> Path:
        base = out / "runs" / self.arch
        if self.train_size is None:
            return base / self.split / f"seed{self.seed}"
        return base / "curve" / f"n{self.train_size}-seed{self.seed}"


@dataclass(frozen=True)
class Job:
    """Runs that differ only in seed, trained together as one batched ensemble."""

    runs: tuple[RunSpec, ...]

    @property
    def cost(self) -> float:
        first = self.runs[0]
        return _ARCH_COST[Architecture(first.arch)] * (first.train_size or 4000) * len(self.runs)


def plan_runs(
    seeds: Sequence[int],
    epochs: int,
    curve_sizes: Sequence[int],
    learning_rate: float,
    action_text: str = ACTION_TEXT_CHARACTERS,
    archs: Sequence[Architecture] = PAPER_ARCHITECTURES,
) -> list[RunSpec]:
    """Every model x split x seed, plus learning-curve subsets (first seed only)."""
    runs = [
        RunSpec(arch.value, split, seed, epochs, learning_rate, None, action_text)
        for arch in archs
        for split in SPLITS
        for seed in seeds
    ]
    runs += [
        RunSpec(arch.value, "standard", seeds[0], epochs, learning_rate, size, action_text)
        for arch in archs
        for size in curve_sizes
    ]
    return runs


def plan_jobs(runs: Sequence[RunSpec]) -> list[Job]:
    """Group unfinished runs by everything but the seed; longest jobs first."""
    groups: dict[RunSpec, list[RunSpec]] = {}
    for run in runs:
        groups.setdefault(replace(run, seed=0), []).append(run)
    jobs = [Job(tuple(group)) for group in groups.values()]
    return sorted(jobs, key=lambda job: -job.cost)


def execute_job(job: Job, data_dir: str, out: str) -> list[dict[str, Any]]:
    """Train, evaluate and save every run of a job; each run's result.json is written last.

    An interrupted training is not finished: it raises ``KeyboardInterrupt`` and leaves no
    ``result.json``, so the rerun trains it again.
    """
    torch.set_num_threads(1)
    first = job.runs[0]
    split = load_split(data_dir, first.split)
    train = [example for example in split.train if example.aliased_from is None]
    dropped = len(split.train) - len(train)
    if first.train_size is not None:
        # the subset depends on the split only, so every seed sees the same examples
        order = torch.randperm(len(train), generator=torch.Generator().manual_seed(0))
        train = [train[i] for i in order[: first.train_size].tolist()]
    started = time.perf_counter()
    arch = Architecture(first.arch)
    models = train_models(
        arch, train, seeds=[run.seed for run in job.runs], epochs=first.epochs,
        config=config_for_action_text(arch, first.action_text),
        training=TrainingConfig(learning_rate=first.learning_rate), progress=False,
        description=f"{data_dir} {first.split} train ({len(train)} examples)",
    )  # fmt: skip
    if any(model.metrics.get("interrupted") for model in models):
        raise KeyboardInterrupt
    seconds = time.perf_counter() - started
    results = []
    for run, model in zip(job.runs, models, strict=True):
        report = evaluate_split(model, split)
        run_dir = run.directory(Path(out))
        model.save(run_dir / "model")
        result = {
            "spec": asdict(run),
            "train_examples": len(train),
            "dropped_aliased_rows": dropped,
            "seconds": seconds,
            "ensemble_size": len(job.runs),
            "columns": {name: score.to_json() for name, score in report.columns.items()},
        }
        write_text_atomic(run_dir / "result.json", json.dumps(result, indent=2) + "\n")
        results.append(result)
    return results


def load_result(spec: RunSpec, out: Path) -> dict[str, Any] | None:
    path = spec.directory(out) / "result.json"
    if not path.is_file():
        return None
    try:
        result = parse_json(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        return None  # unreadable: treat as unfinished and train again
    return result if isinstance(result, dict) and result.get("spec") == asdict(spec) else None


def reproduce(
    data_dir: str | os.PathLike[str],
    out: str | os.PathLike[str],
    *,
    seeds: Sequence[int] = (0, 1, 2),
    jobs: int = 1,
    epochs: int = 125,
    learning_rate: float = RELEASED_CODE_LEARNING_RATE,
    curve_sizes: Sequence[int] = DEFAULT_CURVE_SIZES,
    progress: bool = True,
    log: Callable[[str], None] | None = None,
    action_text: str = ACTION_TEXT_CHARACTERS,
    archs: Sequence[Architecture] = PAPER_ARCHITECTURES,
) -> dict[str, Any]:
    """Run (or resume) the whole reproduction and write table3.md/.json and the curve plot.

    ``action_text`` is how the models read action-oriented commands: ``"characters"``, as
    the authors' released code did and as the published numbers were made, or ``"words"``.
    ``archs`` are the table's rows (default the paper's three; an architecture the paper
    does not have, such as H-DRAGGN, gets its numbers without paper values or verdicts).
    """
    if not seeds:
        raise DataError("reproduce needs at least one seed")
    if len(set(seeds)) != len(seeds):
        raise DataError(f"seeds must be distinct, got {list(seeds)}")
    if jobs < 1:
        raise DataError(f"jobs must be at least 1, got {jobs}")
    if not archs:
        raise DataError("reproduce needs at least one architecture")
    if len(set(archs)) != len(archs):
        raise DataError(f"architectures must be distinct, got {[a.value for a in archs]}")
    for split in SPLITS:
        load_split(data_dir, split)  # fail fast on a bad data directory
    out_dir = Path(out)
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise DataError(f"{out_dir}: cannot create the output directory: {error}") from None
    reads_characters(action_text)  # fail fast on a bad value
    specs = plan_runs(seeds, epochs, curve_sizes, learning_rate, action_text, archs)
    results = {spec: load_result(spec, out_dir) for spec in specs}
    todo = plan_jobs([spec for spec in specs if results[spec] is None])
    if log:
        missing = sum(len(job.runs) for job in todo)
        log(
            f"{len(specs) - missing} of {len(specs)} runs already finished; {missing} to go "
            f"in {len(todo)} job(s), {jobs} at a time"
        )
    started = time.perf_counter()
    _run_all(todo, str(data_dir), str(out_dir), jobs, progress, results)
    finished = {spec: r for spec, r in results.items() if r is not None}
    summary = summarise(finished, seeds, epochs, learning_rate, curve_sizes, action_text, archs)
    summary["seconds_this_invocation"] = time.perf_counter() - started
    summary["jobs"] = jobs
    # the atomic writes report any OSError as a DraggnError naming the file
    write_text_atomic(out_dir / "table3.json", json.dumps(summary, indent=2) + "\n")
    write_text_atomic(out_dir / "table3.md", render_markdown(summary))
    plot_learning_curve(summary, out_dir / "learning_curve.png")
    plot_table3(summary, out_dir / "table3.png")
    return summary


def _run_all(
    todo: list[Job],
    data_dir: str,
    out: str,
    jobs: int,
    progress: bool,
    results: dict[RunSpec, dict[str, Any] | None],
) -> None:
    total = sum(len(job.runs) for job in todo)
    bar = tqdm(total=total, desc="runs", unit="run", file=sys.stderr, disable=not progress)

    def finished(job: Job, job_results: list[dict[str, Any]]) -> None:
        for run, result in zip(job.runs, job_results, strict=True):
            results[run] = result
        bar.update(len(job.runs))

    if jobs == 1:
        try:
            for job in todo:
                finished(job, execute_job(job, data_dir, out))
        finally:
            bar.close()
        return
    executor = ProcessPoolExecutor(max_workers=jobs, mp_context=get_context("spawn"))
    try:
        pending: dict[Future[list[dict[str, Any]]], Job] = {
            executor.submit(execute_job, job, data_dir, out): job for job in todo
        }
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for future in done:
                finished(pending.pop(future), future.result())
    finally:
        executor.shutdown(wait=True, cancel_futures=True)
        bar.close()


def _mean_std(values: list[float]) -> dict[str, float]:
    mean = sum(values) / len(values)
    var = sum((v - mean) ** 2 for v in values) / (len(values) - 1) if len(values) > 1 else 0.0
    return {"mean": mean, "std": math.sqrt(var), "n": len(values)}


def summarise(
    results: dict[RunSpec, dict[str, Any]],
    seeds: Sequence[int],
    epochs: int,
    learning_rate: float,
    curve_sizes: Sequence[int],
    action_text: str = ACTION_TEXT_CHARACTERS,
    archs: Sequence[Architecture] = PAPER_ARCHITECTURES,
) -> dict[str, Any]:
    """Per architecture: each column's per-seed accuracy (percent), mean and std."""
    text = action_text
    table: dict[str, Any] = {}
    for arch in archs:
        per_seed: dict[str, list[float]] = {c: [] for c in (*TABLE_COLUMNS, "unseen_goal")}
        seconds: list[float] = []
        for seed in seeds:
            standard, unseen = (
                results.get(RunSpec(arch.value, split, seed, epochs, learning_rate, None, text))
                for split in SPLITS
            )
            if standard is None or unseen is None:
                continue
            cols = {**standard["columns"], **unseen["columns"]}
            for name in ("action", "goal", "unseen", "unseen_goal"):
                per_seed[name].append(100.0 * cols[name]["accuracy"])
            counted = [cols[name] for name in ("action", "goal", "unseen")]
            overall = sum(c["correct"] for c in counted) / sum(c["total"] for c in counted)
            per_seed["overall"].append(100.0 * overall)
            if not seconds:  # the seeds of one split train together: one time per split
                seconds = [standard["seconds"], unseen["seconds"]]
        table[arch.value] = {
            "per_seed": per_seed,
            "columns": {c: _mean_std(v) for c, v in per_seed.items() if v},
            "paper": {c: {"mean": m, "std": s} for c, (m, s) in PAPER_TABLE3.get(arch, {}).items()},
            "within_target": within_target(arch, per_seed),
            "train_seconds": sum(seconds),
        }
    totals = _test_totals(results)
    return {
        "table": table,
        "test_counts": totals,
        "curve": _curve(results, curve_sizes, archs),
        "seeds": list(seeds),
        "epochs": epochs,
        "learning_rate": learning_rate,
        "batch_size": TrainingConfig().batch_size,
        "action_text": action_text,
    }


def _test_totals(results: dict[RunSpec, dict[str, Any]]) -> dict[str, int]:
    totals: dict[str, int] = {}
    for spec, result in results.items():
        if spec.train_size is None:
            for name, column in result["columns"].items():
                totals[name] = column["total"]
    return totals


def _curve(
    results: dict[RunSpec, dict[str, Any]],
    curve_sizes: Sequence[int],
    archs: Sequence[Architecture] = PAPER_ARCHITECTURES,
) -> dict[str, list[dict[str, float]]]:
    """Per architecture, (training examples, action accuracy, goal accuracy) points."""
    curve: dict[str, list[dict[str, float]]] = {}
    for arch in archs:
        points = []
        for spec, result in results.items():
            if spec.arch != arch.value or spec.split != "standard":
                continue
            if spec.train_size is not None and spec.train_size not in curve_sizes:
                continue
            points.append(
                {
                    "examples": result["train_examples"],
                    "seed": spec.seed,
                    "action": 100.0 * result["columns"]["action"]["accuracy"],
                    "goal": 100.0 * result["columns"]["goal"]["accuracy"],
                }
            )
        curve[arch.value] = sorted(points, key=lambda p: (p["examples"], p["seed"]))
    return curve
