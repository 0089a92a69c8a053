"""The part of a chatty message that asks for something.

People wrap a request in its story: "Hey, so I'm setting up for a game night and the yellow
chair is stuck down in the red room. Could you shove it into the green room? That's where
everyone hangs out." A model reads every word it knows, and the story's rooms and blocks sway
it (here "the red room" and "that's where"), or its unknown words outnumber the known ones
and the robot gives up. So a message of several sentences keeps only those that ask for
something, and in each of them the clauses before the one that asks go too, when that one
names where to go itself:

- A sentence or clause *asks* when one of its verbs is a verb of the robot's
  (:data:`~draggn.language.lexicon.ASK_VERBS`: "go", "shove", "visit"...) opening a request
  (at a clause's start, after "and", "so", "to"...; "she is *visiting*", "I can *take* a
  reading" are told, not asked), or when it counts steps ("one step north").
- A sentence that asks nothing, and a clause before the asking one, go when they name no
  room, block or direction (and are more than one word), or tell a story
  (:data:`_STORY_WORDS` words or more, with a subject or a verb of being); "red , avoid
  yellow" keeps its "red", "then west again" and "and the bag to the blue room" go on from
  the request.
- What is kept must say where to go (a colour or a direction), or nothing is dropped:
  "yellow room . go" and "the chair is in the red room . take it there" stay whole.
- What is said before in the story is what "it" and "there" after a verb may stand for:
  "shove it into the green room" keeps the one block the dropped sentences name ("the yellow
  chair"), "pop over there" the one room ("the green room").
- A message none of whose sentences asks, or of one sentence that names nothing after its
  asking clause, is left as it is.

Words are the reader's (normalised, clause marks "," and "." as words). What was dropped is
reported like a correction, so the user sees what the robot read.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from draggn.language import lexicon as lx
from draggn.language.anchors import STEP_NOUN_FORMS, says_where
from draggn.language.normalize import phrase_alternation
from draggn.language.patterns import COLORS
from draggn.language.spelling import Correction

#: words after which a verb opens a request: a clause's start, a joining word, "to" ("all I
#: need is to get ..."), a filler; after anything else ("she is visiting", "I can take a
#: reading", "the whole place") the word is told, not asked
_REQUEST_OPENERS = frozenset(
    {
        ",", "and", "then", "so", "just", "to", "now", "first", "also", "but", "please", "you",
        "u", "go", "anyway", "ok", "okay", "simply", "pls", "next", "finally", "after", "that",
    }
)  # fmt: skip
#: what someone else wants, before "to" and a verb: told, not asked ("my grandma wants to
#: sit in the blue room , so ...")
_THEIR_WANTS = frozenset(
    {"wants", "needs", "likes", "loves", "hopes", "plans", "prefers", "tries", "wanted",
     "needed", "liked", "loved", "hoped", "planned", "tried", "decided", "used"}
)  # fmt: skip
#: a verb of the robot's in an idiom that asks nothing of it ("take care of")
_IDIOMS = frozenset({("take", "care"), ("get", "it"), ("find", "out")})
#: a sentence or clause that asks nothing goes when it names nothing, or tells a story this
#: long (with a subject, a verb of being or a possessive: "the yellow chair is stuck down in
#: the red room", "my son left the chair in the red room"; not "basket to the green room")
_STORY_WORDS = 5
#: verbs of being after a sentence's subject, within its first few words
_BEING = frozenset({"is", "are", "am", "you're", "it's", "there's", "we're", "they're"})
_SUBJECT_WORDS = 4
#: words of a sentence of being that says what is wanted
_WANTED = frozenset(
    {"want", "wants", "need", "needs", "like", "should", "must", "destination", "target",
     "goal", "objective", "wish", "hope", "supposed", "meant", "belongs", "goes", "to be"}
)  # fmt: skip
_TELLERS = frozenset(
    {
        "i", "he", "she", "we", "they", "is", "are", "was", "were", "be", "been", "i'm",
        "we're", "they're", "he's", "she's", "it's", "i've", "we've", "there's", "that's",
        "has", "have", "had", "lives", "belongs", "looks", "seems", "feels", "my", "our",
        "his", "her", "their", "someone", "somebody",
    }
)  # fmt: skip
#: the words a question opens with, as a sentence's first word ("what", "what's")
_ASKING_OPENERS = lx.QUESTION_WORDS | {"what's", "where's"}
#: words that forbid: a short clause with one ("do not , whatever happens , ...") is never
#: taken for one that only tells
_NEGATIONS = lx.KEEP_OUT_WORDS | {"no"}
#: words that open a condition on the request ("if the green room is empty , go there"):
#: such a clause tells nothing that can go unread
_CONDITIONS = frozenset({"if", "unless", "when", "once", "whenever"})
#: a time long past that a condition word opens: a story ("when i was 10 i had a bike")
_IN_THE_PAST = re.compile(r"^(?:when|once) (?:i|we|he|she|they) (?:was|were|had|used)\b")
#: words that open a sentence or clause going on from the request before it
_GOING_ON = frozenset({"then", "and", "also", "after", "next", "finally", "afterwards"})
_SHAPES = phrase_alternation(lx.SHAPE_NAMES)
_BLOCK_NAMED = re.compile(
    rf"\b(?:the|a|my|his|her|our|their|your) ((?:(?:{COLORS}) )?(?:{_SHAPES}))\b"
)
_ROOM_NAMED = re.compile(
    rf"\b({COLORS}) (?:{phrase_alternation(lx.ROOM_NAMES)})\b"
    # ... or by a question about it: "which room is green ? go there"
    rf"|\b(?:which|what) (?:room|1) is (?:the )?({COLORS})\b"
)
#: words after which "there" is where the verb goes ("go over there", "move it there")
_THERE_AFTER = frozenset({"over", "it", "them", "up", "down", "back"})
#: ... and after which it is the room itself ("stand in there")
_THERE_INSIDE = frozenset({"in", "inside", "into"})
#: words after which "it" is a room kept out of, where the story names a room and no block
#: ("i'm vacuuming the yellow room , so stay out of it")
_ROOM_AVOIDED = frozenset({"of", "avoid", "enter", "entering", "avoiding"})
#: where the speaker says they are, which "me" then stands for: "i'm in the yellow room ,
#: bring it to me"
_WHERE_I_AM = re.compile(rf"\b(?:i'm|im|i am|i'll be|i will be) in the ({COLORS}) room\b")
_TO_ME = re.compile(r"\b(?:to|over to) me\b")
#: a block brought to the robot's room says where too: "where's the chair ? bring it to me"
_BROUGHT_HERE = re.compile(r"\b(?:bring|take|get|fetch) the [a-z ]+ (?:to me|here|over here)\b")


def asking_part(words: Sequence[str]) -> tuple[list[str], list[Correction]]:
    """``words`` without the sentences and leading clauses that ask for nothing (see the
    module docs), and the change reported; ``words`` unchanged if nothing is dropped."""
    sentences = _split(list(words), ".")
    if not any(asks(s) for s in sentences):
        return list(words), []
    kept: list[list[str]] = []
    dropped: list[str] = []
    for sentence in sentences:
        if _tells(sentence) or _states(sentence):
            dropped += sentence
            continue
        asking = _from_asking_clause(sentence)
        dropped += sentence[: len(sentence) - len(asking)]
        kept.append(asking)
    result = _with_antecedents(_join(kept, "."), " ".join(dropped))
    if result == list(words) or not (says_where(result) or _BROUGHT_HERE.search(" ".join(result))):
        return list(words), []
    return result, [Correction(" ".join(words), " ".join(result))]


def _tells(words: Sequence[str]) -> bool:
    """Whether a sentence or clause only tells (see the module docs): it asks nothing, does
    not go on from what was asked ("then west again"), and names no room, block or
    direction, or tells a story of :data:`_STORY_WORDS` words or more."""
    if asks(words) or words[0] in _GOING_ON:
        return False
    if words[0] in _CONDITIONS and not _IN_THE_PAST.match(" ".join(words)):
        return False  # a condition, unless it is a time long past ("when i was 10 , ...")
    if words[0] in lx.UNABLE_VERBS:  # "recharge your battery": asked, if never to be done
        return False
    if len(words) == 1 and words[0] in lx.FILLER_WORDS:  # "... , anyway , take it to red"
        return True
    story = len(words) >= _STORY_WORDS and any(w in _TELLERS for w in words)
    # a question asks for nothing the robot can do, but may name what "there" is after it
    # ("what's the room under you ? go there")
    story = story or words[0] in _ASKING_OPENERS
    # one word alone is kept, and read as any word is ("go up 3 steps !!! xyzzy": the model
    # lacks it, and the robot says so); so is a short clause that forbids ("do not , ...")
    short = len(words) > 1 and not _names_a_place(words) and not _NEGATIONS.intersection(words)
    return story or short


def _split(words: list[str], mark: str) -> list[list[str]]:
    parts: list[list[str]] = [[]]
    for word in words:
        if word == mark:
            parts.append([])
        else:
            parts[-1].append(word)
    return [part for part in parts if part]


def _join(parts: Sequence[Sequence[str]], mark: str) -> list[str]:
    joined: list[str] = []
    for part in parts:
        if joined:
            joined.append(mark)
        joined.extend(part)
    return joined


def asks(words: Sequence[str]) -> bool:
    """Whether ``words`` ask the robot for something (see the module docs)."""
    for index, word in enumerate(words):
        following = words[index + 1] if index + 1 < len(words) else ""
        opens = index == 0 or words[index - 1] in _REQUEST_OPENERS
        if index > 1 and words[index - 1] == "to" and words[index - 2] in _THEIR_WANTS:
            opens = False
        if word in lx.ASK_VERBS and opens and (word, following) not in _IDIOMS:
            return True
        if word in STEP_NOUN_FORMS and index and words[index - 1].isdigit():
            return True
    return False


def _states(words: Sequence[str]) -> bool:
    """Whether a sentence says what is, not what to do, though it names places and counts:
    "you are at the right side of the blue room , and the west door is 3 cells to your
    left", "the bag is in magenta" (a thing, then a verb of being within its first words;
    not what is wanted: "the red room is where i want you", "green is your destination")."""
    if not words or not _BEING.intersection(words[:_SUBJECT_WORDS]):
        return False
    # (not what is wanted, nor what asks after it: "it's cold in here , go to the red room")
    return not (_WANTED.intersection(words) or _asks_by_verb(words))


def _asks_by_verb(words: Sequence[str]) -> bool:
    """Whether one of the robot's verbs opens a request in ``words`` (:func:`asks` without
    its counted steps: "the west door is 3 cells to your left" counts, and asks nothing)."""
    return any(
        word in lx.ASK_VERBS and (index == 0 or words[index - 1] in _REQUEST_OPENERS)
        for index, word in enumerate(words)
    )


def _names_a_place(words: Sequence[str]) -> bool:
    """Whether ``words`` say where to go or what to move themselves: a colour, a shape, or
    a direction; not "go there"."""
    return any(w in lx.COLOR_NAMES or w in lx.SHAPE_NAMES or w in lx.HEADING for w in words)


def _from_asking_clause(sentence: list[str]) -> list[str]:
    """The sentence from its first asking clause on, when that clause and what follows name a
    place; else the whole sentence ("the green room , go there" needs its first clause)."""
    clauses = _split(sentence, ",")
    first = next((i for i, clause in enumerate(clauses) if asks(clause)), 0)
    rest = _join(clauses[first:], ",")
    if first == 0 or not all(_tells(clause) for clause in clauses[:first]):
        return sentence
    told = " ".join(w for clause in clauses[:first] for w in clause)
    return rest if says_where(_with_antecedents(rest, told)) else sentence


def _with_antecedents(words: list[str], dropped: str) -> list[str]:
    """``words`` with "it" and "there" after a verb read as the one block or room the dropped
    words name, when ``words`` name none themselves."""
    result = list(words)
    blocks = {m.group(1) for m in _BLOCK_NAMED.finditer(dropped)}
    shapes = {phrase.split(" ")[-1] for phrase in blocks}
    if len(shapes) == 1 and not any(w in lx.SHAPE_NAMES for w in result):
        block = max(blocks, key=len).split(" ")
        for index, word in enumerate(result):
            if word == "it" and index and result[index - 1] in lx.ASK_VERBS:
                result[index : index + 1] = ["the", *block]
                break
    rooms = {m.group(1) or m.group(2) for m in _ROOM_NAMED.finditer(dropped)}
    if len(rooms) == 1:
        (color,) = rooms
        _there_as(result, color, room_for_it=not blocks)
    speaker = _WHERE_I_AM.search(dropped)
    if speaker is not None:  # "i'm in the yellow room , bring it to me"
        text = _TO_ME.sub(f"to the {speaker.group(1)} room", " ".join(result))
        result = text.split(" ")
    return result


def _there_as(words: list[str], color: str, *, room_for_it: bool) -> None:
    """The first "there" after a verb ("go there", "move it over there", "stand in there")
    read as the room of ``color``, before any colour the words name; with
    ``room_for_it``, "it" after "out of" or "avoid" too ("stay out of it")."""
    for index, word in enumerate(words):
        if any(w in lx.COLOR_NAMES for w in words[:index]):
            return
        previous = words[index - 1] if index else ""
        if word == "there" and (previous in lx.ASK_VERBS or previous in _THERE_AFTER):
            words[index : index + 1] = ["to", "the", color, "room"]
            return
        if word == "there" and previous in _THERE_INSIDE:
            words[index : index + 1] = ["the", color, "room"]
            return
        if word == "it" and room_for_it and previous in _ROOM_AVOIDED:
            words[index : index + 1] = ["the", color, "room"]
            return
