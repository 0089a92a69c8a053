"""Every block at once, rewritten as one errand per block of the world.

"Put every block in the red room" asks for more blocks than a goal of the models holds, and
no model trained on sentences naming one or two blocks reads "every" as all four. But the
world says which blocks there are, so the reader spells the request out, one clause per
block, which the segmenter cuts into goal steps and the predictor keeps together (a block
an earlier step placed stays placed):

* one room for all: "put every block in the red room", "all the objects should go to the
  green room", "move everything into blue" (a room already read as "the C room") -> "put the
  red basket in the red room and the yellow chair in the red room and ...";
* each to the room of its own colour: "put each block in its own colour room", "every object
  into the room whose colour matches its own" -> "put the green bag in the green room and
  the blue backpack in the blue room and ...", each block's colour naming one room;
* either of them but one block: "move everything except the chair to red", "all the blocks
  but the bag go to yellow" -> the errands of the other blocks.

Nothing is guessed. The phrase is left as typed (and the robot says it moves one or two
blocks at a time) where two blocks share a colour and shape, so that no words name either
alone, where a block's colour names no room or several, where the block left out is none of
the world's, or where no block is left. "All of them" and "the rest" need a list said
before, and are left as typed too.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from draggn.grounding.mentions import named_block
from draggn.grounding.positions import room_named
from draggn.language.lexicon import CARRY, OBJECT_NAMES, SHAPE_NAMES
from draggn.language.spelling import Correction
from draggn.world.objects import Block
from draggn.world.state import State

#: the one-word verbs that move a block, and those that gather several
_VERB = "|".join([*(w for w, _ in CARRY if " " not in w), "get", "collect", "gather"])
_NOUN = r"(?:blocks?|objects?|items?|things?|ones?|pieces?|stuff)"
_COUNT = r"(?:2|3|4|5|6|7|8|9) "
#: all the world's blocks, however they are counted out
_EVERY = (
    r"(?:everything(?: movable| that moves| you can move)?|every (?:single )?"
    + _NOUN
    + r"|each (?:single )?"
    + _NOUN
    + r"|each of the (?:"
    + _COUNT
    + r")?"
    + _NOUN
    + r"|all (?:of )?(?:the )?(?:"
    + _COUNT
    + r")?"
    + _NOUN
    + r"|(?:the|both) "
    + _COUNT.strip()
    + r" "
    + _NOUN
    + r"|both "
    + _NOUN
    + r")"
    # "every block you can find", "all the objects in the world"
    + r"(?: (?:you can find|you can see|you see|there is|there are|in (?:the|this) world"
    + r"|around|here))?"
)
#: what may stand between the blocks and where they go: "should go", "need to end up"
_GO = (
    r"(?:(?:should|must|shall|needs? to|has to|have to|ought to|are to|is to) )?"
    r"(?:(?:go|end up|be|get|wind up|belong|goes|belongs) )?"
)
_INTO = r"(?:to|into|in|inside|over to|back to|back into)"
#: a block left out of them: "everything except the chair", "all the blocks but the bag"
_BLOCK_WORDS = "|".join(sorted(w for w in {*SHAPE_NAMES, *OBJECT_NAMES} if " " not in w))
_EXCEPT = (
    r"(?:(?: ,)? (?:except|except for|but|apart from|other than|besides|save)"
    rf" (?P<kept>(?:the )?(?:[a-z]+ )?(?:{_BLOCK_WORDS}))(?: ,)?)?"
)
_ONE_ROOM = re.compile(
    rf"\b(?:(?P<verb>{_VERB}) )?{_EVERY}{_EXCEPT} {_GO}{_INTO} the (?P<color>[a-z]+) room\b"
)
#: the room of each block's own colour, however it is said
_OWN_ROOM = (
    r"(?:(?:its|their) (?:own )?(?:matching )?(?:colou?r(?:ed)? )?rooms?"
    r"|the (?:matching|right|correct) (?:colou?r(?:ed)? )?rooms?"
    r"|the rooms? (?:of|with|in) (?:its|their) (?:own )?colou?rs?"
    r"|the rooms? (?:of|with|in) the same colou?rs?(?: as (?:it|them|itself|themselves))?"
    r"|the rooms? (?:that|which|whose colou?rs?) (?:match(?:es)?|is|are) "
    r"(?:the same as )?(?:its|theirs?|it|them)(?: (?:own )?colou?rs?| own)?"
    r"|the rooms? (?:that|which) (?:has|have|is|are) the same colou?rs? as (?:it|them))"
)
#: verbs said with "in" ("put the basket in ..."); the others with "to"
_PLACING = frozenset({"put", "place", "set", "drop", "leave", "keep", "stick"})
_OWN_ROOMS = re.compile(
    rf"\b(?:(?P<verb>{_VERB}) )?{_EVERY}{_EXCEPT} {_GO}(?:{_INTO} )?{_OWN_ROOM}\b"
)


def resolve_every_block(words: Sequence[str], state: State) -> tuple[list[str], list[Correction]]:
    """``words`` with every block at once spelled out one block at a time (module docs)."""
    text = " ".join(words)
    rewrites: list[Correction] = []
    text = _OWN_ROOMS.sub(lambda m: _each_to_its_own(m, state, rewrites), text)
    text = _ONE_ROOM.sub(lambda m: _all_to_one(m, state, rewrites), text)
    text = _SHAPES_TO_ONE_ROOM.sub(lambda m: _shaped_to_one(m, state, rewrites), text)
    return (text.split(" ") if text else []), rewrites


def _all_to_one(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """ "put every block in the red room" -> one clause per block, all to the red room."""
    if _counted_wrong(match.group(0), state):
        return match.group(0)
    room = f"the {match.group('color')} room"
    return _spelled_out(match, [(block, room) for block in state.blocks], state, rewrites)


def _shaped_to_one(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """ "put both chairs in the red room", "the 2 bags to green" -> one clause per block of
    that shape, where the world has as many as counted; as typed otherwise (too few is
    asked about by `miscount_problem`, too many leaves the model to ask which)."""
    blocks = _blocks_counted(match, state)
    if blocks is None:
        return match.group(0)
    room = f"the {match.group('color')} room"
    return _spelled_out(match, [(block, room) for block in blocks], state, rewrites)


def _blocks_counted(match: re.Match[str], state: State) -> list[Block] | None:
    """The blocks "the 2 bags" counts: those of the shape named if as many, else of every
    shape the word names ("bag" is also the backpack), else None."""
    count = _said_count(match.group("count")) or 0
    word = match.group("shape")
    for shapes in (
        {shape for shape in SHAPE_NAMES[word] if shape.value == word},
        SHAPE_NAMES[word],
    ):
        blocks = [block for block in state.blocks if block.shape in shapes]
        if len(blocks) == count:
            return blocks
    return None


def _each_to_its_own(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """ "each block in its own colour room" -> one clause per block, to the one room its
    colour names; as typed if some block's colour names no room or several."""
    errands = []
    for block in state.blocks:
        room = room_named(block.color.value, state.layout)
        if room is None or _counted_wrong(match.group(0), state):
            return match.group(0)
        errands.append((block, f"the {room.color.value} room"))
    return _spelled_out(match, errands, state, rewrites)


