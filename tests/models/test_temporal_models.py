"""Temporal commands through the model commands: training on a ``text<TAB>ltl`` data
directory, and scoring an ltl file by formula equivalence and by the executed run."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import pytest

from draggn.cli.main import main
from draggn.language.schema import CallableUnit, Task, parse_label
from draggn.models import load_model
from draggn.models.evaluation import same_formula
from draggn.world.ltl import equivalent, parse_formula

COLORS = {"red": "R", "blue": "B", "green": "C", "yellow": "Y"}


def _rows() -> list[tuple[str, str]]:
    rows = []
    for (a, la), (b, lb) in itertools.permutations(COLORS.items(), 2):
        rows += [
            (f"go to the {a} room but avoid the {b} room", f"& F {la} G ! {lb}"),
            (f"go through the {b} room to the {a} room", f"F & {lb} F {la}"),
        ]
    for color, letter in COLORS.items():
        rows.append((f"go to the {color} room", f"F {letter}"))
    return rows


def _write(path: Path, rows: list[tuple[str, str]]) -> Path:
    body = "".join(f"{text}\t{ltl}\n" for text, ltl in rows)
    path.write_text("text\tltl\n" + body, encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def temporal_model(tmp_path_factory: pytest.TempPathFactory) -> Path:
    data = tmp_path_factory.mktemp("temporal-data")
    _write(data / "train.tsv", _rows())
    out = tmp_path_factory.mktemp("temporal") / "model"
    argv = ["train", "--arch", "i-draggn", "--data", str(data), "--seed", "0", "--epochs", "30"]
    assert main([*argv, "--learning-rate", "0.01", "--quiet", "--out", str(out)]) == 0
    return out


def test_training_on_temporal_data_predicts_every_unit(temporal_model: Path) -> None:
    model = load_model(temporal_model)
    assert set(model.space.units) == set(CallableUnit)  # the saved output space
    predictions = model.predict(["go to the green room but avoid the red room"])
    assert predictions[0].task.steps[0].unit is CallableUnit.REACH_AVOIDING


def test_evaluate_ltl_file_scores_formulas_and_runs(
    capsys: pytest.CaptureFixture[str], temporal_model: Path, tmp_path: Path
) -> None:
    rows = _rows()[:6]
    path = _write(tmp_path / "held.tsv", rows)
    argv = ["evaluate", "--model", str(temporal_model), "--file", str(path), "--segments", "none"]
    assert main([*argv, "--execute", "--layout", "four-rooms", "--json"]) == 0
    columns = json.loads(capsys.readouterr().out)["columns"]
    assert columns["formula"]["total"] == len(rows)
    assert columns["formula"]["correct"] >= columns["exact"]["correct"]
    # the labels' own runs: every formula here is satisfiable in four rooms except those
    # that avoid the blue room, where the robot starts
    avoid_blue = sum(ltl.endswith("! B") for _, ltl in rows)
    assert columns["label_executed"]["correct"] == len(rows) - avoid_blue


@pytest.mark.parametrize(
    ("expected", "predicted", "same"),
    [
        ("F & | R Y F C", "F & | Y R F C", True),  # "red or yellow" = "yellow or red"
        ("& F C G ! R", "& F C G ! R", True),
        ("& F C G ! R", "& F R G ! C", False),
        ("F & B F C", "F & C F B", False),
        ("F C", "F & B F C", False),  # a route is more than its end
        ("Left 2 | F & B F C", "Left 2 | F & B F C", True),
        ("Left 2 | F & B F C", "Left 3 | F & B F C", False),
        # goals one after another mean the route through them
        ("F & B F C", "F B | F C", True),
        ("F & R F B | F C", "F R | F B | F C", True),
        ("F & B F C", "F C | F B", False),
        ("F B | F C", "& F B G ! R | F C", False),  # a constraint before "then": no route
    ],
)
def test_formula_column_compares_meanings(expected: str, predicted: str, same: bool) -> None:
    assert same_formula(parse_label(expected), parse_label(predicted)) is same
    assert isinstance(parse_label(expected), Task)


@pytest.mark.parametrize(
    ("label", "formula"),
    [
        ("F B", "F B"),
        ("F B | F C", "F (B & F C)"),
        ("F R | F B | F C", "F (R & F (B & F C))"),
        ("F B | & F C G ! R", "F (B & (F C & G !R))"),  # then reach C, from there avoiding R
        ("F & B F C | F R", "F (B & F (C & F R))"),
        ("& F B G ! R | F C", None),
        ("Left 2 | F C", None),
    ],
)
def test_goals_one_after_another_are_one_formula(label: str, formula: str | None) -> None:
    meaning = parse_label(label).formula()
    if formula is None:
        assert meaning is None
    else:
        assert meaning is not None and equivalent(meaning, parse_formula(formula))
