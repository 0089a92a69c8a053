"""Experiment sweeps: a grid of trained models, run on a backend, resumable, with a report.

A sweep is the union of one or more :class:`Grid` objects, each the product of
architecture x split x seed x training data x text reading. Training data is a fraction (or
a count) of the real train split, optionally with synthetic commands added
(:mod:`draggn.language.synth`), so "how much data does each model need" and "does
synthetic data help" are the same kind of question.

The engine, shared by ``draggn sweep`` and ``draggn reproduce`` (Table 3 is one preset of it,
see :mod:`draggn.models.reproduce`):

1. every run's ``result.json`` that already exists with the same spec is kept (resume);
2. the missing runs are grouped into jobs (runs that differ only in seed train together,
   as ``reproduce`` always did), longest first;
3. a backend (:mod:`draggn.models.backends`: the local process pool or Ray) runs
   :func:`execute_job` on each job. The job function does no I/O: it receives the split,
   returns the models and their results, and the driver writes them. So a Ray cluster needs no
   shared file system, and a backend cannot change a number: both call the same function on
   the same jobs with the same seeds.
4. the driver writes each run's model directory, then its ``result.json`` (atomically, last),
   so an interrupted sweep (Ctrl-C, a killed worker, a killed machine) loses only runs in
   flight and a rerun trains exactly what is missing.

Output of :func:`sweep`::

    OUT/runs/<arch>/<split>/<text>/<data>/seed<N>/result.json (+ model/)
    OUT/sweep.json, OUT/sweep.md            every run and the mean ± std over seeds per group
    OUT/data_efficiency.png                 accuracy against training commands per architecture
    OUT/learning_curves.png                 training loss per epoch, mean ± std over seeds

Synthetic commands on the unseen split: commands whose label has a unit-argument pair that
the split tests but keeps out of its real training data are dropped, so synthetic data can
never leak a held-out pair into training.
"""

from __future__ import annotations

import json
import math
import os
import sys
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path, PurePosixPath
from typing import TYPE_CHECKING, Any, Protocol

from tqdm import tqdm

from draggn.errors import DataError
from draggn.fileio import parse_json, write_text_atomic
from draggn.language.readers import Example, Split, load_split
from draggn.models.config import ACTION_TEXT_CHARACTERS, Architecture, reads_characters
from draggn.models.figures import pyplot_agg, save_figure
from draggn.models.table3 import PAPER_ARCHITECTURES

if TYPE_CHECKING:
    from draggn.models.grounding_model import GroundingModel

SPLITS = ("standard", "unseen")
#: the synthetic corpus's seed: fixed, so every model seed sees the same synthetic commands
SYNTHETIC_CORPUS_SEED = 0
#: the seed of the permutation that picks a subset of the real train split (every model seed
#: sees the same subset, and a smaller subset is a prefix of a larger one)
SUBSET_SEED = 0
#: relative cost of one epoch per architecture, to start the longest runs first
#: (H-DRAGGN: a seed's epoch costs ~2.8 I-DRAGGN ones, and its seeds train one after another)
_ARCH_COST = {
    Architecture.H_DRAGGN: 6.0,
    Architecture.I_DRAGGN: 2.0,
    Architecture.J_DRAGGN: 1.1,
    Architecture.SINGLE_RNN: 1.0,
}
#: an unspecified train split's size, for the cost estimate only
_FULL_SIZE = 4000
#: fields of :class:`RunSpec` that only sweeps use; left out of a spec's JSON at their default,
#: so a Table 3 run's ``result.json`` is what ``reproduce`` always wrote (and old outputs resume)
_SWEEP_ONLY_FIELDS = {"train_fraction": None, "synthetic": 0}


# -- what one run is -----------------------------------------------------------------------


