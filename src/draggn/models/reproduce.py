"""Reproduce the paper's Table 3: every model x split x seed, resumable and parallel.

Layout of the output directory::

    OUT/runs/<arch>/<split>/seed<N>/result.json     one finished run (written last, atomically)
    OUT/runs/<arch>/<split>/seed<N>/model/          its model directory
    OUT/runs/<arch>/curve/n<size>-seed<N>/...       learning-curve runs (standard split subsets)
    OUT/table3.md, OUT/table3.json, OUT/table3.png, OUT/learning_curve.png

Table 3 is one preset of the sweep engine (:mod:`draggn.models.sweep`, ``draggn sweep
--preset table3``): :func:`table3_grids` are its runs, :func:`table3_layout` its folders, and
this module adds only the table. A run counts as finished when its ``result.json`` exists
with the same settings, so a rerun after an interruption (Ctrl-C, a crash, a killed machine)
trains only what is missing. The seeds of one setting train together as one stacked job
(``TrainingConfig.stack_seeds``, as the published reproduction always did), ``jobs`` processes
at a time with one torch thread each, or on Ray (``backend``), longest first.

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
import os
import time
from collections.abc import Callable, Sequence
from pathlib import Path, PurePosixPath
from typing import Any

from draggn.errors import DataError
from draggn.fileio import write_text_atomic
from draggn.models.config import ACTION_TEXT_CHARACTERS, Architecture
from draggn.models.sweep import (
    SPLITS,
    Backend,
    Grid,
    Job,
    RunSpec,
    mean_std,
    plan_jobs,
    plan_specs,
    run_specs,
    write_sweep_report,
)
from draggn.models.table3 import (
    PAPER_ARCHITECTURES,
    PAPER_TABLE3,
    TABLE_COLUMNS,
    plot_learning_curve,
    plot_table3,
    render_markdown,
    within_target,
)
from draggn.models.training import RELEASED_CODE_LEARNING_RATE, TrainingConfig

__all__ = ["DEFAULT_CURVE_SIZES", "SPLITS", "Job", "RunSpec", "plan_jobs", "reproduce"]

#: learning-curve subset sizes (standard split), as the authors' curve (every 400 examples)
DEFAULT_CURVE_SIZES = (400, 800, 1600)


def table3_layout(spec: RunSpec) -> PurePosixPath:
    """``runs/<arch>/<split>/seed<N>`` and ``runs/<arch>/curve/n<size>-seed<N>``, as always."""
    base = PurePosixPath("runs", spec.arch)
    if spec.train_size is None:
        return base / spec.split / f"seed{spec.seed}"
    return base / "curve" / f"n{spec.train_size}-seed{spec.seed}"


def table3_grids(
    seeds: Sequence[int],
    epochs: int,
    curve_sizes: Sequence[int],
    learning_rate: float,
    action_text: str = ACTION_TEXT_CHARACTERS,
    archs: Sequence[Architecture] = PAPER_ARCHITECTURES,
) -> list[Grid]:
    """Table 3 as a sweep: every model x split x seed on all the data, plus the learning
    curve's subsets of the standard split (first seed only)."""
    common: dict[str, Any] = {
        "archs": tuple(archs), "action_texts": (action_text,), "epochs": epochs,
        "learning_rate": learning_rate,
    }  # fmt: skip
    grids = [Grid(splits=SPLITS, seeds=tuple(seeds), **common)]
    if curve_sizes:
        grids.append(Grid(seeds=(seeds[0],), data=(), sizes=tuple(curve_sizes), **common))
    return grids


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
    backend: Backend | None = None,
    sweep_report: bool = False,
) -> dict[str, Any]:
    """Run (or resume) the whole reproduction and write table3.md/.json and the curve plot.

    ``action_text`` is how the models read action-oriented commands: ``"characters"``, as
    the authors' released code did and as the published numbers were made, or ``"words"``.
    ``archs`` are the table's rows (default the paper's three; an architecture the paper
    does not have, such as H-DRAGGN, gets its numbers without paper values or verdicts).
    ``backend`` runs the jobs (default the process pool of ``jobs`` processes; see
    :mod:`draggn.models.backends`); ``sweep_report`` also writes the sweep's own report
    (sweep.json, sweep.md, data_efficiency.png, learning_curves.png), as ``draggn sweep
    --preset table3`` does.
    """
    from draggn.models.backends import ProcessPoolBackend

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
    grids = table3_grids(seeds, epochs, curve_sizes, learning_rate, action_text, archs)
    backend = backend or ProcessPoolBackend(jobs)
    out_dir = Path(out)
    started = time.perf_counter()
    finished = run_specs(
        plan_specs(grids), data_dir, out_dir, backend=backend, layout=table3_layout,
        progress=progress, log=log,
    )  # fmt: skip
    summary = summarise(finished, seeds, epochs, learning_rate, curve_sizes, action_text, archs)
    summary["seconds_this_invocation"] = time.perf_counter() - started
    summary["jobs"] = jobs
    # the atomic writes report any OSError as a DraggnError naming the file
    write_text_atomic(out_dir / "table3.json", json.dumps(summary, indent=2) + "\n")
    write_text_atomic(out_dir / "table3.md", render_markdown(summary))
    plot_learning_curve(summary, out_dir / "learning_curve.png")
    plot_table3(summary, out_dir / "table3.png")
    if sweep_report:
        extra = {
            "preset": "table3",
            "grids": [grid.to_json() for grid in grids],
            "backend": backend.describe(),
            "seconds_this_invocation": summary["seconds_this_invocation"],
        }
        write_sweep_report(finished, out_dir, layout=table3_layout, extra=extra)
    return summary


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
            "columns": {c: mean_std(v) for c, v in per_seed.items() if v},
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
