"""Development splits carved from the TRAIN files only, for design choices (never the tests).

    .venv/bin/python benchmarks/dev_split.py --data ../shared/data/draggn2017 --arch h-draggn
        [--set field=value ...] [--seed 0] [--epochs 125] [--splits standard,unseen]
        [--synthetic N]

Two measurements, both from training data:

* ``dev_action`` / ``dev_goal``: the standard split's training set with 15% held out
  (a fixed permutation), exact match on the held-out actions and goals;
* ``dev_unseen``: the unseen split's training set with every action labelled ``Up 3`` or
  ``Left 4`` held out (about 180 commands), so that the model must compose a direction and a
  count it never saw together, as the unseen test does with other pairs.

Training as ``draggn reproduce --action-text words``: Adam, batch 16, learning rate 1e-3.
``--set`` overrides config fields (``--set dropout=0.2 --set shared_encoder=true``).
``--synthetic N`` adds N synthetic commands of the paper's kinds, drawn as ``draggn sweep
--synthetic`` draws them: none has a step that the dev set holds out (``Up 3``, ``Left 4``)
or that the real unseen test holds out, so composition is still measured on pairs never
trained on.
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from dataclasses import replace
from typing import Any

import torch

from draggn.language.readers import Example, Split, load_split
from draggn.language.schema import UnitKind
from draggn.models import Architecture, GroundingModel, TrainingConfig, train_model
from draggn.models.config import config_for_action_text
from draggn.models.sweep import synthetic_examples

DEV_FRACTION = 0.15
UNSEEN_DEV_LABELS = ("Up 3", "Left 4")


def _train(data: str, split_name: str) -> list[Example]:
    split = load_split(data, split_name)
    return [example for example in split.train if example.aliased_from is None]


def standard_dev(data: str) -> tuple[list[Example], list[Example]]:
    train = _train(data, "standard")
    order = torch.randperm(len(train), generator=torch.Generator().manual_seed(2017)).tolist()
    held = round(len(train) * DEV_FRACTION)
    return [train[i] for i in order[held:]], [train[i] for i in order[:held]]


def unseen_dev(data: str) -> tuple[list[Example], list[Example]]:
    train = _train(data, "unseen")
    held = [e for e in train if e.kind is UnitKind.ACTION and e.label in UNSEEN_DEV_LABELS]
    return [e for e in train if e not in held], held


def with_synthetic(train: list[Example], held_out: list[Example], count: int) -> list[Example]:
    """``train`` plus ``count`` synthetic commands, none with a step of ``held_out`` (the
    dev set and the real unseen test) that ``train`` lacks; a split of these is what the
    sweep's synthetic draw reads them from."""
    if count == 0:
        return train
    return train + synthetic_examples(count, Split("dev", train, [], held_out, []))


def accuracy(model: GroundingModel, examples: list[Example]) -> tuple[float, list[str]]:
    """Exact match (%) and the most common mistakes, as ``gold -> predicted (count)``."""
    predictions = model.predict([e.text for e in examples], kind=examples[0].kind)
    wrong: Counter[str] = Counter()
    for prediction, example in zip(predictions, examples, strict=True):
        if prediction.task != example.task:
            wrong[f"{example.label} -> {prediction.task.label()}"] += 1
    right = len(examples) - sum(wrong.values())
    return 100.0 * right / len(examples), [f"{k} ({n})" for k, n in wrong.most_common(4)]


def json_or_text(text: str) -> Any:
    """A ``--set`` value: JSON where it parses (``true``, ``0.3``), else the text."""
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        return text


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", required=True)
    parser.add_argument("--arch", required=True, choices=[a.value for a in Architecture])
    parser.add_argument("--set", action="append", default=[], metavar="FIELD=VALUE")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--epochs", type=int, default=125)
    parser.add_argument("--splits", default="standard,unseen", help="which dev splits to run")
    parser.add_argument("--synthetic", type=int, default=0, help="synthetic commands added")
    args = parser.parse_args()
    arch = Architecture(args.arch)
    overrides = {k: json_or_text(v) for k, v in (item.split("=", 1) for item in args.set)}
    config = replace(config_for_action_text(arch, "words"), **overrides)
    training = TrainingConfig(epochs=args.epochs, learning_rate=1e-3)
    row: dict[str, Any] = {
        "arch": arch.value,
        "seed": args.seed,
        "set": overrides,
        "synthetic": args.synthetic,
    }
    carve = {"standard": standard_dev, "unseen": unseen_dev}
    unseen_test = load_split(args.data, "unseen").test_actions if args.synthetic else []
    for name in args.splits.split(","):
        train, dev = carve[name](args.data)
        train = with_synthetic(train, [*dev, *unseen_test], args.synthetic)
        model = train_model(arch, train, seed=args.seed, config=config, training=training)
        row[f"{name}_epoch_seconds"] = model.metrics["seconds"] / len(model.metrics["epochs"])
        for kind in UnitKind:
            part = [e for e in dev if e.kind is kind]
            if part:
                column = {"standard": f"dev_{kind.value}", "unseen": "dev_unseen"}[name]
                row[column], row[f"{column}_mistakes"] = accuracy(model, part)
                row[column] = round(row[column], 1)
        print(json.dumps(row), flush=True)


if __name__ == "__main__":
    main()
