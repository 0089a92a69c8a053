"""End-to-end speed of the predictor and of a warm ``draggn run`` (prints a table).

Usage: ``python benchmarks/bench_pipeline.py [--repeats N]``. Uses the default model (trains it
first if it is not cached). Wall times on a shared machine are noisy, so each figure is a
median, and the CLI is shown beside ``draggn execute`` (no model) run the same way, as a
baseline for interpreter start-up. Grounding alone is timed twice in the same process: the
NumPy reader every command goes through, and the PyTorch network it is proven equal to (the
reference, imported only for this comparison).
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

from draggn.pipeline import Predictor
from draggn.world import classic_state

COMMANDS = (
    "go to the red room",
    "take the basket to the green room",
    "go up three steps",
    "walk two steps west then go to the blue room",
    "take the basket to the green room and go to the blue room",
)


def median_seconds(run: Callable[[], object], repeats: int) -> float:
    times = []
    for _ in range(repeats):
        started = time.perf_counter()
        run()
        times.append(time.perf_counter() - started)
    return statistics.median(times)


def cli_seconds(arguments: list[str], repeats: int) -> float:
    draggn = Path(sys.executable).with_name("draggn")
    command = [str(draggn), *arguments]
    return median_seconds(
        lambda: subprocess.run(command, capture_output=True, check=False), repeats
    )


def grounding(predictor: Predictor, repeats: int) -> None:
    """Median time of ``model.predict`` on one command: NumPy reader against PyTorch."""
    import torch

    from draggn.models import GroundingModel
    from draggn.models.decoding import decoding_logits, one_thread
    from draggn.models.outputs import Allowed

    model = predictor.model
    twin = GroundingModel(  # the same weights, read by PyTorch
        model.arch, model.config, model.vocabulary, model.space, weights=model.weight_arrays()
    )
    network = twin.network

    def reference(text: str) -> object:
        tokens = [twin.tokens(text)]
        with torch.inference_mode(), one_thread():
            scores = decoding_logits(network, twin.network_input(tokens), twin.config)
        return twin.space.decode(scores, Allowed())

    print("grounding one command (model.predict), in process, ms")
    print(f"{'command':60s} {'numpy':>8s} {'pytorch':>8s} {'ratio':>7s}")
    for text in COMMANDS:
        fast = median_seconds(lambda t=text: model.predict([t]), repeats)
        slow = median_seconds(lambda t=text: reference(t), repeats)
        print(f"{text:60s} {fast * 1000:8.2f} {slow * 1000:8.2f} {slow / fast:6.1f}x")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    predictor = Predictor.default()
    state = classic_state()
    print("predictor.run, in process (median of", args.repeats * 4, "calls)")
    print(f"{'command':60s} {'ms':>8s} {'actions':>8s}")
    for text in COMMANDS:
        seconds = median_seconds(lambda t=text: predictor.run(t, state), args.repeats * 4)
        actions = len(predictor.run(text, state).actions)
        print(f"{text:60s} {seconds * 1000:8.1f} {actions:8d}")
    print()
    grounding(predictor, args.repeats * 4)
    print()
    run_s = cli_seconds(["run", "take the basket to the green room", "--json"], args.repeats)
    base_s = cli_seconds(["execute", "--actions", "south", "--json"], args.repeats)
    print(f"warm `draggn run` (whole process)      {run_s:6.2f} s   (target <= 2 s)")
    print(f"`draggn execute` baseline (no model)   {base_s:6.2f} s")
    print(f"ratio run / execute                    {run_s / base_s:6.1f} x")


if __name__ == "__main__":
    main()
