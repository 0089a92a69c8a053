"""Cutting a whole command into the parts the grounding models read one at a time.

The models ground one callable unit per text, as in the paper, so "walk two steps west then
go to the blue room" must reach them as two texts. The rules:

1. Split into clauses at punctuation and connectives (``then``, ``and``, ``after that`` ...).
2. A clause that talks about a room is *goal-like*; consecutive goal-like clauses
   form one goal segment, because people describe one goal as a path ("go to the red room
   then to the green room" means: end in the green room), and the models are trained on
   exactly such descriptions.
3. Runs of the other clauses are movement instructions, cut by the movement segmenter of
   :mod:`draggn.language.movements` ("down four left five" -> "down four" | "left five").
   A goal-like clause that sends a block of another shape to a room starts a new goal
   segment: "put the chair in the blue room and the basket in the green room" is two goals.
4. A clause that names no room and no direction ("leave it there", "take the basket",
   "robot c") joins the goal description it follows or precedes: goal sentences in the data
   are full of such steps and asides, while every movement instruction says which way.
   Among movements it stays in the movement run, where the movement segmenter decides.
5. Rule 2 has one exception: a plain visit of one room followed by "then" (or by a verb of
   going of its own: "and go to the green room", "go to red room go to green room") and a
   plain visit of another ("go to the yellow room, then to the green room") is a route the
   user wants walked, two goal segments. In the paper's classic world the first room lies
   on the way to the second for every such sentence of its data, so ending in the last room
   was the same run; in other worlds it is not, and the temporal data (Gopalan et al. 2018)
   labels these sentences as a sequence. So is a list of rooms after one verb of going
   ("visit the green room and the red room", "go to the green room, the red room"); "be in
   the red room and the green room" is both at once, and stays one. A clause with a block,
   a source ("from the red room"), a constraint ("through", "avoid", "not") or more than one
    room stays in rule 2. So does a room after "and to" ("go to the green room and to the red
   room": the second "to" is no place where both hold).
"""

from __future__ import annotations

from collections.abc import Callable
from itertools import pairwise

from draggn.constants import Color, Shape
from draggn.language.anchors import (
    BLOCK_NAMES,
    COLOR_WORDS,
    DOOR_WORDS,
    ROOM_WORDS,
    names_a_direction,
)
from draggn.language.lexicon import (
    COLOR_NAMES,
    GO_TO,
    KEEP_OUT_WORDS,
    NEGATION_STEMS,
    SHAPE_NAMES,
    SHAPE_OWN_NAMES,
)
from draggn.language.movements import (
    CONNECTIVES,
    PUNCTUATION,
    segment_movements,
    split_on_boundaries,
)
from draggn.language.tokenize import tokenize


def segment_command(text: str) -> list[str]:
    """The segments of ``text``: one for a simple command, several for a compound one."""
    tokens = tokenize(text)
    segments: list[str] = []
    movement_run: list[str] = []
    goal_run: list[str] = []
    undecided: list[str] = []  # direction-less clauses, not yet known to belong to a goal
    for clause in split_on_boundaries(tokens):
        if names_a_room(clause):
            if movement_run:
                segments += segment_movements(" ".join(movement_run))
                movement_run = []
            if goal_run and _moves_another_block(goal_run, undecided + clause):
                segments += _goal_segments(goal_run)  # "... and the basket in the green room"
                goal_run = []
            goal_run += undecided + clause
            undecided = []
        elif not names_a_direction(clause):
            if goal_run and _moves_another_block(goal_run, clause):
                segments += _goal_segments(goal_run)  # "..., then get the bag and ..."
                goal_run = list(clause)
            elif goal_run:
                goal_run += clause  # "..., take the basket": part of the goal it follows
            else:
                undecided += clause
        else:
            if goal_run:
                segments += _goal_segments(goal_run)
                goal_run = []
            movement_run += undecided + clause
            undecided = []
    movement_run += undecided  # no goal followed: it stays with the movements
    if movement_run:
        segments += segment_movements(" ".join(movement_run))
    if goal_run:
        segments += _goal_segments(goal_run)
    return [s for s in segments if s.strip()]


