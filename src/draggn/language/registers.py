"""Errands said in the registers of rules, headlines, wishes and quizzes.

"The basket shall remain in the red room", "the robot is prohibited at all times from
entering the green room", "ROBOT VISITS YELLOW, SHUNS GREEN", "Backpack Leaves Green Room For
Magenta", "it would be nice if the robot were found in the red room at the end", "show me you
know where the red room is by going there": each asks for an errand the models know in plain
words, but says it in a form they never read. Each function here puts one such form in plain
words (the reader's text: a leading space, clause marks as words), and leaves any other text
as it is:

- :func:`rules_said`: a block to remain in a room is its goal; forbidden to enter is never
  entering; a time frame ("during the term of this agreement") asks for nothing;
- :func:`headline_said`: a verb in the third person at a clause's start is the robot's own
  ("walks", "visits"; never a noun that counts steps: "steps south" stays), and "X leaves the
  green room for magenta" is taking X there;
- :func:`end_state_wished`: the robot wished in a room (with a frame such as "it would be
  nice if", or a verb: "you, standing in the red room"), "let the magenta room be where you
  end up";
- :func:`shown_by_going`: a quiz answered "by going there" is going to the one room named;
- :func:`room_nouns_said`: another trade's word for a room after its colour ("the red ward",
  "the magenta suite") is a room.
"""

from __future__ import annotations

import re

from draggn.language import lexicon as lx
from draggn.language.anchors import STEP_NOUN_FORMS
from draggn.language.normalize import phrase_alternation
from draggn.language.patterns import COLORS

_A_ROOM = rf"(?:the )?(?:{COLORS})(?: room)?"

#: a block to stay in a room (already true or not, the planner sees)
_BLOCK_REMAINS = re.compile(
    r"(?<= )(?P<block>(?:the|that|this) (?:[a-z]+ )?(?:"
    rf"{phrase_alternation(lx.BLOCK_WORDS)}))"
    r" (?:(?:shall|should|must|will|is to|has to|needs to|is going to) )?"
    r"(?:remain|stay|remains|stays|be kept|is kept)"
    r" (?=(?:in|inside) (?:the )?[a-z]+ room(?= ,| \.|$))"
)
#: the robot forbidden to enter a room, as a rule says
_FORBIDDEN_TO_ENTER = re.compile(
    r"(?<= )(?:is |are )?(?:prohibited|forbidden|barred|banned|not permitted|not allowed)"
    r"(?: at all times| at any time)? (?:from |to )(?:entering|enter|going into|go into"
    r"|visiting|visit)(?= )"
)
#: who comes and goes in a household, and how ("the baby wakes up", "i get home")
_SOMEONE = (
    r"(?:i|we|he|she|they|everyone|the (?:baby|kids?|children|guests?|family|boss)"
    r"|my (?:husband|wife|partner|mum|mom|dad|kids?|son|daughter|boss|guests?))"
)
_COMES_HOME = (
    r"(?:wakes? up|gets? (?:home|back|here|up|in)|comes? (?:home|back|down|in)|arrives?"
    r"|returns?|leaves?|(?:is|am|are|'s|'m|'re) (?:back|home|up))"
)
#: the span of time a rule holds for, or a deadline, which the robot has no clock for
_TIME_FRAME = re.compile(
    r"(?<= )(?:during|within|throughout|for the duration of|by the end of|before the end of)"
    r" (?:the |this |your |today's )?(?:current |present )?(?:term|duration|course|session"
    r"|day|shift|agreement|contract|meeting)(?: of (?:this |the )?(?:agreement|contract|session"
    r"|day|shift|meeting))?(?: ,)?(?= |$)"
    # ... or a drill sergeant's deadline: "before i count to 10"
    r"|(?<= )before i count to \d+(?= |$)"
)
#: ... or a household's, with the space before it: "before the baby wakes up", "until i come
#: home" (so that what it follows ends the text: "and stay there until i come home")
_HOUSEHOLD_DEADLINE = re.compile(
    rf" (?:for (?:me|us) )?(?:before|until|till|til|by the time) {_SOMEONE} {_COMES_HOME}"
    r"(?: from (?:work|school|the shops|the store))?(?= |$)"
)


def _third_person(verb: str) -> str:
    """ "walk" -> "walks", "carry" -> "carries", "push" -> "pushes"."""
    if verb.endswith(("s", "sh", "ch", "x", "z", "o")):
        return verb + "es"
    if verb.endswith("y") and verb[-2:-1] not in "aeiou":
        return verb[:-1] + "ies"
    return verb + "s"


