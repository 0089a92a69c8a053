"""``draggn sweep``: a grid of trained models on the process pool or Ray, resumable, reported.

- ``draggn sweep --data DIR --out DIR`` runs the default preset, ``data-efficiency``: the
  paper's three architectures x 4 fractions of the real standard train split x seeds 0, 1, 2.
- ``--preset table3`` is ``draggn reproduce`` (same runs, folders, tables and numbers), plus
  the sweep's own report.
- Axes: ``--archs``, ``--splits``, ``--seeds``, ``--fractions`` (of the real train split),
  ``--synthetic`` (synthetic commands added; with ``--fractions 0`` synthetic only),
  ``--action-text words,characters``; flags given replace the preset's value of that axis.
- Backend: ``--jobs N`` local processes (default 1), ``--ray`` a local Ray of ``--jobs`` CPUs
  (default all), ``--ray ADDRESS`` a Ray cluster (``auto``, ``HOST:6379``, ``ray://HOST:10001``).

Ctrl-C stops the sweep: every run finished so far is on disk, and the same command resumes.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from typing import Any

from draggn.cli.output import add_json_flag, print_json
from draggn.errors import DataError
from draggn.models.backends import DEFAULT_RAY_RETRIES, ProcessPoolBackend, RayBackend
from draggn.models.config import ACTION_TEXT_CHARACTERS, ACTION_TEXTS, Architecture
from draggn.models.reproduce import DEFAULT_CURVE_SIZES, reproduce
from draggn.models.sweep import (
    Backend,
    Grid,
    SweepInterrupted,
    data_efficiency_grid,
    data_points,
    render_sweep_markdown,
    sweep,
)
from draggn.models.table3 import PAPER_ARCHITECTURES, render_markdown
from draggn.models.training import RELEASED_CODE_LEARNING_RATE

PRESETS = ("data-efficiency", "table3")
#: axes that the table3 preset fixes (it is the paper's table, not a grid of choice)
_TABLE3_FIXED = ("splits", "fractions", "synthetic")  # and stacking: reproduce stacks seeds


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "sweep",
        help="train a grid of models (architecture x split x seed x data x text reading)",
        description="Train and evaluate a grid of models on local processes or Ray; "
        "resumable from --out. Flags given replace the preset's value of that axis.",
    )
    parser.add_argument("--data", required=True, metavar="DIR")
    parser.add_argument("--out", required=True, metavar="DIR")
    parser.add_argument(
        "--preset", choices=PRESETS, default="data-efficiency",
        help="data-efficiency (default): 3 architectures x fractions 0.125,0.25,0.5,1 x "
        "seeds 0,1,2, standard split; table3: what draggn reproduce runs",
    )  # fmt: skip
    parser.add_argument("--archs", help="comma-separated architectures (default the paper's)")
    parser.add_argument("--splits", help="comma-separated splits: standard,unseen")
    parser.add_argument("--seeds", help="comma-separated seeds (default 0,1,2)")
    parser.add_argument(
        "--fractions", help="fractions of the real train split, e.g. 0.125,0.25,0.5,1 (0: none)"
    )
    parser.add_argument(
        "--synthetic", help="synthetic commands added to each fraction, e.g. 0,2000 (default 0)"
    )
    parser.add_argument(
        "--curve-sizes",
        help="table3 only: learning-curve sizes (default 400,800,1600; empty for none)",
    )
    parser.add_argument(
        "--action-text",
        help=f"comma-separated readings of action commands: {', '.join(ACTION_TEXTS)} "
        "(default characters, as the released code read them)",
    )
    parser.add_argument("--epochs", type=int, default=125, help="training epochs (default 125)")
    parser.add_argument(
        "--learning-rate", type=float, default=RELEASED_CODE_LEARNING_RATE,
        help="Adam's learning rate (default 1e-3, the released code's; the paper states 1e-4)",
    )  # fmt: skip
    parser.add_argument(
        "--jobs", type=int, default=None,
        help="parallel training processes (default 1), or CPUs of a local Ray (default all)",
    )  # fmt: skip
    parser.add_argument(
        "--ray", nargs="?", const="local", default=None, metavar="ADDRESS",
        help="run on Ray: alone, a local Ray of --jobs CPUs; with an address (auto, "
        "HOST:6379, ray://HOST:10001), that cluster (needs draggn[ray])",
    )  # fmt: skip
    parser.add_argument(
        "--ray-retries", type=int, default=DEFAULT_RAY_RETRIES,
        help=f"times a Ray task is retried after its worker died (default {DEFAULT_RAY_RETRIES})",
    )  # fmt: skip
    parser.add_argument(
        "--no-stack-seeds", dest="stack_seeds", action="store_false",
        help="train every run alone on the plain path, one task each (most tasks for a "
        "cluster); by default the seeds of a setting train as one batched network, as "
        "draggn reproduce does (equal to float precision)",
    )  # fmt: skip
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    add_json_flag(parser)
    parser.set_defaults(handler=run_sweep)


def run_sweep(args: argparse.Namespace) -> int:
    backend = backend_of(args)
    log = None if args.json else _log
    try:
        if args.preset == "table3":
            summary = _table3(args, backend, log)
        else:
            summary = sweep(
                args.data, args.out, [grid_of(args)], backend=backend, preset=args.preset,
                progress=not args.quiet, log=log, stack_seeds=args.stack_seeds,
            )  # fmt: skip
    except SweepInterrupted as interrupted:
        print(
            f"interrupted: {interrupted.finished} of {interrupted.total} runs are finished and "
            f"kept in {args.out}; run the same command again to resume",
            file=sys.stderr,
        )
        return 130
    if args.json:
        print_json(summary)
        return 0
    if args.preset == "table3":
        print(render_markdown(summary), end="")
        files = "table3.md, table3.json, table3.png, learning_curve.png, sweep.md, sweep.json"
    else:
        print(render_sweep_markdown(summary), end="")
        files = "sweep.md, sweep.json"
    print(
        f"\nwrote {args.out}/{files}, data_efficiency.png, learning_curves.png "
        f"({summary['seconds_this_invocation']:.0f}s)"
    )
    return 0


def _log(message: str) -> None:
    print(message, file=sys.stderr)


def backend_of(args: argparse.Namespace) -> Backend:
    if args.jobs is not None and args.jobs < 1:
        raise DataError(f"--jobs must be at least 1, got {args.jobs}")
    if args.ray is None:
        return ProcessPoolBackend(args.jobs or 1)
    if args.ray_retries < 0:
        raise DataError(f"--ray-retries must be at least 0, got {args.ray_retries}")
    address = None if args.ray == "local" else args.ray
    return RayBackend(address, args.jobs, args.ray_retries)


def grid_of(args: argparse.Namespace) -> Grid:
    """The preset's grid with every axis given on the command line replaced."""
    if args.curve_sizes is not None:
        raise DataError("--curve-sizes goes with --preset table3")
    changes: dict[str, Any] = {"epochs": args.epochs, "learning_rate": args.learning_rate}
    if args.archs is not None:
        changes["archs"] = tuple(_archs(args.archs))
    if args.splits is not None:
        changes["splits"] = tuple(_words(args.splits, "--splits"))
    if args.seeds is not None:
        changes["seeds"] = tuple(_numbers(args.seeds, "--seeds", int))
    if args.action_text is not None:
        changes["action_texts"] = tuple(_words(args.action_text, "--action-text"))
    if args.fractions is not None or args.synthetic is not None:
        fractions = _numbers(args.fractions or "1", "--fractions", float)
        synthetic = _numbers(args.synthetic or "0", "--synthetic", int)
        changes["data"] = tuple(data_points(fractions, synthetic))
    return replace(data_efficiency_grid(), **changes)


