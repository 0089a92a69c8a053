"""Fixtures for end-to-end tests: one default model, trained once per test run."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from draggn.pipeline import Predictor
from draggn.pipeline.default_model import HOME_VARIABLE, ensure_default_model


@pytest.fixture(scope="session")
def draggn_home(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """A DRAGGN_HOME shared by every xdist worker (the base temp's parent is common)."""
    home = tmp_path_factory.getbasetemp().parent / "draggn-home"
    home.mkdir(exist_ok=True)
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv(HOME_VARIABLE, str(home))
        yield home


@pytest.fixture(scope="session")
def default_model_dir(draggn_home: Path) -> Path:
    return ensure_default_model(progress=False)


@pytest.fixture(scope="session")
def predictor(default_model_dir: Path) -> Predictor:
    return Predictor.from_directory(default_model_dir)
