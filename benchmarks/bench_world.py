"""Cleanup World speed: steps, transitions, random layouts, rendering, env steps.

Prints one row per operation with the time per call and calls per second, best of
``--repeats`` timed rounds (the machine is shared, so the best round is the least noisy).

    .venv/bin/python benchmarks/bench_world.py [--repeats 5]
"""

from __future__ import annotations

import argparse
import random
import time
from collections.abc import Callable

from draggn.constants import Action
from draggn.world import Dynamics, classic_state, load_world, random_world, transitions
from draggn.world.env import CleanupWorldEnv
from draggn.world.io import world_from_dict, world_to_dict
from draggn.world.render import render_png, render_rgb


def best_time(operation: Callable[[], object], calls: int, repeats: int) -> float:
    """Best seconds per call over ``repeats`` rounds of ``calls`` calls."""
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            operation()
        best = min(best, (time.perf_counter() - start) / calls)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()

    classic = classic_state()
    rng = random.Random(0)
    actions = [rng.choice(list(Action)) for _ in range(1000)]
    big = random_world(random.Random(1), 9, 3, 25)
    noisy = Dynamics(lock_probability=0.2, slip_probability=0.1)
    lockable = classic.with_lockable_doors()
    classic_dict = world_to_dict(classic)
    env = CleanupWorldEnv(goal="blockInRoom block0 room1")
    env.reset(seed=0)

    def run_classic() -> None:
        classic.run(actions)

    def env_steps() -> None:
        env.reset()
        for action in actions[:100]:
            env.step(int(action))

    cases: list[tuple[str, Callable[[], object], int, int]] = [
        # name, operation, calls per round, unit count per call
        ("step (classic, 1000 actions)", run_classic, 5, 1000),
        ("transitions slip+locks", lambda: transitions(lockable, Action.SOUTH, noisy), 2000, 1),
        ("random_world 3 rooms side 9", lambda: random_world(rng, 3, 1, 9), 50, 1),
        ("random_world 9 rooms side 25", lambda: random_world(rng, 9, 3, 25), 20, 1),
        ("world_from_dict classic", lambda: world_from_dict(classic_dict), 500, 1),
        (
            "load_world five_rooms.json",
            lambda: load_world("examples/layouts/five_rooms.json"),
            200,
            1,
        ),
        ("render_rgb classic cell 16", lambda: render_rgb(classic, cell=16), 100, 1),
        ("render_png 25x25 cell 32", lambda: render_png(big, cell=32), 10, 1),
        ("env.step (100 per reset)", env_steps, 10, 100),
    ]
    print(f"{'operation':<32} {'per unit':>12} {'units/s':>12}")
    for name, operation, calls, units in cases:
        seconds = best_time(operation, calls, args.repeats) / units
        print(f"{name:<32} {seconds * 1e6:>10.1f}us {1 / seconds:>12,.0f}")


if __name__ == "__main__":
    main()
