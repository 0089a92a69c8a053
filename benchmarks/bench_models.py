"""Speed of the grounding models: single-command latency, batch throughput, training epoch.

    .venv/bin/python benchmarks/bench_models.py [--data ../shared/data/draggn2017] [--repeats N]
        [--action-text words|characters] [--archs i-draggn,h-draggn]

Prints one table row per architecture. Latency is the median wall time of
``model.predict([text])`` for one command (tokenising, forward pass, decoding); throughput is
commands per second through ``model.predict`` in one call of 512 commands; the training columns
are the CPU seconds of one epoch (Adam, batch 16) on the standard split's training set when
``--data`` is given, else on a synthetic corpus of the same size: one seed on the plain path
(the network as written, the default) and on the stacked path (``stack_seeds``), then three
seeds each way (plain: one after another; stacked: one batched network; H-DRAGGN has no
stacked path and shows the plain time in both). One torch thread throughout,
as in training. ``--action-text characters`` measures models that read action commands as
characters, as ``draggn reproduce`` trains them (the commands are then timed as actions).
Numbers depend on the machine and its load; nothing here asserts on them.
"""

from __future__ import annotations

import argparse
import statistics
import time

import torch

from draggn.language.readers import load_split
from draggn.language.schema import UnitKind
from draggn.language.synth import generate_corpus
from draggn.models import Architecture, TrainingConfig, train_model
from draggn.models.config import ACTION_TEXT_WORDS, ACTION_TEXTS, config_for_action_text
from draggn.models.training import train_models

COMMANDS = [
    "go up three steps",
    "take the basket to the green room",
    "move two spaces to the left and then stop",
    "go to the red room, push the chair into the blue room and come back to the green room",
]


def epoch_seconds(arch: Architecture, train, config, seeds: int, stacked: bool) -> float:
    """CPU seconds of one training epoch of ``seeds`` seeds on the plain or the stacked path.

    Process CPU time, not wall time: on a shared machine the wall time mostly measures the
    other processes (one torch thread, so CPU time is this run's work). It includes the
    set-up (vocabulary, tensors, networks), the same for both paths and small beside an
    epoch.
    """
    training = TrainingConfig(epochs=1, stack_seeds=stacked)
    started = time.process_time()
    train_models(
        arch, train, seeds=list(range(seeds)), config=config, training=training, progress=False
    )
    return time.process_time() - started


def measure(arch: Architecture, train, repeats: int, action_text: str) -> dict[str, float]:
    config = config_for_action_text(arch, action_text)
    model = train_model(arch, train, seed=0, config=config, epochs=1, progress=False)
    timings = {
        f"{way}_{seeds}": epoch_seconds(arch, train, config, seeds, way == "stacked")
        for seeds in (1, 3)
        for way in ("plain", "stacked")
    }
    kind = UnitKind.ACTION  # read only by models that read actions as characters
    latencies = []
    for i in range(repeats):
        text = COMMANDS[i % len(COMMANDS)]
        start = time.perf_counter()
        model.predict([text], kind=kind)
        latencies.append(time.perf_counter() - start)
    batch = [COMMANDS[i % len(COMMANDS)] for i in range(512)]
    model.predict(batch, kind=kind)  # warm up
    start = time.perf_counter()
    rounds = max(1, repeats // 100)
    for _ in range(rounds):
        model.predict(batch, kind=kind)
    throughput = rounds * len(batch) / (time.perf_counter() - start)
    return {
        "latency_ms": 1000 * statistics.median(latencies),
        "p90_ms": 1000 * statistics.quantiles(latencies, n=10)[-1],
        "throughput": throughput,
        **timings,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", help="DRAGGN data directory (standard split trains)")
    parser.add_argument("--repeats", type=int, default=300)
    parser.add_argument("--action-text", choices=ACTION_TEXTS, default=ACTION_TEXT_WORDS)
    parser.add_argument(
        "--archs", default=",".join(a.value for a in Architecture),
        help="comma-separated architectures to measure (default all, H-DRAGGN included)",
    )  # fmt: skip
    args = parser.parse_args()
    torch.set_num_threads(1)
    if args.data:
        train = load_split(args.data, "standard").train
        source = f"{args.data} standard train ({len(train)})"
    else:
        train = generate_corpus(3677, seed=0)
        source = "synthetic corpus (3677)"
    print(
        f"training data for the epoch column: {source}; torch threads: 1; "
        f"action commands read as {args.action_text}"
    )
    print(
        f"{'model':<11} {'latency ms':>10} {'p90 ms':>8} {'cmds/s (batch 512)':>19} "
        f"{'epoch CPU s: plain':>18} {'stacked':>8} {'3 seeds plain':>14} {'stacked':>8}"
    )
    for arch in (Architecture.parse(name) for name in args.archs.split(",")):
        row = measure(arch, train, args.repeats, args.action_text)
        print(
            f"{arch.value:<11} {row['latency_ms']:>10.2f} {row['p90_ms']:>8.2f} "
            f"{row['throughput']:>19.0f} {row['plain_1']:>18.2f} {row['stacked_1']:>8.2f} "
            f"{row['plain_3']:>14.2f} {row['stacked_3']:>8.2f}"
        )


if __name__ == "__main__":
    main()
