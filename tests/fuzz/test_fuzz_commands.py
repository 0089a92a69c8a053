"""Commands as people and attackers type them: word salad, every Unicode category, control
characters, one word a thousand times. The predictor answers each with a result (done,
refused, unsure, failed...) and a message, never an exception, within a time bound."""

from __future__ import annotations

import random
from pathlib import Path

import pytest
from fuzzing import fuzz, time_bound
from hypothesis import given
from hypothesis import strategies as st
from strategies_fuzz import commands

from draggn.models.problems import MAX_COMMAND_CHARACTERS
from draggn.pipeline import Predictor
from draggn.pipeline.result import CommandResult
from draggn.world import State, classic_state, random_world
from draggn.world.four_rooms import four_rooms_state

pytestmark = pytest.mark.xdist_group("default_model")

WORLDS: list[State] = [
    classic_state(),
    four_rooms_state(),
    random_world(random.Random(5), 6, 3, side=30),
]


@pytest.fixture(scope="module")
def predictor(default_model_dir: Path) -> Predictor:
    return Predictor.from_directory(default_model_dir)


@fuzz(120)
@given(text=commands, world=st.sampled_from(WORLDS))
def test_any_command_gets_a_result(predictor: Predictor, text: str, world: State) -> None:
    with time_bound():
        result = predictor.run(text[:MAX_COMMAND_CHARACTERS], world)
    assert isinstance(result, CommandResult)
    if not result.success:
        assert result.message  # it says why
    assert result.trace[0] == world
    payload = result.to_dict()
    assert payload["success"] is result.success
