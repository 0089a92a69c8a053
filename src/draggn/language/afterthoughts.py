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
from draggn.language.patterns import READ_MARKS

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
#: the words that open a clause about the speaker ("..., I am counting", "..., my neighbour
#: says you can't"): what follows is about them, unless it names a place, a block or a count
_SPEAKER = frozenset({"i", "i'm", "im", "i've", "ive", "i'll", "i'd", "my", "we", "we're", "our"})
#: the words that make such a clause part of the request after all: "..., i want it there",
#: "..., i'll be in the red room", "..., i need you back", "..., i mean 3"
_PLACED = (
    frozenset(lx.COLOR_NAMES)
    | frozenset(lx.SHAPE_NAMES)
    | lx.OBJECT_NAMES
    | lx.ROOM_NAMES
    | frozenset({"here", "there", "back", "too", "also", "then", "first", "twice", "once"})
)
#: the words before "right" that make it "correct", not a way: "i hope i got that right"
_NOT_A_WAY = frozenset({"that", "it", "this", "all", "everything", "you're", "youre"})
#: the words the robot is asked to do in, which a clause about the speaker may still hold
_DOING = frozenset(lx.HEADING) - {"right"}
_PLACED_OR_DONE = _PLACED | _DOING

#: the words after "keep" that make it the robot's ("keep out", "keep going"); "keep those
#: legs pumping", "keep it up" ask for nothing
_KEPT = frozenset({"out", "away", "clear", "off", "going", "moving", "walking", "to", "in", "on"})


#: the words that join a clause to the one before ("..., but could you ...", "..., so ...")
_JOINERS = frozenset({"but", "so", "and"})


def without_idle_head(words: list[str]) -> list[str]:
    """``words`` without the clauses before the request that name nothing or only tell about
    the speaker ("sorry to be fussy , but ...", "i hope i'm not interrupting , but ...",
    "apologies , this is probably a silly request , but ..."), with the word that joined
    them to it, once what follows names something; ``words`` unchanged otherwise."""
    start = 0
    while True:
        end = _clause_end(words, start)
        clause = _without_joiners(words[start:end])
        after = words[end:]
        idle = bool(clause) and (
            _about_the_speaker(clause)
            or _greeting(clause)
            or (clause[0] in _IDLE_OPENERS and not _names_something(clause))
        )
        if end == len(words) or not idle or not _names_something(after):
            break
        start = end
        while start < len(words) and words[start] in READ_MARKS:
            start += 1
    return words if start == 0 else _without_joiners(words[start:])


#: apologies that open an aside typed with no comma before it ("go north sorry was muting
#: myself", "magneta room sorry autocorrect")
_APOLOGIES = frozenset({"sorry", "sry", "soz", "srry"})
#: the words an apology opens with
_SORRY = _APOLOGIES | {"apologies", "apology", "forgive", "pardon", "excuse"}
#: the words an idle clause before the request opens with: an apology ("sorry to be fussy"),
#: "this is probably a silly request", a filler ("well", "so", "possibly"); not a verb the
#: robot cannot obey ("recharge your battery , then go to green" is refused)
_IDLE_OPENERS = _SORRY | frozenset(
    {"terribly", "awfully", "very", "really", "this", "that", "it", "it's", "well", "so", "ok",
     "okay", "alright", "possibly", "perhaps", "oh", "ah", "hmm", "um", "please", "pls", "plz"}
)  # fmt: skip
#: the words a greeting opens with: "hello there ." names no place ("there")
_GREETINGS = frozenset({"hello", "hi", "hey", "hiya", "howdy", "greetings", "morning", "evening"})


def _apology(clause: list[str]) -> bool:
    """Whether a clause only apologises: "sorry to have troubled you", "apologies for the
    muddle" (it names no place, block, count or way)."""
    return clause[0] in _SORRY and not _holds_any(clause, _PLACED_OR_DONE)


def _greeting(clause: list[str]) -> bool:
    """Whether a clause only greets: "hello there", "hi there robot", "morning all"."""
    short = clause[0] in _GREETINGS and len(clause) <= 3
    return short and not _holds_any(clause, _PLACED - {"there"})


def _without_joiners(words: list[str]) -> list[str]:
    """``words`` without the joining words they open with ("but so could you" is "could
    you")."""
    start = 0
    while start < len(words) and words[start] in _JOINERS:
        start += 1
    return words[start:]


def without_asides_between(words: list[str]) -> list[str]:
    """``words`` without the clauses about the speaker between two parts of the request
    ("go west , i always mix them up , 2 steps"), once the words before say where to go."""
    kept: list[str] = []
    start = 0
    while start < len(words):
        end = _clause_end(words, start)
        clause = words[start:end]
        between = end < len(words) and bool(kept) and says_where(kept)
        if not (between and clause and _about_the_speaker(clause)):
            kept += words[start:end]
            if end < len(words):
                kept.append(words[end])
        start = end + 1
    return kept


def without_idle_tail(words: list[str]) -> list[str]:
    """``words`` without the trailing clauses that name nothing (see the module docs), once
    what comes before them says where to go; ``words`` unchanged otherwise."""
    end = _aside_start(words)
    while True:
        start = _clause_start(words, end)
        clause = [w for w in words[start:end] if w not in READ_MARKS]
        before = words[:start]
        idle = not _names_something(clause) or _about_the_speaker(clause) or _opinion(clause)
        idle = idle or _apology(clause)
        if start == 0 or not clause or not idle or not says_where(before):
            break
        end = start
        while end and words[end - 1] in READ_MARKS:
            end -= 1
    return words if end == len(words) else words[:end]


