"""Interrupts that lose nothing: Ctrl-C at any step of ``draggn train`` leaves the model
directory either as it was or holding a complete model that says how far it got."""

from __future__ import annotations

import json
import os
import signal
from collections.abc import Iterator
from pathlib import Path

import pytest
import torch
from safetensors.torch import load_file

from draggn.cli import main as cli_main
from draggn.cli.main import main
from draggn.errors import ModelWarning
from draggn.models import load_model, storage

EPOCHS = 30


def train_argv(out: Path, epochs: int = EPOCHS, *extra: str) -> list[str]:
    return [
        "train", "--arch", "j-draggn", "--synthetic", "60", "--seed", "0",
        "--epochs", str(epochs), "--quiet", "--out", str(out), *extra,
    ]  # fmt: skip


@pytest.fixture()
def ctrl_c_at(monkeypatch: pytest.MonkeyPatch) -> Iterator[dict[str, int]]:
    """Set ``ctrl_c_at["step"]``: Ctrl-C arrives during that optimiser step (1-based)."""
    plan = {"step": 0, "calls": 0}
    original = torch.optim.Adam.step

    def step(self, *args, **kwargs):
        plan["calls"] += 1
        if plan["calls"] == plan["step"]:
            raise KeyboardInterrupt
        return original(self, *args, **kwargs)

    monkeypatch.setattr(torch.optim.Adam, "step", step)
    yield plan


@pytest.fixture(scope="module")
def steps_per_epoch(tmp_path_factory: pytest.TempPathFactory) -> int:
    """Optimiser steps in one epoch of the training :func:`train_argv` runs."""
    calls = {"n": 0}
    original = torch.optim.Adam.step

    def counting(self, *args, **kwargs):
        calls["n"] += 1
        return original(self, *args, **kwargs)

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(torch.optim.Adam, "step", counting)
        assert main(train_argv(tmp_path_factory.mktemp("count") / "m", epochs=1)) == 0
    return calls["n"]


def snapshot(directory: Path) -> dict[str, bytes]:
    return {path.name: path.read_bytes() for path in sorted(directory.iterdir())}


@pytest.mark.parametrize("step", [1, 2])
def test_ctrl_c_before_the_first_epoch_saves_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], ctrl_c_at: dict[str, int], step: int
) -> None:
    ctrl_c_at["step"] = step
    out = tmp_path / "model"
    assert main(train_argv(out)) == 130
    err = capsys.readouterr().err
    assert "before the first epoch completed; nothing saved" in err and err.count("\n") == 1
    assert not out.exists() and list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("epochs_done", [1, 2])
@pytest.mark.parametrize("into_epoch", [1, 2])
def test_ctrl_c_keeps_the_last_completed_epoch(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    ctrl_c_at: dict[str, int],
    steps_per_epoch: int,
    epochs_done: int,
    into_epoch: int,
) -> None:
    """The saved weights are exactly those of an uninterrupted run of ``epochs_done``
    epochs: the half-updated batch Ctrl-C landed in is thrown away."""
    ctrl_c_at["step"] = epochs_done * steps_per_epoch + into_epoch
    out = tmp_path / "interrupted"
    assert main(train_argv(out)) == 130
    assert capsys.readouterr().out.startswith(f"interrupted j-draggn for {epochs_done} epoch(s)")
    ctrl_c_at["step"] = 0  # no more interrupts
    reference = tmp_path / "reference"
    assert main(train_argv(reference, epochs=epochs_done)) == 0
    got = load_file(str(out / "weights.safetensors"))
    expected = load_file(str(reference / "weights.safetensors"))
    assert all(torch.equal(got[name], expected[name]) for name in expected)
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["interrupted"] is True and len(metrics["epochs"]) == epochs_done


@pytest.mark.parametrize("when", ["before the first epoch", "after an epoch"])
def test_an_interrupted_retrain_never_replaces_a_good_model(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    ctrl_c_at: dict[str, int],
    steps_per_epoch: int,
    when: str,
) -> None:
    out = tmp_path / "model"
    assert main(train_argv(out, epochs=2)) == 0
    before = snapshot(out)
    ctrl_c_at["calls"] = 0
    ctrl_c_at["step"] = 1 if when == "before the first epoch" else steps_per_epoch + 1
    assert main(train_argv(out)) == 130
    captured = capsys.readouterr()
    assert snapshot(out) == before
    checkpoint = tmp_path / "model.interrupted"
    if when == "before the first epoch":
        assert not checkpoint.exists()
    else:
        assert f"saved to {checkpoint} ({out} holds a model and was left as it was)" in (
            captured.out
        )
        with pytest.warns(ModelWarning, match="interrupted after 1 of 30 epoch"):
            load_model(checkpoint)


def test_an_unfinished_model_loads_with_a_warning_and_run_says_so(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], ctrl_c_at: dict[str, int], steps_per_epoch
) -> None:
    ctrl_c_at["step"] = steps_per_epoch + 1
    out = tmp_path / "model"
    assert main(train_argv(out)) == 130
    ctrl_c_at["step"] = 0
    capsys.readouterr()
    code = main(["run", "go up two steps", "--model", str(out), "--quiet", "--json"])
    err = capsys.readouterr().err
    assert code in (0, 1)
    lines = [line for line in err.splitlines() if line.startswith("warning:")]
    assert lines == [
        f"warning: model {out}: its training was interrupted after 1 of {EPOCHS} epoch(s); "
        "its groundings may be guesses"
    ]


def test_fewer_epochs_than_asked_warns_even_without_the_interrupted_flag(tmp_path: Path) -> None:
    out = tmp_path / "model"
    assert main(train_argv(out, epochs=1)) == 0
    path = out / "metrics.json"
    metrics = json.loads(path.read_text())
    metrics["training"]["epochs"] = 99
    path.write_text(json.dumps(metrics))
    with pytest.warns(ModelWarning, match="trained for only 1 of 99 epoch"):
        load_model(out)


def test_a_finished_model_loads_without_a_warning(tmp_path: Path) -> None:
    import warnings

    out = tmp_path / "model"
    assert main(train_argv(out, epochs=1)) == 0
    with warnings.catch_warnings():
        warnings.simplefilter("error", ModelWarning)
        load_model(out)


def test_ctrl_c_while_saving_finishes_the_save_first(
    tmp_path: Path, trained, monkeypatch: pytest.MonkeyPatch
) -> None:
    out = tmp_path / "model"
    trained["j-draggn"].save(out)
    original = storage.save_file

    def interrupted_save(*args, **kwargs):
        os.kill(os.getpid(), signal.SIGINT)  # Ctrl-C arrives in the middle of the save
        return original(*args, **kwargs)

    monkeypatch.setattr(storage, "save_file", interrupted_save)
    with pytest.raises(KeyboardInterrupt):
        trained["i-draggn"].save(out)
    assert load_model(out).arch.value == "i-draggn"  # the new model, whole
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model"]  # no staging left


def test_ctrl_c_during_start_up_is_one_line(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    def slow_import(_argv: object) -> None:
        raise KeyboardInterrupt  # as if pressed while torch was being imported

    monkeypatch.setattr(cli_main, "build_parser", slow_import)
    assert main(["run", "go up"]) == 130
    assert capsys.readouterr().err == "interrupted\n"
