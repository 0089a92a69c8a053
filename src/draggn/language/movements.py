"""Cutting compound movement instructions: "go down four, then left five" -> two segments.

The grounding models ground ONE step per text, so a compound command is cut into segments
first and each segment is grounded on its own. The rules, in order:

1. Tokenise (lower case, punctuation split off).
2. Cut before every *boundary*: punctuation (``, ; .``) and the connectives ``then``,
   ``and``, ``next``, ``finally``, ``after that``. The connective stays at the start of the
   following segment, as in the training segments (", left three", "and up five").
3. Inside a piece, cut again before a movement verb (``go``, ``move``, ``walk`` ...) or a
   direction word when the piece already holds a direction word ("go down left up" ->
   "go down" | "left" | "up"), except before a direction that only restates the piece's
   heading after "to" ("go down to south").
4. People put the count before the direction ("three steps down four to the right") or
   after it ("south five west five"). When the first movement of a run has its count first,
   the run is read that way: a count after the piece's direction starts the next movement
   ("three steps down" | "four to the right").
5. A piece with no direction word ("then go forward one spot") cannot be a movement of its
   own: it joins the piece before it (or, at the start, the one after).

It is deliberately simple and transparent; its numbers on the released compound file are in
the reproduction notes (``draggn evaluate --file .../segmented_commands.tsv``).
"""

from __future__ import annotations

from draggn.constants import Action
from draggn.language import lexicon as lx
from draggn.language.anchors import direction_positions
from draggn.language.tokenize import NUMBER_WORDS, tokenize

#: every one-word direction, and the compass heading of each (to tell a restatement of the
#: heading from a new direction); both from the lexicon
HEADING = lx.HEADING
DIRECTION_WORDS = frozenset(HEADING)
MOVEMENT_VERBS = frozenset(("go", "move", "walk", "head", "step", "travel", "proceed", "turn"))
#: words that say how many steps and can open a movement ("another step south")
COUNT_WORDS = frozenset({*NUMBER_WORDS, "another"})
#: prepositions after which a direction restating the heading continues the movement
TOWARDS = frozenset(("to", "towards", "toward"))
PUNCTUATION = frozenset(",;.")
CONNECTIVES = frozenset(("then", "and", "next", "finally"))


def segment_movements(text: str) -> list[str]:
    """Cut ``text`` into the segments of a compound command (one segment if it is simple)."""
    tokens = tokenize(text)
    if not tokens:
        return []
    pieces = split_on_boundaries(tokens)
    counts_first = _counts_come_first(tokens)
    pieces = [sub for piece in pieces for sub in _split_on_directions(piece, counts_first)]
    merged = _merge_directionless(pieces)
    return [" ".join(piece) for piece in merged]


def split_on_boundaries(tokens: list[str]) -> list[list[str]]:
    """Cut before punctuation and connectives; a run of them (", and then") opens one piece."""
    pieces: list[list[str]] = [[]]
    for position, token in enumerate(tokens):
        after_that = token == "after" and tokens[position + 1 : position + 2] == ["that"]
        is_boundary = token in PUNCTUATION or token in CONNECTIVES or after_that
        previous = pieces[-1]
        # a run of boundary tokens (", and then") starts one segment, not several
        previous_is_boundary_only = bool(previous) and all(_is_boundary_word(t) for t in previous)
        if is_boundary and previous and not previous_is_boundary_only:
            pieces.append([])
        pieces[-1].append(token)
    return [piece for piece in pieces if piece]


def _is_boundary_word(token: str) -> bool:
    return token in PUNCTUATION or token in CONNECTIVES or token in ("after", "that")


def _is_count(token: str) -> bool:
    return token in COUNT_WORDS or (token.isdecimal() and token.isascii())


def _counts_come_first(tokens: list[str]) -> bool:
    """Whether the run's first movement says its count before its direction."""
    for token, direction in zip(tokens, direction_positions(tokens), strict=True):
        if direction:
            return False
        if _is_count(token):
            return True
    return False


def _split_on_directions(piece: list[str], counts_first: bool) -> list[list[str]]:
    parts: list[list[str]] = [[]]
    heading: Action | None = None  # the current part's latest direction
    for position, (token, direction) in enumerate(
        zip(piece, direction_positions(piece), strict=True)
    ):
        previous = piece[position - 1] if position else ""
        if heading is not None and (
            _starts_movement(token, previous, direction, heading)
            or (counts_first and _is_count(token))  # "three steps down | four to the right"
        ):
            parts.append([])
            heading = None
        parts[-1].append(token)
        if direction:
            heading = HEADING[token]
    return [part for part in parts if part]


def _starts_movement(token: str, previous: str, direction: bool, heading: Action | None) -> bool:
    """Whether ``token`` opens a new movement in a part that already has ``heading``."""
    if token in MOVEMENT_VERBS:
        return True
    if not direction:
        return False
    return not (previous in TOWARDS and HEADING[token] == heading)  # "go down to south"


def _merge_directionless(pieces: list[list[str]]) -> list[list[str]]:
    merged: list[list[str]] = []
    pending: list[str] = []  # direction-less words seen before the first direction
    for piece in pieces:
        if any(direction_positions(piece)):
            merged.append(pending + piece)
            pending = []
        elif merged:
            merged[-1] = merged[-1] + piece
        else:
            pending += piece
    if pending:  # no piece had a direction word: the whole text is one segment
        merged.append(pending)
    return merged
