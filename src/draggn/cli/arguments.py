"""Argument types for argparse: numbers with bounds, with messages that say what is allowed.

``type=positive_int`` makes ``--n 0`` fail as ``argument --n: must be at least 1, got 0``
instead of a traceback somewhere deeper.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

from draggn.world.io import MAX_CELLS, MAX_OBJECTS, LayoutLimits


def int_within(low: int, high: int | None = None, unit: str = "") -> Callable[[str], int]:
    """A parser of whole numbers from ``low`` to ``high`` (inclusive; no upper bound if None)."""
    suffix = f" {unit}" if unit else ""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
        if value < low:
            raise argparse.ArgumentTypeError(f"must be at least {low}{suffix}, got {value}")
        if high is not None and value > high:
            raise argparse.ArgumentTypeError(f"must be at most {high}{suffix}, got {value}")
        return value

    return parse


def float_within(
    low: float, high: float | None = None, *, low_inclusive: bool = True
) -> Callable[[str], float]:
    """A parser of numbers in ``[low, high]`` (or ``(low, high]`` with ``low_inclusive=False``)."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
        too_low = value < low if low_inclusive else value <= low
        if too_low or (high is not None and value > high) or value != value:
            bound = f"[{low}, {high}]" if high is not None else f"above {low}"
            if not low_inclusive and high is not None:
                bound = f"({low}, {high}]"
            raise argparse.ArgumentTypeError(f"must be within {bound}, got {text}")
        return value

    return parse


positive_int = int_within(1)
non_negative_int = int_within(0)
probability = float_within(0.0, 1.0)
positive_float = float_within(0.0, low_inclusive=False)


def add_layout_flag(
    parser: argparse.ArgumentParser,
    help: str = "a built-in world (classic, the default, or four-rooms) or a layout JSON file",
) -> None:
    """``--layout classic|four-rooms|PATH``, the same on every command that acts in a world,
    with the size limits that layout must keep (:func:`add_limit_flags`)."""
    parser.add_argument("--layout", default="classic", metavar="classic|four-rooms|PATH", help=help)
    add_limit_flags(parser)


def add_limit_flags(parser: argparse.ArgumentParser) -> None:
    """``--max-cells`` and ``--max-objects``: the layout size limits, raised on purpose only."""
    parser.add_argument(
        "--max-cells",
        type=positive_int,
        default=MAX_CELLS,
        metavar="N",
        help=f"refuse layouts of more than N grid cells, width x height ({MAX_CELLS})",
    )
    parser.add_argument(
        "--max-objects",
        type=positive_int,
        default=MAX_OBJECTS,
        metavar="N",
        help=f"refuse layouts of more than N rooms, doors and blocks together ({MAX_OBJECTS})",
    )


def layout_limits(args: argparse.Namespace) -> LayoutLimits:
    """The limits :func:`add_limit_flags` parsed into ``args``."""
    return LayoutLimits(max_cells=args.max_cells, max_objects=args.max_objects)