@dataclass(frozen=True)
class RunSpec:
    """One trained model.

    Real training data: ``train_size`` examples or a ``train_fraction`` of the (alias-free)
    train split, both None for all of it; ``synthetic`` synthetic commands are added.
    """

    arch: str
    split: str
    seed: int
    epochs: int
    learning_rate: float
    train_size: int | None = None
    action_text: str = ACTION_TEXT_CHARACTERS
    train_fraction: float | None = None
    synthetic: int = 0

    def to_json(self) -> dict[str, Any]:
        data = asdict(self)
        for name, default in _SWEEP_ONLY_FIELDS.items():
            if data[name] == default:
                del data[name]
        return data

    @property
    def data_label(self) -> str:
        return data_label(self.train_size, self.train_fraction, self.synthetic)

    @property
    def cost(self) -> float:
        real = self.train_size or (self.train_fraction or 1.0) * _FULL_SIZE
        return _ARCH_COST[Architecture(self.arch)] * (real + self.synthetic)


def data_label(size: int | None, fraction: float | None, synthetic: int) -> str:
    """Training data in a few characters: ``all``, ``n400``, ``f0.25``, ``f0+s4000``."""
    if size is not None:
        real = f"n{size}"
    elif fraction is not None:
        real = f"f{fraction:g}"
    else:
        real = "all"
    return real if not synthetic else f"{real}+s{synthetic}"


def data_points(
    fractions: Iterable[float] = (1.0,), synthetic: Iterable[int] = (0,)
) -> list[tuple[float | None, int]]:
    """Every (fraction of the real train split, synthetic commands) pair of two axes.

    A fraction of 1 is the whole split (``None``), so the full-data run of a sweep is the run
    Table 3 has. A fraction of 0 needs synthetic data.
    """
    points: list[tuple[float | None, int]] = []
    for fraction in fractions:
        if not 0.0 <= fraction <= 1.0:
            raise DataError(f"a training fraction must be within [0, 1], got {fraction}")
        for count in synthetic:
            if count < 0:
                raise DataError(f"a synthetic command count must be >= 0, got {count}")
            if fraction == 0.0 and count == 0:
                raise DataError("fraction 0 with no synthetic commands leaves nothing to train")
            points.append((None if fraction == 1.0 else fraction, count))
    return points


@dataclass(frozen=True)
class Grid:
    """The product of its axes; ``data`` holds (real fraction or None, synthetic) pairs and
    ``sizes`` real-example counts (as Table 3's learning curve has), both expanded."""

    archs: tuple[Architecture, ...] = PAPER_ARCHITECTURES
    splits: tuple[str, ...] = ("standard",)
    seeds: tuple[int, ...] = (0, 1, 2)
    data: tuple[tuple[float | None, int], ...] = ((None, 0),)
    sizes: tuple[int, ...] = ()
    action_texts: tuple[str, ...] = (ACTION_TEXT_CHARACTERS,)
    epochs: int = 125
    learning_rate: float = 1e-3

    def __post_init__(self) -> None:
        for name in ("archs", "splits", "seeds", "action_texts"):
            values = getattr(self, name)
            if not values:
                raise DataError(f"a sweep needs at least one value of {name}")
            if len(set(values)) != len(values):
                raise DataError(f"{name} must be distinct, got {list(values)}")
        if not self.data and not self.sizes:
            raise DataError("a sweep needs at least one training-data point")
        for split in self.splits:
            if split not in SPLITS:
                raise DataError(f"unknown split {split!r}; allowed: {', '.join(SPLITS)}")
        for text in self.action_texts:
            reads_characters(text)  # raises on an unknown reading
        if self.epochs < 1:
            raise DataError(f"epochs must be at least 1, got {self.epochs}")
        if not self.learning_rate > 0:
            raise DataError(f"the learning rate must be positive, got {self.learning_rate}")
        if any(size < 1 for size in self.sizes):
            raise DataError(f"training sizes must be at least 1, got {list(self.sizes)}")

    def runs(self) -> list[RunSpec]:
        data: list[tuple[int | None, float | None, int]] = [
            (None, fraction, count) for fraction, count in self.data
        ]
        data += [(size, None, 0) for size in self.sizes]
        return [
            RunSpec(arch.value, split, seed, self.epochs, self.learning_rate, size, text,
                    fraction, count)
            for arch in self.archs
            for split in self.splits
            for text in self.action_texts
            for size, fraction, count in data
            for seed in self.seeds
        ]  # fmt: skip

    def to_json(self) -> dict[str, Any]:
        return {
            "archs": [arch.value for arch in self.archs],
            "splits": list(self.splits),
            "seeds": list(self.seeds),
            "data": [data_label(None, f, s) for f, s in self.data]
            + [data_label(size, None, 0) for size in self.sizes],
            "action_texts": list(self.action_texts),
            "epochs": self.epochs,
            "learning_rate": self.learning_rate,
        }


