""" "... and come back": the return is taken off the command and added back as a step to the
room the robot starts in, in any world."""

from __future__ import annotations

import random
from dataclasses import replace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.grounding.returns import RETURN_ENDINGS, come_back_steps, split_return
from draggn.language.schema import CallableUnit, Step, room_descriptor
from draggn.world import State, classic_state
from draggn.world.generate import random_world

worlds = st.builds(
    lambda seed, rooms: random_world(random.Random(seed), rooms, 1),
    st.integers(0, 10_000),
    st.integers(2, 5),
)
GOAL = ["go", "to", "the", "red", "room"]


def _start_color(state: State):
    room = state.layout.room_at(state.agent.x, state.agent.y)
    if room is None or len(state.layout.rooms_with_color(room.color)) != 1:
        return None
    return room.color


@settings(max_examples=60)
@given(worlds, st.sampled_from(RETURN_ENDINGS), st.sampled_from([[], ["."], ["!", "!"]]))
def test_an_ending_comes_off_and_names_the_room_the_robot_is_in(state, ending, marks) -> None:
    split = split_return([*GOAL, *ending, *marks], state)
    start = _start_color(state)
    if start is None:
        assert split is None
        return
    assert split is not None
    kept, comes_back = split
    assert kept == GOAL
    assert comes_back.start is start
    assert comes_back.typed == " ".join(t for t in ending if t != ",")


@pytest.mark.parametrize("ending", ["then come back here", "and return here", ", then return"])
def test_here_may_end_a_return(ending: str) -> None:
    """ "... then come back here": "here" is the room it came from, like a bare return."""
    split = split_return([*GOAL, *ending.split(" ")], classic_state())
    assert split is not None and split[0] == GOAL


@pytest.mark.parametrize(
    "tokens",
    [
        [*GOAL, "and", "come", "back", "to", "the", "green", "room"],  # names its own room
        ["and", "come", "back"],  # nothing to come back from
        GOAL,
        [*GOAL, "and", "come", "back", "to", "the", "basket"],
    ],
)
def test_no_bare_ending_no_return(tokens: list[str]) -> None:
    assert split_return(tokens, classic_state()) is None


def test_in_a_doorway_there_is_no_start_room_to_name() -> None:
    state = classic_state()
    in_door = replace(state, agent=replace(state.agent, x=6, y=4))
    assert state.layout.room_at(6, 4) is None
    assert split_return([*GOAL, "and", "come", "back"], in_door) is None


def test_after_a_goal_the_return_is_to_the_start_room() -> None:
    start = _start_color(classic_state())
    goal = Step(CallableUnit.BLOCK_IN_ROOM, ("roomIsGreen",))
    back = Step(CallableUnit.AGENT_IN_ROOM, (room_descriptor(start),))
    assert come_back_steps([goal], start) == (back,)
    assert come_back_steps([Step(CallableUnit.GO_UP, ("2",)), goal], start) == (back,)
    # movements after a goal: back to the start room, or to where the goal ended?
    assert come_back_steps([goal, Step(CallableUnit.GO_UP, ("2",))], start) is None


_MOVES = st.builds(
    Step,
    st.sampled_from([CallableUnit.GO_UP, CallableUnit.GO_DOWN, CallableUnit.GO_LEFT,
                     CallableUnit.GO_RIGHT]),
    st.tuples(st.sampled_from([str(n) for n in range(1, 8)])),
)  # fmt: skip


@given(st.lists(_MOVES, min_size=1, max_size=5))
def test_after_movements_the_return_walks_them_back(moves: list[Step]) -> None:
    """Each primitive step of the return undoes one of the movements', in reverse order:
    on an open floor the robot ends where it started."""
    back = come_back_steps(moves, _start_color(classic_state()))
    assert back is not None
    there = [a for m in moves for a in [m.unit.primitive] * int(m.arguments[0])]
    again = [a for m in back for a in [m.unit.primitive] * int(m.arguments[0])]
    assert [a.direction.opposite for a in reversed(there)] == [a.direction for a in again]


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("command", "via"),
    [
        ("go to the red room and come back", "room0"),
        ("walk into the green room, then come back.", "room1"),
        ("take the basket to the green room and then return here", None),
        ("go to the red room and back", "room0"),
        ("would you mind going to the green room and then coming back?", "room1"),
        ("pop over to the red room and then come right back", "room0"),
    ],
)
def test_the_robot_goes_and_comes_back(predictor, command: str, via: str | None) -> None:
    result = predictor.run(command, classic_state())
    assert result.success, result.message
    rooms = [s.layout.room_at(s.agent.x, s.agent.y) for s in result.trace]
    assert rooms[-1] is not None and rooms[-1].name == "room2"  # back in the blue room
    if via is not None:
        assert via in {room.name for room in rooms if room is not None}
    assert any(c.typed.endswith(("come back", "return here", "back")) for c in result.corrections)


@pytest.mark.xdist_group("default_model")
def test_come_back_after_a_movement_walks_it_back(predictor) -> None:
    """It ran "go down two steps" alone: the return was dropped without a word."""
    result = predictor.run("go down two steps and come back", classic_state())
    assert [a.label for a in result.actions] == ["south", "south", "north", "north"]
    assert any("back the same way: go up 2" in c.read_as for c in result.corrections)
    assert result.trace[-1].agent.cell == classic_state().agent.cell