def split_errand(segment: str, block_room: Callable[[list[str]], str | None]) -> list[str]:
    """A goal segment that first visits a room and then moves a block standing elsewhere,
    as two: "go to the green room | and put the basket in the blue room" where the basket
    is in the red room. Where the block stands in the room visited ("go to the red room and
    push the basket to the green room"), the visit is the way to it, one goal, as the
    paper's data labels it. ``block_room`` is the colour of the room the block that tokens
    name stands in (None: unknown); the world decides, so the caller supplies it."""
    tokens = segment.split(" ")
    clauses = _clauses_of_a_route(tokens)
    if len(clauses) < 2:
        return [segment]
    visit, rest = clauses[0], [t for clause in clauses[1:] for t in clause]
    visited = _visited_room(visit)
    if visited is None or not _shapes_sent_to_a_room(rest) or visited in _room_colours(rest):
        return [segment]
    stands_in = block_room(rest)
    if stands_in is None or stands_in == visited:
        return [segment]
    return [" ".join(visit), " ".join(rest)]


def _goal_segments(goal: list[str]) -> list[str]:
    """One goal description as its segments: one, or one per room of a route (rule 5)."""
    visits: list[list[str]] = []
    for clause in _clauses_of_a_route(goal):
        listed = (
            bool(visits)
            and _listed_room(clause, visits[0])
            and _visited_room(visits[-1]) is not None
        )
        if visits and names_a_room(visits[-1]) and (_goes_on(clause) or listed):
            visits.append(list(clause))
        elif visits:
            visits[-1] += clause
        else:
            visits.append(list(clause))
    # a way through one room opens a route of three rooms or more as a visit; of two ("go
    # through the blue room and then into the green room") it is the models' reachThrough
    opening = len(visits) > 2
    rooms = [_route_room(visit, opening=opening and i == 0) for i, visit in enumerate(visits)]
    if len(rooms) > 1 and rooms[-1] is None:  # "..., then to the green room, avoiding red"
        rooms[-1] = _visited_keeping_out(visits[-1])
    if len(rooms) > 2 and rooms[-1] is not None and rooms[-1] == rooms[-2]:
        # the end said again: "blue , then green , then red . go in the red room"
        visits, rooms = [*visits[:-2], visits[-2] + visits[-1]], rooms[:-1]
    plain_route = all(rooms) and all(a != b for a, b in pairwise(rooms))
    if len(visits) < 2 or not plain_route:
        return [" ".join(goal)]
    # "go to the red room first | , then ...": the order is now the segments'
    return [" ".join(t for t in _as_visit(visit) if t != "first") for visit in visits]


def _route_room(visit: list[str], *, opening: bool) -> str | None:
    """The room a visit of a route ends in: a plain visit's, or that of a plain way through
    rooms: through one, where it opens a route (``opening``: "go thru the yellow room | then
    to red | then to blue": yellow; "..., then go through yellow" is the way to the room
    before, no visit after it), or
    through one to another anywhere ("go to the red room via the green room | , then to
    blue": red); else None. Nothing else may be said: "instead of going through the red
    room", "to reach the blue go through the green" are no such visits."""
    plain = _visited_room(visit)
    if plain is not None:
        return plain
    through = [i for i, token in enumerate(visit) if token in _THROUGH]
    colours = _room_colours(visit)
    if len(through) != 1 or not set(visit) <= _PLAIN_WAY | set(colours):
        return None
    passed = [t for t in visit[through[0] + 1 : through[0] + 3] if t != "the"][:1]
    if len(colours) == 1 and opening:
        return colours[0]
    if len(colours) == 2 and passed and passed[0] in colours and len(set(colours)) == 2:
        return next(colour for colour in colours if colour != passed[0])
    return None


