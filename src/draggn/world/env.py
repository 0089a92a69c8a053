"""Cleanup World as a Gymnasium environment, registered as ``draggn/CleanupWorld-v0``.

``import draggn`` registers it, so RL code can write::

    import gymnasium as gym, draggn
    env = gym.make("draggn/CleanupWorld-v0", layout="classic",
                   goal="blockInRoom block0 room1", render_mode="rgb_array")

* Actions: ``Discrete(5)`` numbered as :class:`draggn.constants.Action`
  (north, south, east, west, pull).
* Observations: a ``MultiDiscrete`` vector that fully describes the moving part of the
  state (the layout and block attributes are fixed per environment): agent x, y, direction,
  then x, y of each block in layout order, then the lock state of each door
  (:class:`~draggn.constants.DoorLock`) when doors are lockable.
* Reward: 1 when a step reaches the goal, which ends the episode; otherwise ``-step_cost``
  (0 by default). Without a goal the episode only ends by truncation.
* Truncation after ``max_episode_steps`` steps.
* Stochastic dynamics (lockable doors, slip) are sampled with the environment's
  ``np_random``, so ``reset(seed=...)`` fixes the whole episode.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from draggn.constants import Action, Direction, DoorLock
from draggn.errors import GoalError
from draggn.world.ascii import render_ascii
from draggn.world.dynamics import DETERMINISTIC, Dynamics, sample
from draggn.world.goals import Goal, true_propositions
from draggn.world.io import load_world
from draggn.world.state import State

ENV_ID = "draggn/CleanupWorld-v0"
DEFAULT_MAX_EPISODE_STEPS = 200


class CleanupWorldEnv(gym.Env[np.ndarray, np.int64]):
    """One layout, an optional goal, deterministic or stochastic Cleanup World dynamics."""

    metadata: dict[str, Any] = {"render_modes": ["ansi", "rgb_array"], "render_fps": 4}  # noqa: RUF012

    def __init__(
        self,
        layout: str | Path | State = "classic",
        goal: str | Goal | None = None,
        *,
        render_mode: str | None = None,
        max_episode_steps: int | None = DEFAULT_MAX_EPISODE_STEPS,
        dynamics: Dynamics = DETERMINISTIC,
        step_cost: float = 0.0,
        cell: int = 16,
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            allowed = ", ".join(self.metadata["render_modes"])
            raise ValueError(f"unknown render_mode {render_mode!r}; allowed: {allowed}")
        if max_episode_steps is not None and max_episode_steps < 1:
            raise ValueError(f"max_episode_steps must be at least 1, got {max_episode_steps}")
        initial = dynamics.prepare(layout if isinstance(layout, State) else load_world(layout))
        self.initial_state = initial
        self.dynamics = dynamics
        self.render_mode = render_mode
        self.max_episode_steps = max_episode_steps
        self.step_cost = step_cost
        self.cell = cell
        self.default_goal = self._bind_goal(goal)
        self.goal = self.default_goal
        self.state = initial
        self.steps = 0
        grid = initial.layout
        sizes = [grid.width, grid.height, len(Direction)]
        sizes += [grid.width, grid.height] * len(initial.blocks)
        sizes += [len(DoorLock)] * len(initial.locks)
        self.observation_space = spaces.MultiDiscrete(np.array(sizes, dtype=np.int64))
        self.action_space = spaces.Discrete(len(Action))

    # -- Gymnasium API ---------------------------------------------------------------------

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Start from the layout's initial state; ``options={"goal": ...}`` sets the goal."""
        super().reset(seed=seed)
        options = options or {}
        unknown = set(options) - {"goal"}
        if unknown:
            raise ValueError(f"unknown reset option(s) {sorted(unknown)}; allowed: goal")
        self.goal = self._bind_goal(options["goal"]) if "goal" in options else self.default_goal
        self.state = self.initial_state
        self.steps = 0
        return self.observe(self.state), self._info(self._reached())

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if not self.action_space.contains(action):
            raise ValueError(f"action {action!r} is not in {self.action_space}")
        self.state = self._successor(Action(int(action)))
        self.steps += 1
        reached = self._reached()
        reward = 1.0 if reached else -self.step_cost
        truncated = (
            not reached
            and self.max_episode_steps is not None
            and self.steps >= self.max_episode_steps
        )
        return self.observe(self.state), reward, reached, truncated, self._info(reached)

    def render(self) -> str | np.ndarray | None:
        if self.render_mode == "ansi":
            return render_ascii(self.state) + "\n"
        if self.render_mode == "rgb_array":
            from draggn.world.render import render_rgb  # Pillow only when pictures are asked for

            return render_rgb(self.state, cell=self.cell)
        return None

    # -- helpers ----------------------------------------------------------------------------

    def observe(self, state: State) -> np.ndarray:
        """The observation vector of ``state`` (see the module docstring for its layout)."""
        values = [state.agent.x, state.agent.y, int(state.agent.direction)]
        for block in state.blocks:
            values += [block.x, block.y]
        values += [int(lock) for lock in state.locks]
        return np.array(values, dtype=np.int64)

    def _successor(self, action: Action) -> State:
        if self.dynamics.deterministic and not self.state.locks:
            return self.state.step(action)
        return sample(self.state, action, self.np_random, self.dynamics)

    def _bind_goal(self, goal: str | Goal | None) -> Goal | None:
        if goal is None:
            return None
        if isinstance(goal, str):
            goal = Goal.parse(goal)
        if not isinstance(goal, Goal):
            raise GoalError(f"goal must be a Goal or its text form, got {type(goal).__name__}")
        return goal.bound(self.initial_state)

    def _reached(self) -> bool:
        return self.goal is not None and self.goal.holds(self.state)

    def _info(self, reached: bool) -> dict[str, Any]:
        return {
            "state": self.state,
            "goal": None if self.goal is None else str(self.goal),
            "true_propositions": true_propositions(self.state),
            "is_success": reached,
        }
