"""Everyday commands: carried out as meant, and never a wrong move.

``benchmarks/data/everyday_commands.tsv`` holds commands written for this benchmark (not
taken from any data set or issue) in the classic world, the four-room world and the
five-room world (``examples/layouts``), each with what it means: a goal that must hold when
the robot stops, the primitive actions it must take, a temporal formula that must hold on
the whole run (``ltl:F red & G !green``: it reached the red room and never entered the
green one), or ``refuse`` (the command asks for something the world lacks, something
impossible, or means nothing: the robot must not move). Every command runs
through ``Predictor.run`` with the default settings. Printed: the share carried out as
meant, per world, how many commands whose meaning was missed still moved the robot (the
target is none), and how many goal commands were carried out with more actions than a
shortest plan to their goal takes: some say steps to take first ("take one step left, then
go to the red room"), others hide a step nobody asked for ("robot , wake up" read as a step
up before the goal); ``--show-extra`` lists them.

    .venv/bin/python benchmarks/everyday.py [--model DIR] [--commands TSV] [--show-misses]
        [--show-extra]
"""

from __future__ import annotations

import argparse
import csv
from collections import defaultdict
from pathlib import Path

from draggn.pipeline import CommandResult, Predictor, carried_out_as_meant, describe_result
from draggn.planning import plan
from draggn.world import Goal, State, classic_state, load_world

HERE = Path(__file__).resolve().parent
COMMANDS = HERE / "data" / "everyday_commands.tsv"
LAYOUTS = HERE.parent / "examples" / "layouts"
WORLDS = {
    "classic": "classic",
    "four": LAYOUTS / "four_rooms.json",
    "five": LAYOUTS / "five_rooms.json",
}


def world(name: str) -> State:
    where = WORLDS[name]
    return classic_state() if where == "classic" else load_world(str(where))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--model", help="a model directory (default: the embedded model)")
    parser.add_argument("--show-misses", action="store_true")
    parser.add_argument("--show-extra", action="store_true", help="list goal rows done long")
    parser.add_argument(
        "--commands", type=Path, default=COMMANDS, help="a TSV of layout, text, expect rows"
    )
    args = parser.parse_args()
    predictor = Predictor.load(args.model, progress=False)
    with args.commands.open(encoding="utf-8") as handle:
        rows = list(csv.DictReader(handle, delimiter="\t"))
    right: dict[str, list[bool]] = defaultdict(list)
    wrong_moves = extra = 0
    for row in rows:
        state = world(row["layout"])
        result = predictor.run(row["text"], state)
        ok = carried_out_as_meant(result, row["expect"])
        longer = ok and _longer_than_needed(result, state, row["expect"])
        extra += longer
        if longer and args.show_extra:
            print(f"LONGER [{row['layout']}] {row['text']!r} ({len(result.actions)} actions)")
        right[row["layout"]].append(ok)
        if not ok and len(result.trace) > 1:
            wrong_moves += 1
        if not ok and args.show_misses:
            print(f"MISSED [{row['layout']}] {row['text']!r} (expected {row['expect']})")
            print("    " + describe_result(result).split("\n\n")[0].replace("\n", "\n    "))
    total = [ok for oks in right.values() for ok in oks]
    for name, oks in right.items():
        share = 100 * sum(oks) / len(oks)
        print(f"{name:<8} {share:5.1f}% carried out as meant ({sum(oks)}/{len(oks)})")
    print(f"{'all':<8} {100 * sum(total) / len(total):5.1f}% ({sum(total)}/{len(total)})")
    print(f"missed commands that still moved the robot: {wrong_moves}")
    print(f"goal commands done with more actions than a shortest plan: {extra}")


def _longer_than_needed(result: CommandResult, state: State, meant: str) -> bool:
    """Whether a run that reached a ``goal:`` meaning took more actions than a shortest
    plan to that goal from the start."""
    kind, _, value = meant.partition(":")
    if kind != "goal":
        return False
    shortest = plan(state, Goal.parse(value)).length
    return shortest is not None and len(result.actions) > shortest


if __name__ == "__main__":
    main()
