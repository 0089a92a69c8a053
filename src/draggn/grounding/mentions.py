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

import itertools
import re
from collections.abc import Container, Sequence
from functools import lru_cache

from draggn.constants import Color, Shape
from draggn.errors import GroundingError
from draggn.grounding.module import BlockDescription, resolve_block
from draggn.language.lexicon import (
    AVOID,
    COLOR_NAMES,
    DETERMINERS,
    HEADING,
    INTO,
    KEEP_OUT_WORDS,
    OBJECT_NAMES,
    RELATIONAL_ROOM_WORDS,
    ROOM_NAMES,
    SHAPE_NAMES,
    SHAPE_OWN_NAMES,
)
from draggn.language.normalize import phrase_alternation
from draggn.world.objects import Block
from draggn.world.state import State

#: words before "room" that say whose room ("take the basket out of *its* room") or which by
#: relation ("the *current* room"), not a room by a name this world lacks
NOT_A_ROOM_NAME = RELATIONAL_ROOM_WORDS | {
    "its", "their", "his", "her", "our", "my", "your", "whose", "own",
}  # fmt: skip
#: words that may follow a block's name: where it goes or comes from, or the clause's end
AFTER_OBJECT = frozenset(
    {w for w, _ in INTO if " " not in w}
    | {"onto", "on", "toward", "over", "here", "there", "from", "out", "back", ",", "."}
)


def describe_block(tokens: Sequence[str], unknown_objects: Sequence[str] = ()) -> BlockDescription:
    """The block description in a tokenised, lower-cased command.

    ``unknown_objects`` (:func:`unknown_objects` of the command as typed) name a block only
    when ``tokens`` name no shape: then the description is of that unknown thing, which no
    block matches ("take the lamp to the red room" in a world of one basket).
    """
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
    if not shapes and unknown_objects:
        return BlockDescription(colors=colors, unknown_noun=unknown_objects[0])
    return BlockDescription(colors=colors, shapes=shapes, named_shape=named)


def named_block(words: Sequence[str], state: State) -> Block | None:
    """The one block of ``state`` that ``words`` describe (:func:`describe_block`), or
    ``None`` where they fit none or several: what the references and conditions read a block
    by, which then leave the phrase as typed rather than guess."""
    try:
        return resolve_block(describe_block(words), state)
    except GroundingError:
        return None


#: the verbs that take a block: a bare word after one is the block ("take specimen from
#: magenta to red"), and so is a colour and an unknown word ("move the green bad to red")
TAKING_VERBS = frozenset({"take", "move", "push", "bring", "carry", "put", "drag", "fetch"})


#: what a verb asked of the robot comes after: the start, a mark, a joining word
_ASKED_AFTER = frozenset({"", ",", ".", "and", "then", "please", "now", "just", "to", "so"})


def _asked(tokens: Sequence[str], verb: int) -> bool:
    """Whether the verb at ``verb`` asks (opens a clause), not tells ("you carry")."""
    return (tokens[verb - 1] if verb else "") in _ASKED_AFTER


def unknown_objects(tokens: Sequence[str], unknown: Container[str]) -> tuple[str, ...]:
    """The ``unknown`` words of ``tokens`` that stand where a command names a block: after a
    determiner (and perhaps a colour or another unknown word, kept with it), before where it
    goes, "and" or the clause's end ("take the lamp to the red room": "lamp"; "bring the
    green umbrella here": "green umbrella"), or bare right after a verb of taking ("take
    specimen from magenta to red": "specimen").

    The model never reads unknown words, so without this "take the lamp to the red room"
    would read as "take the to the red room" and move whatever block there is.
    """
    found: list[str] = []
    for index, token in enumerate(tokens):
        if token not in unknown:
            continue
        before = index - 1
        if before >= 1 and (tokens[before] in COLOR_NAMES or tokens[before] in unknown):
            before -= 1  # "the green umbrella", "the fuel drum"
        after = tokens[index + 1] if index + 1 < len(tokens) else "."
        ends = after in AFTER_OBJECT or after == "and"  # "secure the fuel drum and haul it"
        if before >= 0 and tokens[before] in DETERMINERS and ends:
            found.append(" ".join(tokens[before + 1 : index + 1]))  # with its colour
        elif index and tokens[index - 1] in TAKING_VERBS and ends and _asked(tokens, index - 1):
            found.append(token)  # "take specimen from ..." (not "the thing you carry stuff in")
    return tuple(dict.fromkeys(found))


