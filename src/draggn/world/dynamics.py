"""Cleanup World dynamics: the reference semantics every planner and executor must agree with.

Deterministic core (spec §2, as in the BURLAP ``CleanupModel``):

* a move goes one cell; a block in the target cell is pushed one cell further when that cell
  is neither wall nor block, otherwise nothing moves; walls stop the agent;
* the agent turns to face the direction of every move, even a blocked one;
* ``pull`` swaps the agent with the block it faces, after which the agent faces the block;
  with no block in front, ``pull`` changes nothing.

Optional stochasticity (off by default, :class:`Dynamics`):

* lockable doors — a door whose lock is unknown locks with probability ``lock_probability``
  the first time the agent or a pushed block enters it. A locked door turns the whole move
  back: the state is unchanged, direction included, as in BURLAP;
* action slip — with probability ``slip_probability`` a move goes in one of the two
  perpendicular directions instead (half each). ``pull`` never slips.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Protocol

from draggn.constants import Action, Direction, DoorLock
from draggn.world.state import State

PERPENDICULAR: dict[Direction, tuple[Direction, Direction]] = {
    Direction.NORTH: (Direction.EAST, Direction.WEST),
    Direction.SOUTH: (Direction.EAST, Direction.WEST),
    Direction.EAST: (Direction.NORTH, Direction.SOUTH),
    Direction.WEST: (Direction.NORTH, Direction.SOUTH),
}


@dataclass(frozen=True, slots=True)
class Dynamics:
    """Stochastic options of the world. The default is deterministic."""

    lock_probability: float = 0.0
    slip_probability: float = 0.0

    def __post_init__(self) -> None:
        for name in ("lock_probability", "slip_probability"):
            value = getattr(self, name)
            if not 0.0 <= value <= 1.0:
                raise ValueError(f"{name} must be within [0, 1], got {value}")

    @property
    def deterministic(self) -> bool:
        return self.lock_probability == 0.0 and self.slip_probability == 0.0

    def prepare(self, state: State) -> State:
        """``state`` ready for these dynamics: its doors' locks unknown if doors can lock."""
        if self.lock_probability > 0.0 and not state.locks:
            return state.with_lockable_doors()
        return state


DETERMINISTIC = Dynamics()


@dataclass(frozen=True, slots=True)
class Outcome:
    """One possible successor of a transition and its probability."""

    probability: float
    state: State


def step(state: State, action: Action) -> State:
    """The successor under deterministic dynamics (unknown doors open, moves never slip).

    A door already locked still stops the move, exactly as :func:`transitions` has it.
    """
    if action is Action.PULL:
        return _pull(state)
    moved, door_indices = _move(state, action.direction)  # type: ignore[arg-type]
    if door_indices and any(state.locks[i] is DoorLock.LOCKED for i in door_indices):
        return state
    return moved


def transitions(state: State, action: Action, dynamics: Dynamics = DETERMINISTIC) -> list[Outcome]:
    """The distribution over successors, merged so that each state appears once."""
    if action is Action.PULL:
        return [Outcome(1.0, _pull(state))]
    direction = action.direction
    assert direction is not None
    slip = dynamics.slip_probability
    weighted: list[tuple[float, Direction]] = [(1.0 - slip, direction)]
    if slip > 0.0:
        weighted += [(slip / 2.0, side) for side in PERPENDICULAR[direction]]
    merged: dict[State, float] = {}
    for weight, actual in weighted:
        if weight <= 0.0:
            continue
        for outcome in _move_outcomes(state, actual, dynamics.lock_probability):
            merged[outcome.state] = merged.get(outcome.state, 0.0) + weight * outcome.probability
    return [Outcome(p, s) for s, p in merged.items() if p > 0.0]


class UniformSource(Protocol):
    """Anything with ``random() -> float`` in [0, 1): ``random.Random`` or a NumPy Generator."""

    def random(self) -> float: ...


def sample(
    state: State, action: Action, rng: UniformSource, dynamics: Dynamics = DETERMINISTIC
) -> State:
    """Draw one successor from :func:`transitions` with the caller's generator."""
    outcomes = transitions(state, action, dynamics)
    if len(outcomes) == 1:
        return outcomes[0].state
    roll = float(rng.random())
    cumulative = 0.0
    for outcome in outcomes:
        cumulative += outcome.probability
        if roll < cumulative:
            return outcome.state
    return outcomes[-1].state


# -- internals --------------------------------------------------------------------------------


def _pull(state: State) -> State:
    agent = state.agent
    dx, dy = agent.direction.delta
    index = state.block_index_at(agent.x + dx, agent.y + dy)
    if index is None:
        return state
    block = state.blocks[index]
    blocks = list(state.blocks)
    blocks[index] = block.moved_to(agent.cell)
    new_agent = agent.moved_to(block.cell, agent.direction.opposite)
    return replace(state, agent=new_agent, blocks=tuple(blocks))


def _move(state: State, direction: Direction) -> tuple[State, list[int]]:
    """Deterministic move; also the indices of lockable doors that the move enters.

    Entering a door whose lock is unknown marks it unlocked in the returned state.
    """
    layout = state.layout
    agent = state.agent
    dx, dy = direction.delta
    nx, ny = agent.x + dx, agent.y + dy
    blocks = state.blocks
    entered: list[tuple[int, int]] = []
    moved = False
    index = state.block_index_at(nx, ny)
    if index is not None:
        bx, by = nx + dx, ny + dy
        if not state.occupied(bx, by):
            new_blocks = list(blocks)
            new_blocks[index] = blocks[index].moved_to((bx, by))
            blocks = tuple(new_blocks)
            entered.append((bx, by))
            moved = True
    elif not layout.is_wall(nx, ny):
        moved = True
    if moved:
        entered.append((nx, ny))
        new_agent = agent.moved_to((nx, ny), direction)
    else:
        new_agent = agent.moved_to(agent.cell, direction)
    locks = state.locks
    door_indices: list[int] = []
    if locks and moved:
        door_indices = _lockable_doors_entered(state, entered)
        if door_indices:
            new_locks = list(locks)
            for door_index in door_indices:
                if new_locks[door_index] is DoorLock.UNKNOWN:
                    new_locks[door_index] = DoorLock.UNLOCKED
            locks = tuple(new_locks)
    return State(layout, new_agent, blocks, locks), door_indices


def _lockable_doors_entered(state: State, cells: list[tuple[int, int]]) -> list[int]:
    indices: list[int] = []
    for x, y in cells:
        door = state.layout.door_at(x, y)
        if door is None:
            continue
        door_index = state.layout.door_index(door.name)
        if state.locks[door_index] is not DoorLock.UNLOCKED and door_index not in indices:
            indices.append(door_index)
    return indices


def _move_outcomes(state: State, direction: Direction, lock_probability: float) -> list[Outcome]:
    moved, door_indices = _move(state, direction)
    if not door_indices:
        return [Outcome(1.0, moved)]
    if any(state.locks[i] is DoorLock.LOCKED for i in door_indices):
        return [Outcome(1.0, state)]
    # Every door entered is of unknown lock: each locks independently; any lock stops the move.
    p_all_open = (1.0 - lock_probability) ** len(door_indices)
    outcomes = [Outcome(p_all_open, moved)] if p_all_open > 0.0 else []
    if p_all_open < 1.0:
        locks = list(state.locks)
        for i in door_indices:
            locks[i] = DoorLock.LOCKED
        # With a single door this is exact; with several, the "some locked" branches are
        # merged into one where all of them are marked locked (a conservative model).
        outcomes.append(Outcome(1.0 - p_all_open, replace(state, locks=tuple(locks))))
    return outcomes
