"""Whole-call planner limits at the layout limit: where the time goes, and whether
``--timeout`` / ``--max-nodes`` hold from the first byte read to the answer.

For a few worlds at the layout limit (MAX_CELLS, MAX_OBJECTS) it prints, per world: reading
and validating the layout JSON, compiling it (cold), the heuristic's set-up (cold), and then
whole ``plan()`` calls, cold (no cached tables) with ``timeout=2``, with ``max_nodes=100`` and
with neither; finally ``draggn plan --timeout 2 --max-nodes 100`` as a subprocess (wall time
from start to exit, interpreter start-up included, and its peak resident size).

    .venv/bin/python benchmarks/bench_limits.py [--no-cli] [--timeout 2]

The figures are wall-clock seconds on a shared machine: read them, do not assert on them.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from draggn.planning import plan
from draggn.planning.compiled import clear_cache, compile_layout
from draggn.planning.planner import prepare
from draggn.world import Goal, random_world
from draggn.world.io import MAX_CELLS, MAX_OBJECTS, world_from_dict, world_to_dict
from draggn.world.ltl import parse_formula

Case = tuple[str, dict[str, Any], str]


def random_case() -> Case:
    """66 rooms, 65 doors, 67 blocks on 100 x 100: a block sent to the far side."""
    state = random_world(random.Random(1), 66, 67, side=100)
    rooms = state.layout.rooms
    goal = f"blockInRoom block0 {rooms[-1].name} agentInRoom agent0 {rooms[3].name}"
    return "random 100x100, 66 rooms, 67 blocks", world_to_dict(state), goal


def crowded_case() -> Case:
    """Two rooms split by a wall with one door, 197 blocks; five blocks must cross."""
    side = 100
    rooms = [
        {"name": "west", "top": side - 1, "left": 0, "bottom": 0, "right": 50, "color": "red"},
        {"name": "east", "top": side - 1, "left": 50, "bottom": 0, "right": side - 1,
         "color": "blue"},
    ]  # fmt: skip
    blocks = []
    for i in range(197):
        x, y = 2 + 2 * (i % 24), 2 + 4 * (i // 24)
        blocks.append({"name": f"b{i}", "x": x, "y": y, "color": "red", "shape": "basket"})
    world = {
        "name": "crowded",
        "width": side,
        "height": side,
        "rooms": rooms,
        "doors": [{"name": "door0", "top": 50, "left": 50, "bottom": 50, "right": 50}],
        "agent": {"x": 75, "y": 50, "direction": "west"},
        "blocks": blocks,
    }
    goal = " ".join(f"blockInRoom b{i} east" for i in (0, 40, 80, 120, 160))
    return "crowded 100x100, 2 rooms, 197 blocks", world, goal


def corridor_case() -> Case:
    """A 100 x 100 grid of 1-cell-wide rooms in a serpentine: the longest walks there are."""
    state = random_world(random.Random(7), 99, 1, side=100)
    rooms = state.layout.rooms
    return (
        "random 100x100, 99 rooms, 1 block",
        world_to_dict(state),
        (f"blockInRoom block0 {rooms[0].name} agentInRoom agent0 {rooms[-1].name}"),
    )


def seconds(operation: Callable[[], object]) -> tuple[float, object]:
    start = time.perf_counter()
    value = operation()
    return time.perf_counter() - start, value


def in_process(name: str, world: dict[str, Any], goal_text: str, timeout: float) -> None:
    text = json.dumps(world)
    load, state = seconds(lambda: world_from_dict(json.loads(text), source=name))
    assert not isinstance(state, float)
    goal = Goal.parse(goal_text)
    clear_cache()
    compiled_s, _ = seconds(lambda: compile_layout(state.layout))  # type: ignore[attr-defined]
    setup, _ = seconds(lambda: prepare(state, goal))  # type: ignore[arg-type]
    print(f"\n{name}: {len(text) // 1024} KiB of JSON")
    print(f"  read + validate     {load:8.3f} s")
    print(f"  compile_layout      {compiled_s:8.3f} s (cold)")
    print(f"  heuristic set-up    {setup:8.3f} s (cold, no budget)")
    budgets: list[tuple[str, dict[str, Any]]] = [
        (f"timeout={timeout}", {"timeout": timeout}),
        ("max_nodes=100", {"max_nodes": 100}),
        (f"timeout={timeout}, max_nodes=100", {"timeout": timeout, "max_nodes": 100}),
        ("no budget (500k nodes)", {"max_nodes": 500_000}),
    ]
    for label, budget in budgets:
        clear_cache()
        took, result = seconds(lambda budget=budget: plan(state, goal, **budget))  # type: ignore[arg-type]
        status = result.status.value  # type: ignore[attr-defined]
        extra = f"length {result.length}" if result.solved else result.reason  # type: ignore[attr-defined]
        print(f"  plan {label:<28} {took:7.3f} s  {status} ({result.expanded} nodes; {extra})")  # type: ignore[attr-defined]


def temporal(world: dict[str, Any], timeout: float) -> None:
    from draggn.grounding.temporal import bind_formula

    state = world_from_dict(world)
    counts: dict[str, int] = {}
    for room in state.layout.rooms:
        counts[room.color.value] = counts.get(room.color.value, 0) + 1
    colors = sorted(color for color, n in counts.items() if n == 1)  # formulas name one room
    if len(colors) < 2:
        print("  ltl: no two colours with one room each here; skipped")
        return
    text = f"F {colors[0]} & G !{colors[1]}"
    formula = bind_formula(parse_formula(text), state)
    budgets: list[tuple[str, dict[str, Any]]] = [
        (f"timeout={timeout}", {"timeout": timeout}),
        ("max_nodes=100", {"max_nodes": 100}),
    ]
    for label, budget in budgets:
        clear_cache()
        took, result = seconds(lambda budget=budget: plan(state, formula, **budget))
        status, expanded = result.status.value, result.expanded  # type: ignore[attr-defined]
        print(f"  ltl {text!r} {label:<14} {took:7.3f} s  {status} ({expanded} nodes)")


#: runs the CLI in a child and reports the child's own peak resident size, VmHWM of its
#: address space (ru_maxrss would carry over the parent's peak through fork and exec)
CHILD = (
    "import re, sys; from draggn.cli.main import main; code = main(sys.argv[1:]); "
    "status = open('/proc/self/status').read(); "
    "sys.stderr.write('maxrss_kb=' + re.search(r'VmHWM:\\s+(\\d+)', status).group(1)); "
    "sys.exit(code)"
)


def cli(world: dict[str, Any], goal: str, timeout: float) -> None:
    with tempfile.TemporaryDirectory() as scratch:
        path = Path(scratch) / "world.json"
        path.write_text(json.dumps(world), encoding="utf-8")
        command = [
            sys.executable, "-c", CHILD, "plan", "--layout", str(path), "--goal", goal,
            "--timeout", str(timeout), "--max-nodes", "100", "--json",
        ]  # fmt: skip
        env = os.environ | {"OMP_NUM_THREADS": "1"}
        start = time.perf_counter()
        done = subprocess.run(command, capture_output=True, text=True, env=env)
        took = time.perf_counter() - start
        peak = int(done.stderr.rsplit("maxrss_kb=", 1)[-1]) / 1024
        status = json.loads(done.stdout)["status"] if done.returncode == 0 else done.stderr
        print(
            f"  draggn plan --timeout {timeout} --max-nodes 100: {took:.2f} s wall "
            f"(start-up included), peak RSS {peak:.0f} MB, {status}"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--timeout", type=float, default=2.0)
    parser.add_argument("--no-cli", action="store_true", help="skip the subprocess runs")
    args = parser.parse_args()
    print(f"layout limits: {MAX_CELLS} cells, {MAX_OBJECTS} objects")
    for name, world, goal in (random_case(), crowded_case(), corridor_case()):
        in_process(name, world, goal, args.timeout)
        temporal(world, args.timeout)
        if not args.no_cli:
            cli(world, goal, args.timeout)


if __name__ == "__main__":
    main()
