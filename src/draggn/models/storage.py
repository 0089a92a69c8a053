"""Model directories: self-describing, validated on load, written atomically.

A model directory holds four files::

    config.json          {"format": "draggn-model", "format_version": 1, "arch": ...,
                          "config": {sizes, tokeniser}, "outputs": {output space},
                          "vocabulary_size": N}
    vocabulary.json      the word vocabulary (draggn.language.tokenize.Vocabulary)
    weights.safetensors  every tensor of the network, float32
    metrics.json         training history: loss/accuracy per epoch, seconds, seed, data

Loading rebuilds the config first (every size within
:data:`~draggn.models.config.MAX_LAYER_SIZE`), then checks every weight name, shape and dtype
in the safetensors *header* against the shapes the config implies (for the paper's networks
:func:`~draggn.models.layouts.weight_shapes`; for H-DRAGGN a shapes-only copy of the network
built on PyTorch's ``meta`` device, which allocates nothing), and only then reads the
numbers, as NumPy arrays: a model with a layout grounds from them without PyTorch
(:mod:`draggn.models.inference`), and its PyTorch network is built only when asked for. So
a config that asks for ``embedding_size: 1000000000``, or sizes that do not fit the
weights, fails in milliseconds instead of allocating terabytes.
Weights are read with safetensors, which parses a JSON header and raw numbers: nothing in a
model directory is ever executed (no pickle, no ``torch.load``). Every problem is a
:class:`~draggn.errors.ModelError` naming the file.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import tempfile
import threading
import warnings
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from safetensors import SafetensorError, safe_open
from safetensors.numpy import load_file, save_file

from draggn.errors import DraggnError, ModelError, ModelWarning
from draggn.fileio import parse_json, read_text_bounded
from draggn.language.tokenize import Vocabulary
from draggn.models.config import CONFIG_CLASSES, Architecture
from draggn.models.layouts import layout_for, weight_shapes
from draggn.models.outputs import FactoredSpace, OutputSpace, PairSpace

if TYPE_CHECKING:
    from draggn.models.grounding_model import GroundingModel

FORMAT = "draggn-model"
FORMAT_VERSION = 1
CONFIG_FILE = "config.json"
VOCABULARY_FILE = "vocabulary.json"
WEIGHTS_FILE = "weights.safetensors"
METRICS_FILE = "metrics.json"
MODEL_FILES = (CONFIG_FILE, VOCABULARY_FILE, WEIGHTS_FILE, METRICS_FILE)
#: largest config.json or metrics.json read (both are a few kilobytes)
MAX_JSON_FILE_BYTES = 16 * 1024 * 1024
#: the fields of config.json; anything else is a typo or another program's file
HEADER_FIELDS = ("format", "format_version", "arch", "config", "outputs", "vocabulary_size")


def save_model(model: GroundingModel, directory: str | os.PathLike[str]) -> None:
    """Write all four files into a temporary sibling directory, then move it into place.

    A crash at any point leaves either the old directory or the new one, never a mixture;
    Ctrl-C while saving is held back until the save is complete (it takes well under a
    second), so an interrupt cannot land between moving the old directory out and the new
    one in.
    """
    target = Path(directory)
    try:
        with _interrupts_deferred():
            _save_into(model, target)
    except OSError as error:
        raise ModelError(f"{target}: cannot write the model directory: {error}") from None


def _save_into(model: GroundingModel, target: Path) -> None:
    target.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp"))
    try:
        staging.chmod(0o755)  # mkdtemp makes it private; a model directory is ordinary data
        _write_json(staging / CONFIG_FILE, _config_json(model))
        _write_json(staging / VOCABULARY_FILE, model.vocabulary.to_json())
        state = {k: np.ascontiguousarray(v) for k, v in model.weight_arrays().items()}
        save_file(state, str(staging / WEIGHTS_FILE), metadata={"format": FORMAT})
        _write_json(staging / METRICS_FILE, model.metrics)
        (staging / WEIGHTS_FILE).chmod(0o644)
        _swap_into_place(staging, target)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise


@contextmanager
def _interrupts_deferred() -> Iterator[None]:
    """Hold SIGINT until the block ends, then raise the KeyboardInterrupt it asked for.

    Outside the main thread (where handlers cannot be installed) the block just runs.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    received: list[int] = []
    previous = signal.signal(signal.SIGINT, lambda number, _frame: received.append(number))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
    if received:
        raise KeyboardInterrupt


