"""Whole commands as people type them: a room kept out of for every goal of the command,
questions that are no command, and movements whose words speak of a room."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from draggn.constants import Outcome
from draggn.pipeline import Predictor
from draggn.world import State, classic_state
from draggn.world.ltl import holds_on_run, parse_formula

pytestmark = pytest.mark.xdist_group("default_model")


@pytest.mark.parametrize(
    ("world", "text", "formula"),
    [
        ("four", "put the yellow chair in the green room but stay out of the yellow room",
         "F block0:green & G !yellow"),
        ("five", "Move the chair into the magenta room but never go into the red room.",
         "F block1:magenta & G !red"),
        ("classic", "get the basket into the blue room without ever setting foot in green",
         "F block0:blue & G !green"),
        ("four", "Go to the red room first, and after that go to the green room, never "
         "stepping into yellow.", "F (red & F green) & G !yellow"),
        ("five", "Go down to the red room and then over to the yellow room, avoiding magenta.",
         "F (red & F yellow) & G !magenta"),
    ],
)  # fmt: skip
def test_a_room_kept_out_of_holds_for_every_goal_of_the_command(
    predictor: Predictor, world: str, text: str, formula: str, worlds: dict[str, State]
) -> None:
    """A block's errand kept out of a room (no unit says it: the model reads the robot's
    own reach-avoiding) and a route that ends "..., avoiding magenta" keep out of the room
    the whole way, and say so."""
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert holds_on_run(parse_formula(formula), result.trace)
    assert any("keeping out of" in c.read_as or "never entering" in c.read_as
               for c in result.corrections)  # fmt: skip


def test_a_block_kept_out_of_a_room_it_must_cross_is_not_moved(predictor: Predictor) -> None:
    """In the classic world every way between the blue and the green room crosses the red
    one: keeping out of red, the basket (in red) cannot be fetched, and the robot says so."""
    result = predictor.run(
        "take the basket to the green room but stay out of the red room", classic_state()
    )
    assert not result.success
    assert len(result.trace) == 1


@pytest.mark.parametrize(
    "text",
    [
        "what colour is the room you're in?",
        "is the red room bigger than the green room?",
        "how many rooms are there?",
    ],
)
def test_a_question_is_no_command(refuses: Callable[[str, str, str], None], text: str) -> None:
    refuses("classic", text, "is a question")


@pytest.mark.parametrize(
    "text",
    ["can you go to the red room?", "how about the red room?", "would you go to the red room?"],
)
def test_a_request_asked_as_a_question_is_carried_out(predictor: Predictor, text: str) -> None:
    result = predictor.run(text, classic_state())
    assert result.success, result.message
    assert result.grounded_goal == "agentInRoom agent0 room0"


def test_a_question_where_a_block_is_then_go_there_goes_to_its_room(predictor) -> None:
    result = predictor.run("wheres the basket? go to that room", classic_state())
    assert result.success, result.message
    assert result.grounded_goal == "agentInRoom agent0 room0"


@pytest.mark.parametrize(
    ("world", "text"),
    [
        # (a move counted in rooms is the room it reaches: tests/pipeline/
        # test_doors_and_rooms_counted.py)
        ("four", "Please, to the room down on the right side you must go."),
    ],
)
def test_a_movement_whose_words_speak_of_a_room_asks(
    predictor, world: str, text: str, worlds: dict[str, State]
) -> None:
    """Read as "go right 1 step", the words' room is lost: the robot asks, and moves not."""
    result = predictor.run(text, worlds[world])
    assert len(result.trace) == 1
    assert result.steps[-1].outcome is Outcome.UNSURE
    assert "speak of a room" in (result.message or "")
