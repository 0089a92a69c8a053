"""The Grounding Module: a lifted goal (goal unit + binding arguments) + the world -> a goal.

The paper's Grounding Module is a lookup table from binding arguments to room ids of the one
classic world. Here binding arguments are resolved against object *attributes* of whatever
world the robot is in: ``roomIsGreen`` means "the room whose colour is green", and the block of
``blockInRoom`` is the block that matches the description the command gives (colour, shape,
name), or the only block there is. Nothing matching, or several things matching, is a
:class:`~draggn.errors.GroundingError` that lists the candidates, never a guess.
"""

from __future__ import annotations

from dataclasses import dataclass

from draggn.constants import Color, Shape
from draggn.errors import GroundingError
from draggn.language.schema import DESCRIPTOR_COLOR, Slot, Step, UnitKind
from draggn.world.goals import Goal, Proposition, Relation
from draggn.world.objects import Block, Room
from draggn.world.state import State


@dataclass(frozen=True, slots=True)
class BlockDescription:
    """What a command says about the block to move; every field is optional.

    ``colors`` is a set because people's colour words are loose: the workers of the paper's
    data call a red object "pink" as often as a magenta one. An empty description matches
    every block ("take the object to the green room").
    """

    colors: frozenset[Color] = frozenset()
    shape: Shape | None = None
    name: str | None = None

    def matches(self, block: Block) -> bool:
        return (
            (not self.colors or block.color in self.colors)
            and (self.shape is None or block.shape is self.shape)
            and (self.name is None or block.name == self.name)
        )

    def __str__(self) -> str:
        words = ["/".join(sorted(c.value for c in self.colors))] if self.colors else []
        words.append(self.shape.value if self.shape is not None else "block")
        if self.name:
            words.append(self.name)
        return " ".join(words)


ANY_BLOCK = BlockDescription()


def resolve_room(descriptor: str, state: State) -> Room:
    """The one room of ``state`` that a room descriptor such as ``roomIsGreen`` names."""
    color = DESCRIPTOR_COLOR.get(descriptor)
    if color is None:
        raise GroundingError(f"{descriptor!r} is not a room descriptor")
    matches = state.layout.rooms_with_color(color)
    if len(matches) == 1:
        return matches[0]
    rooms = ", ".join(f"{r.name} ({r.color.value})" for r in state.layout.rooms) or "none"
    if not matches:
        raise GroundingError(f"there is no {color.value} room in this world; rooms: {rooms}")
    names = ", ".join(r.name for r in matches)
    raise GroundingError(
        f"{len(matches)} rooms are {color.value} ({names}); the command does not say which"
    )


def resolve_block(description: BlockDescription, state: State) -> Block:
    """The one block of ``state`` that ``description`` matches.

    In a world with a single block that block is the answer whatever the description says:
    that is the paper's setting, where people call the one red basket a "chair", an "object"
    or "the yellow thing" and mean it all the same.
    """
    if len(state.blocks) == 1:
        return state.blocks[0]
    matches = [b for b in state.blocks if description.matches(b)]
    if len(matches) == 1:
        return matches[0]
    candidates = ", ".join(f"{b.name} ({b.describe()})" for b in state.blocks) or "none"
    if not matches:
        raise GroundingError(f"no block matches '{description}'; blocks: {candidates}")
    names = ", ".join(f"{b.name} ({b.describe()})" for b in matches)
    raise GroundingError(f"several blocks match '{description}': {names}; say which one")


def ground_step(step: Step, state: State, block: BlockDescription = ANY_BLOCK) -> Goal:
    """The grounded goal of a goal unit in ``state`` (``ValueError`` for a movement unit)."""
    if step.kind is not UnitKind.GOAL:
        raise ValueError(f"{step.unit.value} is an action unit; only goal units are grounded")
    agent = state.agent.name
    propositions: list[Proposition] = []
    if Slot.AGENT_ROOM in step.unit.slots:
        room = resolve_room(step.argument(Slot.AGENT_ROOM), state)
        propositions.append(Proposition(Relation.AGENT_IN_ROOM.value, (agent, room.name)))
    if Slot.BLOCK_ROOM in step.unit.slots:
        room = resolve_room(step.argument(Slot.BLOCK_ROOM), state)
        target = resolve_block(block, state)
        propositions.append(Proposition(Relation.BLOCK_IN_ROOM.value, (target.name, room.name)))
    return Goal(tuple(propositions))
