"""Model directories: every kind of damage is refused with a clear ModelError."""

from __future__ import annotations

import json
import pickle
from collections.abc import Callable
from pathlib import Path

import pytest
import torch
from safetensors.torch import save_file

from draggn.cli.main import main
from draggn.errors import ModelError
from draggn.models import load_model


@pytest.fixture()
def saved(trained, tmp_path) -> Path:
    directory = tmp_path / "model"
    trained["j-draggn"].save(directory)
    return directory


def _edit_json(name: str, change: Callable[[dict], None]) -> Callable[[Path], None]:
    def damage(directory: Path) -> None:
        path = directory / name
        data = json.loads(path.read_text())
        change(data)
        path.write_text(json.dumps(data))

    return damage


def _truncate_weights(directory: Path) -> None:
    path = directory / "weights.safetensors"
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])


def _pickle_as_weights(directory: Path) -> None:
    weights = {"core.embedding.weight": torch.zeros(3, 3).numpy()}
    (directory / "weights.safetensors").write_bytes(pickle.dumps(weights))


def _wrong_shapes(directory: Path) -> None:
    _edit_json("config.json", lambda d: d["config"].update(hidden_size=7))(directory)


def _missing_tensor(directory: Path) -> None:
    from safetensors.torch import load_file

    tensors = load_file(str(directory / "weights.safetensors"))
    tensors.pop(sorted(tensors)[0])
    save_file(tensors, str(directory / "weights.safetensors"))


def _nan_tensor(directory: Path) -> None:
    from safetensors.torch import load_file

    tensors = load_file(str(directory / "weights.safetensors"))
    name = sorted(tensors)[0]
    tensors[name] = torch.full_like(tensors[name], float("nan"))
    save_file(tensors, str(directory / "weights.safetensors"))


DAMAGE: dict[str, tuple[Callable[[Path], None], str]] = {
    "missing config": (lambda d: (d / "config.json").unlink(), "config.json is missing"),
    "missing weights": (lambda d: (d / "weights.safetensors").unlink(), "weights.safetensors"),
    "missing vocabulary": (lambda d: (d / "vocabulary.json").unlink(), "vocabulary.json"),
    "bad JSON": (lambda d: (d / "config.json").write_text("{not json"), "not valid JSON"),
    "not a model config": (_edit_json("config.json", lambda d: d.update(format="x")), "format"),
    "wrong version": (
        _edit_json("config.json", lambda d: d.update(format_version=99)),
        "version 99",
    ),
    "unknown arch": (
        _edit_json("config.json", lambda d: d.update(arch="transformer")),
        "unknown architecture 'transformer'",
    ),
    "unknown config field": (
        _edit_json("config.json", lambda d: d["config"].update(layers=4)),
        "layers",
    ),
    "bad config value": (
        _edit_json("config.json", lambda d: d["config"].update(dropout=3)),
        "dropout",
    ),
    "vocabulary size mismatch": (
        _edit_json("vocabulary.json", lambda d: d["tokens"].append("zzz")),
        "tokens but",
    ),
    "truncated safetensors": (_truncate_weights, "not a readable safetensors file"),
    "pickle named weights": (_pickle_as_weights, "not a readable safetensors file"),
    "wrong shapes": (_wrong_shapes, "has shape"),
    "missing tensor": (_missing_tensor, "missing:"),
    "NaN weights": (_nan_tensor, "NaN"),
    "bad metrics": (lambda d: (d / "metrics.json").write_text("[1"), "metrics.json"),
}


@pytest.mark.parametrize("case", list(DAMAGE))
def test_damaged_model_directory_is_refused(saved, case):
    damage, expected = DAMAGE[case]
    damage(saved)
    with pytest.raises(ModelError) as caught:
        load_model(saved)
    assert expected in str(caught.value)


def test_missing_directory_is_refused(tmp_path):
    with pytest.raises(ModelError, match="model directory not found"):
        load_model(tmp_path / "nothing")


def test_cli_reports_a_damaged_model_on_one_line(saved, capsys):
    _truncate_weights(saved)
    code = main(["evaluate", "--model", str(saved), "--file", str(saved / "x.tsv")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith("error: ") and err.count("\n") == 1
    assert "safetensors" in err


def test_loading_never_unpickles(saved, monkeypatch):
    """A pickle payload in the weights file must not run: loading refuses before unpickling."""

    def forbidden(*args, **kwargs):
        raise AssertionError("pickle was used")

    _pickle_as_weights(saved)
    monkeypatch.setattr(pickle, "loads", forbidden)
    monkeypatch.setattr(pickle, "load", forbidden)
    monkeypatch.setattr(torch, "load", forbidden)
    with pytest.raises(ModelError):
        load_model(saved)


def test_saving_over_an_existing_model_replaces_it_whole(trained, saved):
    trained["i-draggn"].save(saved)
    assert load_model(saved).arch.value == "i-draggn"
    assert not [p for p in saved.parent.iterdir() if p.name.startswith(".")]


def test_saving_over_a_file_is_refused(trained, tmp_path):
    target = tmp_path / "file"
    target.write_text("keep me")
    with pytest.raises(ModelError, match="not a directory"):
        trained["j-draggn"].save(target)
    assert target.read_text() == "keep me"


def test_unwritable_target_is_a_model_error(trained, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("a file, not a directory")
    with pytest.raises(ModelError, match="cannot write the model directory"):
        trained["j-draggn"].save(blocker / "inside" / "model")


@pytest.mark.parametrize("arch", ["single-rnn", "j-draggn", "i-draggn"])
def test_loading_a_model_leaves_torch_dynamo_unimported(trained, tmp_path, arch) -> None:
    """The shape check builds the network on the meta device; random initialisation there
    would import torch._dynamo, which costs more than the rest of a warm ``draggn run``."""
    import subprocess
    import sys

    directory = tmp_path / "model"
    trained[arch].save(directory)
    script = (
        "import sys\n"
        "from draggn.models import load_model\n"
        f"model = load_model({str(directory)!r})\n"
        "model.predict(['go up three steps'])\n"
        "print('torch._dynamo' in sys.modules)\n"
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "False"
