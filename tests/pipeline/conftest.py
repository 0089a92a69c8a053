"""Fixtures for end-to-end tests: one default model, trained once per test run."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest

from draggn.pipeline import Predictor
from draggn.pipeline.default_model import HOME_VARIABLE, ensure_default_model


@pytest.fixture(scope="session")
def draggn_home(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """A fresh DRAGGN_HOME for this test run, shared by its xdist workers.

    Fresh, so that the default model is trained by the code under test rather than found in
    a cache left by an earlier version.
    """
    base = tmp_path_factory.getbasetemp()
    run_dir = base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base
    home = run_dir / "draggn-home"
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
