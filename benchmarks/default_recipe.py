"""Train the embedded default model's recipe with another architecture or settings, to ask
whether it would make a better default.

The default model trains on synthetic commands only, so "would H-DRAGGN be a better default"
is asked of the default recipe with H-DRAGGN in it, not of a model trained on the real data.
This trains that model into ``--out`` (a usual model directory); measure it as the default
is measured, with ``--model``::

    .venv/bin/python benchmarks/default_recipe.py --arch h-draggn \\
        --set arguments_read_features=true --out /tmp/hdef/model
    draggn evaluate --model /tmp/hdef/model --data ../shared/data/draggn2017 --split standard \\
        --execute --calibration
    .venv/bin/python benchmarks/everyday.py --model /tmp/hdef/model

``--set FIELD=VALUE`` sets a field of the architecture's config the recipe does not (values
read as JSON where they parse: ``true``, ``0.3``). Printed: the training time.
"""

from __future__ import annotations

import argparse
import time
from dataclasses import replace
from pathlib import Path

from dev_split import json_or_text
from draggn.models.config import Architecture
from draggn.pipeline import default_model


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--arch", required=True, choices=[a.value for a in Architecture])
    parser.add_argument("--set", action="append", default=[], metavar="FIELD=VALUE")
    parser.add_argument("--out", required=True, type=Path, help="the model directory to write")
    args = parser.parse_args()
    overrides = {k: json_or_text(v) for k, v in (item.split("=", 1) for item in args.set)}
    # the recipe's stacked path is I-DRAGGN's: any other architecture trains on the plain one
    recipe = replace(default_model.DEFAULT_RECIPE, arch=args.arch)
    started = time.perf_counter()
    default_model._train_default(recipe, args.out, progress=True, config_overrides=overrides)
    print(f"trained {args.arch} {overrides} in {time.perf_counter() - started:.0f} s: {args.out}")


if __name__ == "__main__":
    main()
