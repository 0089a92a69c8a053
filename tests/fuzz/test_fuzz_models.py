"""Model directories corrupted as a disk, a download or an attacker would: config.json and
vocabulary.json replaced by any JSON or mutated field by field, weights cut short or
overwritten. Loading gives a model (perhaps with a warning) or a :class:`ModelError`; it
never allocates what the file claims, never runs code, never ends in a traceback."""

from __future__ import annotations

import copy
import json
import shutil
import tempfile
import warnings
from pathlib import Path
from typing import Any

import pytest
from fuzzing import fuzz, time_bound
from hypothesis import given
from hypothesis import strategies as st
from strategies_fuzz import json_values, odd_text

from draggn.errors import DraggnError, DraggnWarning
from draggn.models import load_model

pytestmark = pytest.mark.xdist_group("default_model")

#: values that once made loading allocate terabytes or recurse: sizes, depths, lengths
HOSTILE_NUMBERS = st.sampled_from([0, -1, 1, 7, 4096, 4097, 10**9, 2**63, 1.5, True])


@st.composite
def mutated_json(draw: st.DrawFn, original: Any) -> Any:
    """``original`` with a few values replaced (any JSON, hostile numbers), keys dropped
    or added, or the whole document replaced by any JSON."""
    if draw(st.integers(0, 9)) == 0:
        return draw(json_values)
    document = copy.deepcopy(original)
    for _ in range(draw(st.integers(1, 3))):
        target = document
        while isinstance(target, dict) and target and draw(st.booleans()):
            key = draw(st.sampled_from(sorted(target)))
            if not isinstance(target[key], dict):
                break
            target = target[key]
        if not isinstance(target, dict) or not target:
            continue
        key = draw(st.sampled_from(sorted(target)))
        action = draw(st.sampled_from(["number", "json", "delete", "add"]))
        if action == "number":
            target[key] = draw(HOSTILE_NUMBERS)
        elif action == "json":
            target[key] = draw(json_values)
        elif action == "delete":
            del target[key]
        else:
            target[draw(odd_text)] = draw(json_values)
    return document


@pytest.fixture(scope="module")
def original(default_model_dir: Path) -> dict[str, Any]:
    return {
        name: json.loads((default_model_dir / name).read_text(encoding="utf-8"))
        for name in ("config.json", "vocabulary.json")
    }


def _loads_or_refuses(directory: Path) -> None:
    with warnings.catch_warnings(), time_bound():
        warnings.simplefilter("ignore", DraggnWarning)  # a warned model is an answer too
        try:
            load_model(directory)
        except DraggnError as error:
            assert str(error)


def _copy(source: Path, scratch: str) -> Path:
    target = Path(scratch) / "model"
    shutil.copytree(source, target)
    return target


@fuzz(40)
@given(data=st.data(), name=st.sampled_from(["config.json", "vocabulary.json"]))
def test_a_corrupted_json_file_is_loaded_or_refused(
    default_model_dir: Path, original: dict[str, Any], data: st.DataObject, name: str
) -> None:
    document = data.draw(mutated_json(original[name]))
    text = json.dumps(document)
    if data.draw(st.booleans()):
        text = data.draw(st.sampled_from(["[" * 5000, text[: len(text) // 2], "", text + "}"]))
    with tempfile.TemporaryDirectory() as scratch:
        directory = _copy(default_model_dir, scratch)
        (directory / name).write_text(text, encoding="utf-8")
        _loads_or_refuses(directory)


@fuzz(30)
@given(
    cut=st.integers(0, 400),
    junk=st.binary(max_size=64),
    where=st.sampled_from(["truncate", "overwrite-start", "overwrite-header", "append"]),
)
def test_corrupted_weights_are_loaded_or_refused(
    default_model_dir: Path, cut: int, junk: bytes, where: str
) -> None:
    with tempfile.TemporaryDirectory() as scratch:
        directory = _copy(default_model_dir, scratch)
        weights = directory / "weights.safetensors"
        data = bytearray(weights.read_bytes())
        if where == "truncate":
            data = data[: min(cut, len(data))]
        elif where == "overwrite-start":
            data[: len(junk)] = junk
        elif where == "overwrite-header":
            data[8 + cut : 8 + cut + len(junk)] = junk  # inside the JSON header
        else:
            data += junk
        weights.write_bytes(bytes(data))
        _loads_or_refuses(directory)


@pytest.mark.parametrize("missing", ["config.json", "vocabulary.json", "weights.safetensors"])
def test_a_missing_file_is_a_model_error(default_model_dir: Path, missing: str) -> None:
    with tempfile.TemporaryDirectory() as scratch:
        directory = _copy(default_model_dir, scratch)
        (directory / missing).unlink()
        with pytest.raises(DraggnError):
            load_model(directory)
