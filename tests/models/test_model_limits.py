"""Model directories with hostile sizes or JSON: refused before any network is allocated."""

from __future__ import annotations

import json
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from unittest.mock import patch

import pytest
import torch
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from safetensors.torch import load_file, save_file

from draggn.errors import ModelError
from draggn.models import load_model
from draggn.models.config import MAX_LAYER_SIZE

SIZE_FIELDS = ("embedding_size", "hidden_size", "head_hidden_size")


@pytest.fixture()
def saved(trained, tmp_path) -> Path:
    directory = tmp_path / "model"
    trained["j-draggn"].save(directory)
    return directory


def _boom(*_: object, **__: object) -> None:
    raise AssertionError("weights were read or a network built before the config was checked")


@contextmanager
def no_real_network() -> Iterator[None]:
    """Fail if loading reads the weights, or builds a network to fill, before the checks."""
    with (
        patch("draggn.models.storage._read_weights", _boom),
        patch("draggn.models.grounding_model.GroundingModel._built_network", _boom),
    ):
        yield


def _edit_config(directory: Path, **sizes: object) -> None:
    path = directory / "config.json"
    data = json.loads(path.read_text())
    data["config"].update(sizes)
    path.write_text(json.dumps(data))


@settings(max_examples=20, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(field=st.sampled_from(SIZE_FIELDS), size=st.integers(MAX_LAYER_SIZE + 1, 10**15))
def test_a_huge_size_is_refused_from_the_config_alone(saved: Path, field: str, size: int) -> None:
    with tempfile.TemporaryDirectory() as folder:  # a fresh copy per example
        model = Path(shutil.copytree(saved, Path(folder) / "model"))
        _edit_config(model, **{field: size})
        with no_real_network(), pytest.raises(ModelError) as caught:
            load_model(model)
    assert f"config {field} must be at most {MAX_LAYER_SIZE}, got {size}" in str(caught.value)


@pytest.mark.parametrize("field", SIZE_FIELDS)
def test_sizes_that_do_not_fit_the_weights_fail_on_the_header(saved: Path, field: str) -> None:
    _edit_config(saved, **{field: MAX_LAYER_SIZE})
    with no_real_network(), pytest.raises(ModelError, match=r"has shape .* the config implies"):
        load_model(saved)


def test_a_wrong_dtype_is_refused_on_the_header(saved: Path) -> None:
    path = saved / "weights.safetensors"
    tensors = load_file(str(path))
    name = sorted(tensors)[0]
    tensors[name] = tensors[name].to(torch.float16)
    save_file(tensors, str(path))
    with no_real_network(), pytest.raises(ModelError, match=f"weight {name} is F16"):
        load_model(saved)


def test_an_unknown_config_json_field_is_refused(saved: Path) -> None:
    path = saved / "config.json"
    data = json.loads(path.read_text())
    data["tempreature"] = 2.0
    path.write_text(json.dumps(data))
    with pytest.raises(ModelError, match=r"config.json: unknown field\(s\) 'tempreature'"):
        load_model(saved)


@pytest.mark.parametrize("name", ["config.json", "vocabulary.json", "metrics.json"])
@pytest.mark.parametrize("depth", [65, 3000, 100_000])
def test_deeply_nested_model_json_is_a_model_error(saved: Path, name: str, depth: int) -> None:
    (saved / name).write_text("[" * depth + "]" * depth)
    with pytest.raises(ModelError) as caught:
        load_model(saved)
    message = str(caught.value)
    assert name in message and "nested deeper than 64 levels" in message


@pytest.mark.parametrize("name", ["config.json", "vocabulary.json", "metrics.json"])
def test_a_repeated_key_in_model_json_is_a_model_error(saved: Path, name: str) -> None:
    path = saved / name
    text = path.read_text().rstrip()
    assert text.endswith("}")
    path.write_text(text[:-1] + ', "format": "draggn-model", "format": "again"}')
    with pytest.raises(ModelError, match=f'{name}: .*duplicate key "format"'):
        load_model(saved)


def test_an_intact_model_still_loads(saved: Path, trained) -> None:
    model = load_model(saved)
    original = trained["j-draggn"].network.state_dict()
    for key, value in model.network.state_dict().items():
        assert torch.equal(value, original[key])


@pytest.mark.parametrize(
    ("name", "constant"),
    [
        ("config.json", "draggn.models.storage.MAX_JSON_FILE_BYTES"),
        ("metrics.json", "draggn.models.storage.MAX_JSON_FILE_BYTES"),
        ("vocabulary.json", "draggn.language.tokenize.MAX_VOCABULARY_BYTES"),
    ],
)
def test_an_oversize_model_json_file_is_refused_unread(
    saved: Path, monkeypatch: pytest.MonkeyPatch, name: str, constant: str
) -> None:
    size = (saved / name).stat().st_size
    monkeypatch.setattr(constant, size - 1)
    with pytest.raises(ModelError, match=f"{name}: .*larger than {size - 1} bytes"):
        load_model(saved)
