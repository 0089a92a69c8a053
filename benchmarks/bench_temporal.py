"""Temporal commands: formula accuracy on held-out parts of the shared Gopalan et al. data.

The shared ``train.tsv`` (2,572 commands, 35 formulas) is the only temporal data here; its
test part is kept back. Two development splits are carved from it, never from a test file:

* **by sentence**: 20% of the distinct sentences (every copy of a held-out sentence goes with
  it, so "go to the red room", written by many workers, cannot be in both halves);
* **by formula**: every sentence of a few whole formulas held out (``--held-formulas``; one
  per shape, each a unit-argument pair whose unit and whose rooms, slot by slot, training
  still shows): the model must compose a callable unit with binding arguments it never saw
  together, DRAGGN's argument one level up.

A prediction is right when its formula is *equivalent* to the label's
(:func:`draggn.world.ltl.equivalent`: ``F & | R Y F C`` equals ``F & | Y R F C``). Each text
goes through the one grounding path (:func:`draggn.models.understand`, one step per command).
With ``--noise`` the held-out sentences are also perturbed as in ``benchmarks/robustness.py``
and the worst perturbation's cost is printed.

Models per architecture (``--archs``): trained on the training half alone (``real``), and on
it plus a synthetic corpus of temporal and plain goal commands in the crowd's four-room world
(``real+synth``). Training: Adam 1e-3, batch 32, ``--epochs`` epochs, reading text the
default model's way (normalised, spelling corrected).

    .venv/bin/python benchmarks/bench_temporal.py [--data ../shared/data/gopalan2018]
        [--archs i-draggn,h-draggn] [--epochs 30] [--seed 0] [--noise] [--planning]
        [--json OUT.json]

``--planning`` also prints the planning half (``benchmarks/bench_temporal_planning.py``): ms
per plan of A* over the product of world and formula against plain BFS over it, for every
formula shape and room binding in the classic and four-room worlds.
"""

from __future__ import annotations

import argparse
import json
import random
import time
from collections import Counter
from dataclasses import replace
from pathlib import Path
from typing import Any

import torch

from draggn.language.readers import Example, load_split
from draggn.language.synth import Mix, generate_corpus
from draggn.models import GroundingModel, TrainingConfig, train_model, understand
from draggn.models.config import Architecture, default_config
from draggn.models.evaluation import same_formula
from draggn.pipeline.default_model import DEFAULT_RECIPE
from draggn.world import load_world
from draggn.world.ltl import equivalent, parse_formula
from robustness import perturbed_texts  # this script's folder: the same perturbations

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_DATA = ROOT.parent / "shared" / "data" / "gopalan2018"
FOUR_ROOMS = ROOT / "examples" / "layouts" / "four_rooms.json"
SENTENCE_FRACTION = 0.2
SPLIT_SEED = 2018
#: one formula per shape; the unit and each slot's room stay in training through the others
HELD_FORMULAS = ("F R", "& F B G ! R", "F & Y F C", "F & | C Y F B", "F & R F Z")
#: the synthetic part of ``real+synth``, in the temporal data's convention (walks through two
#: rooms are routes, "go to the red room and push the chair ..." is ``deliverVia``): room
#: goals, temporal goals and deliveries, none of the paper's block goals
TEMPORAL_MIX = Mix(
    action=0.0,
    agent_goal=0.3,
    block_goal=0.0,
    both_goal=0.0,
    compound=0.0,
    mixed=0.0,
    two_blocks=0.0,
    temporal=0.6,
    deliver=0.1,
)


def _key(text: str) -> str:
    return " ".join(text.lower().split())


def sentence_split(rows: list[Example]) -> tuple[list[Example], list[Example]]:
    """20% of the distinct sentences held out, with every copy of each."""
    distinct = sorted({_key(row.text) for row in rows})
    random.Random(SPLIT_SEED).shuffle(distinct)
    held = set(distinct[: round(len(distinct) * SENTENCE_FRACTION)])
    return [r for r in rows if _key(r.text) not in held], [r for r in rows if _key(r.text) in held]


def formula_split(
    rows: list[Example], formulas: tuple[str, ...]
) -> tuple[list[Example], list[Example]]:
    """Every sentence of ``formulas`` held out (and no copy of one of them kept in training)."""
    held_formulas = [parse_formula(text) for text in formulas]

    def held(row: Example) -> bool:
        formula = row.task.steps[0].formula()
        return any(equivalent(formula, other) for other in held_formulas)

    test = [row for row in rows if held(row)]
    texts = {_key(row.text) for row in test}
    return [r for r in rows if not held(r) and _key(r.text) not in texts], test


