"""Temporal commands end to end: the robot honours the constraint on the way, or says why not.

Two kinds of test. Through labels (``execute_task``), what happens is independent of any
model: an avoided room is never entered, an impossible constraint is reported, a colour the
world lacks is refused. Through the default model (``run``), everyday commands it never saw
either do what they mean, checked on the whole run, or leave the robot where it was.
"""

from __future__ import annotations

import json

import pytest

from draggn.cli.main import main
from draggn.constants import Outcome
from draggn.language.schema import parse_label
from draggn.pipeline import Predictor
from draggn.world import classic_state
from draggn.world.four_rooms import four_rooms_state
from draggn.world.ltl import Formula, holds_on_run, parse_formula, true_atoms

pytestmark = pytest.mark.xdist_group("default_model")

#: everyday temporal commands in the four-room world (robot in blue, chair in red) and the
#: formula each means
EVERYDAY = [
    ("walk to the yellow room but keep out of the red room", "& F Y G ! R"),
    ("head over to the red room, stay away from the green one", "& F R G ! C"),
    ("go to the green room passing through the red room", "F & R F C"),
    ("make your way to the yellow room via the green room", "F & C F Y"),
    ("get to the red room without setting foot in the yellow room", "& F R G ! Y"),
    ("please go through the yellow room and into the red room", "F & Y F R"),
]


def _bound(result_formula: object) -> Formula:
    assert isinstance(result_formula, Formula)
    return result_formula


@pytest.mark.parametrize("label", ["& F R G ! Y", "& F Y G ! R", "& F R G ! C", "& F C G ! Y"])
def test_an_avoided_room_is_never_entered(predictor: Predictor, label: str) -> None:
    state = four_rooms_state()
    result = predictor.execute_task(parse_label(label), state)
    assert result.success, result.message
    formula = _bound(result.steps[0].goal)
    avoided = parse_formula(label).args[1].args[0].args[0].atom
    assert avoided is not None
    assert all(avoided not in true_atoms(s, {avoided}) for s in result.trace)
    assert holds_on_run(formula, result.trace)


def test_a_route_visits_its_room_first(predictor: Predictor) -> None:
    """From the blue room the green room is next door; through the yellow room it is not."""
    state = four_rooms_state()
    direct = predictor.execute_task(parse_label("F C"), state)
    around = predictor.execute_task(parse_label("F & Y F C"), state)
    assert around.success and direct.success
    assert len(around.actions) > len(direct.actions)
    assert holds_on_run(_bound(around.steps[0].goal), around.trace)


def test_an_impossible_constraint_is_reported_not_approximated(predictor: Predictor) -> None:
    """In the classic world the green room's only door opens from the red room."""
    result = predictor.execute_task(parse_label("& F C G ! R"), classic_state())
    assert not result.success and result.actions == ()
    assert result.outcome is Outcome.FAILED
    assert "cannot" in (result.message or "") and "never entering the red room" in (
        result.message or ""
    )


def test_a_colour_the_world_lacks_is_refused(predictor: Predictor) -> None:
    result = predictor.execute_task(parse_label("& F C G ! Y"), classic_state())
    assert not result.success and result.actions == ()
    assert result.outcome is Outcome.REFUSED
    assert "no yellow room" in (result.message or "")


@pytest.mark.parametrize(("text", "meant"), EVERYDAY)
def test_everyday_temporal_commands_do_what_they_mean_or_nothing(
    predictor: Predictor, text: str, meant: str
) -> None:
    state = four_rooms_state()
    result = predictor.run(text, state)
    if result.outcome in (Outcome.UNSURE, Outcome.REFUSED):
        assert result.actions == ()  # asked or refused: the robot did not move
        return
    assert result.success, result.message
    steps = [str(s.step) for s in result.steps]
    assert holds_on_run(parse_formula(meant), result.trace), (text, steps)


def test_most_everyday_temporal_commands_are_carried_out(predictor: Predictor) -> None:
    state = four_rooms_state()
    done = 0
    for text, meant in EVERYDAY:
        result = predictor.run(text, state)
        done += result.success and holds_on_run(parse_formula(meant), result.trace)
    assert done >= len(EVERYDAY) - 2


@pytest.mark.parametrize(
    ("text", "meant"),
    [
        ("walk to the yellow room and then to the green room", "F & Y F C"),
        ("first head into the red room, then go to the yellow room", "F & R F Y"),
        ("go to the yellow room first, then the red room, then the green room", "F & Y F & R F C"),
    ],
)
def test_a_route_of_rooms_is_walked_room_by_room(
    predictor: Predictor, text: str, meant: str
) -> None:
    """From the blue room the green and yellow rooms are next door: a route through another
    room is a longer walk than its last room alone, and every room of it is visited."""
    state = four_rooms_state()
    result = predictor.run(text, state)
    assert result.success, result.message
    assert len(result.steps) == meant.count("F")
    assert all(step.step.unit.value == "agentInRoom" for step in result.steps)
    assert holds_on_run(parse_formula(meant), result.trace)


def test_movement_then_constrained_goal(predictor: Predictor) -> None:
    result = predictor.run(
        "take one step up, then go to the green room without entering the red room",
        four_rooms_state(),
    )
    units = [s.step.unit.value for s in result.steps]
    assert units == ["goUp", "reachAvoiding"]
    if result.success:
        assert holds_on_run(_bound(result.steps[1].goal), result.trace)


def test_run_json_and_words_say_the_formula(
    default_model_dir: object, capsys: pytest.CaptureFixture[str]
) -> None:
    text = "walk to the yellow room but keep out of the red room"
    assert main(["run", text, "--layout", "four-rooms", "--json"]) in (0, 1)
    payload = json.loads(capsys.readouterr().out)
    step = payload["steps"][0]
    assert step["ltl"] == parse_label(step["lifted_goal"]).steps[0].formula().prefix()
    assert payload["ltl"] == step["ltl"]
    assert step["says"]
    main(["run", text, "--layout", "four-rooms"])
    human = capsys.readouterr().out
    if step["callable_unit"] == "reachAvoiding":
        assert "meaning: reach the yellow room, never entering the red room" in human


def test_an_impossible_constraint_says_why(predictor: Predictor) -> None:
    """The planner's reason reaches the user, not only "cannot be reached"."""
    result = predictor.execute_task(parse_label("& F C G ! R"), classic_state())
    assert "no run reaches the green room without entering the red room" in (result.message or "")
