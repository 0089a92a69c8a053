"""World commands: run primitive actions, look at a world, make a random one.

- ``draggn execute --layout classic|PATH --actions "south,west,pull" [--json] [--gif OUT]``:
  apply the actions (deterministic unless ``--slip``/``--lock`` are given) and print the
  final world and the propositions that hold in it.
- ``draggn show --layout classic|PATH [--png OUT] [--json]``: the world as ASCII (or its
  layout file as JSON), optionally drawn as a PNG.
- ``draggn random-world --seed S --rooms N --blocks K [--side SIDE] [--out FILE] [--png OUT]``:
  a seeded random layout, printed and optionally saved as a layout file.
"""

from __future__ import annotations

import argparse
import random
import sys
from pathlib import Path

from draggn.cli.arguments import (
    add_layout_flag,
    add_limit_flags,
    int_within,
    layout_limits,
    non_negative_int,
    positive_int,
    probability,
)
from draggn.cli.output import add_json_flag, print_json, print_text
from draggn.constants import Action
from draggn.errors import ActionError
from draggn.world import (
    Dynamics,
    State,
    load_world,
    random_world,
    sample,
    save_world,
    true_propositions,
    world_to_dict,
)
from draggn.world.ascii import render_ascii
from draggn.world.render import DEFAULT_CELL, render_png, save_gif

CELL_SIZE = int_within(4, 256, "pixels")
FRAME_TIME = int_within(10, unit="ms")  # the shortest frame save_gif accepts


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    _register_execute(subparsers)
    _register_show(subparsers)
    _register_random_world(subparsers)


def _register_execute(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "execute",
        help="run primitive actions in a world and show where everything ends up",
        description=(
            "Apply a comma-separated list of primitive actions (north, south, east, west, "
            "pull) to a world's initial state and print the final world and the true "
            "propositions. Dynamics are deterministic unless --slip or --lock is given."
        ),
    )
    add_layout_flag(parser)
    parser.add_argument(
        "--actions", required=True, metavar="A,B,...", help='e.g. "south,south,west,pull"'
    )
    parser.add_argument("--gif", type=Path, metavar="OUT", help="also write the run as a GIF")
    parser.add_argument(
        "--ms-per-frame", type=FRAME_TIME, default=400, metavar="MS", help="GIF frame time (400)"
    )
    parser.add_argument(
        "--slip", type=probability, default=0.0, metavar="P", help="action slip probability"
    )
    parser.add_argument(
        "--lock", type=probability, default=0.0, metavar="P", help="door lock probability"
    )
    parser.add_argument("--seed", type=int, default=0, help="seed for stochastic dynamics (0)")
    _add_cell_flag(parser)
    add_json_flag(parser)
    parser.set_defaults(handler=run_execute)


def _register_show(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "show",
        help="print a world (ASCII, or its layout JSON) and optionally draw it as PNG",
        description=(
            "Print a world's initial state as ASCII with its true propositions; --json prints "
            "the layout file (loadable with --layout) plus the true propositions."
        ),
    )
    add_layout_flag(parser)
    parser.add_argument("--png", type=Path, metavar="OUT", help="also draw the world as a PNG")
    parser.add_argument("--title", help="title over the PNG (default: the layout's name)")
    _add_cell_flag(parser)
    add_json_flag(parser)
    parser.set_defaults(handler=run_show)


def _register_random_world(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "random-world",
        help="make a seeded random layout (rooms tiling a square grid, doors, blocks)",
        description=(
            "Generate a random valid world: N rooms tiling a SIDE x SIDE grid, doors so "
            "every room is reachable, K blocks of random colour and shape. The same seed "
            "gives the same world."
        ),
    )
    parser.add_argument("--seed", type=int, required=True, help="random seed")
    parser.add_argument("--rooms", type=positive_int, required=True, metavar="N")
    parser.add_argument("--blocks", type=non_negative_int, default=1, metavar="K")
    parser.add_argument("--side", type=positive_int, metavar="SIDE", help="grid side")
    parser.add_argument("--out", type=Path, metavar="FILE", help="save as a layout JSON file")
    parser.add_argument("--png", type=Path, metavar="OUT", help="also draw the world as a PNG")
    add_limit_flags(parser)
    _add_cell_flag(parser)
    add_json_flag(parser)
    parser.set_defaults(handler=run_random_world)