def plan_specs(grids: Sequence[Grid]) -> list[RunSpec]:
    """The union of the grids' runs, in order, each once."""
    return list(dict.fromkeys(spec for grid in grids for spec in grid.runs()))


#: data-efficiency preset: fractions of the real standard train split, doubling
DATA_EFFICIENCY_FRACTIONS = (0.125, 0.25, 0.5, 1.0)


def data_efficiency_grid(**overrides: Any) -> Grid:
    """The default sweep: the paper's 3 architectures x 4 sizes x 3 seeds, standard split."""
    return replace(Grid(data=tuple(data_points(DATA_EFFICIENCY_FRACTIONS))), **overrides)


# -- jobs and their execution --------------------------------------------------------------


@dataclass(frozen=True)
class Job:
    """Runs that differ only in seed, trained together in one ``train_models`` call.

    ``stacked``: the seeds train as one batched network (``TrainingConfig.stack_seeds``),
    the speed-up ``reproduce`` has always used; equal to training them one by one to float
    precision, not bit for bit, so whether a sweep stacks is part of how its numbers came about.
    """

    runs: tuple[RunSpec, ...]
    stacked: bool = True

    @property
    def split(self) -> str:
        return self.runs[0].split

    @property
    def cost(self) -> float:
        return self.runs[0].cost * len(self.runs)


def plan_jobs(runs: Sequence[RunSpec], stack_seeds: bool = True) -> list[Job]:
    """Longest jobs first (ties keep their order).

    Stacked, runs that differ only in seed make one job; otherwise every run is a job of its
    own (on the plain path), which gives a cluster the most tasks to spread.
    """
    if not stack_seeds:
        jobs = [Job((run,), stacked=False) for run in runs]
    else:
        groups: dict[RunSpec, list[RunSpec]] = {}
        for run in runs:
            groups.setdefault(replace(run, seed=0), []).append(run)
        jobs = [Job(tuple(group)) for group in groups.values()]
    return sorted(jobs, key=lambda job: -job.cost)


@dataclass
class RunOutput:
    """What a job returns for one run: its result (JSON-ready) and the trained model."""

    spec: RunSpec
    result: dict[str, Any]
    model: GroundingModel


def held_out_steps(split: Split) -> frozenset[Any]:
    """Unit-argument steps the split tests but never trains on (the unseen split's point)."""
    trained = {step for example in split.train for step in example.task.steps}
    return frozenset(s for e in split.test for s in e.task.steps if s not in trained)


def synthetic_examples(count: int, split: Split) -> list[Example]:
    """``count`` synthetic commands of the paper's kinds, none with a held-out step.

    Dropping commands keeps the order of the rest, and a longer corpus starts with a shorter
    one, so the first ``count`` kept commands are the same whatever else the grid holds.
    """
    if count == 0:
        return []
    from draggn.language.synth import PAPER_MIX, generate_corpus

    banned = held_out_steps(split)
    drawn = count
    while True:
        corpus = generate_corpus(drawn, SYNTHETIC_CORPUS_SEED, mix=PAPER_MIX)
        kept = [e for e in corpus if not banned.intersection(e.task.steps)]
        if len(kept) >= count:
            return kept[:count]
        drawn *= 2


