"""Rooms and blocks called by the names the world gives them: "go to room1", "mv block0 rm2".

People who have read a world file (or the map the CLI prints, which lists "room0 = red")
type its names: "rm0 pls", "mv backpack rm4". No sentence of the corpus says them, so a model
reads "room 1" as some room and "block 0" as nothing. The reader rewrites such a name into
what it names in the current world, as :mod:`draggn.grounding.positions` does a room named by
its place: "room 1" is "the green room", "block 0" "the red basket", each reported. A name
the world does not have ("room 7") is left as it is. "Room" before a count of steps is no
name ("the room 2 steps to the left").

Typed that tersely, a room just after the block to move leaves out "to" ("mv block0 room1"):
it is put back, so the room reads as where the block goes.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from draggn.grounding.positions import sub_in_turn
from draggn.language.anchors import STEP_NOUN_FORMS
from draggn.language.lexicon import ROOM_NAMES, SHAPE_NAMES
from draggn.language.normalize import phrase_alternation
from draggn.language.spelling import Correction
from draggn.world.state import State

_BLOCK_KINDS = ("block", "object")
_NAME = re.compile(
    rf"(?<!\S)(?:the )?(?P<kind>{phrase_alternation(ROOM_NAMES - {'rooms'})}|block|object)"
    rf" (?P<index>\d+)(?!\S)(?! (?:{phrase_alternation(STEP_NOUN_FORMS)})\b)"
)


def resolve_identifiers(words: Sequence[str], state: State) -> tuple[list[str], list[Correction]]:
    """``words`` with "room N" and "block N" rewritten as the room or block of that name in
    ``state``, and the rewrites made."""
    rewrites: list[Correction] = []

    def rewrite(match: re.Match[str], text: str) -> str:
        meant = _named(match, state)
        if meant is None:
            return match.group(0)
        before = text[: match.start()].split()
        if match.group("kind") not in _BLOCK_KINDS and before and before[-1] in SHAPE_NAMES:
            meant = f"to {meant}"  # "mv backpack rm4": where the backpack goes
        rewrites.append(Correction(match.group(0), meant))
        return meant

    text = sub_in_turn(_NAME, " ".join(words), rewrite)
    return (text.split(), rewrites) if rewrites else (list(words), [])


def _named(match: re.Match[str], state: State) -> str | None:
    """What "room N" or "block N" names in ``state``: "the green room", "the red basket"."""
    index = int(match.group("index"))
    if match.group("kind") in _BLOCK_KINDS:
        block = next((b for b in state.blocks if b.name == f"block{index}"), None)
        return None if block is None else f"the {block.color.value} {block.shape.value}"
    room = next((r for r in state.layout.rooms if r.name == f"room{index}"), None)
    return None if room is None else f"the {room.color.value} room"
