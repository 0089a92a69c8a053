"""Input the predictor cannot act on ends in a result with a message, never an exception."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.models.problems import MAX_COMMAND_CHARACTERS
from draggn.pipeline import Predictor
from draggn.world import classic_state

pytestmark = pytest.mark.xdist_group("default_model")


def test_ungroundable_room_reports_candidates(predictor: Predictor) -> None:
    result = predictor.run("go to the yellow room", classic_state())
    assert not result.success
    assert result.message is not None
    assert "yellow" in result.message
    for room in ("room0 (red)", "room1 (green)", "room2 (blue)"):
        assert room in result.message
    assert result.final_state == classic_state()


@pytest.mark.parametrize("text", ["", "   ", "\n\t", "!!!", "?? ,, ..", "xyzzy plugh"])
def test_empty_or_meaningless(predictor: Predictor, text: str) -> None:
    result = predictor.run(text, classic_state())
    assert not result.success
    assert result.message
    assert result.actions == ()


def test_enormous_command(predictor: Predictor) -> None:
    text = "go up " * (MAX_COMMAND_CHARACTERS // 3)
    result = predictor.run(text, classic_state())
    assert not result.success
    assert "too long" in (result.message or "")


@settings(max_examples=40)
@given(
    st.one_of(
        st.text(max_size=300),
        st.text(alphabet=st.characters(categories=["P", "S", "Z"]), max_size=60),
        st.lists(
            st.sampled_from(["go", "up", "the", "red", "room", "3", "then", ",", "basket"]),
            max_size=60,
        ).map(" ".join),
    )
)
def test_fuzzed_text_never_raises(predictor: Predictor, text: str) -> None:
    result = predictor.run(text, classic_state())
    assert isinstance(result.success, bool)
    assert len(result.trace) == len(result.actions) + 1
    assert result.to_dict()["text"] == text