def training_data(spec: RunSpec, split: Split) -> tuple[list[Example], int, int]:
    """The run's training commands, how many aliased rows were dropped, how many are synthetic.

    Aliased rows (the one ``West 3``) are left out: mapped to ``Left 3`` it would put a
    held-out pair of the unseen split into training.
    """
    import torch

    train = [example for example in split.train if example.aliased_from is None]
    dropped = len(split.train) - len(train)
    size = spec.train_size
    if size is None and spec.train_fraction is not None:
        size = round(spec.train_fraction * len(train))
    if size is not None:
        # the subset depends on the split only, so every seed sees the same examples
        generator = torch.Generator().manual_seed(SUBSET_SEED)
        order = torch.randperm(len(train), generator=generator)
        train = [train[i] for i in order[:size].tolist()]
    synthetic = synthetic_examples(spec.synthetic, split)
    return train + synthetic, dropped, len(synthetic)


@dataclass(frozen=True)
class JobData:
    """What jobs read: the splits by name, and where they came from (for the models' metrics)."""

    splits: Mapping[str, Split]
    source: str = ""


def execute_job(job: Job, split: Split, source: str = "") -> list[RunOutput]:
    """Train and evaluate every run of a job; no file is read or written here.

    ``source`` (the data directory) is only written into each model's metrics.

    An interrupted training is not finished: it raises ``KeyboardInterrupt`` and returns
    nothing, so no run of the job is recorded and a rerun trains it again.
    """
    import torch

    from draggn.models.config import config_for_action_text
    from draggn.models.evaluation import evaluate_split
    from draggn.models.training import TrainingConfig, train_models

    torch.set_num_threads(1)
    first = job.runs[0]
    train, dropped, synthetic = training_data(first, split)
    started = time.perf_counter()
    arch = Architecture(first.arch)
    what = f"{source} {split.name} train ({len(train)} examples)".lstrip()
    models = train_models(
        arch, train, seeds=[run.seed for run in job.runs], epochs=first.epochs,
        config=config_for_action_text(arch, first.action_text),
        training=TrainingConfig(learning_rate=first.learning_rate, stack_seeds=job.stacked),
        progress=False,
        description=what if not synthetic else f"{what}, {synthetic} of them synthetic",
    )  # fmt: skip
    if any(model.metrics.get("interrupted") for model in models):
        raise KeyboardInterrupt
    seconds = time.perf_counter() - started
    outputs = []
    for run, model in zip(job.runs, models, strict=True):
        report = evaluate_split(model, split)
        result: dict[str, Any] = {
            "spec": run.to_json(),
            "train_examples": len(train),
            "dropped_aliased_rows": dropped,
            "seconds": seconds,
            "ensemble_size": len(job.runs),
            "columns": {name: score.to_json() for name, score in report.columns.items()},
            "history": [
                {key: epoch[key] for key in ("epoch", "loss", "train_accuracy") if key in epoch}
                for epoch in model.metrics.get("epochs", [])
            ],
        }
        if synthetic:
            result["synthetic_examples"] = synthetic
        outputs.append(RunOutput(run, result, model))
    return outputs


# -- where runs live, resuming -------------------------------------------------------------

#: a run's folder relative to the output folder
Layout = Callable[[RunSpec], PurePosixPath]


def sweep_layout(spec: RunSpec) -> PurePosixPath:
    """``runs/<arch>/<split>/<text>/<data>/seed<N>``: every axis of the grid has its level."""
    return PurePosixPath(
        "runs", spec.arch, spec.split, spec.action_text, spec.data_label, f"seed{spec.seed}"
    )