def unknown_beside_blocks(tokens: Sequence[str], unknown: Container[str]) -> tuple[str, ...]:
    """The ``unknown`` words of ``tokens`` named as a block beside one it knows, joined by
    "and": "put the *sofa* and the bag in the red room", "the chair and the *lamp*". Alone,
    such a word is :func:`unknown_objects`'; beside a shape the block description is that
    shape's, and the robot would move it and say nothing of the other."""
    found: list[str] = []
    for index, token in enumerate(tokens):
        if token not in unknown or index == 0 or tokens[index - 1] not in DETERMINERS:
            continue
        after = list(tokens[index + 1 : index + 5])
        if after[:1] and (after[0] in SHAPE_NAMES or after[0] in OBJECT_NAMES):
            continue  # it names the block's colour or kind: "the yelo chair"
        before = list(tokens[max(0, index - 3) : index - 1])
        # "the sofa and the (red) bag", "the bag and the lamp": no verb between the two
        named_after = after[:1] == ["and"] and len(after) > 1 and after[1] in DETERMINERS
        named_before = before[-1:] == ["and"] and len(before) > 1 and before[-2] in SHAPE_NAMES
        if (named_after and any(w in SHAPE_NAMES for w in after[2:4])) or named_before:
            found.append(token)
    return tuple(dict.fromkeys(found))


def unknown_rooms(tokens: Sequence[str], unknown: Container[str]) -> tuple[str, ...]:
    """Rooms a command names by a word the model does not know, with its room word: "the
    *white* room", "the *brown* area", "the *living* room"; or by a number or a letter
    ("room 9", "room B").
    Without it the model would read "go to the white room" as "go to the room" and pick
    one; the robot should say that this world has no such room instead."""
    found: list[str] = []
    for index, token in enumerate(tokens[:-1]):
        after_color = index > 0 and tokens[index - 1] in COLOR_NAMES  # "green coloured room"
        named = token in unknown and token not in NOT_A_ROOM_NAME and not after_color
        following = tokens[index + 1]
        if named and following in ROOM_NAMES:
            found.append(f"{token} {following}")
        elif token in ROOM_NAMES and following.isdecimal() and not after_color:
            found.append(f"{token} {following}")  # "go to room 9": rooms have colours here
        elif (
            token in ROOM_NAMES and following in unknown and len(following) == 1 and not after_color
        ):
            found.append(f"{token} {following}")  # "room b": nor letters
    return tuple(dict.fromkeys(found))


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


#: what keeps a route out of a room: "avoid", "never", "stay out of", "steer clear of"...
_KEEP_OUT = re.compile(
    r"(?:^| )(?:"
    + phrase_alternation([*KEEP_OUT_WORDS, *(w for w, _ in AVOID), "clear of", "away from"])
    + r")(?= |$)"
)


#: what joins a keep-out clause to the rest of a command
_JOINING = frozenset({",", ".", "and", "but", "while", "then", ";"})
#: a way through a room, in a route
_WAY_THROUGH = frozenset({"via", "through", "thru"})
#: phrases after a keep-out that only stress it
_KEEP_OUT_FILLERS = (
    ("at", "all"), ("the", "whole", "time"), ("the", "whole", "way"), ("on", "the", "way"),
    ("whatever", "you", "do"), ("either",),
)  # fmt: skip
#: the words that list one more room kept out of after the first: "avoid the yellow room *and
#: the* magenta room", "stay away from green *and from* yellow", "*or* the green room"
_LISTING = frozenset({"and", "or", "nor", ",", "the", "room", "rooms", "from", "either", "both"})
# (no "in", "into" or "go": "avoid the yellow room and go into the red room" reaches red)


def more_rooms_kept_out(tokens: Sequence[str]) -> tuple[int, int, tuple[Color, ...]] | None:
    """Where a keep-out phrase lists more rooms than its first: ``(start, end, colours)``,
    ``tokens[start:end]`` the words that list the others ("avoiding the yellow room | and the
    magenta room |", "never enter green | or magenta |") and their colours, in order; None
    for a phrase of one room, of a room whose colour word could be several ("pink"), or of
    a room the command names elsewhere too ("reach the yellow place ... avoiding yellow and
    red": which is meant, no list can say)."""
    words = list(tokens)
    for _, after in keep_out_cues(tuple(words)):
        first = next(
            (i for i in range(after, min(after + 5, len(words))) if words[i] in COLOR_NAMES), None
        )
        if first is None:
            continue
        colours: list[Color] = list(COLOR_NAMES[words[first]])
        if len(colours) != 1:
            return None
        end = index = first + 1
        while index < len(words) and (words[index] in _LISTING or words[index] in COLOR_NAMES):
            named = COLOR_NAMES.get(words[index])
            if named is not None:
                if len(named) != 1:
                    return None
                colours += [c for c in named if c not in colours]  # "red , the red room": one
                end = index + 1 + (words[index + 1 : index + 2] == ["room"])
            index += 1
        start = first + 1 + (words[first + 1 : first + 2] == ["room"])
        elsewhere = {c for w in [*words[:first], *words[end:]] for c in COLOR_NAMES.get(w, ())}
        if len(colours) < 2 or elsewhere & set(colours):  # "reach yellow ... avoiding yellow"
            return None
        return start, end, tuple(colours[1:])
    return None


