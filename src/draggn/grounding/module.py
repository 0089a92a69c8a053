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

    ``colors`` and ``shapes`` are sets because people's words are loose: the workers of the
    paper's data call a red object "pink" as often as a magenta one, and "bag" means a bag or
    a backpack. An empty description matches every block ("take the object to the green
    room").
    """

    colors: frozenset[Color] = frozenset()
    shapes: frozenset[Shape] = frozenset()
    name: str | None = None
    #: the shape the command calls by its very name ("bag"), if any: among several blocks
    #: that match, a bag beside a backpack, the one of this shape is meant
    named_shape: Shape | None = None
    #: a word nobody knows where the command names its block ("take the lamp to ..."): it
    #: matches no block, so the robot says what the world has instead of moving another
    unknown_noun: str | None = None

    def matches(self, block: Block) -> bool:
        return (
            self.unknown_noun is None
            and (not self.colors or block.color in self.colors)
            and (not self.shapes or block.shape in self.shapes)
            and (self.name is None or block.name == self.name)
        )

    def __str__(self) -> str:
        words = ["/".join(sorted(c.value for c in self.colors))] if self.colors else []
        shapes = "/".join(sorted(s.value for s in self.shapes)) if self.shapes else "block"
        words.append(self.unknown_noun or shapes)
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


def resolve_block(description: BlockDescription, state: State, *, lenient: bool = False) -> Block:
    """The one block of ``state`` that ``description`` matches.

    A description no block matches is an error even when the world has one block: asked for
    "the chair" in a world whose only block is a basket, the robot says so instead of moving
    the basket. ``lenient`` takes the only block whatever the description says: the paper's
    data was written about a world whose one block its workers called a "chair", a "basket",
    an "object" or "the yellow thing" alike, so scoring that data uses it.
    """
    if lenient and len(state.blocks) == 1:
        return state.blocks[0]
    matches = [b for b in state.blocks if description.matches(b)]
    named = description.named_shape
    if named is not None and any(b.shape is named for b in state.blocks):
        # a shape called by its own name is that shape where the world has one: "the purple
        # bag" beside a green bag and a blue backpack is no bag here, not the backpack
        exact = [b for b in matches if b.shape is named]
        matches = exact if exact or len(matches) <= 1 else matches
    if len(matches) == 1:
        return matches[0]
    if not state.blocks:
        raise GroundingError("there is no block in this world to move")
    if not matches:
        raise GroundingError(_no_such_block(description, state.blocks))
    names = ", ".join(f"{b.name} ({b.describe()})" for b in matches)
    raise GroundingError(f"several blocks match '{description}': {names}; say which one")


def _no_such_block(description: BlockDescription, blocks: tuple[Block, ...]) -> str:
    """ "there is no chair here; the only block is a red basket" """
    wanted = str(description).replace("/", " or ")
    if len(blocks) == 1:
        return f"there is no {wanted} here; the only block is a {blocks[0].describe()}"
    listed = ", ".join(f"a {b.describe()} ({b.name})" for b in blocks)
    return f"there is no {wanted} here; the blocks are {listed}"


def ground_step(
    step: Step, state: State, block: BlockDescription = ANY_BLOCK, *, lenient: bool = False
) -> Goal:
    """The grounded goal of a goal unit in ``state`` (``ValueError`` for a movement unit).

    ``lenient`` is :func:`resolve_block`'s.
    """
    if step.kind is not UnitKind.GOAL:
        raise ValueError(f"{step.unit.value} is an action unit; only goal units are grounded")
    if step.unit.is_temporal:
        raise ValueError(
            f"{step.unit.value} constrains the way, so it grounds to a formula "
            "(draggn.grounding.temporal.bind_formula), not to an end state"
        )
    agent = state.agent.name
    propositions: list[Proposition] = []
    if Slot.AGENT_ROOM in step.unit.slots:
        room = resolve_room(step.argument(Slot.AGENT_ROOM), state)
        propositions.append(Proposition(Relation.AGENT_IN_ROOM.value, (agent, room.name)))
    if Slot.BLOCK_ROOM in step.unit.slots:
        room = resolve_room(step.argument(Slot.BLOCK_ROOM), state)
        target = resolve_block(block, state, lenient=lenient)
        propositions.append(Proposition(Relation.BLOCK_IN_ROOM.value, (target.name, room.name)))
    return Goal(tuple(propositions))
