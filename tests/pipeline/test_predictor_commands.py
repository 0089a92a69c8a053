"""End to end through the predictor: text in, behaviour out, in the classic world."""

from __future__ import annotations

import pytest

from draggn.constants import Action, CommandKind
from draggn.language.schema import Task, UnitKind, all_steps, parse_label
from draggn.pipeline import Predictor
from draggn.world import Goal, State, classic_state

pytestmark = pytest.mark.xdist_group("default_model")

N, S, E, W = Action.NORTH, Action.SOUTH, Action.EAST, Action.WEST


@pytest.mark.parametrize(
    ("text", "goal"),
    [
        ("go to the red room", "agentInRoom agent0 room0"),
        ("take the basket to the green room", "blockInRoom block0 room1"),
        ("walk into the green room", "agentInRoom agent0 room1"),
        ("move the basket to the blue room", "blockInRoom block0 room2"),
        ("Go to the red room.", "agentInRoom agent0 room0"),
        ("take the basket to the green room!", "blockInRoom block0 room1"),
    ],
)
def test_common_goal_commands(predictor: Predictor, text: str, goal: str) -> None:
    result = predictor.run(text, classic_state())
    assert result.kind is CommandKind.GOAL
    assert result.grounded_goal == goal
    assert result.success, result.message
    assert Goal.parse(goal).holds(result.final_state), str(result.final_state)


@pytest.mark.parametrize(
    ("text", "actions"),
    [
        ("go up three steps", (N, N, N)),
        ("move south two times", (S, S)),
        ("go left", (W,)),
        ("take four steps east", (E, E, E, E)),
        ("go up three steps.", (N, N, N)),
    ],
)
def test_common_action_commands(predictor: Predictor, text: str, actions: tuple) -> None:
    result = predictor.run(text, classic_state())
    assert result.kind is CommandKind.ACTION
    assert result.actions == actions
    assert result.success
    assert result.final_state == classic_state().run(list(actions))[-1]


def test_mixed_compound_command(predictor: Predictor) -> None:
    result = predictor.run("walk two steps west then go to the blue room", classic_state())
    assert result.kind is CommandKind.COMPOUND
    assert [str(s.step) for s in result.steps] == ["goLeft(2)", "agentInRoom(roomIsBlue)"]
    assert result.actions[:2] == (W, W)
    assert result.success
    assert Goal.parse("agentInRoom agent0 room2").holds(result.final_state)


def test_trace_replays_actions(predictor: Predictor) -> None:
    result = predictor.run("go down two steps then go to the green room", classic_state())
    assert len(result.trace) == len(result.actions) + 1
    assert result.trace[-1] == classic_state().run(list(result.actions))[-1]


def _label_tasks() -> list[Task]:
    """Every single-step label of the schema that the classic world can ground."""
    classic_colors = {"roomIsRed", "roomIsGreen", "roomIsBlue"}
    tasks = []
    for step in all_steps():
        if step.kind is UnitKind.GOAL and not set(step.arguments) <= classic_colors:
            continue
        if step.kind is UnitKind.ACTION and step.steps > 5:
            continue
        tasks.append(Task((step,)))
    return tasks


@pytest.mark.parametrize("task", _label_tasks(), ids=lambda t: t.label())
def test_every_callable_unit_executes(predictor: Predictor, task: Task) -> None:
    state = classic_state()
    result = predictor.execute_task(task, state)
    assert result.success, result.message
    step = task.steps[0]
    if step.kind is UnitKind.ACTION:
        assert result.actions == step.primitive_actions()
    else:
        goal = Goal.parse(result.grounded_goal or "")
        assert goal.holds(result.final_state), str(result.final_state)
        assert not goal.holds(state) or result.actions == ()


def test_compound_label_executes_each_part_in_order(predictor: Predictor) -> None:
    task = parse_label("Down 1 | Left 2 | blockInRegion roomIsGreen")
    result = predictor.execute_task(task, classic_state())
    assert result.kind is CommandKind.COMPOUND
    assert result.actions[:3] == (S, W, W)
    assert Goal.parse("blockInRoom block0 room1").holds(result.final_state)


def test_interpret_does_not_move(predictor: Predictor) -> None:
    result = predictor.interpret("take the basket to the green room", classic_state())
    assert result.trace == (classic_state(),)
    assert result.grounded_goal == "blockInRoom block0 room1"


def test_goal_in_other_state(predictor: Predictor, classic: State) -> None:
    moved = classic.with_block_at("block0", 6, 2)
    result = predictor.run("take the basket to the green room", moved)
    assert result.success
    assert Goal.parse("blockInRoom block0 room1").holds(result.final_state)
