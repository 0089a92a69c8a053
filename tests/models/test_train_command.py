"""``draggn train``'s defaults: the reproduction's recipe, said in --help; aliased rows out."""

from __future__ import annotations

import shutil

import pytest

from draggn.cli.main import main
from draggn.models import load_model


def test_help_says_the_defaults_are_the_reproduction_recipe(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["train", "--help"])
    assert exit_info.value.code == 0
    text = " ".join(capsys.readouterr().out.split())
    assert "Defaults are the recipe draggn reproduce trains with" in text
    assert "default 0.001 as draggn reproduce" in text
    assert "--learning-rate 0.0001 is the rate the paper states" in text
    assert "--stack-seeds" in text


@pytest.mark.parametrize("stacked", [False, True])
def test_train_leaves_out_aliased_rows_and_says_so(capsys, tmp_path, tiny_data_dir, stacked):
    """The unseen split's train set gets a ``West 3`` row (read as ``Left 3``, a pair the split
    holds out): it is left out with a note naming it, and the model never saw it."""
    data = tmp_path / "data"
    shutil.copytree(tiny_data_dir, data)
    train_file = data / "unseen" / "train_actions.tsv"
    rows = train_file.read_text(encoding="utf-8").splitlines()
    train_file.write_text("\n".join([*rows, "go west three steps\tWest 3"]) + "\n")
    out = tmp_path / "model"
    argv = ["train", "--arch", "single-rnn", "--data", str(data), "--split", "unseen"]
    argv += ["--epochs", "1", "--quiet", "--out", str(out)] + (["--stack-seeds"] if stacked else [])
    assert main(argv) == 0
    err = capsys.readouterr().err
    assert f"left out training row {train_file}:{len(rows) + 1}" in err
    assert "label 'West 3' read as 'Left 3'" in err
    model = load_model(out)
    assert model.metrics["data"]["examples"] == len(rows) - 1 + _goal_rows(data)
    assert model.metrics["training"]["learning_rate"] == 1e-3
    assert model.metrics["path"] == ("stacked" if stacked else "plain")
    assert "Left 3" not in {step.label() for step in model.space.pairs}


def _goal_rows(data) -> int:
    lines = (data / "unseen" / "train_goals.tsv").read_text(encoding="utf-8").splitlines()
    return len(lines) - 1
