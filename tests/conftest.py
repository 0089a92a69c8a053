"""Fixtures shared by every test package."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

from draggn.world import State, classic_state

# The machine is shared and noisy: Hypothesis must not fail a property on wall time.
settings.register_profile(
    "draggn", deadline=None, suppress_health_check=[HealthCheck.too_slow], print_blob=True
)
settings.load_profile("draggn")

REAL_DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "draggn2017"


@pytest.fixture(scope="session")
def real_data_dir() -> Path:
    """The authors' released data beside the repository; skips the test when absent."""
    if not (REAL_DATA / "standard" / "train_actions.tsv").is_file():
        pytest.skip(f"real DRAGGN data not found at {REAL_DATA} (it lives in ../shared/data)")
    return REAL_DATA


@pytest.fixture()
def classic() -> State:
    return classic_state()