def _spelled_out(
    match: re.Match[str],
    errands: Sequence[tuple[Block, str]],
    state: State,
    rewrites: list[Correction],
) -> str:
    """ "VERB the C1 S1 in ROOM1 and the C2 S2 in ROOM2 ...", reported as a rewrite; the
    match as typed when the world has no blocks or two blocks that no words tell apart."""
    names = [_name(block) for block in state.blocks]
    if len(set(names)) != len(names):
        return match.group(0)
    if match.groupdict().get("kept"):  # "everything except the chair": that block stays
        kept = named_block(match.group("kept").split(" "), state)
        if kept is None:
            return match.group(0)
        errands = [(block, room) for block, room in errands if block != kept]
    if not errands:
        return match.group(0)
    verb = match.group("verb") or "put"
    into = "in" if verb in _PLACING else "to"
    clauses = [f"{_name(block)} {into} {room}" for block, room in errands]
    read_as = f"{verb} " + " and ".join(clauses)
    rewrites.append(Correction(match.group(0), read_as))
    return read_as


def _said_count(text: str) -> int | None:
    """How many blocks a phrase counts ("both blocks": 2, "the 3 objects": 3), if any."""
    words = text.split(" ")
    if "both" in words:
        return 2
    return next((int(word) for word in words if word.isdigit()), None)


def _counted_wrong(text: str, state: State) -> bool:
    said = _said_count(text)
    return said is not None and said != len(state.blocks)


#: more blocks of one shape than one: "the 2 chairs", "both baskets", "3 bags" (a plural
#: is read as its singular's shapes, so "bags" counts the backpack as "bag" does)
_COUNTED_SHAPE = (
    r"(?P<count>[2-9]|both(?: the)?) (?P<shape>"
    + "|".join(
        sorted(
            (s for s in SHAPE_NAMES if " " not in s and s[:-1] not in SHAPE_NAMES),
            key=len,
            reverse=True,
        )
    )
    + r")(?:e?s)?"
)
_SHAPES_COUNTED = re.compile(rf"\b{_COUNTED_SHAPE}\b")
_SHAPES_TO_ONE_ROOM = re.compile(
    rf"\b(?:(?P<verb>{_VERB}) )?(?:all (?:of )?)?(?:the )?{_COUNTED_SHAPE} {_GO}{_INTO}"
    r" the (?P<color>[a-z]+) room\b"
)


def miscount_problem(words: Sequence[str], state: State) -> str | None:
    """Why "move both blocks to green" is not done where the world has one block, or three,
    nor "move the 2 chairs" where it has one chair: the blocks meant are not the world's."""
    text = " ".join(words)
    for match in _SHAPES_COUNTED.finditer(text):
        count = _said_count(match.group("count")) or 0
        shapes = SHAPE_NAMES[match.group("shape")]
        have = [block for block in state.blocks if block.shape in shapes]
        if count > len(have):
            there = ", ".join(block.describe() for block in have) or "none"
            return (
                f"not sure what to do: '{match.group(0)}' counts {count}, but this world has"
                f" {len(have)} {match.group('shape')} ({there})"
            )
    for pattern in (_OWN_ROOMS, _ONE_ROOM):
        for match in pattern.finditer(text):
            if _counted_wrong(match.group(0), state):
                there = ", ".join(block.describe() for block in state.blocks) or "none"
                return (
                    f"not sure what to do: '{match.group(0)}' counts {_said_count(match.group(0))}"
                    f" blocks, but this world has {len(state.blocks)} ({there})"
                )
    return None


def _name(block: Block) -> str:
    return f"the {block.describe()}"
