"""What was said and taken back, replaced by what was meant.

People correct themselves as they type: "go to the red, no wait, the green room", "left 2...
sorry, 3", "put the bag in the yellow room. I mean the green bag", "south south east, no,
south south west". Read as typed, the robot would do both, or whichever the model leans to.
:func:`taking_back` finds the mark that takes something back (:data:`~draggn.language.
lexicon.SELF_CORRECTIONS`) and what it takes back: a room, a count, a way, a block, or the
whole sentence before it, and reports the change like a correction. It reads a user's
command only, after :func:`~draggn.language.rephrasing.without_wrappers`.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Sequence

from draggn.language import lexicon as lx
from draggn.language.anchors import STEP_NOUN_FORMS, WAYS
from draggn.language.named_back import named_taken_back
from draggn.language.normalize import phrase_alternation
from draggn.language.patterns import CLAUSE_OPENERS, COLORS
from draggn.language.spelling import Correction

#: ", no wait , the green room": a mark taking back what was said, then what was meant
#: (each mark with or without commas between its words: "sorry , i mean"; several in a row:
#: "no wait , i meant"); after a comma or a sentence's end, or, for a mark of several words,
#: after nothing ("the magenta room no wait , the red room")
_MARKS = sorted(lx.SELF_CORRECTIONS, key=len, reverse=True)
#: one-word marks that take nothing back at the very start ("no , go to red" may refuse)
_OPENING_WORDS = frozenset({"actually", "oops", "whoops", "sorry"})
_MARK = "|".join(r"(?: ,)? ".join(map(re.escape, m.split(" "))) for m in _MARKS)
_CORRECTION_MARK = re.compile(
    rf"(?P<end> ,| \.)?(?P<marks> (?:{_MARK})(?:(?: ,)? (?:{_MARK}))*)(?: ,| \.)?"
    # ("... to blue , no sorry , to green": the "to" said again goes with what it took back)
    r"(?: (?:to|into|in)(?= (?:the )?[a-z]+(?: room)?(?: |$)))?"
    r"(?: (?:just|only)(?= (?:\d|the |once|twice|thrice)))?"
    r" (?P<meant>(?:the )?[a-z]+(?: (?:room|1|one))?|\d+)(?= |$)"
)


#: a mark that would take back what was said, with nothing said before it: "(oops ,) i meant
#: west . go west 3 steps"; it takes nothing back, and goes
_OPENING_MARK = re.compile(
    rf"^(?:(?:{'|'.join(re.escape(m) for m in _MARKS if ' ' in m or m in _OPENING_WORDS)})"
    r"(?: ,)? )+"
)


def taking_back(words: Sequence[str]) -> tuple[list[str], list[Correction]]:
    """What was said and taken back, replaced by what was meant, reported:

    - a room: "go to the red , no wait , the green room" is "go to the green room" (the one
      taken back named by colour in the words just before the mark);
    - a block: "put the bag in the yellow room . i mean the green bag , the one in the
      magenta room" is "put the green bag in the yellow room" (what follows the block meant,
      which only said again which block, goes too);
    - a whole sentence: "take the basket to the green room . actually no , just go to the
      green room" is "just go to the green room".
    """
    typed = list(words)
    words = [_COMMA_LIKE.get(word, word) for word in words]  # "to - actually , scratch that -"
    text = " ".join(words)
    opening = _OPENING_MARK.match(text)
    if opening is not None:  # "i meant west . go west 3 steps": nothing said before it
        typed = typed[len(text[: opening.end()].split()) :]
        text = text[opening.end() :]
    corrections: list[Correction] = []
    for forgetting in (_instruction_forgotten, named_taken_back):
        forgotten = forgetting(text)
        if forgotten is not None:
            text = forgotten.read_as
            corrections.append(forgotten)
    for _ in range(_MOST_TAKEN_BACK):  # "put the bag , i mean the green bag , in the blue
        taken = _first_taken_back(text)  # room , no , the green room": each in turn
        if taken is None:
            break
        text, correction = taken
        corrections.append(correction)
    if corrections:  # "..., non, la green, oublie le yellow": yellow was taken back already
        text = _FORGOTTEN_ROOM.sub(lambda m: _forgotten(m, text), text)
    return (text.split(" ") if corrections else typed), corrections


#: an instruction taken back by its place in a list: "firstly , bring the basket to green .
#: secondly , forget the first one"
_FORGET_NUMBERED = re.compile(
    r"(?:^|(?<= , )|(?<= \. ))(?:then |and )?(?:forget|ignore|cancel|scratch|disregard|drop)"
    r" (?:about )?the (?P<which>first|1st|previous|last) (?:1|one|instruction|thing|part|bit"
    r"|step|command|order|request)(?= ,| \.| and| then|$)"
)
_CLAUSE_BREAK = re.compile(r" (?:,|\.) (?:then |and )?")


def _clauses_before(text: str, match: re.Match[str]) -> list[str]:
    """The instructions said before ``match``, one per clause."""
    return [c for c in _CLAUSE_BREAK.split(text[: match.start()].rstrip(" ,.")) if c]


def _instruction_forgotten(text: str) -> Correction | None:
    """``text`` without the instruction a later one forgets by its place ("forget the first
    one" the first, "the previous one" the one just before), and without the forgetting; or
    ``None`` where none is forgotten, or nothing would be left."""
    match = _FORGET_NUMBERED.search(text)
    if match is None:
        return None
    clauses = _clauses_before(text, match)
    if not clauses:
        return None
    kept = clauses[1:] if match["which"] in ("first", "1st") else clauses[:-1]
    rest = re.sub(r"^(?: ?(?:,|\.|and|then))+ ?", "", text[match.end() :])
    read = " , then ".join([*kept, rest] if rest else kept)
    return Correction(text, read) if read else None


#: a room put out of mind after the one meant: "go into the green room , forget the yellow"
_FORGOTTEN_ROOM = re.compile(
    rf" (?:,|\.) (?:and )?(?:forget|forget about|never mind) (?:the )?(?P<color>{COLORS})"
    r"(?: room| 1| one)?(?= ,| \.|$)"
)


def _forgotten(match: re.Match[str], text: str) -> str:
    """A room forgotten (:data:`_FORGOTTEN_ROOM`) once a taking back has left the rest of
    ``text`` without it asks for nothing more; one the rest still names stays."""
    rest = text[: match.start()] + text[match.end() :]
    return match[0] if re.search(rf"\b{match['color']}\b", rest) else ""


#: dashes typed as words, which set a mark off as commas do
_COMMA_LIKE = {"-": ",", "--": ",", "\u2013": ",", "\u2014": ","}
#: the most things taken back in one command (each mark takes back one)
_MOST_TAKEN_BACK = 4


def _first_taken_back(text: str) -> tuple[str, Correction] | None:
    """``text`` with the first thing taken back replaced by what was meant, reported;
    ``None`` where nothing is taken back."""
    for match in _CORRECTION_MARK.finditer(text):
        cut_off = text[: match.start()].endswith((" to", " into", " the"))  # "to , actually"
        alone = match.group("end") is None and " " not in match.group("marks").strip()
        if alone and not cut_off and not _alike_for_alike(text, match):
            continue  # "no", "sorry" alone take nothing back without a comma before
        taken = (
            _block_taken_back(text, match)
            or _count_taken_back(text, match)
            or _room_taken_back(text, match)
            or _way_taken_back(text, match)
            or _movement_taken_back(text, match)
            or _command_taken_back(text, match)
        )
        if taken is None and (match.group("end") is not None or cut_off):
            taken = _all_taken_back(text, match)  # ("take the chair to actually , scratch that")
        if taken is None and match.group("end") == " .":
            kept = re.sub(r"^(?:(?:,|and|then) )+", "", text[match.end("marks") :].lstrip())
            taken = kept, Correction(text, kept)
        if taken is not None:
            return taken
    return None


#: the words around a colour that say it is a room's ("the green one", "the red room")
_ROOM_AFTER_COLOR = frozenset({"the", "room", "1", "one"})


def _alike_for_alike(text: str, match: re.Match[str]) -> bool:
    """Whether a one-word mark with no comma stands between a room and another one, as
    speech typed by a machine has it ("go to the green room no the magenta room", "the
    green one no the yellow one"), between two colours, as a hurried user types ("go red no
    green"), or between two ways ("go east no west")."""
    meant = [w for w in match.group("meant").split() if w not in _ROOM_AFTER_COLOR]
    before = text[: match.start()].split()
    if before[-1:] and before[-1] in _ROOM_AFTER_COLOR:
        before.pop()
    said = before[-1] if before else ""
    return len(meant) == 1 and any(
        meant[0] in names and said in names for names in (lx.COLOR_NAMES, lx.HEADING)
    )


#: the most words between a room taken back and the mark, fillers and marks among them
_MOST_BETWEEN = 5


def _just_before(between: Sequence[str]) -> bool:
    """Whether the words ``between`` a colour and a mark leave the colour just before it:
    "red room ," at most, or with only fillers and marks besides ("the yellow room . oh
    dear , i mean ...")."""
    if len(between) <= 2:
        return True
    said = [w for w in between if w not in lx.FILLER_WORDS and w not in (",", ".")]
    return len(between) <= _MOST_BETWEEN and said in ([], ["room"])


def _room_taken_back(text: str, match: re.Match[str]) -> tuple[str, Correction] | None:
    meant = match.group("meant")
    if not lx.COLOR_NAMES.keys() & meant.split():
        return None
    before = text[: match.start()].split(" ")
    colors = [i for i, w in enumerate(before) if w in lx.COLOR_NAMES]
    if not colors or not _just_before(before[colors[-1] + 1 :]):
        return None
    said = text[match.start("meant") :].split(" . ")[0]
    sentence = 1 + max((i for i, w in enumerate(before) if w == "."), default=-1)
    route = [i for i in colors if i >= sentence]
    if len(route) > 1 and len([w for w in said.split(" ") if w in lx.COLOR_NAMES]) > 1:
        # a route taken back: "go to red then green , no , green then red"
        start = route[0] - (before[route[0] - 1] == "the")
        typed = " ".join(before[start:]) + text[match.start() : match.end()] + said[len(meant) :]
        kept = " ".join([*before[:start], said]) + text[match.start("meant") + len(said) :]
        return kept, Correction(typed, said)
    start = colors[-1] - (colors[-1] > 0 and before[colors[-1] - 1] == "the")
    typed = " ".join(before[start:]) + text[match.start() : match.end()]
    kept = " ".join([*before[:start], meant]) + text[match.end() :]
    return kept, Correction(typed, meant)


#: a count said again as how many times ("north 3 times , no sorry , twice")
_TIMES_AS_COUNT = {"once": "1", "twice": "2", "thrice": "3"}


def _count_taken_back(text: str, match: re.Match[str]) -> tuple[str, Correction] | None:
    """ "left 2 ... sorry , 3" is "left 3": a number alone after the mark replaces the last
    count of the clause just before it (nothing else said there can be what it corrects).
    A number said again with what it counts replaces the count and what followed it: "5
    steps , no , 4 steps south" is "4 steps south", "go 8 , no , 7 steps south" "go 7
    steps south"."""
    meant = _TIMES_AS_COUNT.get(match.group("meant"), match.group("meant"))
    if not meant.isdigit():
        return None
    before = text[: match.start()].split(" ")
    start = 1 + max((i for i, w in enumerate(before) if w in CLAUSE_OPENERS), default=-1)
    counts = [i for i in range(start, len(before)) if before[i].isdigit()]
    if not counts:
        return None
    if not re.match(r" *(?:[,.]|and |then |$)", text[match.end() :]):
        return _counted_again(text, match, before, counts[-1])  # "5 steps , no , 4 steps"
    clause = before[start:]
    clause[counts[-1] - start] = meant
    kept = " ".join([*before[:start], *clause]) + text[match.end() :]
    typed = " ".join(before[start:]) + text[match.start() : match.end()]
    return kept, Correction(typed, " ".join(clause))


def _counted_again(
    text: str, match: re.Match[str], before: list[str], count: int
) -> tuple[str, Correction] | None:
    """The count at ``count`` of ``before`` (the words before the mark), and what it
    counted, replaced by the number meant and the words after it, where those begin with
    what the count counted ("5 steps , no , 4 steps south"), or the count counted nothing
    yet ("go 8 , no , 7 steps")."""
    counted = before[count + 1 :]
    after = text[match.end() :].split()
    clause = list(itertools.takewhile(lambda word: word not in CLAUSE_OPENERS, after))
    if clause and len(clause) < len(counted) and counted[: len(clause)] == clause:
        # "3 steps east , i mean 2 steps": what it counts said in part, the rest still holds
        kept = " ".join([*before[:count], match.group("meant"), *counted, *after[len(clause) :]])
        typed = " ".join(before[count:]) + text[match.start() : match.end()]
        said = " ".join([match.group("meant"), *counted])
        return kept, Correction(f"{typed} {' '.join(clause)}", said)
    if after[: len(counted)] != counted or not after or after[0] not in _COUNTED:
        return None  # ("go north 2 , wait , 5 seconds" counts no steps)
    said = " ".join([match.group("meant"), *after[: max(len(counted), 1)]])
    start = count
    if not counted and count > 0 and before[count - 1] in lx.HEADING and after[0] in lx.HEADING:
        start = count - 1  # "south 2 , no make it 1 south" (or "1 east"): the way said with it
    kept = " ".join([*before[:start], match.group("meant"), *after])
    typed = " ".join(before[start:]) + text[match.start() : match.end()]
    return kept, Correction(f"{typed} {' '.join(after[: max(len(counted), 1)])}", said)


#: what a count said again may count: steps, ways, blocks, times
_COUNTED = STEP_NOUN_FORMS | frozenset(lx.HEADING) | lx.BLOCK_WORDS | {"blocks", "times"}


#: ways said one after another, each a step: "south west" in "... , no , south south west"
_ROUTE_AFTER = re.compile(rf"^(?: (?:{WAYS}))+(?= ,| \.|$)")


def _way_taken_back(text: str, match: re.Match[str]) -> tuple[str, Correction] | None:
    """ "go up 1 , i mean down 1" is "go down 1", "move 1 step left , no , right" "move 1
    step right": the direction in the clause just before the mark is replaced by the one
    meant, with its count if it says one; when the one meant is said again as a movement of
    its own ("..., no , right , 1 step right"), that movement replaces the clause."""
    meant = match.group("meant").split(" ")
    if meant[0] == "the" and meant[1:2] and meant[1] in lx.HEADING:
        meant = meant[1:]  # "a step to the south , actually no , to the west"
    if meant[0] not in lx.HEADING:
        return None
    before = text[: match.start()].split(" ")
    start = 1 + max((i for i, w in enumerate(before) if w in CLAUSE_OPENERS), default=-1)
    ways = [i for i in range(start, len(before)) if before[i] in lx.HEADING]
    if not ways:
        return None
    rest = text[match.end() :]
    route = _ROUTE_AFTER.match(rest)
    if route and len(before) - start > 1 and all(w in lx.HEADING for w in before[start:]):
        # a route of ways taken back for another: "south south east , no , south south west"
        clause = [meant[0], *route.group(0).split()]
        kept = " ".join([*before[:start], *clause]) + rest[route.end() :]
        typed = " ".join(before[start:]) + text[match.start() : match.end()] + route.group(0)
        return kept, Correction(typed, " ".join(clause))
    count = re.match(r"^ (\d+)(?= |$)", rest)  # "..., sorry , south 2"
    counted = ""
    if count and len(meant) == 1:
        meant, counted, rest = [*meant, count.group(1)], count.group(0), rest[count.end() :]
    again = re.match(rf"^ , ([^,.]*\b{meant[0]}\b[^,.]*)", rest)
    if again and any(w.isdigit() or w in STEP_NOUN_FORMS for w in again.group(1).split()):
        clause = again.group(1).split(" ")
        consumed, rest = rest[: again.end()], rest[again.end() :]
    else:
        consumed = ""
        clause = [*before[start : ways[-1]], *meant]
        if len(meant) == 1:  # "right" alone: the clause's count stays
            clause += before[ways[-1] + 1 :]
    kept = " ".join([*before[:start], *clause]) + rest
    typed = " ".join(before[start:]) + text[match.start() : match.end()] + counted + consumed
    return kept, Correction(typed, " ".join(clause))


#: verbs that make a way said after a mark a movement of its own ("i mean go west")
_MOVING = lx.GOING_VERBS | lx.MOVEMENT_VERBS


def _said_after(text: str, match: re.Match[str]) -> tuple[list[str], str]:
    """The words said after the mark, to the end of their clause, and the rest of the text
    from that clause's end (its mark included)."""
    after = text[match.start("meant") :]
    end = re.search(r" [,.](?= |$)", after)
    if end is None:
        return after.split(" "), ""
    return after[: end.start()].split(" "), after[end.start() :]


def _movement_taken_back(text: str, match: re.Match[str]) -> tuple[str, Correction] | None:
    """ "go west , i mean go west 2 steps", "go east , sorry , go west 2 steps", "step north ,
    north , sorry , 1 step north": a movement said in full after the mark (one way, with a
    count or a verb) replaces the movement just before the mark, and the clauses before that
    which went the way meant; none that names a room."""
    said, rest = _said_after(text, match)
    ways = {lx.HEADING[w] for w in said if w in lx.HEADING}
    counted = any(w.isdigit() or w in STEP_NOUN_FORMS or w in _MOVING for w in said)
    if len(ways) != 1 or not counted:
        return None
    before = text[: match.start()].split(" ")
    start = end_of_clause = len(before)
    while end_of_clause > 0:  # back over the clauses of this sentence going the same way
        opened = max((i for i in range(end_of_clause) if before[i] in (",", ".")), default=-1)
        clause = before[opened + 1 : end_of_clause]
        clause_ways = {lx.HEADING[w] for w in clause if w in lx.HEADING}
        # the clause just before is taken back if it goes any way; those before it, if
        # they said the way meant ("north , north , sorry , 1 step north")
        if not clause_ways or (clause_ways != ways and start < len(before)):
            break
        if any(w in lx.COLOR_NAMES for w in clause):
            break
        start = opened + 1
        if opened < 0 or before[opened] == ".":
            break
        end_of_clause = opened
    if start == len(before):
        return None
    joined = before[start:][:1] if before[start:][:1] in (["then"], ["and"]) else []
    kept = " ".join([*before[:start], *joined, *said]) + rest
    typed = " ".join(before[start:]) + text[match.start() : match.start("meant")] + " ".join(said)
    return kept.strip(), Correction(typed.strip(), " ".join(said))


#: verbs that open a command of their own, before a mark and after it
_COMMANDING = (
    _MOVING
    | lx.MOVING_VERBS
    | {"put", "bring", "push", "carry", "place", "get", "come", "stay", "remain"}
)
#: words that may come before a command's verb
_BEFORE_VERB = frozenset({"just", "please", "then", "and", "now"})


def _command_verb_at(words: Sequence[str]) -> bool:
    """Whether ``words`` open with a command's verb, after words like "just" or "please"."""
    rest = list(words)
    while rest and rest[0] in _BEFORE_VERB:
        rest.pop(0)
    return bool(rest) and rest[0] in _COMMANDING


def _command_taken_back(text: str, match: re.Match[str]) -> tuple[str, Correction] | None:
    """ "go to red , sorry , go west 2 steps" is "go west 2 steps": a command said in full
    after a comma and the mark replaces the command of the clause just before it, whatever
    it asked (a room, a block); not when the one meant names its block by "it" or "them",
    which the clause taken back named, nor when it goes on ("..., sorry, and then ...").
    Where that clause joins two commands with "and", the second is the one taken back: "put
    the basket in green and come back , no , stay in green with it" keeps the basket's
    errand (which "it" names)."""
    if match.group("end") != " ,":
        return None
    said, rest = _said_after(text, match)
    if said[0] in CLAUSE_OPENERS or not _command_verb_at(said):
        return None  # ", sorry , and then go north" goes on
    before = text[: match.start()].split(" ")
    start = 1 + max((i for i, w in enumerate(before) if w in (",", ".")), default=-1)
    if not _command_verb_at(before[start:]):
        return None
    joined = _second_command_at(before, start)
    if joined is None and lx.PRONOUNS & set(said):
        return None
    start = start if joined is None else joined
    kept = " ".join([*before[:start], *said]) + rest
    typed = " ".join(before[start:]) + text[match.start() : match.start("meant")] + " ".join(said)
    return kept.strip(), Correction(typed.strip(), " ".join(said))


def _second_command_at(words: Sequence[str], start: int) -> int | None:
    """Where the last command joined by "and" (or "and then") begins in the clause of
    ``words`` from ``start``, its first command kept before it; ``None`` where there is
    none."""
    for i in range(len(words) - 1, start, -1):
        if words[i] == "and" and _command_verb_at(words[i + 1 :]):
            return i + 1 + (words[i + 1] == "then")
    return None


def _all_taken_back(text: str, match: re.Match[str]) -> tuple[str, Correction] | None:
    """ "go to the red room , then the green , no , scratch that , just stay put" is "just
    stay put": a mark that takes back all said before it (:data:`~draggn.language.lexicon.
    TAKE_ALL_BACK`) leaves what follows it."""
    if not _TAKES_ALL_BACK.search(match.group("marks")):
        return None
    kept = re.sub(r"^(?:(?:,|and|then) )+", "", text[match.end("marks") :].lstrip())
    return kept, Correction(text, kept)


_TAKES_ALL_BACK = re.compile(rf"\b(?:{'|'.join(map(re.escape, lx.TAKE_ALL_BACK))})\b")
#: what may follow a mark that takes all back and still leave nothing asked
_NOTHING_AFTER = frozenset(
    {",", ".", "please", "thanks", "then", "ok", "okay", "sorry", "sry", "soz", "srry",
     "whatever", "anyway",
     "anyways", "matter", "doesn't",
     # ("..., no, forget it, (do) nothing")
     "nothing", "do", "don't"}
)  # fmt: skip


def taken_back_entirely(words: Sequence[str]) -> str | None:
    """The mark that takes back every word before it, where nothing is asked after it: "go
    to the red room , scratch that", "... . never mind", "... , no"; ``None`` otherwise.
    Such a command asks for nothing, and the robot does not move. The words that may follow
    such a mark are left off one by one, each time looking again ("..., actually, do
    nothing" ends with a mark before "nothing" goes)."""
    kept = list(words)
    while True:
        mark = _mark_at_the_end(" ".join(kept))
        if mark is not None or not kept or kept[-1] not in _NOTHING_AFTER:
            return mark
        kept.pop()


#: the pause before the last two words of a text at most
_LAST_PAUSE = re.compile(r" , (?=(?:\S+ )?\S+$)")


def _mark_at_the_end(text: str) -> str | None:
    """The mark that ``text`` ends with that takes back all before it, or ``None``."""
    forgotten = _FORGET_NUMBERED.search(text)
    # the one instruction, forgotten at the end
    if forgotten and forgotten.end() == len(text) and len(_clauses_before(text, forgotten)) == 1:
        return forgotten[0].removeprefix("then ").removeprefix("and ")
    unpaused = _LAST_PAUSE.sub(" ", text)  # "..., no, leave it" ends with "no leave it"
    for mark in lx.TAKEN_BACK_AT_THE_END:
        if text.endswith(f" , {mark}") or text.endswith(f" . {mark}"):
            return mark
        if " " in mark and any(
            said.endswith(f" {mark}") and len(said) > len(mark) + 1 for said in (text, unpaused)
        ):
            return mark
    for mark in lx.TAKEN_BACK_AT_THE_END:  # several in a row: "go to red . jk nvm"
        before = _mark_at_the_end(text[: -len(mark) - 1]) if text.endswith(f" {mark}") else None
        if before is not None:
            return f"{before} {mark}"
    return None


_SHAPE_WORDS = phrase_alternation(lx.SHAPE_NAMES)
#: a block named by its colour and shape: "the green bag" (after a mark, "the" may be left
#: out: "i mean green bag")
_BLOCK_PHRASE = re.compile(rf"\bthe (?:(?:{COLORS}) )?(?:{_SHAPE_WORDS})\b")
_BLOCK_MEANT = re.compile(rf"(?:the )?((?:(?:{COLORS}) )?(?:{_SHAPE_WORDS}))\b")
#: what only says again which block was meant: ", the one in the magenta room"
_BLOCK_AGAIN = re.compile(r"^ , the 1 [^,.]*")


def _block_taken_back(text: str, match: re.Match[str]) -> tuple[str, Correction] | None:
    """ "put the bag in the yellow room . i mean the green bag": the block said before the
    mark is replaced by the one after it."""
    meant = _BLOCK_MEANT.match(text, match.start("meant"))
    said = list(_BLOCK_PHRASE.finditer(text, 0, match.start()))
    if meant is None or not said:
        return None
    block = f"the {meant.group(1)}"
    rest = _BLOCK_AGAIN.sub("", text[meant.end() :])
    last = said[-1]
    kept = text[: last.start()] + block + text[last.end() : match.start()] + rest
    # "take the chair to - actually the basket - to blue": one "to"
    kept = re.sub(r" (?:to|into) ,(?= (?:to|into) )", "", kept)
    return kept, Correction(text[last.start() : meant.end()], block)
