"""Which block a command talks about, read from its words.

The grounding models predict the goal unit and the room arguments; in a world with several
blocks the command must also say *which* block ("put the yellow chair in the blue room").
This reads that description from the text: a shape word names the shape (with synonyms), and a
colour word directly before a shape or object word names the block's colour — a colour before
"room" names a room, not a block. Nothing is guessed: an empty description matches every
block, and the Grounding Module reports an ambiguity if that is more than one.
"""

from __future__ import annotations

from draggn.constants import Color, Shape
from draggn.grounding.module import BlockDescription

SHAPE_WORDS: dict[str, Shape] = {
    "chair": Shape.CHAIR,
    "chairs": Shape.CHAIR,
    "seat": Shape.CHAIR,
    "stool": Shape.CHAIR,
    "bag": Shape.BAG,
    "bags": Shape.BAG,
    "sack": Shape.BAG,
    "backpack": Shape.BACKPACK,
    "backpacks": Shape.BACKPACK,
    "rucksack": Shape.BACKPACK,
    "knapsack": Shape.BACKPACK,
    "basket": Shape.BASKET,
    "baskets": Shape.BASKET,
    "hamper": Shape.BASKET,
}

#: words that stand for "a block" without saying its shape
OBJECT_WORDS: frozenset[str] = frozenset(
    {"block", "object", "item", "thing", "box", "one", "toy", "cube"}
)

COLOR_WORDS: dict[str, frozenset[Color]] = {
    **{color.value: frozenset({color}) for color in Color},
    "pink": frozenset({Color.MAGENTA, Color.RED}),
    "purple": frozenset({Color.MAGENTA, Color.RED}),
    "violet": frozenset({Color.MAGENTA}),
    "orange": frozenset({Color.RED, Color.YELLOW}),
}


def describe_block(tokens: list[str]) -> BlockDescription:
    """The block description in a tokenised, lower-cased command."""
    shape: Shape | None = None
    colors: frozenset[Color] = frozenset()
    for index, token in enumerate(tokens):
        if token in SHAPE_WORDS and shape is None:
            shape = SHAPE_WORDS[token]
        if token in COLOR_WORDS and not colors:
            following = tokens[index + 1] if index + 1 < len(tokens) else ""
            if following in SHAPE_WORDS or following in OBJECT_WORDS:
                colors = COLOR_WORDS[token]
    return BlockDescription(colors=colors, shape=shape)
