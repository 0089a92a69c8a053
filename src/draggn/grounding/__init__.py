"""The Grounding Module: lifted goals plus the current world to grounded goals."""

from draggn.grounding.mentions import describe_block, world_words
from draggn.grounding.module import (
    ANY_BLOCK,
    BlockDescription,
    ground_step,
    resolve_block,
    resolve_room,
)

__all__ = [
    "ANY_BLOCK",
    "BlockDescription",
    "describe_block",
    "ground_step",
    "resolve_block",
    "resolve_room",
    "world_words",
]
