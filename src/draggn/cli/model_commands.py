"""Model commands: train a grounding model, evaluate one, reproduce the paper's Table 3.

- ``draggn train --arch A (--data DIR --split S | --synthetic N) [--seed N] --out MODEL_DIR``
  (``--epochs``, ``--learning-rate``, ``--validation FRACTION``, ``--patience``,
  ``--normalize-numbers``, ``--stack-seeds``, ``--quiet``). Defaults are the reproduction's
  recipe (:data:`TRAIN_RECIPE`); training rows whose label was read through an alias are
  left out, with a message. Ctrl-C stops training and exits with 130, keeping the last
  completed epoch: saved to MODEL_DIR if that holds no model yet, else beside it in
  ``MODEL_DIR.interrupted`` (an existing model is never replaced by an unfinished one);
  interrupted before the first epoch completed, nothing is saved.
- ``draggn evaluate [--model MODEL_DIR] (--data DIR --split S | --file FILE) [--execute]
  [--layout L] [--json]``; without ``--model`` the embedded default model.
- ``draggn reproduce --data DIR [--seeds 0,1,2] [--archs A,B] [--jobs N] [--epochs 125]
  --out DIR``; ``--archs`` defaults to the paper's three (``h-draggn`` has no paper numbers).
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

from draggn.cli.arguments import add_layout_flag, layout_limits
from draggn.cli.output import add_json_flag, print_json
from draggn.errors import DataError
from draggn.language.readers import SPLIT_NAMES, Example, load_split, read_tsv
from draggn.language.synth import generate_corpus
from draggn.models import (
    Architecture,
    ColumnScore,
    EvaluationReport,
    GroundingModel,
    TrainingConfig,
    evaluate,
    evaluate_split,
    load_model,
    train_model,
)
from draggn.models.calibration import plot_reliability
from draggn.models.config import (
    ACTION_TEXT_CHARACTERS,
    ACTION_TEXT_WORDS,
    ACTION_TEXTS,
    config_for_action_text,
)
from draggn.models.evaluation import split_test_sets
from draggn.models.reproduce import DEFAULT_CURVE_SIZES, reproduce
from draggn.models.storage import holds_model
from draggn.models.table3 import PAPER_ARCHITECTURES, render_markdown
from draggn.models.training import (
    PAPER_LEARNING_RATE,
    RELEASED_CODE_LEARNING_RATE,
    drop_aliased_rows,
)
from draggn.world import State, load_world
from draggn.world.io import LayoutLimits

if TYPE_CHECKING:
    from draggn.pipeline.success import ExecutionReport

#: how many missed executions --failure-gifs draws
MAX_FAILURE_GIFS = 20
#: how many wrong commands the human-readable evaluation lists
SHOWN_ERRORS = 10


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    _register_train(subparsers)
    _register_evaluate(subparsers)
    _register_reproduce(subparsers)


def _add_optimiser_flags(
    parser: argparse.ArgumentParser, learning_rate: float, rate_note: str
) -> None:
    """``--epochs`` and ``--learning-rate``, shared by train and reproduce (defaults differ)."""
    parser.add_argument("--epochs", type=int, default=TrainingConfig.epochs)
    parser.add_argument(
        "--learning-rate", type=float, default=learning_rate,
        help=f"Adam learning rate ({rate_note})",
    )  # fmt: skip


def _add_action_text_flag(parser: argparse.ArgumentParser, default: str) -> None:
    """``--action-text``, shared by train and reproduce (defaults differ)."""
    parser.add_argument(
        "--action-text", choices=ACTION_TEXTS, default=default,
        help=(
            f"read action-oriented commands as words, or as characters as the authors' "
            f"released code did (such a model grounds only split test sets; default {default})"
        ),
    )  # fmt: skip


# -- train ---------------------------------------------------------------------------------


#: what ``draggn train --help`` says about its defaults
TRAIN_RECIPE = (
    "Defaults are the recipe draggn reproduce trains with: 125 epochs, batch 16, Adam at "
    "learning rate 1e-3 (the rate of the authors' released code; the paper states 1e-4, "
    "which underfits goal commands in 125 epochs: pass --learning-rate 1e-4 for it), and "
    "training rows whose label was read through an alias are left out (the one 'West 3' "
    "row, read as 'Left 3', would put a held-out pair of the unseen split into training). "
    "Unlike reproduce, action commands are read as words by default, since a model that "
    "reads them as characters grounds only split test sets (draggn run refuses it): pass "
    "--action-text characters for the reproduction's reading."
)


def _register_train(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "train", help="train a grounding model (Single-RNN, J-, I- or H-DRAGGN)",
        description=f"Train one grounding model. {TRAIN_RECIPE}",
    )  # fmt: skip
    parser.add_argument("--arch", required=True, choices=[a.value for a in Architecture])
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--data", metavar="DIR", help="DRAGGN data directory")
    source.add_argument(
        "--synthetic", type=int, metavar="N", help="train on N synthetic commands instead"
    )
    parser.add_argument("--split", choices=SPLIT_NAMES, default="standard")
    parser.add_argument("--seed", type=int, default=0, help="the training seed (default 0)")
    _add_optimiser_flags(
        parser, RELEASED_CODE_LEARNING_RATE,
        f"default {RELEASED_CODE_LEARNING_RATE:g} as draggn reproduce and the authors' released "
        f"code; --learning-rate {PAPER_LEARNING_RATE:g} is the rate the paper states",
    )  # fmt: skip
    parser.add_argument(
        "--validation", type=float, default=0.0, metavar="FRACTION",
        help="hold out this fraction of the training data to pick the best epoch",
    )  # fmt: skip
    parser.add_argument(
        "--patience", type=int, default=None, metavar="EPOCHS",
        help="stop after this many epochs without validation improvement",
    )  # fmt: skip
    parser.add_argument(
        "--normalize-numbers", action="store_true",
        help="read number words and digits alike ('three' = '3')",
    )  # fmt: skip
    _add_action_text_flag(parser, default=ACTION_TEXT_WORDS)
    parser.add_argument(
        "--stack-seeds", action="store_true",
        help="train on the stacked (batched) path instead of the network as written: the "
        "same model to float precision, for Single-RNN, J- and I-DRAGGN",
    )  # fmt: skip
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    parser.add_argument("--out", required=True, metavar="MODEL_DIR")
    add_json_flag(parser)
    parser.set_defaults(handler=_train)


def _train(args: argparse.Namespace) -> int:
    arch = Architecture.parse(args.arch)
    if args.synthetic is not None:
        if args.synthetic < 1:
            raise DataError(f"--synthetic needs a positive count, got {args.synthetic}")
        examples = generate_corpus(args.synthetic, args.seed)
        description = f"synthetic corpus: {args.synthetic} commands, seed {args.seed}"
    else:
        examples = _without_aliased_rows(load_split(args.data, args.split).train)
        description = f"{args.data} {args.split} split, train"
    config = config_for_action_text(arch, args.action_text)
    if args.normalize_numbers:
        config = replace(config, normalize_numbers=True)
    training = TrainingConfig(
        epochs=args.epochs, learning_rate=args.learning_rate,
        validation_fraction=args.validation, patience=args.patience, stack_seeds=args.stack_seeds,
    )  # fmt: skip
    model = train_model(
        arch, examples, seed=args.seed, config=config, training=training,
        progress=not args.quiet, description=description,
    )  # fmt: skip
    metrics = model.metrics
    epochs_done = len(metrics["epochs"])
    if metrics["interrupted"] and epochs_done == 0:
        print(
            f"interrupted before the first epoch completed; nothing saved ({args.out} "
            "left as it was)",
            file=sys.stderr,
        )
        return 130
    target = _checkpoint_target(Path(args.out), interrupted=metrics["interrupted"])
    model.save(target)
    last = metrics["epochs"][-1] if epochs_done else {}
    if args.json:
        print_json(
            {
                "model": str(target),
                "arch": arch.value,
                "epochs": epochs_done,
                "interrupted": metrics["interrupted"],
                "stopped_early": metrics["stopped_early"],
                "seconds": metrics["seconds"],
                "final": last,
                "temperature": model.config.temperature,
            }
        )
    else:
        state = "interrupted" if metrics["interrupted"] else "trained"
        kept = (
            f" ({args.out} holds a model and was left as it was)"
            if target != Path(args.out)
            else ""
        )
        print(
            f"{state} {arch.value} for {epochs_done} epoch(s) in {metrics['seconds']:.1f}s "
            f"on {metrics['data']['train']} examples; saved to {target}{kept}"
        )
        if last:
            print(f"final loss {last['loss']:.4f}, train accuracy {last['train_accuracy']:.3f}")
        if "best_epoch" in metrics:
            print(
                f"best validation accuracy {metrics['best_validation_accuracy']:.3f} "
                f"at epoch {metrics['best_epoch']} (weights of that epoch kept)"
            )
        if "temperature" in metrics:
            temperature = metrics["temperature"]
            print(f"confidence temperature {temperature:.3f}, fitted on the validation split")
    return 130 if metrics["interrupted"] else 0


def _without_aliased_rows(examples: list[Example]) -> list[Example]:
    """The training rows whose label was read as written, saying which were left out.

    An aliased row (``Example.aliased_from``) is one whose label the reader mapped through
    the alias table: the one ``West 3`` training row, read as ``Left 3``, is a pair the
    unseen split holds out of training, so keeping it would let Single-RNN produce an
    "unseen" pair. ``draggn reproduce`` leaves these rows out too.
    """
    kept, dropped = drop_aliased_rows(examples)
    for example in dropped:
        print(
            f"note: left out training row {example.where} (label {example.aliased_from!r} "
            f"read as {example.label!r}): an aliased label may put a held-out pair into "
            "training",
            file=sys.stderr,
        )
    return kept


def _checkpoint_target(out: Path, *, interrupted: bool) -> Path:
    """Where a trained model goes: ``out``, unless the run was interrupted and ``out``
    already holds a model, which an unfinished one must not replace; then the sibling
    ``out.interrupted`` (replaced by the next interrupted run)."""
    if interrupted and holds_model(out):
        return out.with_name(out.name + ".interrupted")
    return out


# -- evaluate ------------------------------------------------------------------------------


def _register_evaluate(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser("evaluate", help="score a model on a split or a file")
    parser.add_argument(
        "--model", metavar="MODEL_DIR", help="the model directory (default: the embedded model)"
    )
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--data", metavar="DIR", help="DRAGGN data directory (with --split)")
    source.add_argument("--file", metavar="FILE", help="a TSV of commands and labels")
    parser.add_argument("--split", choices=SPLIT_NAMES, default=None)
    parser.add_argument(
        "--segments", choices=("rules", "annotated", "none"), default="rules",
        help="how --file commands are cut into steps: the rule-based segmenter (default), "
        "the file's own segment annotation, or not at all",
    )  # fmt: skip
    parser.add_argument(
        "--execute", action="store_true",
        help="also run every command through the whole pipeline in the world and score "
        "execution success (columns executed and label_executed; per test set for a split)",
    )  # fmt: skip
    add_layout_flag(parser, help="the world --execute runs in: classic (default) or a layout file")
    parser.add_argument(
        "--failure-gifs", metavar="DIR",
        help=f"with --execute, write GIFs of the first {MAX_FAILURE_GIFS} runs that missed",
    )  # fmt: skip
    parser.add_argument(
        "--calibration", nargs="?", const="", default=None, metavar="PNG",
        help="also report how well confidence tracks exact-match accuracy (ECE, bins); "
        "with PNG, draw the reliability diagram there",
    )  # fmt: skip
    add_json_flag(parser)
    parser.set_defaults(handler=_evaluate)


def _evaluate(args: argparse.Namespace) -> int:
    if args.failure_gifs and not args.execute:
        raise DataError("--failure-gifs needs --execute")
    model = load_model(args.model) if args.model else _default_model()
    if args.data is not None:
        if args.split is None:
            raise DataError("--data needs --split standard or --split unseen")
        split = load_split(args.data, args.split)
        parts = [(column, examples) for column, examples, _ in split_test_sets(split)]
        report = evaluate_split(model, split)
    else:
        if args.split is not None:
            raise DataError("--split goes with --data, not with --file")
        skipped: list[DataError] = []
        examples = read_tsv(args.file, skipped=skipped)
        for problem in skipped:
            print(f"warning: skipped {problem}", file=sys.stderr)
        if not examples:
            raise DataError(f"{args.file}: no usable commands to evaluate")
        report = _evaluate_file(
            model, examples, args.segments, load_world(args.layout, layout_limits(args))
        )
        parts = [("", examples)]
    executions = _execution(model, parts, args.layout, layout_limits(args)) if args.execute else []
    if args.failure_gifs:
        _write_failure_gifs(executions, Path(args.failure_gifs))
    calibration = args.calibration is not None
    if args.calibration and report.calibration is not None:
        plot_reliability(report.calibration, Path(args.calibration))
    if args.json:
        payload = report.to_json(with_calibration=calibration)
        if executions:
            for execution in executions:
                payload["columns"].update(execution.to_json()["columns"])
            payload["execution_failures"] = [
                failure.to_json() for execution in executions for failure in execution.failures
            ]
        print_json(payload)
    else:
        _print_report(report, calibration)
        if executions:
            _print_execution(executions)
    return 0


def _default_model() -> GroundingModel:
    from draggn.pipeline import Predictor

    return Predictor.default().model


def _execution(
    model: GroundingModel,
    parts: list[tuple[str, list[Example]]],
    layout: str,
    limits: LayoutLimits,
) -> list[ExecutionReport]:
    """Execution success of each named part of the examples (a split's two test sets)."""
    from draggn.pipeline import Predictor, PredictorSettings
    from draggn.pipeline.success import execution_success

    # lenient blocks: the paper's workers called its one block a chair, a basket or a box
    # alike, so a label's block is the world's only block whatever the command calls it
    predictor = Predictor(model, PredictorSettings(lenient_blocks=True))
    world = load_world(layout, limits)
    return [execution_success(predictor, part, world, name=name) for name, part in parts]


def _evaluate_file(
    model: GroundingModel, examples: list[Example], mode: str, state: State
) -> EvaluationReport:
    """Score a file's commands as they are read in ``state`` (the ``--layout`` world)."""
    from draggn.models.understanding import read_command

    if mode == "rules":  # evaluate's default segmenter is the rule-based one
        return evaluate(model, examples, state=state)
    if mode == "none":
        return evaluate(model, examples, segmenter=None, state=state)
    # the segmenter sees each command's read text (normalised, corrected, rooms resolved)
    segments = {
        read_command(model, e.text, state).text: list(e.segments) or [e.text] for e in examples
    }
    return evaluate(model, examples, segmenter=lambda text: segments[text], state=state)


def _print_columns(columns: dict[str, ColumnScore]) -> None:
    width = max(len(name) for name in columns)
    for name, score in columns.items():
        print(f"{name:<{width}}  {100 * score.accuracy:5.1f}%  ({score.correct}/{score.total})")


def _print_report(report: EvaluationReport, calibration: bool) -> None:
    _print_columns(report.columns)
    if calibration and report.calibration is not None:
        print(report.calibration.summary())
    if report.errors:
        print(f"\n{len(report.errors)} wrong; the first {min(SHOWN_ERRORS, len(report.errors))}:")
        for error in report.errors[:SHOWN_ERRORS]:
            print(f"  {error.text!r}\n    expected {error.expected}; predicted {error.predicted}")


def _write_failure_gifs(executions: list[ExecutionReport], directory: Path) -> None:
    runs = [f for execution in executions for f in execution.failures if f.run is not None]
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise DataError(f"{directory}: cannot create the GIF directory: {error.strerror}") from None
    for number, failure in enumerate(runs[:MAX_FAILURE_GIFS], start=1):
        assert failure.run is not None
        path = directory / f"missed-{number:02d}.gif"
        failure.run.save_gif(path)
        print(f"{path}: {failure.text!r}", file=sys.stderr)


def _print_execution(executions: list[ExecutionReport]) -> None:
    print()
    _print_columns({k: v for execution in executions for k, v in execution.columns.items()})
    failures = [failure for execution in executions for failure in execution.failures]
    if failures:
        shown = min(SHOWN_ERRORS, len(failures))
        print(f"\n{len(failures)} not executed as meant; the first {shown}:")
        for failure in failures[:SHOWN_ERRORS]:
            print(f"  {failure.text!r}\n    expected {failure.expected}\n    {failure.happened}")


# -- reproduce -----------------------------------------------------------------------------


def _register_reproduce(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "reproduce", help="train every model x split x seed and write the paper's Table 3"
    )
    parser.add_argument("--data", required=True, metavar="DIR")
    parser.add_argument("--seeds", default="0,1,2", help="comma-separated seeds (default 0,1,2)")
    parser.add_argument(
        "--archs", default=",".join(a.value for a in PAPER_ARCHITECTURES),
        help="comma-separated architectures, the table's rows (default the paper's three; "
        f"allowed: {', '.join(a.value for a in Architecture)})",
    )  # fmt: skip
    parser.add_argument("--jobs", type=int, default=1, help="parallel training processes")
    _add_optimiser_flags(
        parser, RELEASED_CODE_LEARNING_RATE,
        "default 1e-3, the released code's; the paper states 1e-4",
    )  # fmt: skip
    parser.add_argument(
        "--curve-sizes", default=",".join(map(str, DEFAULT_CURVE_SIZES)),
        help="training-set sizes of the learning curve (first seed; empty for none)",
    )  # fmt: skip
    _add_action_text_flag(parser, default=ACTION_TEXT_CHARACTERS)
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    parser.add_argument("--out", required=True, metavar="DIR")
    add_json_flag(parser)
    parser.set_defaults(handler=_reproduce)


def _int_list(text: str, option: str) -> list[int]:
    try:
        return [int(part) for part in text.split(",") if part.strip()]
    except ValueError:
        raise DataError(f"{option} must be comma-separated integers, got {text!r}") from None


def _arch_list(text: str) -> list[Architecture]:
    archs = [Architecture.parse(part) for part in text.split(",") if part.strip()]
    if not archs:
        raise DataError(f"--archs needs at least one architecture, got {text!r}")
    return archs


def _reproduce(args: argparse.Namespace) -> int:
    seeds = _int_list(args.seeds, "--seeds")
    archs = _arch_list(args.archs)
    sizes = _int_list(args.curve_sizes, "--curve-sizes")
    if args.epochs < 1:
        raise DataError(f"--epochs must be at least 1, got {args.epochs}")
    if not args.learning_rate > 0:
        raise DataError(f"--learning-rate must be positive, got {args.learning_rate}")
    summary = reproduce(
        args.data, args.out, seeds=seeds, jobs=args.jobs, epochs=args.epochs,
        learning_rate=args.learning_rate, curve_sizes=sizes, progress=not args.quiet,
        action_text=args.action_text, archs=archs,
        log=None if args.json else lambda m: print(m, file=sys.stderr),
    )  # fmt: skip
    if args.json:
        print_json(summary)
    else:
        print(render_markdown(summary), end="")
        print(
            f"\nwrote {args.out}/table3.md, table3.json, table3.png, learning_curve.png "
            f"({summary['seconds_this_invocation']:.0f}s)"
        )
    return 0
