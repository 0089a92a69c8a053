"""Which block a command talks about, read from its words.

The grounding models predict the goal unit and the room arguments; in a world with several
blocks the command must also say *which* block ("put the yellow chair in the blue room").
This reads that description from the text: a shape word names the shapes people mean by it
("bag": a bag or a backpack), and a colour word directly before a shape or object word names
the block's colours — a colour before "room" names a room, not a block. The words are the
lexicon's (:mod:`draggn.language.lexicon`). Nothing is guessed: an empty description matches
every block, and the Grounding Module reports an ambiguity if that is more than one.
"""

from __future__ import annotations

from collections.abc import Sequence

from draggn.constants import Color, Shape
from draggn.grounding.module import BlockDescription
from draggn.language.lexicon import (
    COLOR_NAMES,
    OBJECT_NAMES,
    ROOM_NAMES,
    SHAPE_NAMES,
    SHAPE_OWN_NAMES,
)
from draggn.world.state import State


def describe_block(tokens: Sequence[str]) -> BlockDescription:
    """The block description in a tokenised, lower-cased command."""
    shapes: frozenset[Shape] = frozenset()
    named: Shape | None = None
    colors: frozenset[Color] = frozenset()
    for index, token in enumerate(tokens):
        if token in SHAPE_NAMES and not shapes:
            shapes, named = SHAPE_NAMES[token], SHAPE_OWN_NAMES.get(token)
        if token in COLOR_NAMES and not colors:
            following = tokens[index + 1] if index + 1 < len(tokens) else ""
            if following in SHAPE_NAMES or following in OBJECT_NAMES:
                colors = COLOR_NAMES[token]
    return BlockDescription(colors=colors, shapes=shapes, named_shape=named)


def world_words(state: State) -> tuple[str, ...]:
    """The words that name this world's rooms and blocks: its colours and shapes.

    The spelling corrector prefers them, so "yelow" in a world with a yellow room is yellow.
    """
    colors = [room.color.value for room in state.layout.rooms]
    colors += [block.color.value for block in state.blocks]
    shapes = [block.shape.value for block in state.blocks]
    return tuple(dict.fromkeys([*colors, *shapes]))


def loose_room_words(tokens: Sequence[str], state: State) -> dict[str, tuple[Color, ...]]:
    """Colour words naming a room ("the pink room", "the orange one") that this world makes
    ambiguous: each with the colours of this world's rooms it may mean, when there are two
    or more ("pink" where there are a red and a magenta room). The crowd's words are loose
    ("pink" for red, "purple" for blue); in a world with one of those rooms they are clear,
    in a world with both the robot must ask, not pick the likelier."""
    rooms = {room.color for room in state.layout.rooms}
    loose: dict[str, tuple[Color, ...]] = {}
    for index, token in enumerate(tokens[:-1]):
        following = tokens[index + 1]
        if token in COLOR_NAMES and (following in ROOM_NAMES or following == "one"):
            meant = tuple(sorted(COLOR_NAMES[token] & rooms, key=lambda c: c.value))
            if len(meant) > 1:
                loose[token] = meant
    return loose