def _as_visit(visit: list[str]) -> list[str]:
    """A visit as a segment: a way through one room alone is a visit of it ("then thru the
    yellow room" -> "then go to the yellow room"; the models read a pass through one room
    as a way to another); every other visit as it is."""
    colours = _room_colours(visit)
    if len(colours) != 1 or _visited_room(visit) is not None:
        return visit
    joining = (t in CONNECTIVES or t in PUNCTUATION for t in visit)
    opening = next((i for i, joins in enumerate(joining) if not joins), len(visit))
    return [*visit[:opening], "go", "to", "the", colours[0], "room"]


def _listed_room(clause: list[str], first_visit: list[str]) -> bool:
    """Whether a clause is a room after a comma and nothing more: ", the red room" in a list
    of rooms to go to ("go to the green room, the red room and then the yellow room"); or
    after "and" where the route opens with a verb of going ("visit the green room and the red
    room": both, one after the other). Not "be in the red room and the green room", which is
    both rooms at once; nor is "and to the red room" (a second destination, one after the
    other)."""
    words = [t for t in clause if t not in CONNECTIVES and t not in PUNCTUATION and t != "the"]
    words = words[1:] if words[:1] in (["to"], ["into"]) else words
    bare = len(words) in (1, 2) and words[0] in COLOR_WORDS and words[1:] in ([], ["room"])
    going = bool(first_visit) and first_visit[0] in _VISITING_VERBS
    return bare and (clause[0] == "," or (clause[0] == "and" and going))


def _visited_keeping_out(visit: list[str]) -> str | None:
    """The room of a visit that ends a route and keeps out of a room on the way: "then go to
    the green room | , never stepping into the yellow room". The keep-out holds for the
    whole route (the Grounding Module applies it to every goal), so the route is still a
    sequence of visits."""
    first, *rest = split_on_boundaries(visit)
    kept_out = [
        clause
        for clause in rest
        if KEEP_OUT_WORDS.intersection(clause) or any(map(_is_negation, clause))
    ]
    if not rest or len(kept_out) != len(rest):
        return None
    return _visited_room(first)


def _clauses_of_a_route(goal: list[str]) -> list[list[str]]:
    """The clauses of a goal description, also cut before a verb of going that follows a
    room with no connective between ("go to red room | go to green room")."""
    clauses: list[list[str]] = []
    for clause in split_on_boundaries(goal):
        start = 0
        for index in range(1, len(clause)):
            if clause[index] in GOING_VERBS and clause[index - 1] in ROOM_WORDS:
                clauses.append(clause[start:index])
                start = index
        clauses.append(clause[start:])
    return clauses


def _goes_on(clause: list[str]) -> bool:
    """Whether a clause continues a route: it says "then" (or "next", "back" ...), or it
    has a verb of going of its own ("and go to the green room", "go to green room")."""
    if SEQUENCE_WORDS & set(clause):
        return True
    words = [t for t in clause if t not in CONNECTIVES and t not in PUNCTUATION]
    return bool(words) and words[0] in GOING_VERBS


def _moves_another_block(goal: list[str], clause: list[str]) -> bool:
    """Whether ``clause`` sends a block other than the one ``goal`` already sent to a room:
    "put the chair in the blue room | and the basket in the green room" are two goals.

    Blocks are told apart by shape words ("it", "the object" could be either); a shape's
    very name means that shape ("the bag ... and the backpack ..." are two blocks). Where
    the shapes do not tell them apart, colours sent to a room do: "put the red block in the
    green room | and the yellow block in the magenta room".
    """
    placed = _shapes_sent_to_a_room(goal)
    named = {shape for token in clause for shape in shapes_meant(token)}
    if placed and named and not named & placed:
        return True
    placed_colours = _block_colours_sent_to_a_room(goal)
    named_colours = _block_colours_sent_to_a_room(clause)
    return bool(placed_colours) and bool(named_colours) and not named_colours & placed_colours


