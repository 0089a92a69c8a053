"""``draggn plan``: a shortest plan from a world's initial state to a grounded goal.

``draggn plan --layout classic|four-rooms|PATH --goal "blockInRoom block0 room1" [--json]
[--gif OUT] [--planner astar|bfs|wastar] [--max-nodes N] [--timeout S]``

``--ltl "& F C G ! R"`` instead of ``--goal`` plans for a temporal formula (the data's prefix
syntax or the readable ``F green & G !red``), bound to the world: colours name its rooms,
``X``/``Z``/``block:<colour>`` its block. The run, start state included, must satisfy it.

``--timeout`` bounds the whole command from the moment the layout is read: reading and
validating it, compiling it and the planner's set-up count. Names in the human output are
printed with control characters escaped (:func:`draggn.cli.output.terminal_text`).

An unsatisfiable goal, or one the budget stopped, is an answer (exit code 0) reported in the
``status`` field; a goal that names an unknown object, a formula that does not parse or
names a colour no room has, is an error (exit code 2).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from draggn.cli.arguments import add_layout_flag, layout_limits, positive_float, positive_int
from draggn.cli.output import add_json_flag, print_json, print_text
from draggn.grounding.temporal import bind_formula
from draggn.planning import PlannerName, PlanResult, plan
from draggn.world import Goal, State, load_world, true_propositions
from draggn.world.ascii import render_ascii
from draggn.world.ltl import Formula, parse_formula, say


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "plan",
        help="find a shortest plan from a world's initial state to a grounded goal",
        description=(
            "Plan a shortest sequence of primitive actions that makes a grounded goal true "
            "(deterministic dynamics), or whose whole run satisfies a temporal formula "
            "(--ltl). Prints the status, the plan and the final world; --json prints "
            "{goal, status, actions, length, expanded, seconds} (and ltl for a formula)."
        ),
    )
    add_layout_flag(parser)
    target = parser.add_mutually_exclusive_group(required=True)
    target.add_argument(
        "--goal",
        metavar="GOAL",
        help='grounded goal, e.g. "agentInRoom agent0 room1 blockInRoom block0 room2"',
    )
    target.add_argument(
        "--ltl",
        metavar="FORMULA",
        help=(
            'temporal goal instead of --goal, e.g. "& F C G ! R" or "F green & G !red" '
            "(reach the green room, never entering the red room)"
        ),
    )
    parser.add_argument(
        "--planner",
        choices=[p.value for p in PlannerName],
        default=PlannerName.ASTAR.value,
        help="search algorithm (default astar)",
    )
    parser.add_argument(
        "--max-nodes", type=positive_int, metavar="N", help="stop after N expanded nodes"
    )
    parser.add_argument("--timeout", type=positive_float, metavar="S", help="stop after S seconds")
    parser.add_argument("--gif", type=Path, metavar="OUT", help="also write the plan as a GIF")
    add_json_flag(parser)
    parser.set_defaults(handler=run_plan)


def run_plan(args: argparse.Namespace) -> int:
    started = time.perf_counter()  # --timeout covers reading the layout too
    state = load_world(args.layout, layout_limits(args))
    goal: Goal | Formula
    if args.ltl is not None:
        goal = bind_formula(parse_formula(args.ltl), state)
    else:
        goal = Goal.parse(args.goal)
    timeout = _remaining(args.timeout, started)
    result = plan(state, goal, planner=args.planner, max_nodes=args.max_nodes, timeout=timeout)
    # the predicted trajectory, replayed once for both the GIF and the printed final world
    states = result.states() if args.gif is not None or not args.json else []
    gif_path = None
    if args.gif is not None and result.solved:
        gif_path = _write_gif(result, states, args.gif)
    if args.json:
        payload = result.to_dict()
        if gif_path is not None:
            payload["gif"] = str(gif_path)
        print_json(payload)
        return 0
    print_text(_human(result, states))
    if gif_path is not None:
        print_text(f"gif: {gif_path}")
    elif args.gif is not None:
        print("gif: not written (no plan)")
    return 0


#: the least time handed to the planner when reading the layout used up the budget: it
#: then stops at its first look at the clock, with BUDGET_EXCEEDED and the reason
LEAST_TIMEOUT = 1e-6


def _remaining(timeout: float | None, started: float) -> float | None:
    """What is left of ``--timeout`` after reading the layout and the goal."""
    if timeout is None:
        return None
    return max(LEAST_TIMEOUT, timeout - (time.perf_counter() - started))


def _human(result: PlanResult, states: list[State]) -> str:
    goal = result.goal
    if isinstance(goal, Formula):
        lines = [f"formula: {goal.prefix()}  ({goal.readable()})", f"in words: {say(goal)}"]
    else:
        lines = [f"goal: {goal}"]
    lines += [
        f"status: {result.status.value}" + (f" ({result.reason})" if result.reason else ""),
    ]
    if result.solved:
        already = "the start state satisfies the formula" if isinstance(goal, Formula) else ""
        already = already or "the goal already holds"
        actions = ", ".join(a.label for a in result.actions) or f"(none: {already})"
        lines.append(f"plan ({result.length} actions): {actions}")
    lines.append(
        f"planner: {result.planner.value}, {result.expanded} nodes expanded, "
        f"{result.seconds * 1000:.2f} ms"
    )
    if states:
        final = states[-1]
        heading = "final world:" if result.solved else "world (nothing was executed):"
        lines += ["", heading, render_ascii(final)]
        lines.append("true: " + ", ".join(true_propositions(final)))
    return "\n".join(lines)


def _write_gif(result: PlanResult, states: list[State], path: Path) -> Path:
    from draggn.world.render import save_gif

    captions = ["start", *(a.label for a in result.actions)]
    return save_gif(states, path, captions=captions)  # write errors are DraggnErrors already