def score(
    model: GroundingModel, rows: list[Example], texts: list[str]
) -> tuple[float, Counter[str]]:
    """Formula accuracy (%) of ``texts`` (``rows``' commands, maybe perturbed) and the
    mistakes as ``label -> reading`` counts, from one pass of :func:`understand`. A refusal
    or a movement is wrong; a reading is right when its formula is equivalent to the label's
    (:func:`draggn.models.evaluation.same_formula`)."""
    understood = understand(model, texts, segmenter=None)
    wrong: Counter[str] = Counter()
    for reading, row in zip(understood, rows, strict=True):
        if reading.task is None or not same_formula(row.task, reading.task):
            said = reading.task.label() if reading.task is not None else "(refused)"
            wrong[f"{row.label} -> {said}"] += 1
    return 100.0 * (len(rows) - wrong.total()) / len(rows), wrong


def train(arch: Architecture, examples: list[Example], seed: int, epochs: int) -> GroundingModel:
    config = replace(
        default_config(arch),
        normalize_numbers=True,
        normalize_text=True,
        min_word_count=DEFAULT_RECIPE.min_word_count,
        correct_spelling=True,
    )
    training = TrainingConfig(epochs=epochs, learning_rate=1e-3, batch_size=32)
    return train_model(arch, examples, seed=seed, config=config, training=training, progress=False)


def synthetic(size: int, seed: int) -> list[Example]:
    return generate_corpus(size, seed, load_world(FOUR_ROOMS), mix=TEMPORAL_MIX, routes=True)


def measure(args: argparse.Namespace) -> list[dict[str, Any]]:
    rows = load_split(args.data, "standard").train
    splits = {
        "sentence": sentence_split(rows),
        "formula": formula_split(rows, tuple(args.held_formulas.split(","))),
    }
    results = []
    for split_name, (train_rows, test_rows) in splits.items():
        for arch_name in [a for a in args.archs.split(",") if a]:
            arch = Architecture.parse(arch_name)
            for data_name in ("real", "real+synth"):
                examples = list(train_rows)
                if data_name == "real+synth":
                    examples += synthetic(args.synthetic, args.seed)
                started = time.perf_counter()
                model = train(arch, examples, args.seed, args.epochs)
                clean = {"clean": [r.text for r in test_rows]}
                texts = perturbed_texts(test_rows, args.seed) if args.noise else clean
                results_by_text = {name: score(model, test_rows, t) for name, t in texts.items()}
                scores = {name: accuracy for name, (accuracy, _) in results_by_text.items()}
                wrong = results_by_text["clean"][1]
                row = {
                    "split": split_name,
                    "arch": arch.value,
                    "data": data_name,
                    "train": len(examples),
                    "test": len(test_rows),
                    "accuracy": round(scores["clean"], 1),
                    "seconds": round(time.perf_counter() - started, 1),
                    "mistakes": [f"{pair} ({n})" for pair, n in wrong.most_common(6)],
                }
                if args.noise:
                    costs = {k: scores["clean"] - v for k, v in scores.items() if k != "clean"}
                    worst = max(costs, key=lambda k: costs[k])
                    row["worst_noise"] = worst
                    row["worst_cost"] = round(costs[worst], 1)
                results.append(row)
                print(_line(row), flush=True)
    return results


def _line(row: dict[str, Any]) -> str:
    noise = ""
    if "worst_cost" in row:
        noise = f"  worst noise {row['worst_noise']} -{row['worst_cost']}"
    return (
        f"{row['split']:9} {row['arch']:10} {row['data']:11} train {row['train']:5}  "
        f"test {row['test']:4}  formula {row['accuracy']:5.1f}%{noise}  ({row['seconds']} s)\n"
        f"          mistakes: {'; '.join(row['mistakes']) or 'none'}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", type=Path, default=DEFAULT_DATA)
    parser.add_argument("--archs", default="i-draggn,h-draggn")
    parser.add_argument("--epochs", type=int, default=30)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--synthetic", type=int, default=3000, help="synthetic commands added")
    parser.add_argument("--held-formulas", default=",".join(HELD_FORMULAS))
    parser.add_argument("--noise", action="store_true", help="also score perturbed sentences")
    parser.add_argument("--planning", action="store_true", help="also time the planner")
    parser.add_argument("--json", type=Path, help="also write the results as JSON here")
    args = parser.parse_args()
    torch.set_num_threads(1)
    if not args.data.is_dir():
        raise SystemExit(f"{args.data}: no temporal data here (pass --data)")
    results = measure(args)
    if args.json:
        args.json.write_text(json.dumps(results, indent=2) + "\n", encoding="utf-8")
    if args.planning:
        from bench_temporal_planning import main as planning_main  # this script's folder

        planning_main([])


if __name__ == "__main__":
    main()