#: plural nouns that look like a verb of the robot's in the third person
_PLURAL_NOUNS = frozenset({"places", "passes", "races", "strides", "parks", "hits", "drops"})
#: the robot's verbs in the third person, and the verb each is
_BY_THIRD_PERSON = {
    _third_person(verb): verb
    for verb in lx.ASK_VERBS
    if verb.isalpha()
    and len(verb) > 2
    and not verb.endswith(("ing", "s"))
    and verb != "goto"
    and _third_person(verb) not in STEP_NOUN_FORMS | _PLURAL_NOUNS | lx.ASK_VERBS
}
_HEADLINE_VERB = re.compile(
    rf"(?:(?<=^ )|(?<= , )|(?<= \. )|(?<= then )|(?<= and ))(?:(?:the |our |local |a |one )?"
    rf"robot )?(?P<verb>{phrase_alternation(_BY_THIRD_PERSON)})(?= )"
)
#: a block (or the robot) leaving one room for another
_LEAVES_FOR = re.compile(
    rf"(?<= )(?P<block>(?:the )?(?:[a-z]+ )?(?:{phrase_alternation(lx.SHAPE_NAMES)}) )?"
    r"(?:leaves|left|exits|departs|quits) (?:the )?[a-z]+(?: room)? for "
    rf"(?P<room>{_A_ROOM})(?= ,| \.|$)"
)

#: how the end state is wished
_END_STATE_FRAME = (
    r"(?:what (?:i'd|i would|we'd|i) (?:like|want|love) to see(?: at the end| in the end)?"
    r"(?: is)?|it (?:would|'d) be (?:nice|good|great|lovely|ideal) if|ideally ,?)"
)
_YOU_FOUND_IN = re.compile(
    rf"^ (?:(?P<frame>{_END_STATE_FRAME}) (?:, )?)?(?P<who>(?:you|u|the robot|robot)(?: ,)? )?"
    r"(?P<how>(?:were |was |are |is |be |being |would be |to be )?(?:found |seen |located "
    r"|standing |sitting |waiting |positioned |placed |parked )?)"
    rf"(?P<where>in {_A_ROOM})(?: at the end| in the end)?(?= ,| \.|$)"
)
_LET_BE_WHERE = re.compile(
    rf"(?<= )let (?P<room>{_A_ROOM}) be"
    r" (?:where you (?:end up|finish|stop|go)|your (?:destination|goal|final stop|last stop))"
    r"(?= ,| \.|$)"
)

#: a room called by another trade's word for one, after its colour: "the red ward", "the
#: magenta suite", "the yellow valley" (the lexicon's room nouns are the corpus's; these
#: are read as "room" where a colour names them)
_OTHER_ROOM_NOUN = re.compile(
    rf"(?<= )(?P<color>{COLORS}) (?:unit|ward|lab|suite|wing|bay|clearing|valley|spotlight"
    r"|quarter|quarters|sector|office|department|chambers|hall)(?= |$)"
)
#: a quiz answered by going there
_BY_GOING_THERE = re.compile(
    r" (?:by|through) (?:going|heading|walking|moving|getting) (?:there|to it|over there|into it)"
    r"(?= ,| \.|$)"
)
_ROOM_NAMED = re.compile(rf"\b({COLORS}) room\b")


def rules_said(text: str) -> str:
    """``text`` with a block to remain in a room put there, and "is prohibited from
    entering" as "never enter"."""
    text = _BLOCK_REMAINS.sub(lambda m: f"put {m.group('block')} ", text)
    return _FORBIDDEN_TO_ENTER.sub("never enter", text)


def without_time_frame(text: str) -> str:
    """``text`` without the span of time a rule holds for, or a deadline."""
    return _HOUSEHOLD_DEADLINE.sub("", _TIME_FRAME.sub("", text))


def headline_said(text: str) -> str:
    """``text`` with a headline's verbs as the robot's own, and "leaves X for Y" as going."""
    text = _LEAVES_FOR.sub(_left_for, text)
    return _HEADLINE_VERB.sub(lambda m: _BY_THIRD_PERSON[m.group("verb")], text)


def end_state_wished(text: str) -> str:
    """``text`` with the robot wished in a room as going there."""
    text = _YOU_FOUND_IN.sub(_going_where_found, text)
    return _LET_BE_WHERE.sub(lambda m: f"go to {m.group('room')}", text)


def room_nouns_said(text: str) -> str:
    """``text`` with another trade's word for a room, after a colour, as "room"."""
    return _OTHER_ROOM_NOUN.sub(lambda m: f"{m.group('color')} room", text)


def shown_by_going(text: str) -> str:
    """``text`` as going to the one room it names, where it asks to show something by going
    there; unchanged where it names no room or several."""
    if not _BY_GOING_THERE.search(text):
        return text
    named = {m.group(1) for m in _ROOM_NAMED.finditer(text)}
    return f" go to the {named.pop()} room" if len(named) == 1 else text


def _left_for(match: re.Match[str]) -> str:
    block = match.group("block")
    return f"take {block}to {match.group('room')}" if block else f"go to {match.group('room')}"


def _going_where_found(match: re.Match[str]) -> str:
    """The robot wished in a room, with a frame or a verb, as going there; "robot in red"
    alone is left as it is (a list of where things go reads it)."""
    if match.group("frame") or (match.group("who") and match.group("how")):
        return f" go {match.group('where')}"
    return match.group(0)
