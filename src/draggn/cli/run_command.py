"""``draggn run "TEXT"``: understand a command, plan, execute, and show what happened."""

from __future__ import annotations

import argparse

from draggn.cli.arguments import add_layout_flag, layout_limits
from draggn.cli.output import add_json_flag, print_json, print_text
from draggn.errors import DraggnError
from draggn.planning.execute import Disturbance


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "run",
        help="ground a command in plain English and execute it",
        description=(
            "Ground TEXT to callable units, plan goal units, execute everything in the world "
            "and print the interpretation, the actions and the final world. Without --model "
            "the embedded default model is used (trained on first use, then cached)."
        ),
    )
    parser.add_argument("text", help='the command, e.g. "take the basket to the green room"')
    parser.add_argument("--model", metavar="DIR", help="a model directory (draggn train --out)")
    add_layout_flag(parser)
    parser.add_argument("--gif", metavar="OUT", help="write an animated GIF of the execution")
    parser.add_argument(
        "--disturb",
        action="append",
        default=[],
        metavar="STEP:BLOCK:X,Y",
        help="move BLOCK to (X, Y) before action number STEP (0-based), like a gust of wind; "
        "repeatable",
    )
    parser.add_argument(
        "--quiet", action="store_true", help="no progress bar when the default model trains"
    )
    add_json_flag(parser)
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    # imported here so that `draggn --help` and the other commands never pay for torch
    from draggn.pipeline import Predictor, describe_result
    from draggn.world.io import load_world

    state = load_world(args.layout, layout_limits(args))
    predictor = Predictor.load(args.model, progress=not (args.quiet or args.json))
    result = predictor.run(args.text, state, disturbances=parse_disturbances(args.disturb))
    if args.gif:
        result.save_gif(args.gif)
    if args.json:
        print_json(result.to_dict())
    else:
        print_text(describe_result(result))
    return 0 if result.success else 1


def parse_disturbances(specs: list[str]) -> list[Disturbance]:
    """Read ``--disturb STEP:BLOCK:X,Y`` options."""
    disturbances = []
    for spec in specs:
        try:
            step_text, block, cell_text = spec.split(":")
            x_text, y_text = cell_text.split(",")
            disturbances.append(Disturbance(int(step_text), block, (int(x_text), int(y_text))))
        except ValueError:
            raise DraggnError(
                f"--disturb {spec!r}: expected STEP:BLOCK:X,Y, e.g. 6:block0:6,1"
            ) from None
    return disturbances
