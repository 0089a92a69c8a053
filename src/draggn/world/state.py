"""A Cleanup World state: where the agent and the blocks are (and, optionally, door locks).

States are immutable values: they hash and compare by the positions of the movable objects
only, so a planner can keep millions in a set. Each state carries its layout (excluded from
hashing and comparison), which lets ``str(state)`` draw the world and ``state.step(action)``
apply the dynamics without passing the layout around.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

from draggn.constants import Action, DoorLock
from draggn.errors import LayoutError
from draggn.world.layout import Layout
from draggn.world.objects import Agent, Block

if TYPE_CHECKING:
    from draggn.world.goals import Goal


@dataclass(frozen=True, slots=True)
class State:
    """Agent, blocks and door locks, in the context of a layout.

    ``locks`` is empty when doors cannot lock (the default); otherwise it has one entry per
    door of the layout, in layout order.
    """

    layout: Layout = field(compare=False, hash=False, repr=False)
    agent: Agent
    blocks: tuple[Block, ...] = ()
    locks: tuple[DoorLock, ...] = ()

    # -- queries ----------------------------------------------------------------------------

    def block(self, name: str) -> Block:
        """The block called ``name``; a ``KeyError`` naming it if there is none."""
        for block in self.blocks:
            if block.name == name:
                return block
        raise KeyError(name)

    def block_index_at(self, x: int, y: int) -> int | None:
        for index, block in enumerate(self.blocks):
            if block.x == x and block.y == y:
                return index
        return None

    def block_at(self, x: int, y: int) -> Block | None:
        index = self.block_index_at(x, y)
        return None if index is None else self.blocks[index]

    def occupied(self, x: int, y: int) -> bool:
        """Whether a wall or a block is at (x, y): the test for pushing a block there."""
        return self.layout.is_wall(x, y) or self.block_index_at(x, y) is not None

    def lock_of(self, door_name: str) -> DoorLock:
        """The lock state of a door; doors of a world without locks are always unlocked."""
        if not self.locks:
            return DoorLock.UNLOCKED
        return self.locks[self.layout.door_index(door_name)]

    # -- transitions ----------------------------------------------------------------------

    def step(self, action: Action) -> State:
        """The successor under deterministic dynamics (doors never lock, no slip)."""
        from draggn.world.dynamics import step

        return step(self, action)

    def run(self, actions: list[Action] | tuple[Action, ...]) -> list[State]:
        """Apply ``actions`` in turn; the trajectory, starting with this state."""
        trajectory = [self]
        for action in actions:
            trajectory.append(trajectory[-1].step(action))
        return trajectory

    def satisfies(self, goal: Goal) -> bool:
        return goal.holds(self)

    # -- edits (external disturbances, layout building) -----------------------------------

    def with_block_at(self, name: str, x: int, y: int) -> State:
        """This state with block ``name`` moved to (x, y): the paper's gust of wind.

        The target must be a free cell of the grid: not a wall, not the agent, not another
        block.
        """
        try:
            index = next(i for i, b in enumerate(self.blocks) if b.name == name)
        except StopIteration:
            known = ", ".join(b.name for b in self.blocks) or "none"
            raise LayoutError(f"no block named {name!r}; blocks: {known}") from None
        if self.layout.is_wall(x, y):
            raise LayoutError(f"cannot move {name} to ({x}, {y}): that cell is a wall")
        if self.agent.cell == (x, y):
            raise LayoutError(f"cannot move {name} to ({x}, {y}): the agent is there")
        other = self.block_at(x, y)
        if other is not None and other.name != name:
            raise LayoutError(f"cannot move {name} to ({x}, {y}): {other.name} is there")
        blocks = list(self.blocks)
        blocks[index] = blocks[index].moved_to((x, y))
        return replace(self, blocks=tuple(blocks))

    def with_lockable_doors(self) -> State:
        """This state with every door's lock unknown, as BURLAP's lockable-door option."""
        return replace(self, locks=tuple(DoorLock.UNKNOWN for _ in self.layout.doors))

    # -- output -----------------------------------------------------------------------------

    def to_dict(self) -> dict[str, Any]:
        """The JSON form used by ``draggn execute --json`` (``final_state``)."""
        return {
            "agent": {
                "x": self.agent.x,
                "y": self.agent.y,
                "direction": self.agent.direction.name.lower(),
            },
            "blocks": [
                {
                    "name": b.name,
                    "x": b.x,
                    "y": b.y,
                    "color": b.color.value,
                    "shape": b.shape.value,
                }
                for b in self.blocks
            ],
        }

    def __str__(self) -> str:
        from draggn.world.ascii import render_ascii

        return render_ascii(self)