# -- handlers -----------------------------------------------------------------------------------


def run_execute(args: argparse.Namespace) -> int:
    state = load_world(args.layout, layout_limits(args))
    try:
        actions = Action.parse_sequence(args.actions)
    except ValueError as error:
        raise ActionError(f"--actions: {error}") from None
    dynamics = Dynamics(lock_probability=args.lock, slip_probability=args.slip)
    trajectory = _run(state, actions, dynamics, args.seed)
    final = trajectory[-1]
    if args.gif is not None:
        captions = ["start"] + [
            f"{i}/{len(actions)}: {action.label}" for i, action in enumerate(actions, start=1)
        ]
        save_gif(
            trajectory,
            args.gif,
            captions=captions,
            ms_per_frame=args.ms_per_frame,
            cell=args.cell,
            title=state.layout.name,
        )
    if args.json:
        print_json(
            {
                "actions": [action.label for action in actions],
                "final_state": final.to_dict(),
                "true_propositions": true_propositions(final),
            }
        )
    else:
        listed = ", ".join(action.label for action in actions) or "(none)"
        print_text(f"{state.layout.name}: {len(actions)} action(s): {listed}")
        print_text(render_ascii(final))
        _print_propositions(final)
    if args.gif is not None:
        print_text(f"wrote {args.gif} ({len(trajectory)} frames)", file=sys.stderr)
    return 0


def run_show(args: argparse.Namespace) -> int:
    state = load_world(args.layout, layout_limits(args))
    if args.png is not None:
        title = args.title if args.title is not None else state.layout.name
        render_png(state, args.png, cell=args.cell, title=title)
    if args.json:
        print_json({"world": world_to_dict(state), "true_propositions": true_propositions(state)})
    else:
        layout = state.layout
        print_text(
            f"{layout.name}: {layout.width} x {layout.height}, {len(layout.rooms)} room(s), "
            f"{len(layout.doors)} door(s), {len(state.blocks)} block(s)"
        )
        for room in layout.rooms:
            print_text(
                f"  {room.name} ({room.color.value}): top {room.top}, left {room.left}, "
                f"bottom {room.bottom}, right {room.right}"
            )
        print_text(render_ascii(state))
        _print_propositions(state)
    if args.png is not None:
        print_text(f"wrote {args.png}", file=sys.stderr)
    return 0


def run_random_world(args: argparse.Namespace) -> int:
    state = random_world(
        random.Random(args.seed), args.rooms, args.blocks, args.side, layout_limits(args)
    )
    if args.out is not None:
        save_world(state, args.out)
    if args.png is not None:
        render_png(state, args.png, cell=args.cell, title=state.layout.name)
    if args.json:
        print_json(world_to_dict(state))
    else:
        print_text(render_ascii(state))
    for path in (args.out, args.png):
        if path is not None:
            print_text(f"wrote {path}", file=sys.stderr)
    return 0


# -- helpers ----------------------------------------------------------------------------------


def _run(state: State, actions: tuple[Action, ...], dynamics: Dynamics, seed: int) -> list[State]:
    if dynamics.deterministic:
        return state.run(actions)
    rng = random.Random(seed)
    trajectory = [dynamics.prepare(state)]
    for action in actions:
        trajectory.append(sample(trajectory[-1], action, rng, dynamics))
    return trajectory


def _print_propositions(state: State) -> None:
    print_text("true propositions:")
    for proposition in true_propositions(state):
        print_text(f"  {proposition}")


def _add_cell_flag(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--cell",
        type=CELL_SIZE,
        default=DEFAULT_CELL,
        metavar="PX",
        help=f"pixels per grid cell in pictures ({DEFAULT_CELL})",
    )
