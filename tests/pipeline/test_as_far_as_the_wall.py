"""A movement as far as the wall ("go all the way down", "head left till you hit the
wall"): as many steps as are free where the movement starts, counted when it is carried out,
whatever count the model read; where a command has several movements with no count, the
robot asks which one."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.constants import Action
from draggn.pipeline import Predictor
from draggn.world import classic_state
from draggn.world.dynamics import step

_CLASSIC = classic_state()
#: cells a robot may stand on: not a wall, not a block's
_STANDING = [
    cell
    for cell in _CLASSIC.layout.free_cells()
    if all((b.x, b.y) != cell for b in _CLASSIC.blocks)
]
_ACTIONS = {action.label: action for action in Action}
_SAID = {
    "north": "go all the way up",
    "south": "go all the way down",
    "east": "head right till you hit the wall",
    "west": "walk left until you reach the wall",
}


@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        ("classic", "go all the way down", "actions:south,south,south,south,south"),
        ("classic", "go south until you hit the wall", "actions:south,south,south,south,south"),
        ("four", "walk left till you hit the wall", "actions:west,west,west,west,west,west,west"),
        ("classic", "go all the way up", "actions:north"),
        # a count said keeps its count; a room said after the way is the room
        ("classic", "go all the way down 3 steps", "actions:south,south,south"),
        ("classic", "go all the way down to the red room", "goal:agentInRoom agent0 room0"),
    ],
)  # fmt: skip
def test_carried_out(carries_out: Callable[[str, str, str], None], world, text, meant) -> None:
    carries_out(world, text, meant)


def test_the_wall_is_counted_where_the_movement_starts(predictor: Predictor) -> None:
    """After a movement before it, the free steps are counted from where that one ended."""
    result = predictor.run("go 2 steps left then all the way down", _CLASSIC)
    assert [a.label for a in result.actions] == ["west", "west", "south"], result.message
    assert "as far as the wall: 1 step(s)" in (result.steps[-1].message or "")


def test_two_movements_to_the_wall_ask_which(
    refuses: Callable[[str, str, str], None],
) -> None:
    refuses("classic", "go all the way down, then all the way left", "not sure which movement")


@settings(max_examples=25, deadline=None)
@given(st.sampled_from(_STANDING), st.sampled_from(sorted(_SAID)))
def test_it_stops_at_the_wall_and_every_step_moves(
    predictor: Predictor, cell: tuple[int, int], way: str
) -> None:
    """From anywhere in the classic world: every step taken moves the robot, and one more
    step that way would not."""
    start = replace(_CLASSIC, agent=replace(_CLASSIC.agent, x=cell[0], y=cell[1]))
    result = predictor.run(_SAID[way], start)
    assert result.success, result.message
    assert all(action.label == way for action in result.actions)
    positions = [(s.agent.x, s.agent.y) for s in result.trace]
    assert len(set(positions)) == len(positions), "a step that went nowhere"
    end = result.trace[-1]
    after = step(end, _ACTIONS[way])
    assert (after.agent.x, after.agent.y) == (end.agent.x, end.agent.y)
