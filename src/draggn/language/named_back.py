"""A part of the request taken back by naming it again.

People who think while they type take back one piece of what they said by its word: "north,
then east, then east again. scratch the last east", "east then north, then never mind the
north, go south", "go to the yellow room, then to red, wait, scratch the red, then to
green", "step east, then north. actually make the north a south", "south then east, but not
the east, do west instead", "move the basket and the chair into the blue room. actually,
not the chair". The marks :mod:`draggn.language.taking_back` reads take back what was said
just before them; these name what they take back, which may be further back. Read as typed,
the robot does the piece taken back, or reads "the north" as one more step.

:func:`named_taken_back` finds such a mark and the last piece before it that says the word
it names: a way (with its count), a room, a block in a pair. The piece goes, or is changed to
what is named in its place.
"""

from __future__ import annotations

import re

from draggn.language import lexicon as lx
from draggn.language.anchors import WAYS
from draggn.language.normalize import phrase_alternation
from draggn.language.patterns import CLAUSE_OPENERS, COLORS, READ_MARKS
from draggn.language.spelling import Correction

_SHAPES = phrase_alternation(lx.SHAPE_NAMES)
#: what a mark may name: a way, a colour (a room's), a block's shape
_NAMED = rf"(?:{WAYS}|{COLORS}|{_SHAPES})"
#: what opens a mark, after the clause it follows: "actually", "wait", "hmm", "but" ...
_OPENING = r"(?:(?: ,)? (?:then|and|but|wait|hmm|hm|ok|okay|actually|oh|no|so|just))*"
#: what the piece is called after its word: "the red room bit", "the north one"
_PIECE = r"(?: (?:room|one|1|part|bit|step|move|leg|thing))*"
#: a piece named to go: "scratch the last east", "never mind the north", "forget the red
#: room bit"
_FORGET = re.compile(
    rf"(?P<mark> [,.]){_OPENING}(?: ,)? (?:scratch|forget|cancel|drop|skip|ignore|never mind"
    r"|nevermind|remove|delete|lose) (?:about )?(?:the |that )?(?:last |final |second |2nd )?"
    rf"(?P<named>{_NAMED}){_PIECE}(?P<rest>(?: [,.] .*)?)$"
)
#: a piece named to be changed: "make the north a south", "change the red to green", "not
#: the east , do west instead", "wait not west , east"
_CHANGE = re.compile(
    rf"(?P<mark> [,.]){_OPENING}(?: ,)? (?:"
    rf"(?:make|change|turn) (?:the |that )?(?:last )?(?P<named>{_NAMED}){_PIECE}"
    r" (?:a |an |into |to |into a |into an )?(?:the )?"
    rf"|not (?:the )?(?P<named2>{_NAMED}){_PIECE} , (?:do |go |make it |just |but )?(?:the )?"
    rf")(?P<meant>{_NAMED})(?: (?:instead|one|1|room|then|please))*(?P<rest>(?: [,.] .*)?)$"
)
#: a block named to be left out of the pair it was in: ". actually , not the chair"
_NOT_THE_BLOCK = re.compile(
    rf"(?P<mark> [,.]){_OPENING}(?: ,)? (?:but )?not (?:the |that )?(?P<named>{_SHAPES})"
    r"(?: (?:though|please|thanks))?$"
)
#: words of a rest that only say again to do what is left: "just do the chair"
_IDLE_REST = (
    frozenset({"just", "only", "do", "the", "part", "bit", "now", ",", "."}) | lx.BLOCK_WORDS
)


def named_taken_back(text: str) -> Correction | None:
    """``text`` (normalised words, joined by spaces) with the piece a mark names taken back
    (see the module docs), reported; ``None`` where no mark names a piece said before it."""
    for reader in (_changed, _forgotten, _left_out_of_pair):
        read = reader(text)
        if read is not None and read.strip(" ,."):
            return Correction(text, read.strip())
    return None


def _changed(text: str) -> str | None:
    match = _CHANGE.search(text)
    if match is None:
        return None
    named = match["named"] or match["named2"]
    words = text[: match.start()].split(" ")
    at = _last(words, named)
    if at is None or not _alike(named, match["meant"]):
        return None
    words[at] = match["meant"]
    return " ".join(words) + match["rest"]


def _forgotten(text: str) -> str | None:
    match = _FORGET.search(text)
    if match is None:
        return None
    words = text[: match.start()].split(" ")
    at = _last(words, match["named"])
    if at is None:
        return None
    start = max((i for i in range(at) if words[i] in CLAUSE_OPENERS), default=-1)
    end = next((i for i in range(at + 1, len(words)) if words[i] in READ_MARKS), len(words))
    kept = words[:start] + words[end:] if start >= 0 else words[end + 1 :]
    rest = match["rest"]
    if set(rest.split()) <= _IDLE_REST:
        rest = ""  # ". never mind the red room bit , just do the chair"
    return " ".join(kept).rstrip(" ,.") + rest


def _left_out_of_pair(text: str) -> str | None:
    match = _NOT_THE_BLOCK.search(text)
    if match is None:
        return None
    before = text[: match.start()]
    block = rf"(?:the |that )?(?:[a-z]+ )?{re.escape(match['named'])}"
    paired = re.sub(rf" and {block}\b|\b{block} and (?=the |that )", "", before, count=1)
    return paired if paired != before else None


def _last(words: list[str], named: str) -> int | None:
    """Where in ``words`` the word ``named`` was last said (a way by any of its words:
    "the north" names "up" too), or ``None``."""
    way = lx.HEADING.get(named)
    for index in range(len(words) - 1, -1, -1):
        word = words[index]
        if word == named or (way is not None and lx.HEADING.get(word) == way):
            return index
    return None


def _alike(named: str, meant: str) -> bool:
    """Whether ``meant`` can stand where ``named`` was: a way for a way, a colour for a
    colour, a block for a block."""
    kinds = (lx.HEADING, lx.COLOR_NAMES, lx.SHAPE_NAMES)
    return any(named in kind and meant in kind for kind in kinds)
