"""Fixtures shared by every test package."""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

from draggn.pipeline import Predictor, carried_out_as_meant, describe_result
from draggn.pipeline.default_model import HOME_VARIABLE, ensure_default_model
from draggn.world import State, classic_state, load_world

# The machine is shared and noisy: Hypothesis must not fail a property on wall time.
settings.register_profile(
    "draggn", deadline=None, suppress_health_check=[HealthCheck.too_slow], print_blob=True
)
settings.load_profile("draggn")

ROOT = Path(__file__).resolve().parents[1]
REAL_DATA = ROOT.parent / "shared" / "data" / "draggn2017"


@pytest.fixture(scope="session")
def real_data_dir() -> Path:
    """The authors' released data beside the repository; skips the test when absent."""
    if not (REAL_DATA / "standard" / "train_actions.tsv").is_file():
        pytest.skip(f"real DRAGGN data not found at {REAL_DATA} (it lives in ../shared/data)")
    return REAL_DATA


@pytest.fixture()
def classic() -> State:
    return classic_state()


@pytest.fixture()
def worlds() -> dict[str, State]:
    """The example worlds commands are written for: the classic one and the four- and
    five-room layouts (``examples/layouts``), by the names the everyday benchmark gives them."""
    layouts = ROOT / "examples" / "layouts"
    return {
        "classic": classic_state(),
        "four": load_world(str(layouts / "four_rooms.json")),
        "five": load_world(str(layouts / "five_rooms.json")),
    }


# -- the embedded default model, trained once per test run -----------------------------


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


@pytest.fixture()
def carries_out(predictor: Predictor, worlds: dict[str, State]) -> Callable[[str, str, str], None]:
    """Asserts that the default predictor carries out ``text`` in the world named ``world``
    as ``meant`` says (the everyday benchmark's ``goal:``, ``ltl:`` or ``actions:``)."""

    def check(world: str, text: str, meant: str) -> None:
        result = predictor.run(text, worlds[world])
        assert result.success, result.message
        assert carried_out_as_meant(result, meant), describe_result(result)

    return check


@pytest.fixture()
def refuses(predictor: Predictor, worlds: dict[str, State]) -> Callable[[str, str, str], None]:
    """Asserts that the default predictor refuses ``text`` in the world named ``world``
    without moving the robot (its trace holds the starting state only), and that its
    message says ``said``: a refusal should tell the user why."""

    def check(world: str, text: str, said: str) -> None:
        result = predictor.run(text, worlds[world])
        assert not result.success, describe_result(result)
        assert len(result.trace) == 1, describe_result(result)
        assert result.message is not None and said in result.message, describe_result(result)

    return check