def training_shortfall(metrics: dict[str, Any]) -> str | None:
    """Why a model's training did not finish, from its metrics, or None if it did.

    Interrupted, or fewer epochs than its training config asked without stopping early on
    patience: such a model works but may ground commands on guesses.
    """
    epochs = metrics.get("epochs")
    done = len(epochs) if isinstance(epochs, list) else 0
    training = metrics.get("training")
    asked = training.get("epochs") if isinstance(training, dict) else None
    of_asked = f" of {asked}" if isinstance(asked, int) else ""
    if metrics.get("interrupted"):
        return f"its training was interrupted after {done}{of_asked} epoch(s)"
    if isinstance(asked, int) and done < asked and not metrics.get("stopped_early"):
        return f"it was trained for only {done} of {asked} epoch(s)"
    return None


def holds_model(directory: str | os.PathLike[str]) -> bool:
    """Whether ``directory`` looks like a model directory (its config file is there)."""
    return (Path(directory) / CONFIG_FILE).is_file()


def _config_json(model: GroundingModel) -> dict[str, Any]:
    return {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "arch": model.arch.value,
        "config": model.config.to_json(),
        "outputs": model.space.to_json(),
        "vocabulary_size": len(model.vocabulary),
    }


def _write_json(path: Path, payload: Any) -> None:
    path.write_text(json.dumps(payload, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")


def _swap_into_place(staging: Path, target: Path) -> None:
    if target.exists() and not target.is_dir():
        raise ModelError(f"{target}: exists and is not a directory; refusing to overwrite it")
    if not target.exists():
        os.replace(staging, target)
        return
    old = Path(tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}.", suffix=".old"))
    os.rmdir(old)
    os.replace(target, old)
    try:
        os.replace(staging, target)
    except BaseException:
        os.replace(old, target)  # put the old model back rather than leave nothing
        raise
    shutil.rmtree(old, ignore_errors=True)


def load_model(directory: str | os.PathLike[str]) -> GroundingModel:
    """Read and validate a model directory; any problem is a clear :class:`ModelError`."""
    from draggn.models.grounding_model import GroundingModel

    root = Path(directory)
    if not root.is_dir():
        raise ModelError(f"{root}: model directory not found")
    for name in MODEL_FILES:
        if not (root / name).is_file():
            raise ModelError(f"{root}: not a model directory: {name} is missing")
    header = _read_json(root / CONFIG_FILE)
    arch, config, space = _parse_config(header, root / CONFIG_FILE)
    vocabulary = Vocabulary.load(root / VOCABULARY_FILE)
    if header.get("vocabulary_size") != len(vocabulary):
        raise ModelError(
            f"{root / VOCABULARY_FILE}: has {len(vocabulary)} tokens but the config says "
            f"{header.get('vocabulary_size')!r}"
        )
    metrics = _read_json(root / METRICS_FILE)
    if not isinstance(metrics, dict):
        raise ModelError(f"{root / METRICS_FILE}: must hold a JSON object")
    expected = _expected_shapes(arch, config, len(vocabulary), space)
    _check_weights_header(root / WEIGHTS_FILE, expected, arch)
    weights = _read_weights(root / WEIGHTS_FILE)
    model = GroundingModel(arch, config, vocabulary, space, metrics=metrics, weights=weights)
    shortfall = training_shortfall(metrics)
    if shortfall is not None:
        warnings.warn(
            f"model {root}: {shortfall}; its groundings may be guesses",
            ModelWarning,
            stacklevel=2,
        )
    return model


def _read_json(path: Path) -> Any:
    try:
        return parse_json(read_text_bounded(path, MAX_JSON_FILE_BYTES, "a model JSON file"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ModelError(f"{path}: not valid JSON: {error}") from None


def _parse_config(header: Any, path: Path) -> tuple[Architecture, Any, OutputSpace]:
    if not isinstance(header, dict) or header.get("format") != FORMAT:
        found = header.get("format") if isinstance(header, dict) else type(header).__name__
        raise ModelError(f"{path}: not a draggn model config (format {found!r}, not {FORMAT!r})")
    version = header.get("format_version")
    if version != FORMAT_VERSION:
        raise ModelError(
            f"{path}: unsupported model format version {version!r}; "
            f"this draggn reads version {FORMAT_VERSION}"
        )
    unknown = sorted(set(header) - set(HEADER_FIELDS))
    if unknown:
        raise ModelError(
            f"{path}: unknown field(s) {', '.join(map(repr, unknown))}; "
            f"allowed: {', '.join(HEADER_FIELDS)}"
        )
    try:
        arch = Architecture.parse(str(header.get("arch")))
        config = CONFIG_CLASSES[arch].from_json(header.get("config"))
        space = _parse_outputs(arch, header.get("outputs"))
    except (DraggnError, TypeError) as error:
        raise ModelError(f"{path}: {error}") from None
    return arch, config, space


def _parse_outputs(arch: Architecture, data: Any) -> OutputSpace:
    expected = "pairs" if arch is Architecture.SINGLE_RNN else "factored"
    if not isinstance(data, dict) or data.get("kind") != expected:
        raise ModelError(f"'outputs' must be an object of kind {expected!r} for {arch.value}")
    return PairSpace.from_json(data) if expected == "pairs" else FactoredSpace.from_json(data)


def _expected_shapes(
    arch: Architecture, config: Any, vocabulary_size: int, space: OutputSpace
) -> dict[str, tuple[int, ...]]:
    """Every weight's shape in the network ``config`` describes, allocating nothing."""
    layout = layout_for(arch, len(space.head_sizes))
    if layout is not None:
        return weight_shapes(layout, config, vocabulary_size, space.head_sizes)
    from draggn.models.network import network_weight_shapes

    return network_weight_shapes(arch, config, vocabulary_size, space.head_sizes)


def _check_weights_header(
    path: Path, expected: dict[str, tuple[int, ...]], arch: Architecture
) -> None:
    """Compare names, shapes and dtypes in the safetensors header with ``expected`` before
    any tensor is read or the real network allocated."""
    try:
        with safe_open(str(path), framework="numpy") as weights:
            slices = {name: weights.get_slice(name) for name in weights.keys()}  # noqa: SIM118
            found = {
                name: (tuple(part.get_shape()), part.get_dtype()) for name, part in slices.items()
            }
    except (SafetensorError, OSError, ValueError, RuntimeError) as error:
        raise ModelError(f"{path}: not a readable safetensors file: {error}") from None
    missing = sorted(set(expected) - set(found))
    unexpected = sorted(set(found) - set(expected))
    if missing or unexpected:
        raise ModelError(
            f"{path}: weights do not fit a {arch.value} network "
            f"(missing: {', '.join(missing) or 'none'}; "
            f"unexpected: {', '.join(unexpected) or 'none'})"
        )
    for name, (shape, dtype) in sorted(found.items()):
        if shape != expected[name]:
            raise ModelError(
                f"{path}: weight {name} has shape {shape}, the config implies {expected[name]}"
            )
        if dtype != "F32":
            raise ModelError(f"{path}: weight {name} is {dtype}, expected float32 (F32)")


def _read_weights(path: Path) -> dict[str, np.ndarray]:
    """Read the weights. Names, shapes and dtypes were checked against the file's header by
    :func:`_check_weights_header`; only the values are new here."""
    try:
        arrays = load_file(str(path))
    except (SafetensorError, OSError, ValueError, RuntimeError) as error:
        raise ModelError(f"{path}: not a readable safetensors file: {error}") from None
    for name, array in arrays.items():
        if not np.isfinite(array).all():
            raise ModelError(f"{path}: weight {name} contains NaN or infinite values")
    return arrays