#: words that put one visit after another: "go to the red room, then to the green room"
SEQUENCE_WORDS = frozenset(("then", "next", "afterwards", "finally", "after", "back", "return"))
#: the verbs that begin a way of saying "go to" ("go", "walk", "enter", "head", "proceed" ...)
GOING_VERBS = frozenset(phrase.split(" ")[0] for phrase, _ in GO_TO) - {"pass", "stand"}
#: verbs that open a visit of rooms, which "and" then lists: "visit red and green"
_VISITING_VERBS = GOING_VERBS | {"visit", "pass", "tour", "check", "see", "hit"}
#: words that make a visit a way through a room
_THROUGH = frozenset(("through", "thru", "via"))
#: the words of a plain way through rooms: "go to the red room via the green room"
_PLAIN_WAY = (
    _THROUGH
    | GOING_VERBS
    | CONNECTIVES
    | PUNCTUATION
    | SEQUENCE_WORDS
    | ROOM_WORDS
    | {"to", "into", "the", "on"}
)
#: words that make a clause about a room more than a visit of it: a way to go or not to go,
#: a room to leave, an object to move
_MORE_THAN_A_VISIT = frozenset((
    "through", "thru", "via", "passing", "past", "avoid", "avoiding", "without", "not",
    "never", "no", "from", "out", "leave", "exit", "outside", "except", "around",
    "it", "them", "stay", "staying", "keep", "while", "until", "before", "or",
))  # fmt: skip


#: negations as people type them without an apostrophe: "isnt", and "isn" of "isn t" in text
#: the normaliser has not joined (not "can", "won", "don" or "haven": words of their own)
_NEGATIONS = frozenset(f"{stem}nt" for stem in NEGATION_STEMS) | (
    frozenset(f"{stem}n" for stem in NEGATION_STEMS) - {"can", "won", "don", "haven"}
)


def _is_negation(token: str) -> bool:
    return token.endswith("n't") or token in _NEGATIONS


def _visited_room(tokens: list[str]) -> str | None:
    """The colour of the one room ``tokens`` plainly go to, else None ("out to the yellow
    room" goes to it; "out of" leaves)."""
    words = {t for i, t in enumerate(tokens) if t != "out" or tokens[i + 1 : i + 2] == ["of"]}
    if words & _MORE_THAN_A_VISIT or words & BLOCK_NAMES or any(map(_is_negation, words)):
        return None
    colours = set(_room_colours(tokens))  # "back to the blue room , in the blue room": one
    return colours.pop() if len(colours) == 1 else None


def shapes_meant(token: str) -> frozenset[Shape]:
    """The shapes a word names: its own shape for a shape's name, else all it may mean."""
    own = SHAPE_OWN_NAMES.get(token)
    return frozenset({own}) if own is not None else SHAPE_NAMES.get(token, frozenset())


def _shapes_sent_to_a_room(tokens: list[str]) -> set[Shape]:
    """The shapes named before a room word in ``tokens``."""
    shapes: set[Shape] = set()
    for index, token in enumerate(tokens):
        if token in SHAPE_NAMES and names_a_room(tokens[index + 1 :]):
            shapes |= shapes_meant(token)
    return shapes


def _block_colours_sent_to_a_room(tokens: list[str]) -> set[Color]:
    """The colours of blocks named by colour ("the red block", "the yellow one") before a
    room word in ``tokens``."""
    colours: set[Color] = set()
    for index, (token, following) in enumerate(pairwise(tokens)):
        if (
            token in COLOR_NAMES
            and (following in BLOCK_NAMES or following in ("one", "1"))
            and names_a_room(tokens[index + 2 :])
        ):
            colours |= COLOR_NAMES[token]
    return colours


def names_a_room(tokens: list[str]) -> bool:
    """Whether a clause talks about a room: goal language, not a movement instruction.

    Objects alone do not count ("go right pushing the chair" is a movement), and neither does
    a coloured door ("three steps down through the blue door").
    """
    return any(token in ROOM_WORDS for token in tokens) or bool(_room_colours(tokens))


def _room_colours(tokens: list[str]) -> list[str]:
    """The colour words of ``tokens`` that name a room, not a door ("the blue door")."""
    return [
        token
        for token, following in pairwise([*tokens, ""])
        if token in COLOR_WORDS and following not in DOOR_WORDS
    ]