def _table3(args: argparse.Namespace, backend: Backend, log: Any) -> dict[str, Any]:
    fixed = [name for name in _TABLE3_FIXED if getattr(args, name) is not None]
    if not args.stack_seeds:
        fixed.append("no-stack-seeds")
    if fixed:
        flags = ", ".join(f"--{name}" for name in fixed)
        raise DataError(f"--preset table3 fixes the splits, data and stacking; drop {flags}")
    texts = _words(args.action_text or ACTION_TEXT_CHARACTERS, "--action-text")
    if len(texts) != 1:
        raise DataError("--preset table3 takes one --action-text reading")
    sizes = DEFAULT_CURVE_SIZES if args.curve_sizes is None else args.curve_sizes
    if args.epochs < 1:
        raise DataError(f"--epochs must be at least 1, got {args.epochs}")
    if not args.learning_rate > 0:
        raise DataError(f"--learning-rate must be positive, got {args.learning_rate}")
    return reproduce(
        args.data, args.out,
        seeds=_numbers(args.seeds or "0,1,2", "--seeds", int),
        jobs=args.jobs or 1, epochs=args.epochs, learning_rate=args.learning_rate,
        curve_sizes=_numbers(sizes, "--curve-sizes", int) if isinstance(sizes, str) else sizes,
        progress=not args.quiet, log=log, action_text=texts[0],
        archs=_archs(args.archs) if args.archs else PAPER_ARCHITECTURES,
        backend=backend, sweep_report=True,
    )  # fmt: skip


def _words(text: str, option: str) -> list[str]:
    words = [part.strip() for part in text.split(",") if part.strip()]
    if not words:
        raise DataError(f"{option} needs at least one value, got {text!r}")
    return words


def _numbers(text: str, option: str, kind: type[int] | type[float]) -> list[Any]:
    try:
        return [kind(part) for part in text.split(",") if part.strip()]
    except ValueError:
        what = "integers" if kind is int else "numbers"
        raise DataError(f"{option} must be comma-separated {what}, got {text!r}") from None


def _archs(text: str) -> list[Architecture]:
    return [Architecture.parse(part) for part in _words(text, "--archs")]