#: the words after "i'm" that say what the speaker is busy with: "... im on a call", "...
#: pls im watching the match" (or a verb ending in "-ing")
_BUSY_WITH = frozenset({"on", "busy", "driving", "cooking", "eating", "working", "typing"})
#: the verbs that make "my ..." a clause of its own: "my hands are floury"
_BEING = frozenset({"is", "are", "was", "were", "isn't", "aren't", "has", "have"})
#: courtesies an aside may follow with no comma ("go left 2 please my hands are floury")
_COURTESY_FIRST = frozenset({"please", "pls", "plz"})


def _aside_start(words: list[str]) -> int:
    """Where a trailing aside about the speaker begins though no comma marks it off (an
    apology, "while i ...", "im on a call", "please my hands are ..."), once the words
    before it say where to go and it names no place, block, count or way; else the end."""
    for index in range(len(words) - 1, 0, -1):
        if not _opens_an_aside(words, index):
            continue
        aside = [w for w in words[index:] if w not in READ_MARKS]
        if _holds_any(aside, _PLACED_OR_DONE) or not says_where(words[:index]):
            return len(words)
        return index - (words[index - 1] in _COURTESY_FIRST)
    return len(words)


def _opens_an_aside(words: list[str], index: int) -> bool:
    """Whether ``words[index]`` opens an aside about the speaker (see :func:`_aside_start`)."""
    word, following = words[index], words[index + 1] if index + 1 < len(words) else ""
    if word in _APOLOGIES:  # (or the last word: "... wait no dont do anything sry")
        return following not in READ_MARKS
    if word == "while":
        return following in ("i", "im", "i'm")
    if word in ("im", "i'm"):
        return following in _BUSY_WITH or (len(following) > 4 and following.endswith("ing"))
    if word != "my":
        return False
    # ("... please my hands are floury", "go left 2 my hands are full")
    return words[index - 1] in _COURTESY_FIRST or bool(_BEING & set(words[index + 2 : index + 4]))


def _clause_end(words: list[str], start: int) -> int:
    """Where the clause beginning at ``start`` ends: its mark, or the end of ``words``."""
    return next((i for i in range(start, len(words)) if words[i] in READ_MARKS), len(words))


def _clause_start(words: list[str], end: int) -> int:
    """Where the clause ending at ``end`` (its marks after it included) begins."""
    index = end
    while index and words[index - 1] in READ_MARKS:
        index -= 1
    while index and words[index - 1] not in READ_MARKS:
        index -= 1
    return index


#: prepositions that make "room" a place the speaker names: "i'll be in the next room" (not
#: "i'm measuring the room")
_TO_A_ROOM = frozenset({"in", "into", "to", "at", "inside", "from", "through", "out", "of"})
#: the words that make "here" or "there" a place the speaker wants: "i want it there", "i'll
#: be there" (not "my grandson says it's lovely in there")
_WANTING_THERE = frozenset({"want", "wants", "need", "needs", "like", "be", "you", "u", "meet"})
#: ways that are a verb's particle after its object, "up" in "mix them up", "mess it up"
_PARTICLES = frozenset({"up", "down"})
_PARTICLE_OBJECTS = frozenset({"them", "it", "that", "this", "things", "everything"})
#: the words that make a number no count: "i always get those two muddled"
_NOT_COUNTED_AFTER = frozenset({"those", "these", "the", "them", "all", "of"})


def _places(clause: list[str], index: int) -> bool:
    """Whether ``clause[index]`` places the request in a clause about the speaker: a colour,
    a block, a way, a count, a room after a preposition, "there" with a want ("i want it
    there")."""
    word = clause[index]
    if any(ch.isdigit() for ch in word):
        return not index or clause[index - 1] not in _NOT_COUNTED_AFTER
    if word in lx.ROOM_NAMES:
        return bool(_TO_A_ROOM.intersection(clause[max(0, index - 3) : index]))
    if word in ("here", "there"):
        return bool(_WANTING_THERE.intersection(clause))
    if word in _PARTICLES and index and clause[index - 1] in _PARTICLE_OBJECTS:
        return False  # "i always mix them up"
    return word in _PLACED_OR_DONE


def _about_the_speaker(clause: list[str]) -> bool:
    """Whether a clause only tells about the speaker: it opens with "I", "my" or "we", and
    names no place, block, count or way ("right" after "that" is "correct", as in "I hope I
    got that right", not a way)."""
    if clause[0] not in _SPEAKER or any(_places(clause, i) for i in range(len(clause))):
        return False
    return all(
        index > 0 and clause[index - 1] in _NOT_A_WAY
        for index, word in enumerate(clause)
        if word == "right"
    )


#: how a clause giving an opinion of what was asked opens: "..., it matches better there
#: don't you think", "..., it seems the right place for it"
_OPINION_OPENERS = frozenset(
    f"{subject} {verb}"
    for subject in ("it", "that", "this")
    for verb in ("seems", "looks", "matches", "fits", "suits", "sounds", "feels", "belongs")
) | {"it's for", "its for", "that's for", "they belong", "they're for"}


def _opinion(clause: list[str]) -> bool:
    """Whether a clause only gives an opinion of what was asked ("it seems the right place
    for it"): it opens as one does, and names no room, block or count ("there" is where the
    request said)."""
    return " ".join(clause[:2]) in _OPINION_OPENERS and not _holds_any(clause, _NAMED)


#: what an opinion may not name: a room or a block ("there" is the request's place)
_NAMED = _PLACED - {"there", "too", "also"}


def _holds_any(clause: list[str], words: frozenset[str]) -> bool:
    """Whether ``clause`` holds one of ``words`` or a count."""
    return any(word in words or any(ch.isdigit() for ch in word) for word in clause)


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