def record(output: RunOutput, run_dir: Path) -> None:
    """Save the model, then the result: a ``result.json`` only ever stands beside its model."""
    output.model.save(run_dir / "model")
    write_text_atomic(run_dir / "result.json", json.dumps(output.result, indent=2) + "\n")


def load_result(spec: RunSpec, run_dir: Path) -> dict[str, Any] | None:
    """The finished result of ``spec`` in ``run_dir``; None if missing, unreadable or stale."""
    path = run_dir / "result.json"
    if not path.is_file():
        return None
    try:
        result = parse_json(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        return None  # unreadable: treat as unfinished and train again
    if not isinstance(result, dict) or result.get("spec") != spec.to_json():
        return None  # another run's settings: train this one again
    return result


class Backend(Protocol):
    """Runs jobs and reports each finished one to ``finished`` in the calling thread."""

    def describe(self) -> str: ...

    def run(
        self,
        jobs: Sequence[Job],
        data: JobData,
        finished: Callable[[Job, list[RunOutput]], None],
    ) -> None: ...


class SweepInterrupted(KeyboardInterrupt):
    """Ctrl-C during a sweep: every run finished so far is on disk, the rest is not."""

    def __init__(self, finished: int, total: int) -> None:
        super().__init__(f"{finished} of {total} runs finished")
        self.finished = finished
        self.total = total


def _check_layout(specs: Sequence[RunSpec], layout: Layout) -> None:
    """Two runs of one sweep must not share a folder (each would overwrite the other)."""
    seen: dict[PurePosixPath, RunSpec] = {}
    for spec in specs:
        other = seen.setdefault(layout(spec), spec)
        if other != spec:
            raise DataError(
                f"two runs of this sweep would share {layout(spec)} ({other} and {spec}); "
                "sweep them into separate output folders"
            )


def run_specs(
    specs: Sequence[RunSpec],
    data_dir: str | os.PathLike[str],
    out: Path,
    *,
    backend: Backend,
    layout: Layout = sweep_layout,
    progress: bool = True,
    log: Callable[[str], None] | None = None,
    stack_seeds: bool = True,
) -> dict[RunSpec, dict[str, Any]]:
    """Run every spec not finished in ``out`` on ``backend``; every spec's result, in order."""
    splits = {
        name: load_split(data_dir, name) for name in SPLITS if any(s.split == name for s in specs)
    }
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise DataError(f"{out}: cannot create the output directory: {error}") from None
    _check_layout(specs, layout)
    results = {spec: load_result(spec, out / layout(spec)) for spec in specs}
    todo = plan_jobs([spec for spec in specs if results[spec] is None], stack_seeds)
    missing = sum(len(job.runs) for job in todo)
    if log:
        log(
            f"{len(specs) - missing} of {len(specs)} runs already finished; {missing} to go "
            f"in {len(todo)} job(s), {backend.describe()}"
        )
    bar = tqdm(total=missing, desc="runs", unit="run", file=sys.stderr, disable=not progress)

    def finished(job: Job, outputs: list[RunOutput]) -> None:
        for output in outputs:
            record(output, out / layout(output.spec))
            results[output.spec] = output.result
        bar.update(len(outputs))

    try:
        backend.run(todo, JobData(splits, str(data_dir)), finished)
    except KeyboardInterrupt:
        done = sum(result is not None for result in results.values())
        raise SweepInterrupted(done, len(specs)) from None
    finally:
        bar.close()
    return {spec: result for spec, result in results.items() if result is not None}


# -- the report ----------------------------------------------------------------------------

#: per split, the test columns in the order the tables show them
SPLIT_COLUMNS = {"standard": ("action", "goal"), "unseen": ("unseen", "unseen_goal")}


def mean_std(values: Sequence[float]) -> dict[str, float]:
    """Mean and sample standard deviation (n - 1; 0 for a single value)."""
    mean = sum(values) / len(values)
    var = sum((v - mean) ** 2 for v in values) / (len(values) - 1) if len(values) > 1 else 0.0
    return {"mean": mean, "std": math.sqrt(var), "n": len(values)}


def run_row(spec: RunSpec, result: dict[str, Any], layout: Layout) -> dict[str, Any]:
    """One run as a table row: accuracies in percent, ``overall`` weighted by test counts."""
    columns = result["columns"]
    correct = sum(column["correct"] for column in columns.values())
    total = sum(column["total"] for column in columns.values())
    return {
        **asdict(spec),
        "data": spec.data_label,
        "directory": str(layout(spec)),
        "train_commands": result["train_examples"],
        "synthetic_commands": result.get("synthetic_examples", 0),
        "seconds": result["seconds"],
        "accuracy": {
            **{name: 100.0 * column["accuracy"] for name, column in columns.items()},
            "overall": 100.0 * correct / total if total else 0.0,
        },
        "test_counts": {name: column["total"] for name, column in columns.items()},
        "loss": [epoch["loss"] for epoch in result.get("history", [])],
    }


@dataclass
class _Group:
    rows: list[dict[str, Any]] = field(default_factory=list)


def group_key(row: Mapping[str, Any]) -> tuple[Any, ...]:
    """Runs that differ only in seed: one line of the table, one point of the figure."""
    return tuple(row[name] for name in ("arch", "split", "action_text", "data", "epochs",
                                        "learning_rate"))  # fmt: skip


def summarise_groups(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Mean ± std over seeds per group, in the rows' order."""
    groups: dict[tuple[Any, ...], _Group] = {}
    for row in rows:
        groups.setdefault(group_key(row), _Group()).rows.append(row)
    summary = []
    for group in groups.values():
        first = group.rows[0]
        names = list(first["accuracy"])
        losses = [row["loss"] for row in group.rows if row["loss"]]
        epochs = min((len(loss) for loss in losses), default=0)
        summary.append(
            {
                **{k: first[k] for k in ("arch", "split", "action_text", "data", "epochs")},
                "learning_rate": first["learning_rate"],
                "synthetic_commands": first["synthetic_commands"],
                "train_commands": first["train_commands"],
                "seeds": [row["seed"] for row in group.rows],
                "accuracy": {
                    name: mean_std([row["accuracy"][name] for row in group.rows]) for name in names
                },
                "loss": [mean_std([loss[epoch] for loss in losses]) for epoch in range(epochs)],
            }
        )
    return summary


def summarise_sweep(
    results: Mapping[RunSpec, dict[str, Any]], layout: Layout = sweep_layout
) -> dict[str, Any]:
    """Every finished run and the per-group statistics, as ``sweep.json`` holds them."""
    rows = [run_row(spec, result, layout) for spec, result in results.items()]
    return {"format": "draggn-sweep", "version": 1, "runs": rows, "groups": summarise_groups(rows)}


def _cell(stats: Mapping[str, float] | None) -> str:
    return "—" if not stats else f"{stats['mean']:.1f} ± {stats['std']:.1f}"


def render_sweep_markdown(summary: Mapping[str, Any]) -> str:
    """One table per split: mean ± sample std over seeds of each test column (%)."""
    lines = [
        "# Sweep",
        "",
        "Exact-match accuracy (%), mean ± sample std over seeds. `overall` is the split's test",
        "sets together (weighted by their counts). Data: `all` the whole real train split,",
        "`fX` a fraction X of it, `nN` N of its examples, `+sM` M synthetic commands added;",
        "`commands` is the number of training commands a run saw.",
    ]
    groups = summary["groups"]
    for split in SPLITS:
        chosen = [g for g in groups if g["split"] == split]
        if not chosen:
            continue
        columns = [*SPLIT_COLUMNS[split], "overall"]
        lines += [
            "",
            f"## {split} split",
            "",
            "| model | text | data | commands | " + " | ".join(columns) + " | seeds |",
            "|---|---|---|---|" + "---|" * len(columns) + "---|",
        ]
        for group in chosen:
            cells = [_cell(group["accuracy"].get(column)) for column in columns]
            seeds = ",".join(map(str, group["seeds"]))
            lines.append(
                f"| {group['arch']} | {group['action_text']} | {group['data']} | "
                f"{group['train_commands']} | " + " | ".join(cells) + f" | {seeds} |"
            )
    lines += ["", "Per-run values: sweep.json. Figures: data_efficiency.png, learning_curves.png."]
    return "\n".join(lines) + "\n"


def _series_label(group: Mapping[str, Any], varying: set[str]) -> str:
    """The architecture, plus whatever else varies between lines of one panel."""
    parts = [group["arch"]]
    if "action_text" in varying:
        parts.append(group["action_text"])
    if "synthetic_commands" in varying:
        parts.append(f"+{group['synthetic_commands']} synthetic")
    if "epochs" in varying:
        parts.append(f"{group['epochs']} epochs")
    return ", ".join(parts)


def _series(groups: Sequence[Mapping[str, Any]]) -> dict[str, list[Mapping[str, Any]]]:
    """Groups of one split as lines: same label, points sorted by training commands."""
    varying = {
        name
        for name in ("action_text", "synthetic_commands", "epochs")
        if len({g[name] for g in groups}) > 1
    }
    lines: dict[str, list[Mapping[str, Any]]] = {}
    for group in groups:
        lines.setdefault(_series_label(group, varying), []).append(group)
    return {k: sorted(v, key=lambda g: g["train_commands"]) for k, v in lines.items()}


def plot_data_efficiency(summary: Mapping[str, Any], path: Path) -> None:
    """Per split and test column: accuracy against training commands, mean ± std bands."""
    plt = pyplot_agg()
    splits = [s for s in SPLITS if any(g["split"] == s for g in summary["groups"])]
    figure, axes = plt.subplots(
        len(splits), 3, figsize=(13, 3.8 * len(splits)), squeeze=False, sharey=True
    )
    for row, split in enumerate(splits):
        groups = [g for g in summary["groups"] if g["split"] == split]
        for column, name in enumerate([*SPLIT_COLUMNS[split], "overall"]):
            axis = axes[row][column]
            for label, points in _series(groups).items():
                x = [p["train_commands"] for p in points]
                mean = [p["accuracy"][name]["mean"] for p in points]
                std = [p["accuracy"][name]["std"] for p in points]
                axis.errorbar(x, mean, yerr=std, marker="o", capsize=3, label=label)
                low = [m - s for m, s in zip(mean, std, strict=True)]
                high = [m + s for m, s in zip(mean, std, strict=True)]
                axis.fill_between(x, low, high, alpha=0.15)
            _command_ticks(axis, sorted({g["train_commands"] for g in groups}))
            axis.set_title(f"{split}: {name}")
            axis.set_xlabel("training commands")
            axis.set_ylim(0, 100)
            axis.grid(alpha=0.3)
        axes[row][0].set_ylabel("exact-match accuracy (%)")
    axes[0][-1].legend(loc="lower right", fontsize=8)
    figure.suptitle("Data efficiency: mean ± std over seeds")
    figure.tight_layout()
    save_figure(figure, path)


def _command_ticks(axis: Any, counts: Sequence[int]) -> None:
    """A log axis ticked at the sweep's own training-set sizes, written as plain numbers."""
    axis.set_xscale("log")
    axis.minorticks_off()
    axis.set_xticks(list(counts))
    axis.set_xticklabels([str(count) for count in counts], rotation=45, fontsize=8)


def plot_learning_curves(summary: Mapping[str, Any], path: Path) -> None:
    """Training loss per epoch, one panel per split and training data, mean ± std bands."""
    plt = pyplot_agg()
    panels: dict[tuple[str, str, str], list[Mapping[str, Any]]] = {}
    for group in summary["groups"]:
        if group["loss"]:
            key = (group["split"], group["action_text"], group["data"])
            panels.setdefault(key, []).append(group)
    columns = min(4, max(len(panels), 1))
    rows = max(1, math.ceil(len(panels) / columns))
    figure, axes = plt.subplots(
        rows, columns, figsize=(3.6 * columns, 3.0 * rows), squeeze=False, sharey=True
    )
    order = sorted(panels.items(), key=lambda item: (item[0][:2], item[1][0]["train_commands"]))
    for index, ((split, text, data), groups) in enumerate(order):
        axis = axes[index // columns][index % columns]
        for group in groups:
            epochs = range(1, len(group["loss"]) + 1)
            mean = [s["mean"] for s in group["loss"]]
            std = [s["std"] for s in group["loss"]]
            axis.plot(epochs, mean, label=group["arch"])
            low = [m - s for m, s in zip(mean, std, strict=True)]
            high = [m + s for m, s in zip(mean, std, strict=True)]
            axis.fill_between(epochs, low, high, alpha=0.2)
        axis.set_title(f"{split}, {text}, {data}", fontsize=9)
        axis.set_xlabel("epoch")
        axis.set_yscale("log")
        axis.grid(alpha=0.3)
        axis.legend(fontsize=7)
    for index in range(len(panels), rows * columns):
        axes[index // columns][index % columns].axis("off")
    axes[0][0].set_ylabel("training loss")
    figure.suptitle("Learning curves: training loss, mean ± std over seeds")
    figure.tight_layout()
    save_figure(figure, path)


def write_sweep_report(
    results: Mapping[RunSpec, dict[str, Any]],
    out: Path,
    *,
    layout: Layout = sweep_layout,
    extra: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """Write sweep.json, sweep.md and the two figures; the summary written."""
    summary = {**summarise_sweep(results, layout), **(extra or {})}
    write_text_atomic(out / "sweep.json", json.dumps(summary, indent=2) + "\n")
    write_text_atomic(out / "sweep.md", render_sweep_markdown(summary))
    if summary["groups"]:
        plot_data_efficiency(summary, out / "data_efficiency.png")
        plot_learning_curves(summary, out / "learning_curves.png")
    return summary


def sweep(
    data_dir: str | os.PathLike[str],
    out: str | os.PathLike[str],
    grids: Sequence[Grid],
    *,
    backend: Backend,
    preset: str = "custom",
    progress: bool = True,
    log: Callable[[str], None] | None = None,
    stack_seeds: bool = True,
) -> dict[str, Any]:
    """Run (or resume) every grid's runs and write the report; the summary.

    ``stack_seeds`` trains the seeds of a setting together (see :class:`Job`); off, each run
    is a task of its own on the plain path.
    """
    if not grids:
        raise DataError("a sweep needs at least one grid")
    out_dir = Path(out)
    specs = plan_specs(grids)
    started = time.perf_counter()
    results = run_specs(
        specs, data_dir, out_dir, backend=backend, progress=progress, log=log,
        stack_seeds=stack_seeds,
    )  # fmt: skip
    extra = {
        "preset": preset,
        "grids": [grid.to_json() for grid in grids],
        "backend": backend.describe(),
        "stack_seeds": stack_seeds,
        "seconds_this_invocation": time.perf_counter() - started,
    }
    return write_sweep_report(results, out_dir, extra=extra)


def numbers_of(summary: Mapping[str, Any]) -> list[tuple[Any, ...]]:
    """Every run's identity and accuracies, for comparing two sweeps number by number."""
    identity = [item.name for item in fields(RunSpec)]
    rows = [
        (*(row[name] for name in identity), tuple(sorted(row["accuracy"].items())))
        for row in summary["runs"]
    ]
    return sorted(rows, key=repr)
