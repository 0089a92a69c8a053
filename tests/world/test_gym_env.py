"""The Gymnasium environment: registration, env checker, rewards, truncation, stochasticity."""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import draggn  # noqa: F401  (registers the environment)
from draggn.constants import Action, Direction, DoorLock
from draggn.errors import GoalError
from draggn.world import Dynamics, classic_state
from draggn.world.ascii import render_ascii
from draggn.world.env import ENV_ID, CleanupWorldEnv

FIVE_ROOMS = Path(__file__).resolve().parents[2] / "examples" / "layouts" / "five_rooms.json"

CONFIGS: list[dict[str, Any]] = [
    {},
    {"goal": "blockInRoom block0 room1", "render_mode": "rgb_array"},
    {"layout": FIVE_ROOMS, "render_mode": "ansi", "goal": "agentInRoom agent0 room4"},
    {"dynamics": Dynamics(lock_probability=0.5, slip_probability=0.2)},
    {"layout": classic_state(), "step_cost": 0.01, "max_episode_steps": 5},
]


@pytest.mark.parametrize("kwargs", CONFIGS, ids=range(len(CONFIGS)))
def test_env_passes_the_gymnasium_checker(kwargs: dict[str, Any]) -> None:
    env = gym.make(ENV_ID, **kwargs).unwrapped  # made, so the checker can try other modes
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the checker reports problems as warnings
        check_env(env, skip_render_check=kwargs.get("render_mode") is None)


def test_importing_draggn_registers_the_env() -> None:
    env = gym.make(ENV_ID, goal="agentInRoom agent0 room0")
    assert env.spec is not None and env.spec.id == "draggn/CleanupWorld-v0"
    assert isinstance(env.unwrapped, CleanupWorldEnv)
    assert env.action_space == gym.spaces.Discrete(5)


def test_walking_into_the_red_room_is_rewarded_and_ends_the_episode() -> None:
    env = CleanupWorldEnv(goal="agentInRoom agent0 room0")
    obs, info = env.reset(seed=0)
    assert obs.tolist() == [6, 6, int(Direction.SOUTH), 2, 2]
    assert info["true_propositions"] == ["agentInRoom agent0 room2", "blockInRoom block0 room0"]
    # (6, 6) -> (6, 5) -> (6, 4), the door: not yet inside the red room.
    for expected in ([6, 5], [6, 4]):
        obs, reward, terminated, truncated, _ = env.step(int(Action.SOUTH))
        assert obs[:2].tolist() == expected and reward == 0.0
        assert not terminated and not truncated
    obs, reward, terminated, truncated, info = env.step(int(Action.SOUTH))
    assert obs[:2].tolist() == [6, 3]
    assert (reward, terminated, truncated, info["is_success"]) == (1.0, True, False, True)


def test_actions_are_numbered_as_the_action_enum() -> None:
    env = CleanupWorldEnv()
    env.reset(seed=0)
    obs, *_ = env.step(3)  # west: (6, 6) -> (5, 6), facing west
    assert obs[:3].tolist() == [5, 6, int(Direction.WEST)]
    obs, *_ = env.step(2)  # east
    assert obs[:3].tolist() == [6, 6, int(Direction.EAST)]


def test_reset_option_goal_replaces_the_constructor_goal() -> None:
    env = CleanupWorldEnv(goal="agentInRoom agent0 room0")
    _, info = env.reset(options={"goal": "agentInRoom agent0 room1"})
    assert info["goal"] == "agentInRoom agent0 room1"
    _, reward, terminated, *_ = env.step(int(Action.SOUTH))
    assert not terminated and reward == 0.0
    _, info = env.reset()
    assert info["goal"] == "agentInRoom agent0 room0"  # back to the constructor's goal


@pytest.mark.parametrize(
    ("goal", "message"),
    [("agentInRoom agent0 room9", "unknown room 'room9'"), ("blockIn block0", "unknown predicate")],
)
def test_bad_goals_are_reported(goal: str, message: str) -> None:
    with pytest.raises(GoalError, match=message):
        CleanupWorldEnv(goal=goal)
    env = CleanupWorldEnv()
    with pytest.raises(GoalError, match=message):
        env.reset(options={"goal": goal})


def test_unknown_reset_option_and_action_are_rejected() -> None:
    env = CleanupWorldEnv()
    with pytest.raises(ValueError, match="unknown reset option"):
        env.reset(options={"goals": "x"})
    env.reset()
    with pytest.raises(ValueError, match="not in Discrete"):
        env.step(7)


def test_episode_is_truncated_after_max_episode_steps() -> None:
    env = CleanupWorldEnv(goal="agentInRoom agent0 room1", max_episode_steps=3, step_cost=0.25)
    env.reset(seed=0)
    results = [env.step(int(Action.NORTH)) for _ in range(3)]
    assert [r[3] for r in results] == [False, False, True]
    assert [r[1] for r in results] == [-0.25] * 3
    assert not any(r[2] for r in results)


def test_observation_tracks_the_state_exactly() -> None:
    env = CleanupWorldEnv()
    obs, info = env.reset(seed=0)
    rng = np.random.default_rng(3)
    for _ in range(40):
        state = info["state"]
        expected = [state.agent.x, state.agent.y, int(state.agent.direction)]
        expected += [coordinate for b in state.blocks for coordinate in b.cell]
        assert obs.tolist() == expected and env.observation_space.contains(obs)
        obs, _, _, _, info = env.step(int(rng.integers(5)))


def test_a_door_that_always_locks_stops_the_agent() -> None:
    env = CleanupWorldEnv(dynamics=Dynamics(lock_probability=1.0))
    obs, _ = env.reset(seed=0)
    assert obs[-2:].tolist() == [int(DoorLock.UNKNOWN)] * 2
    env.step(int(Action.SOUTH))  # (6, 5)
    obs, *_ = env.step(int(Action.SOUTH))  # door0 at (6, 4) locks: the move is undone
    assert obs[:2].tolist() == [6, 5]
    assert obs[-2:].tolist() == [int(DoorLock.LOCKED), int(DoorLock.UNKNOWN)]


def test_same_seed_same_stochastic_episode() -> None:
    def episode(seed: int) -> list[list[int]]:
        env = CleanupWorldEnv(dynamics=Dynamics(lock_probability=0.3, slip_probability=0.4))
        obs, _ = env.reset(seed=seed)
        trace = [obs.tolist()]
        for action in [1, 1, 1, 3, 3, 0, 2, 1, 1, 3] * 3:
            trace.append(env.step(action)[0].tolist())
        return trace

    assert episode(5) == episode(5)
    assert len({str(episode(seed)) for seed in range(8)}) > 1


def test_render_modes() -> None:
    ansi = CleanupWorldEnv(render_mode="ansi")
    ansi.reset()
    assert ansi.render() == render_ascii(classic_state()) + "\n"
    rgb = CleanupWorldEnv(render_mode="rgb_array", cell=8)
    rgb.reset()
    frame = rgb.render()
    assert isinstance(frame, np.ndarray) and frame.shape == (72, 72, 3)
    assert CleanupWorldEnv().render() is None
    with pytest.raises(ValueError, match="unknown render_mode"):
        CleanupWorldEnv(render_mode="human")
