"""Synthetic-to-real transfer: train on the synthetic corpus only, test on real commands.

Trains a grounding model (I-DRAGGN by default) on ``--n`` synthetic commands of the classic
layout and evaluates exact-match accuracy on the real standard test split (and, for
reference, the unseen split's action test), printing one row per model seed and the mean.
``overall`` is the standard test split (actions and goals weighted by count);
``paper-ovr`` adds the unseen action column, as the paper's Table 3 "overall" does.

    .venv/bin/python benchmarks/synthetic_transfer.py --n 8000 --epochs 40 --seeds 0 1 2

The real data is read from ``--data`` (default ``../shared/data/draggn2017``); no real
command is ever trained on. ``--eval dev`` scores the real *train* split instead and may print
errors: that is what the generator is tuned against; test sentences are never printed.

Last measured (2 shared cores, ~60 s per seed):

    seed  action    goal  overall unseen-act paper-ovr
    mean 97.2%±0.5% 78.9%±1.8% 92.1%±0.7% 97.0%±0.0% 92.8%±0.6%
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections import Counter
from pathlib import Path

import torch

from draggn.language.readers import Example, load_split
from draggn.language.synth import MIXES, generate_corpus
from draggn.models.config import Architecture, default_config
from draggn.models.training import TrainingConfig, train_model

DEFAULT_DATA = Path(__file__).resolve().parents[2] / "shared" / "data" / "draggn2017"


def accuracy(model, examples: list[Example]) -> tuple[float, list[tuple[Example, str]]]:
    predictions = model.predict([e.text for e in examples])
    wrong = [
        (e, p.task.label()) for e, p in zip(examples, predictions, strict=True) if p.task != e.task
    ]
    return 1.0 - len(wrong) / max(len(examples), 1), wrong


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=8000, help="synthetic training commands")
    parser.add_argument("--corpus-seed", type=int, default=0)
    parser.add_argument("--seeds", type=int, nargs="+", default=[0], help="model seeds")
    parser.add_argument("--arch", default="i-draggn")
    parser.add_argument("--epochs", type=int, default=40)
    parser.add_argument("--lr", type=float, default=1e-3)
    parser.add_argument("--batch-size", type=int, default=32)
    parser.add_argument("--normalize-numbers", action="store_true")
    parser.add_argument("--mix", choices=sorted(MIXES), default="default")
    parser.add_argument("--data", type=Path, default=DEFAULT_DATA)
    parser.add_argument(
        "--errors",
        type=int,
        default=0,
        help="print this many errors (with --eval dev only: never tune on test sentences)",
    )
    parser.add_argument(
        "--eval",
        choices=("test", "dev"),
        default="test",
        help="test: the real standard test split; dev: the real standard TRAIN split, which "
        "the synthetic model never sees, for error analysis while improving the generator",
    )
    parser.add_argument("--threads", type=int, default=1, help="torch CPU threads")
    args = parser.parse_args()
    if args.errors and args.eval != "dev":
        parser.error("--errors needs --eval dev: test sentences must not guide the generator")
    torch.set_num_threads(args.threads)

    arch = Architecture.parse(args.arch)
    corpus = generate_corpus(args.n, args.corpus_seed, mix=MIXES[args.mix])
    standard = load_split(args.data, "standard")
    unseen = load_split(args.data, "unseen")
    config = type(default_config(arch))(normalize_numbers=args.normalize_numbers)
    training = TrainingConfig(epochs=args.epochs, batch_size=args.batch_size, learning_rate=args.lr)
    target = "TRAIN split (dev)" if args.eval == "dev" else "test split"
    print(f"evaluated on the real standard {target}")
    print(
        f"{arch.value}: {args.n} synthetic commands (corpus seed {args.corpus_seed}, mix "
        f"{args.mix}), {args.epochs} epochs, lr {args.lr}, batch {args.batch_size}, "
        f"normalize_numbers={args.normalize_numbers}"
    )
    header = (
        f"{'seed':>4} {'action':>7} {'goal':>7} {'overall':>8} {'unseen-act':>10} "
        f"{'paper-ovr':>9} {'time':>6}"
    )
    print(header)
    rows = []
    for seed in args.seeds:
        start = time.perf_counter()
        model = train_model(
            arch,
            corpus,
            seed=seed,
            config=config,
            training=training,
            progress=False,
            description=f"synthetic n={args.n}",
        )
        if args.eval == "dev":
            actions, goals = standard.train_actions, standard.train_goals
        else:
            actions, goals = standard.test_actions, standard.test_goals
        action, action_wrong = accuracy(model, actions)
        goal, goal_wrong = accuracy(model, goals)
        unseen_action, _ = accuracy(model, unseen.test_actions)
        n_a, n_g = len(actions), len(goals)
        overall = (action * n_a + goal * n_g) / (n_a + n_g)
        elapsed = time.perf_counter() - start
        n_u = len(unseen.test_actions)
        paper_overall = (overall * (n_a + n_g) + unseen_action * n_u) / (n_a + n_g + n_u)
        rows.append((action, goal, overall, unseen_action, paper_overall))
        print(
            f"{seed:>4} {action:>7.1%} {goal:>7.1%} {overall:>8.1%} {unseen_action:>10.1%} "
            f"{paper_overall:>9.1%} "
            f"{elapsed:>5.0f}s",
            flush=True,
        )
        if args.errors:
            confusions = Counter((e.label, predicted) for e, predicted in goal_wrong)
            for (gold, predicted), count in confusions.most_common(args.errors):
                print(f"     {count:>3} x  gold {gold!r:<52} predicted {predicted!r}")
            for e, predicted in goal_wrong[: args.errors]:
                print(f"     goal {e.text!r}: gold {e.label!r} predicted {predicted!r}")
            for e, predicted in action_wrong[: args.errors]:
                print(f"     action {e.text!r}: gold {e.label!r} predicted {predicted!r}")
    if len(rows) > 1:
        means = [statistics.mean(column) for column in zip(*rows, strict=True)]
        stds = [statistics.stdev(column) for column in zip(*rows, strict=True)]
        print(
            f"{'mean':>4} " + " ".join(f"{m:.1%}±{s:.1%}" for m, s in zip(means, stds, strict=True))
        )


if __name__ == "__main__":
    main()
