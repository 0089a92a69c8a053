"""The paper's argument for goal-based commands: a gust of wind moves the object mid-task.

The goal-based robot watches every step and re-plans; the same actions replayed open-loop
push nothing into the green room.
"""

from __future__ import annotations

import pytest

from draggn.pipeline import Predictor
from draggn.planning import Disturbance, replay
from draggn.world import Goal, classic_state
from draggn.world.dynamics import Dynamics

pytestmark = pytest.mark.xdist_group("default_model")

COMMAND = "take the basket to the green room"
GOAL = Goal.parse("blockInRoom block0 room1")


@pytest.mark.parametrize(("before_step", "cell"), [(2, (6, 1)), (6, (7, 3)), (8, (1, 1))])
def test_wind_moves_the_basket(
    predictor: Predictor, before_step: int, cell: tuple[int, int]
) -> None:
    calm = predictor.run(COMMAND, classic_state())
    assert calm.success
    wind = [Disturbance(before_step=before_step, block="block0", cell=cell)]
    windy = predictor.run(COMMAND, classic_state(), disturbances=wind)
    assert windy.success, windy.message
    assert windy.replans >= 1
    assert GOAL.holds(windy.final_state)
    open_loop = replay(classic_state(), GOAL, calm.actions, disturbances=wind)
    assert not open_loop.success


def test_movement_commands_do_not_replan(predictor: Predictor) -> None:
    wind = [Disturbance(before_step=1, block="block0", cell=(6, 3))]
    result = predictor.run("go down four steps", classic_state(), disturbances=wind)
    assert result.replans == 0
    # the basket now stands in the robot's way: the last two moves push it south twice
    assert result.final_state.block("block0").cell == (6, 1)
    assert result.final_state.agent.cell == (6, 2)


def test_slippery_world_still_reaches_the_goal(predictor: Predictor) -> None:
    from draggn.pipeline import PredictorSettings

    slippery = Predictor(
        predictor.model, PredictorSettings(dynamics=Dynamics(slip_probability=0.2))
    )
    result = slippery.run("go to the green room", classic_state())
    assert result.success, result.message
    assert Goal.parse("agentInRoom agent0 room1").holds(result.final_state)
