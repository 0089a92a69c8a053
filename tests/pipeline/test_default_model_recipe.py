"""The default model's cache key covers every module whose code makes the model."""

from __future__ import annotations

import sys
from dataclasses import replace
from pathlib import Path

import pytest

import draggn
from draggn.pipeline import default_model
from draggn.pipeline.default_model import DEFAULT_RECIPE, recipe_sources

PACKAGE = Path(draggn.__file__).resolve().parent
#: a recipe as small as the default's code paths allow, to make a model in seconds
TINY_RECIPE = replace(
    DEFAULT_RECIPE,
    corpus_size=40,
    extra_worlds=1,
    extra_per_world=20,
    temporal_size=20,
    temporal_per_world=10,
    four_rooms=20,
    epochs=1,
    mc_samples=2,
)


def _relative(paths: list[Path]) -> set[str]:
    return {path.relative_to(PACKAGE).as_posix() for path in paths}


def test_the_sources_are_the_import_closure_of_the_recipe():
    sources = _relative(recipe_sources())
    # the corpus generator's worlds, not only the files named in the recipe
    assert {"world/generate.py", "world/four_rooms.py", "world/classic.py"} <= sources
    assert {"world/layout.py", "world/state.py", "world/objects.py", "constants.py"} <= sources
    assert {"language/synth.py", "language/tokenize.py", "models/training.py"} <= sources
    assert {"models/stacked.py", "models/layers.py", "pipeline/default_model.py"} <= sources
    # code that never runs while the model is made does not retrain it
    assert not {s for s in sources if s.startswith(("cli/", "server/", "planning/"))}
    assert not {"models/reproduce.py", "pipeline/predictor.py"} & sources


def test_every_function_that_makes_the_model_is_in_a_hashed_source(tmp_path, monkeypatch):
    """Make a (tiny) default model with a profiler on: every ``draggn`` function called on
    the way lives in a file the fingerprint hashes."""
    monkeypatch.setenv("DRAGGN_HOME", str(tmp_path))
    called: set[str] = set()

    def profile(frame, event, _arg):
        if event == "call":
            called.add(frame.f_code.co_filename)

    sys.setprofile(profile)
    try:
        default_model._train_default(TINY_RECIPE, tmp_path / "model", progress=False)
    finally:
        sys.setprofile(None)
    ours = {Path(name).resolve() for name in called if Path(name).resolve().is_relative_to(PACKAGE)}
    assert (tmp_path / "model" / "weights.safetensors").is_file()
    assert len(ours) > 20  # the profiler saw the run
    assert _relative(sorted(ours)) <= _relative(recipe_sources())


@pytest.mark.parametrize(
    "source", ["world/layout.py", "world/classic.py", "world/generate.py", "models/stacked.py"]
)
def test_a_change_to_any_source_changes_the_fingerprint(source, monkeypatch):
    before = DEFAULT_RECIPE.fingerprint()
    assert DEFAULT_RECIPE.fingerprint() == before  # stable
    changed = PACKAGE / source
    read = Path.read_bytes

    def read_bytes(path: Path) -> bytes:
        return read(path) + (b"\n# edited\n" if path == changed else b"")

    monkeypatch.setattr(Path, "read_bytes", read_bytes)
    assert DEFAULT_RECIPE.fingerprint() != before


def test_the_recipe_trains_on_the_stacked_path_it_was_measured_on():
    assert DEFAULT_RECIPE.stack_seeds
    assert replace(DEFAULT_RECIPE, stack_seeds=False).fingerprint() != DEFAULT_RECIPE.fingerprint()


def test_the_recipe_trains_another_architecture_with_its_own_settings(tmp_path):
    """What ``benchmarks/default_recipe.py`` trains: the recipe's data and sizes, another
    architecture, and a setting of its config the recipe does not have."""
    from draggn.models.storage import load_model

    recipe = replace(TINY_RECIPE, arch="h-draggn")
    target = tmp_path / "model"
    default_model._train_default(
        recipe, target, progress=False, config_overrides={"arguments_read_features": True}
    )
    model = load_model(target)
    assert model.config.arguments_read_features is True
    assert model.config.hidden_size == TINY_RECIPE.hidden_size
    assert model.config.mc_samples == TINY_RECIPE.mc_samples
