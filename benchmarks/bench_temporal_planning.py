"""Temporal planning speed: A* against plain BFS over world x residual, per formula shape.

For each shape of the Gopalan et al. formulas (``F a``, ``& F a G ! b``, ``F & a F b``,
``F & | a b F c``, ``F & a F X`` with X the block in a room) and every binding of its rooms
to distinct rooms of the world (the block's room to any room), in the classic and the
four-room worlds: milliseconds per plan of A* and of BFS in this process, median of warm
calls (the first call, which fills the layout's cached tables, is timed apart as ``cold``).
Both planners must agree on the status and the length; a disagreement stops the run.

    .venv/bin/python benchmarks/bench_temporal_planning.py [--repeats 5] [--json OUT.json]

Prints one row per shape and world (medians and maxima over the bindings) and the overall
figures; ``--json`` also writes every (world, formula) measurement.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections.abc import Callable, Iterator
from dataclasses import asdict, dataclass
from itertools import permutations
from pathlib import Path

from draggn.constants import Color
from draggn.planning import PlanResult, plan_formula
from draggn.world import State, load_world
from draggn.world.ltl import (
    Formula,
    RoomAtom,
    always,
    atom,
    conj,
    disj,
    eventually,
    neg,
)

WORLDS = ("classic", "four-rooms")
#: the target of the task: a temporal plan in at most this many milliseconds, in process
TARGET_MS = 10.0


def _robot(color: Color) -> Formula:
    return atom(RoomAtom(color))


def _shapes(block: str) -> dict[str, tuple[int, Callable[..., Formula]]]:
    """Shape -> (number of robot rooms, builder from those colours and the block's colour)."""
    return {
        "F a": (1, lambda a, x: eventually(_robot(a))),
        "& F a G ! b": (2, lambda a, b, x: conj(eventually(_robot(a)), always(neg(_robot(b))))),
        "F & a F b": (2, lambda a, b, x: eventually(conj(_robot(a), eventually(_robot(b))))),
        "F & | a b F c": (
            3,
            lambda a, b, c, x: eventually(conj(disj(_robot(a), _robot(b)), eventually(_robot(c)))),
        ),
        "F & a F X": (
            1,
            lambda a, x: eventually(conj(_robot(a), eventually(atom(RoomAtom(x, block))))),
        ),
    }


def bindings(state: State) -> Iterator[tuple[str, Formula]]:
    """Every formula of every shape over distinct rooms of ``state`` (block: any room)."""
    colors = sorted({room.color for room in state.layout.rooms})
    block = state.blocks[0].name
    for shape, (n_rooms, build) in _shapes(block).items():
        block_colors = colors if shape.endswith("X") else [colors[0]]
        for robot_colors in permutations(colors, n_rooms):
            if shape == "F & | a b F c" and robot_colors[0] > robot_colors[1]:
                continue  # a | b is b | a
            for block_color in block_colors:
                yield shape, build(*robot_colors, block_color)


@dataclass
class Measurement:
    world: str
    shape: str
    formula: str
    status: str
    length: int | None
    astar_ms: float
    astar_cold_ms: float
    astar_nodes: int
    bfs_ms: float
    bfs_nodes: int


def _timed(run: Callable[[], PlanResult], repeats: int) -> tuple[float, float, PlanResult]:
    """(median warm ms, first-call ms, result)."""
    started = time.perf_counter()
    result = run()
    cold = (time.perf_counter() - started) * 1000
    times = []
    for _ in range(repeats):
        started = time.perf_counter()
        result = run()
        times.append((time.perf_counter() - started) * 1000)
    return statistics.median(times), cold, result


def measure(world: str, shape: str, state: State, formula: Formula, repeats: int) -> Measurement:
    astar_ms, cold_ms, astar = _timed(lambda: plan_formula(state, formula), repeats)
    bfs_ms, _, bfs = _timed(lambda: plan_formula(state, formula, planner="bfs"), repeats)
    if astar.status is not bfs.status or astar.length != bfs.length:
        raise SystemExit(
            f"A* and BFS disagree on {world} {formula}: "
            f"{astar.status.value} {astar.length} vs {bfs.status.value} {bfs.length}"
        )
    return Measurement(
        world,
        shape,
        formula.prefix(),
        astar.status.value,
        astar.length,
        astar_ms,
        cold_ms,
        astar.expanded,
        bfs_ms,
        bfs.expanded,
    )


def print_table(rows: list[Measurement]) -> None:
    header = (
        f"{'world':<11} {'shape':<14} {'n':>3} {'solved':>6} {'A* ms':>7} {'A* max':>7} "
        f"{'cold max':>8} {'A* nodes':>8} {'BFS ms':>7} {'BFS max':>7} {'BFS nodes':>9} "
        f"{'BFS/A*':>6}"
    )
    print(header)
    print("-" * len(header))
    groups: dict[tuple[str, str], list[Measurement]] = {}
    for row in rows:
        groups.setdefault((row.world, row.shape), []).append(row)
    for (world, shape), group in groups.items():
        astar = statistics.median(r.astar_ms for r in group)
        bfs = statistics.median(r.bfs_ms for r in group)
        print(
            f"{world:<11} {shape:<14} {len(group):>3} "
            f"{sum(r.status == 'solved' for r in group):>6} {astar:>7.3f} "
            f"{max(r.astar_ms for r in group):>7.3f} {max(r.astar_cold_ms for r in group):>8.3f} "
            f"{statistics.median(r.astar_nodes for r in group):>8.0f} {bfs:>7.3f} "
            f"{max(r.bfs_ms for r in group):>7.3f} "
            f"{statistics.median(r.bfs_nodes for r in group):>9.0f} {bfs / astar:>6.1f}"
        )


def summary(rows: list[Measurement]) -> dict[str, float | int]:
    worst = max(rows, key=lambda r: r.astar_ms)
    figures: dict[str, float | int] = {
        "plans": len(rows),
        "solved": sum(r.status == "solved" for r in rows),
        "astar_median_ms": statistics.median(r.astar_ms for r in rows),
        "astar_max_ms": worst.astar_ms,
        "astar_cold_max_ms": max(r.astar_cold_ms for r in rows),
        "bfs_median_ms": statistics.median(r.bfs_ms for r in rows),
        "bfs_max_ms": max(r.bfs_ms for r in rows),
        "within_target": sum(r.astar_ms <= TARGET_MS for r in rows),
    }
    print(
        f"\n{figures['plans']} plans ({figures['solved']} solved, the rest unsatisfiable); "
        f"A* median {figures['astar_median_ms']:.3f} ms, max {worst.astar_ms:.3f} ms "
        f"({worst.world} {worst.formula}), cold max {figures['astar_cold_max_ms']:.3f} ms; "
        f"BFS median {figures['bfs_median_ms']:.3f} ms, max {figures['bfs_max_ms']:.3f} ms; "
        f"{figures['within_target']}/{figures['plans']} A* plans within {TARGET_MS:g} ms"
    )
    return figures


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=5, help="warm calls per planner")
    parser.add_argument("--json", type=Path, metavar="OUT", help="also write the figures here")
    args = parser.parse_args(argv)
    rows = []
    for world in WORLDS:
        state = load_world(world)
        for shape, formula in bindings(state):
            rows.append(measure(world, shape, state, formula, args.repeats))
    print_table(rows)
    figures = summary(rows)
    if args.json is not None:
        payload = {"summary": figures, "plans": [asdict(row) for row in rows]}
        args.json.write_text(json.dumps(payload, indent=2) + "\n", encoding="utf-8")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
