"""Clauses after a request that name nothing at all, which ask for nothing more.

A coach shouts "up one, back down one, shake it off!", a chatty user adds "..., you know"
or "..., keep those legs pumping": clauses that name no room, block, way or count and hold no
verb of the robot's. The models read every word of them they know ("it", "off", "those"),
and the stray words sway the reading or leave a segment of their own that means nothing. So,
once the words before a clause say where to go, trailing clauses with nothing a request is
made of go. A clause with any such word stays: "..., then right", "..., and wait", "...,
not the red one", "..., twice", "..., first", "..., leave it there".
"""

from __future__ import annotations

from draggn.language import lexicon as lx
from draggn.language.anchors import STEP_NOUN_FORMS, says_where

#: the marks that end a clause, as the reader writes them
_MARKS = frozenset({",", "."})
#: words that make a clause part of the request, besides the lexicon's rooms, blocks, ways,
#: verbs and forbidding words: where, how often, in what order, who with
_REQUEST_WORDS = frozenset(
    {
        "there", "here", "back", "again", "twice", "thrice", "once", "more", "less", "first",
        "then", "last", "after", "before", "finally", "next", "too", "also", "all",
        "every", "each", "everything", "turn", "face", "stop", "hold", "no", "me", "us",
        "instead", "only", "same", "other", "opposite", "way", "if", "unless", "until", "when",
        "you", "u", "yourself", "robot", "forward", "forwards", "backward", "backwards",
        "ahead", "straight", "around", "round", "facing",
    }
)  # fmt: skip
#: every word a request is made of: the lexicon's rooms, blocks, ways, verbs, forbidding and
#: staying words, step nouns, and the words above
_NAMING = (
    frozenset(lx.COLOR_NAMES)
    | frozenset(lx.HEADING)
    | frozenset(lx.SHAPE_NAMES)
    | lx.OBJECT_NAMES
    | lx.ROOM_NAMES
    | lx.ASK_VERBS
    | lx.KEEP_OUT_WORDS
    | STEP_NOUN_FORMS
    | frozenset(phrase.split(" ")[0] for phrase in lx.STAYING_VERBS)
    | _REQUEST_WORDS
)
#: the words after "keep" that make it the robot's ("keep out", "keep going"); "keep those
#: legs pumping", "keep it up" ask for nothing
_KEPT = frozenset({"out", "away", "clear", "off", "going", "moving", "walking", "to", "in", "on"})


def without_idle_tail(words: list[str]) -> list[str]:
    """``words`` without the trailing clauses that name nothing (see the module docs), once
    what comes before them says where to go; ``words`` unchanged otherwise."""
    end = len(words)
    while True:
        start = _clause_start(words, end)
        clause = [w for w in words[start:end] if w not in _MARKS]
        before = words[:start]
        if start == 0 or not clause or _names_something(clause) or not says_where(before):
            break
        end = start
        while end and words[end - 1] in _MARKS:
            end -= 1
    return words if end == len(words) else words[:end]


def _clause_start(words: list[str], end: int) -> int:
    """Where the clause ending at ``end`` (its marks after it included) begins."""
    index = end
    while index and words[index - 1] in _MARKS:
        index -= 1
    while index and words[index - 1] not in _MARKS:
        index -= 1
    return index


def _names_something(clause: list[str]) -> bool:
    """Whether a clause holds a word a request is made of (a count, or a word of
    :data:`_NAMING`; "keep" only before one of :data:`_KEPT`)."""
    for index, word in enumerate(clause):
        if word == "keep":
            if clause[index + 1 : index + 2] and clause[index + 1] in _KEPT:
                return True
        elif word in _NAMING or any(ch.isdigit() for ch in word):
            return True
    return False