def only_kept_out(tokens: Sequence[str]) -> tuple[Color, ...]:
    """The rooms a command keeps out of, where it names no other room and no way to go:
    "avoid green room , then avoid red room", "stay out of the yellow and the red room"; empty
    where any room is named outside a keep-out list ("avoid the yellow room and go into the
    red room") or a way is ("avoid red and go up 2 steps")."""
    words = list(tokens)
    if any(word in HEADING for word in words):
        return ()
    cues = {after - 1 for _, after in keep_out_cues(tuple(words))}
    kept: list[Color] = []
    cue: int | None = None  # the keep-out word whose first room is still to come
    listing = False  # within the list of rooms a keep-out word named
    for index, word in enumerate(words):
        if index in cues:
            cue, listing = index, False
            continue
        named = COLOR_NAMES.get(word)
        if named is None and word not in ("room", "rooms"):
            # a word that lists no room ends a list ("avoid blue | to reach green")
            listing = listing and word in _LISTING
            continue
        if not listing and (cue is None or index - cue > 5):
            return ()  # a room named to go to, or one with no colour ("the room with ...")
        kept += [color for color in named or () if color not in kept]
        cue, listing = None, True
    return tuple(kept)


def route_kept_out(tokens: Sequence[str]) -> tuple[int, int, tuple[Color, ...]] | None:
    """Where a route through a room keeps out of another: ``(start, end, colours)``,
    ``tokens[start:end]`` the keep-out clause with the word joining it ("go to red via
    yellow |, and don't go in green at all|") and the rooms it keeps out of. No unit says a
    way through one room and not another, and the models read one of the two; taken off,
    the rest is a route the models read, and every goal keeps out of the rooms after
    grounding. None where the command has no way through ("via", "through", "thru", "by way
    of") or names fewer than two rooms besides the clause, or one of them is kept out of."""
    words = list(tokens)
    cues = keep_out_cues(tuple(words))
    if not cues:
        return None
    first, after = cues[0]
    end, kept, seen = first, [], False
    for index in range(after, len(words)):
        word = words[index]
        named = COLOR_NAMES.get(word)
        if named is not None:
            if len(named) != 1:
                return None
            kept += [color for color in named if color not in kept]
            end, seen = index + 1, True
        elif word in ("room", "rooms") and seen:
            end = index + 1
        elif (seen and word not in _LISTING) or index - first > 6:
            break
    if not kept:
        return None
    end += _trailing_filler(words[end:])
    start = first
    while start > 0 and words[start - 1] in _JOINING:
        start -= 1
    if start == 0:  # the clause first: "avoiding green , go to red via yellow"
        end += sum(1 for _ in itertools.takewhile(lambda w: w in _JOINING, words[end:]))
    rest = [*words[:start], *words[end:]]
    route = [c for word in rest for c in COLOR_NAMES.get(word, ())]
    if not _WAY_THROUGH.intersection(rest) and "by way of" not in " ".join(rest):
        return None
    if len(set(route)) < 2 or set(route) & set(kept):
        return None
    return start, end, tuple(kept)


def _trailing_filler(words: Sequence[str]) -> int:
    """How many of ``words`` open with a phrase that only stresses a keep-out ("at all",
    "the whole time")."""
    for filler in _KEEP_OUT_FILLERS:
        if tuple(words[: len(filler)]) == filler:
            return len(filler)
    return 0


def reached_and_kept_out(tokens: Sequence[str]) -> Color | None:
    """The one room a command both names to go to and keeps out of ("taxi to red , remain
    clear of red"); None where it names another room, or the room only once, or keeps to
    it ("go to the red room and never leave it")."""
    kept = kept_out_colors(tokens)
    named = [COLOR_NAMES[word] for word in tokens if word in COLOR_NAMES]
    if len(kept) != 1 or len(named) < 2 or any(colors != kept for colors in named):
        return None
    if {"leave", "leaving", "exit", "exiting", "until"}.intersection(tokens):
        return None
    (color,) = kept
    return color


def kept_out_colors(tokens: Sequence[str]) -> frozenset[Color]:
    """The colours of the first room named after a keep-out word or phrase ("never enter
    the *yellow* room", "steer clear of the *green* room"), within five words of it; empty
    if none."""
    words = tuple(tokens)
    for _, after in keep_out_cues(words):
        named = [w for w in words[after : after + 5] if w in COLOR_NAMES]
        if named:
            return COLOR_NAMES[named[0]]
    return frozenset()


@lru_cache(maxsize=1024)
def keep_out_cues(words: tuple[str, ...]) -> tuple[tuple[int, int], ...]:
    """Where the keep-out phrases of ``words`` stand, in order: ``(first word, word after)``
    of each. Every reader of keep-outs (:func:`kept_out_colors`, :func:`more_rooms_kept_out`,
    :func:`only_kept_out`, :func:`route_kept_out`) asks this of the same words, several
    times a command: it is matched once."""
    text = " ".join(words)
    return tuple(
        (len(text[: cue.start()].split()), len(text[: cue.end()].split()))
        for cue in _KEEP_OUT.finditer(text)
    )
