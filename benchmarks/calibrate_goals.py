"""Fit the default model's log-odds scale of goal confidences on real sentences it never saw.

The embedded default model trains on the synthetic corpus only, so the paper's *train*
split is data it never trained on: the place to fit how sure it should be. Every command
of the split is grounded as one step, as the paper's protocol does, by ``model.predict``
(the one path evaluation and the predictor share) with the scale switched off; then, per
kind of reading (movement or goal, by what the model read it as), the factor on the
log-odds that maximises the likelihood of right/wrong (``calibration.fit_log_odds_scale``).
Printed: the factors, and the ECE on the split before and after. The test splits are never
read.

    .venv/bin/python benchmarks/calibrate_goals.py [--data ../shared/data/draggn2017]
"""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

from draggn.language.readers import load_split
from draggn.language.schema import UnitKind
from draggn.models.calibration import fit_log_odds_scale, reliability, scaled_confidence
from draggn.models.reading import read_tokens
from draggn.models.storage import load_model
from draggn.pipeline.default_model import ensure_default_model

DEFAULT_DATA = Path(__file__).resolve().parents[2] / "shared" / "data" / "draggn2017"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", type=Path, default=DEFAULT_DATA)
    args = parser.parse_args()
    model = load_model(ensure_default_model())
    fitted = model.config.goal_confidence_scale
    model.config = replace(model.config, goal_confidence_scale=1.0)
    examples = load_split(args.data, "standard").train
    tokens = [list(read_tokens(model.config, model.vocabulary, e.text).tokens) for e in examples]
    predictions = model.predict([e.text for e in examples], tokens=tokens)
    by_kind: dict[UnitKind, tuple[list[float], list[bool]]] = {k: ([], []) for k in UnitKind}
    for example, prediction in zip(examples, predictions, strict=True):
        confidences, right = by_kind[prediction.task.steps[0].kind]
        confidences.append(prediction.confidence)
        right.append(prediction.task == example.task)
    scales = {kind: fit_log_odds_scale(*by_kind[kind]) for kind in UnitKind}
    for kind, (confidences, right) in by_kind.items():
        before = reliability(confidences, right).ece
        after = [scaled_confidence(c, scales[kind]) for c in confidences]
        print(
            f"{kind.value:<7} {len(right):5d} readings: log-odds scale {scales[kind]:.2f}; "
            f"ECE {100 * before:.1f}% -> {100 * reliability(after, right).ece:.1f}%"
        )
    print(f"the recipe's goal scale: {fitted:.2f}")


if __name__ == "__main__":
    main()
