"""Robustness to how people type: exact match on the real standard test sets, perturbed.

Every command of the real standard test sets (295 actions, 114 goals) is perturbed in one
way at a time (``draggn.language.noise.PERTURBATIONS``: a typo in a colour or direction
word, a typo in another word, casing, "!!!", " ??", ".", an emoji, "please", "um", "robot,",
"can you ...?") and grounded as users' commands are, through the one grounding path
(``draggn.models.understand``: reading with normalisation and spelling correction, the "not
understood" gates, one step per command as the paper's test sets are segments). A refused
command counts as wrong. Printed: exact match per perturbation and model, and the cost of
each perturbation against the clean text, in points.

    .venv/bin/python benchmarks/robustness.py [--data ../shared/data/draggn2017]
        [--archs i-draggn] [--epochs 125] [--seed 0] [--json OUT.json] [--on test|train]

Models: the embedded default model (synthetic data only) and, per ``--archs``, a model of
that architecture trained on the real standard train split (words, Adam 1e-3, batch 16, as
``draggn reproduce --action-text words``), once as the paper read text (raw tokens) and
once reading it the default model's way (``+read``: normalised text, spelling correction).
Typos are seeded: the same ``--seed`` gives the same perturbed texts.
"""

from __future__ import annotations

import argparse
import json
import random
import time
from dataclasses import replace
from pathlib import Path

import torch

from draggn.language.noise import PERTURBATIONS
from draggn.language.readers import Example, load_split
from draggn.models import GroundingModel, TrainingConfig, train_model, understand
from draggn.models.config import Architecture, config_for_action_text
from draggn.pipeline.default_model import DEFAULT_RECIPE, ensure_default_model

DEFAULT_DATA = Path(__file__).resolve().parents[2] / "shared" / "data" / "draggn2017"


def exact_match(model: GroundingModel, examples: list[Example], texts: list[str]) -> float:
    understood = understand(model, texts, segmenter=None)
    right = sum(u.task == e.task for u, e in zip(understood, examples, strict=True))
    return 100.0 * right / len(examples)


def perturbed_texts(examples: list[Example], seed: int) -> dict[str, list[str]]:
    """Each perturbation applied to every command, with its own seeded generator."""
    texts = {}
    for index, (name, perturb) in enumerate(PERTURBATIONS.items()):
        rng = random.Random(seed * 1000 + index)
        texts[name] = [perturb(rng, e.text) for e in examples]
    return texts


def real_model(arch: Architecture, train: list[Example], seed: int, epochs: int, read: bool):
    config = config_for_action_text(arch, "words")
    if read:
        config = replace(
            config,
            normalize_text=True,
            min_word_count=DEFAULT_RECIPE.min_word_count,
            correct_spelling=True,
        )
    training = TrainingConfig(epochs=epochs, learning_rate=1e-3, batch_size=16)
    return train_model(arch, train, seed=seed, config=config, training=training, progress=False)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", type=Path, default=DEFAULT_DATA)
    parser.add_argument("--archs", default="i-draggn", help="comma-separated; '' for none")
    parser.add_argument("--epochs", type=int, default=125)
    parser.add_argument("--seed", type=int, default=0, help="model and typo seed")
    parser.add_argument("--json", type=Path, help="also write the table as JSON here")
    parser.add_argument(
        "--on", choices=("test", "train"), default="test",
        help="the standard split's test sets (the table in docs/), or its train sets: for "
        "choosing a reading rule without looking at the tests (only with --archs '': the "
        "real models train on them)",
    )  # fmt: skip
    args = parser.parse_args()
    torch.set_num_threads(1)

    split = load_split(args.data, "standard")
    if args.on == "train" and args.archs:
        parser.error("--on train scores the real models on their own training data: add --archs ''")
    if args.on == "train":
        examples = split.train_actions + split.train_goals
    else:
        examples = split.test_actions + split.test_goals
    texts = perturbed_texts(examples, args.seed)
    train = [e for e in split.train if e.aliased_from is None]  # the West 3 row, as reproduce
    models: dict[str, GroundingModel] = {}
    from draggn.models import load_model

    models["default"] = load_model(ensure_default_model(progress=False))
    for name in filter(None, args.archs.split(",")):
        arch = Architecture.parse(name)
        for read in (False, True):
            started = time.perf_counter()
            label = f"{arch.value}{'+read' if read else ''}"
            models[label] = real_model(arch, train, args.seed, args.epochs, read)
            print(f"trained {label} in {time.perf_counter() - started:.0f}s", flush=True)

    table = {
        label: {name: exact_match(model, examples, batch) for name, batch in texts.items()}
        for label, model in models.items()
    }
    width = max(len(name) for name in PERTURBATIONS)
    print(f"exact match (%) on the real standard {args.on} sets ({len(examples)} commands)")
    print(f"{'perturbation':<{width}}  " + "  ".join(f"{label:>16}" for label in table))
    for name in PERTURBATIONS:
        cells = []
        for scores in table.values():
            cost = scores[name] - scores["clean"]
            cells.append(f"{scores[name]:6.1f} ({cost:+5.1f})")
        print(f"{name:<{width}}  " + "  ".join(f"{cell:>16}" for cell in cells))
    worst = {
        label: min(scores[name] - scores["clean"] for name in PERTURBATIONS)
        for label, scores in table.items()
    }
    print("worst cost: " + ", ".join(f"{label} {cost:+.1f}" for label, cost in worst.items()))
    if args.json:
        args.json.write_text(json.dumps({"exact_match": table, "worst": worst}, indent=2) + "\n")


if __name__ == "__main__":
    main()
