"""Planner benchmark: prints tables, asserts nothing.

1. Classic world: every single goal (agent in each room, block in each room) and every
   agent + block conjunction. A* (median of warm calls, and the first, cold call that also
   builds the cached tables) against plain BFS, and Fast Downward's optimal configuration
   through unified-planning (one call each, including its start-up).
2. Stochastic classic world: value iteration and RTDP under slip and lockable doors, and
   the closed-loop executor against open-loop replay when wind moves the block.
3. Scaling over seeded random layouts (rooms 3 -> 9, blocks 1 -> 3, side 9 -> 25): per
   layout a one-block goal, an agent + block goal and an all-blocks goal, A* and BFS with the
   same node and time budgets (a budget stop is reported as such), weighted A* (``wastar``,
   plans at most twice the shortest) and Fast Downward beside them.

Run: ``.venv/bin/python benchmarks/bench_planning.py`` (``--quick`` for a short run,
``--no-fd`` to leave Fast Downward out).
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass

from tqdm import tqdm

from draggn.planning import Disturbance, PlanResult, execute, plan, replay, solve_mdp
from draggn.planning.mdp import DEFAULT_DEAD_END_COST
from draggn.planning.pddl import ExternalPlan, fast_downward_available, solve_with_fast_downward
from draggn.world import Dynamics, Goal, State, classic_state, random_world

#: (rooms, blocks, side) of the scaling layouts
SCALING = [(3, 1, 9), (4, 1, 13), (4, 2, 13), (6, 2, 17), (6, 3, 25), (9, 3, 25)]


@dataclass
class Row:
    problem: str
    goal: str
    length: int | None
    astar_ms: float
    astar_cold_ms: float
    astar_nodes: int
    astar_status: str
    bfs_ms: float
    bfs_nodes: int
    bfs_status: str
    wastar_ms: float = 0.0
    wastar_length: int | None = None
    fd_ms: float | None = None
    fd_status: str = ""
    fd_length: int | None = None


GOAL_WIDTH = 76

#: a call slower than this is timed once instead of repeated for a median
REPEAT_BELOW_S = 0.2


def _timed(run: Callable[[], PlanResult], reps: int) -> tuple[float, float, PlanResult]:
    """(median ms, first-call ms, result): the first call is cold (it fills the caches)."""
    started = time.perf_counter()
    result = run()
    first = time.perf_counter() - started
    if first > REPEAT_BELOW_S or reps < 1:
        return first * 1000, first * 1000, result
    times = []
    for _ in range(reps):
        started = time.perf_counter()
        result = run()
        times.append(time.perf_counter() - started)
    return statistics.median(times) * 1000, first * 1000, result


def _measure(
    name: str, state: State, goal: Goal, reps: int, max_nodes: int, timeout: float, fd: bool
) -> Row:
    astar_ms, cold_ms, astar = _timed(
        lambda: plan(state, goal, max_nodes=max_nodes, timeout=timeout), reps
    )
    bfs_ms, _, bfs = _timed(
        lambda: plan(state, goal, planner="bfs", max_nodes=max_nodes, timeout=timeout), reps
    )
    if astar.solved and bfs.solved and astar.length != bfs.length:
        raise SystemExit(f"A* and BFS disagree on {name} {goal}: {astar.length} vs {bfs.length}")
    row = Row(
        name,
        str(goal),
        astar.length,
        astar_ms,
        cold_ms,
        astar.expanded,
        astar.status.value,
        bfs_ms,
        bfs.expanded,
        bfs.status.value,
    )
    wastar_ms, _, wastar = _timed(
        lambda: plan(state, goal, planner="wastar", max_nodes=max_nodes, timeout=timeout), reps
    )
    row.wastar_ms = wastar_ms if wastar.solved else float("nan")
    row.wastar_length = wastar.length
    if fd:
        external: ExternalPlan = solve_with_fast_downward(state, goal, timeout=timeout)
        row.fd_ms = external.seconds * 1000
        row.fd_status = external.status
        row.fd_length = None if external.actions is None else len(external.actions)
    return row


def classic_problems() -> list[tuple[str, State, Goal]]:
    state = classic_state()
    rooms = [room.name for room in state.layout.rooms]
    goals = [f"agentInRoom agent0 {r}" for r in rooms]
    goals += [f"blockInRoom block0 {r}" for r in rooms]
    goals += [f"agentInRoom agent0 {a} blockInRoom block0 {b}" for a in rooms for b in rooms]
    return [("classic", state, Goal.parse(g)) for g in goals]


def scaling_problems(seeds: int) -> list[tuple[str, State, Goal]]:
    problems = []
    for n_rooms, n_blocks, side in SCALING:
        for seed in range(seeds):
            rng = random.Random(seed)
            state = random_world(rng, n_rooms, n_blocks, side)
            name = f"{n_rooms}r{n_blocks}b{side} s{seed}"
            rooms = [room.name for room in state.layout.rooms]
            block_room = _room_of(state, state.blocks[0].cell)
            other = [r for r in rooms if r != block_room] or rooms
            target = rng.choice(other)
            agent_room = rng.choice(rooms)
            goals = [
                f"blockInRoom block0 {target}",
                f"agentInRoom agent0 {agent_room} blockInRoom block0 {target}",
            ]
            if n_blocks > 1:
                goals.append(
                    " ".join(f"blockInRoom {b.name} {rng.choice(rooms)}" for b in state.blocks)
                )
            problems += [(name, state, Goal.parse(g)) for g in goals]
    return problems


def _room_of(state: State, cell: tuple[int, int]) -> str | None:
    room = state.layout.room_at(*cell)
    return None if room is None else room.name


def _fmt(value: float | None, digits: int = 2) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def print_table(title: str, rows: list[Row], fd: bool) -> None:
    print(f"\n## {title}\n")
    header = (
        f"{'problem':<14} {'goal':<{GOAL_WIDTH}} {'len':>4} {'A* ms':>9} {'cold ms':>8} "
        f"{'A* nodes':>9} {'BFS ms':>9} {'BFS nodes':>9} {'wA* ms':>8} {'wA* len':>7}"
    )
    if fd:
        header += f" {'FD ms':>8} {'FD len':>6} {'FD/A*':>8}"
    print(header)
    print("-" * len(header))
    for row in rows:
        astar = _fmt(row.astar_ms, 3) if row.astar_status == "solved" else row.astar_status
        bfs = _fmt(row.bfs_ms, 3) if row.bfs_status != "budget_exceeded" else "budget"
        length = row.length if row.length is not None else "-"
        line = (
            f"{row.problem:<14} {row.goal:<{GOAL_WIDTH}} {length:>4} "
            f"{astar:>9} {_fmt(row.astar_cold_ms, 3):>8} {row.astar_nodes:>9} "
            f"{bfs:>9} {row.bfs_nodes:>9} {_fmt(row.wastar_ms, 2):>8} "
            f"{row.wastar_length if row.wastar_length is not None else '-':>7}"
        )
        if fd:
            ratio = (
                row.fd_ms / row.astar_ms
                if row.fd_ms is not None and row.astar_status == "solved" and row.astar_ms > 0
                else None
            )
            fd_ms = _fmt(row.fd_ms, 0) if row.fd_ms is not None else "-"
            fd_len = row.fd_length if row.fd_length is not None else row.fd_status[:6]
            shown = _fmt(ratio, 0)
            if ratio is not None and row.fd_length is None:
                shown = ">" + shown  # Fast Downward gave up: its time is only a lower bound
            line += f" {fd_ms:>8} {fd_len!s:>6} {shown:>8}"
        print(line)


def summary(rows: list[Row], fd: bool) -> None:
    solved = [r for r in rows if r.astar_status == "solved"]
    print(
        f"\nA*: {len(solved)}/{len(rows)} solved within budget; median of medians "
        f"{statistics.median(r.astar_ms for r in solved) if solved else float('nan'):.3f} ms; "
        f"max {max((r.astar_ms for r in solved), default=float('nan')):.3f} ms"
    )
    quick = [r for r in rows if r.wastar_length is not None]
    print(
        f"weighted A* (w=2): {len(quick)}/{len(rows)} solved; "
        f"max {max((r.wastar_ms for r in quick), default=float('nan')):.1f} ms; "
        "length over A*'s where both solved: "
        f"max {max((r.wastar_length / r.length for r in quick if r.length), default=1.0):.2f}x"
    )
    bfs_stopped = sum(r.bfs_status == "budget_exceeded" for r in rows)
    print(f"BFS: {bfs_stopped}/{len(rows)} stopped by the budget")
    if fd:
        ratios = [
            r.fd_ms / r.astar_ms
            for r in solved
            if r.fd_ms is not None and r.fd_length is not None and r.astar_ms > 0
        ]
        if ratios:
            print(
                "Fast Downward (opt, incl. start-up) / A*: "
                f"median {statistics.median(ratios):.0f}x, min {min(ratios):.1f}x "
                f"over {len(ratios)} problems both solved"
            )
        stopped = [r for r in rows if r.fd_length is None and r.fd_status != "unsolvable_proven"]
        print(
            f"Fast Downward stopped without a plan (timeout or error): {len(stopped)}/{len(rows)}"
        )
        mismatched = [
            r
            for r in rows
            if r.fd_length is not None and r.length is not None and r.fd_length != r.length
        ]
        print(f"plan length mismatches A* vs Fast Downward: {len(mismatched)}")


def stochastic_table() -> None:
    """Value iteration and RTDP under slip and lockable doors, classic and a larger world."""
    print("\n## Stochastic worlds: value iteration vs labeled RTDP (one call each)\n")
    print(
        "-V(s0): expected steps to the goal, plus the dead-end penalty "
        f"({DEFAULT_DEAD_END_COST:.0f}) times the chance of being locked out\n"
    )
    header = (
        f"{'world':<10} {'goal':<28} {'dynamics':<18} {'method':<6} {'status':<16} {'-V(s0)':>9} "
        f"{'states':>7} {'iters':>6} {'seconds':>8}"
    )
    print(header)
    print("-" * len(header))
    settings = [
        ("slip 0.1", Dynamics(slip_probability=0.1), False),
        ("lock 0.1", Dynamics(lock_probability=0.1), True),
        ("slip 0.1 lock 0.1", Dynamics(0.1, 0.1), True),
    ]
    larger = random_world(random.Random(3), 6, 1, 17)
    cases = [
        ("classic", classic_state(), "agentInRoom agent0 room1"),
        ("classic", classic_state(), "blockInRoom block0 room1"),
        ("6r1b17 s3", larger, "blockInRoom block0 room0"),
    ]
    for world, start, text in cases:
        goal = Goal.parse(text)
        for label, dynamics, lockable in settings:
            state = start.with_lockable_doors() if lockable else start
            for method in ("vi", "rtdp"):
                policy = solve_mdp(state, goal, dynamics=dynamics, method=method)
                print(
                    f"{world:<10} {text:<28} {label:<18} {method:<6} {policy.status.value:<16} "
                    f"{policy.expected_steps:>9.2f} {policy.n_states:>7} "
                    f"{policy.iterations:>6} {policy.seconds:>8.3f}"
                )


def wind_table(trials: int) -> None:
    """Closed loop vs open loop when wind moves the block to a random free cell mid-plan."""
    print("\n## Wind: block moved to a random free cell before a random step (classic)\n")
    state = classic_state()
    goal = Goal.parse("blockInRoom block0 room1")
    planned = plan(state, goal).actions
    rng = random.Random(0)
    free = [c for c in state.layout.free_cells() if state.layout.room_at(*c) is not None]
    closed_ok = open_ok = replans = 0
    for _ in range(trials):
        step = rng.randrange(1, len(planned))
        before = replay(state, goal, planned[:step]).final_state
        cells = [c for c in free if c != before.agent.cell]
        wind = [Disturbance(step, "block0", rng.choice(cells))]
        closed = execute(state, goal, disturbances=wind)
        blind = replay(state, goal, planned, disturbances=wind)
        closed_ok += closed.success
        open_ok += blind.success
        replans += closed.replans
    print(
        f"{trials} gusts: closed loop reached the goal {closed_ok}/{trials} "
        f"({replans} re-plans); open loop {open_ok}/{trials}"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions and layouts")
    parser.add_argument("--no-fd", action="store_true", help="leave Fast Downward out")
    parser.add_argument("--reps", type=int, default=21, help="timed A* calls per problem")
    parser.add_argument("--seeds", type=int, default=3, help="random layouts per size")
    parser.add_argument("--max-nodes", type=int, default=300_000, help="node budget per search")
    parser.add_argument("--timeout", type=float, default=20.0, help="seconds per search")
    args = parser.parse_args(argv)
    reps = 5 if args.quick else args.reps
    seeds = 1 if args.quick else args.seeds
    fd = not args.no_fd
    if fd:
        reason = fast_downward_available()
        if reason is not None:
            print(f"Fast Downward skipped: {reason}")
            fd = False
    print(
        f"python {sys.version.split()[0]}; A* reps {reps}; budgets {args.max_nodes} nodes, "
        f"{args.timeout} s"
    )
    classic_rows = [
        _measure(name, state, goal, reps, args.max_nodes, args.timeout, fd)
        for name, state, goal in tqdm(classic_problems(), desc="classic", leave=False)
    ]
    print_table("Classic world (every single goal and agent+block conjunction)", classic_rows, fd)
    summary(classic_rows, fd)
    stochastic_table()
    wind_table(20 if args.quick else 200)
    scaling_rows = [
        _measure(name, state, goal, max(1, reps // 5), args.max_nodes, args.timeout, fd)
        for name, state, goal in tqdm(scaling_problems(seeds), desc="scaling", leave=False)
    ]
    print_table("Scaling over seeded random layouts (rooms, blocks, side, seed)", scaling_rows, fd)
    summary(scaling_rows, fd)
    return 0


if __name__ == "__main__":
    sys.exit(main())
