"""A block's errand said in everyday ways, read as the take, put and bring the models know.

People fetch, pick up and drop off; they name the block first and then say what to do with
"it"; they send a second block "there too" or "as well"; they say the robot goes along with
the block, or meets it there; they tell what should be left alone. The models, trained on
"take the chair to the red room", read such words one by one and move the wrong block, or
none. These functions rewrite them into that plain form, for
:func:`~draggn.language.rephrasing.without_wrappers`.
"""

from __future__ import annotations

import re

from draggn.language import lexicon as lx
from draggn.language.anchors import says_where
from draggn.language.normalize import phrase_alternation
from draggn.language.patterns import A_BLOCK, COLORS, NAMES_A_BLOCK, OBJECTS, SOME_ROOM

#: a block left as it is, which asks for nothing: "leave the chair where it is", "the
#: backpack stays put", "don't touch the basket" (not "don't move the chair into ...",
#: nor "... and leave it there", which ends an errand)
_LEAVE_BE = re.compile(
    r"(?:(?:^| )(?:,|and|but|then|\.))? (?:just )?"
    rf"(?:(?:leave|let) {A_BLOCK} (?:be|alone|where it is|where it's|as it is|in place"
    r"|(?:precisely |exactly |right )?where it (?:lies|sits|stands|is now)"
    r"|in peace|where they are)"
    rf"|{A_BLOCK} (?:stays?|remains?|can stay|should stay) (?:put|where it is|in place)"
    rf"|(?:don't|dont|do not) (?:touch|move|bother with) {A_BLOCK}"
    # "no need to move the basket", "don't take the chair anywhere"
    rf"|(?:there's |there is )?no need to (?:move|touch|take|bring|carry|push) {A_BLOCK}"
    rf"(?: anywhere)?|(?:don't|dont|do not) (?:take|bring|carry|push|move) {A_BLOCK} anywhere"
    rf"|(?:don't|dont|do not) bother (?:moving|taking|with) {A_BLOCK}"
    # "without touching anything else", "don't shove the basket out of red", "keep your hands
    # off the backpack": it stays where it is, as it would
    r"|without (?:touching|moving|pushing|disturbing|bumping(?: into)?) "
    rf"(?:{A_BLOCK}|anything else|anything|everything else|the other blocks?|the others)"
    rf"|(?:don't|dont|do not|never) (?:push|shove|disturb|bump(?: into)?) {A_BLOCK}"
    r"(?: out of (?:the )?[a-z]+(?: room)?)?"
    rf"|keep (?:your hands|away|clear) (?:off|from) {A_BLOCK})(?= ,| and| then| \.|$)"
)

#: ... or "leave it" and nothing more, before what is asked instead, where no errand with the
#: block comes before: "is the basket in red ? then leave it and just go to green" (after one,
#: "push the chair in the red room . leave it and go to ..." ends it: the block stays placed)
_LEAVE_ALONE = re.compile(
    rf"(?:(?:^| )(?:,|then|\.))? (?:just )?leave {A_BLOCK}"
    r"(?= and (?:just |then )?(?:go|head|walk|come|return)\b)"
)

_AN_ERRAND = re.compile(r"\b(?:push|take|bring|put|move|carry|drag|shove|pull|get)\b")


def _left_alone(match: re.Match[str], text: str) -> str:
    """Nothing for a :data:`_LEAVE_ALONE` match, unless an errand comes before it in
    ``text`` (the string matched)."""
    return match.group(0) if _AN_ERRAND.search(text[: match.start()]) else ""


#: a courier's pick-up and drop-off: "pickup : basket red , dropoff : green" (normalised,
#: with its "@" gone), "drop off the bag at red"
_PICKUP = re.compile(
    r"^ pick ?up ,? (?:the )?(?P<block>[a-z]+(?: [a-z]+)?) ,? drop ?off ,? (?:at |in |to )?"
    rf"(?:the )?(?P<room>{COLORS})(?: room)?(?= ,| \.|$)"
)

#: a block picked up in one room and dropped in another: "pick up the chair in red and drop
#: it in blue" is taking it there
_PICK_AND_DROP = re.compile(
    r"(?<= )pick ?up (?P<block>(?:the |that |this )?(?:[a-z]+ )?(?:"
    rf"{OBJECTS})) (?:in|from) {SOME_ROOM}(?: ,)? (?:and |then |and then )"
    r"(?:drop|put|leave|place|set)"
    r" (?:it|that) (?:down )?(?=(?:in|into|at|to|inside) )"
)

#: ... or got, then put, tersely: "get chair put in yellow room", "grab the bag , take it to
#: red"
_GET_THEN_PUT = re.compile(
    r"(?<= )(?:get|grab|fetch) (?P<block>(?:the |that |this )?(?:[a-z]+ )?"
    rf"(?:{OBJECTS}))(?: ,| and| then| and then)? (?:put|take|bring|drop|place)"
    r"(?: it)? (?=(?:in|into|to|inside) )"
)

_DROP_OFF_AT = re.compile(
    r"(?<= )drop off (?P<block>the [a-z]+(?: [a-z]+)?) at (?=(?:the )?[a-z]+)"
)

#: an errand said again for another block or for the robot, by a follow-up that names only
#: it: "move the bag to red . the backpack as well", "put the chair in blue . same for the
#: bag", "basket to green . you too"
_ALSO = re.compile(
    rf"^(?P<errand>.*(?:\b(?:to|into|in|inside) (?P<room>{SOME_ROOM})|(?<= )here))"
    r" (?:\.|,|and) (?:(?:and|oh|ah|also) )*(?:(?:the )?same (?:for|with) |also )?"
    rf"(?P<who>(?:the )?(?:[a-z]+ )?(?:{OBJECTS})|you|u|yourself)"
    r"(?: (?:too|as well|also))?"
    # ("... . oh and the bag too , same room")
    r"(?:(?: ,)? (?:(?:in |to |into )?(?:the )?same (?:room|place)|same|there too))?$"
)

#: something to do "while you're there" that is no errand of the robot's ("have a look
#: around", "say hi", "tidy up a bit"): it asks for nothing the robot can do, so it goes
_WHILE_THERE = re.compile(
    r"(?: ,)?(?: and)?(?: also)? while (?:you're|you are) (?:there|at it|in there)(?: ,)?"
    r"(?P<doing> [^,.]*?)(?= ,| \.|$)"
)

#: a block named first, then what to do with "it": "chair , bring it here", "i want the
#: backpack , bring it here"
_NAMED_THEN_IT = re.compile(
    r"^ (?:(?:i want|i need|i'd like|get me|fetch me) )?"
    rf"(?P<block>(?:the |that |this |my )?(?:[a-z]+ )?(?:{OBJECTS})) ,"
    r" (?:please |just |can you |could you )?(?P<verb>bring|take|put|move|carry|fetch|get"
    r"|push|drag) it(?P<rest> [^,.]+)"
)

#: a block fetched, with nowhere said, before the robot goes on: "fetch the yellow chair and
#: then go to the red room" is the chair brought here, then the robot to the red room (read
#: as it is, the models take the chair along to the red room)
_FETCHED_THEN = re.compile(
    rf"(?<= )(?:fetch|bring) (?P<block>(?:the |that |this )(?:[a-z]+ )?(?:{OBJECTS}))"
    r"(?= (?:and then|then|, then|, and then) (?:go|head|walk) (?:to|into) )"
)

#: a second block put "there", the room the first went to: "put the basket in the magenta
#: room , and put the chair in there too"
_PUT_THERE_TOO = re.compile(
    rf"(?P<before>(?:in|into|to) (?:the )?(?P<color>{COLORS})(?: room)?)"
    r"(?P<between>(?: ,| \.)?(?: and| then| and then)?(?: also)?)"
    r" (?P<verb>put|leave|drop|place|bring|take|move|push|carry)"
    rf" (?P<block>(?:the |that |this )?(?:[a-z]+ )?(?:{OBJECTS}))"
    r" (?:in |into |in to )?there(?: (?:too|as well|also))?(?= ,| \.|$)"
)

#: "the chair's place is the blue room", "the basket's home is the green room": put it there
_OWN_PLACE = re.compile(
    rf"(?<= )(?P<block>the (?:[a-z]+ )?(?:{OBJECTS}))'s (?:place|home|spot|spot is|proper place)"
    r" is (?:in )?(?=the )"
)

#: where the robot and a block should be, said as one state with the robot first: "i want
#: you in the green room and the basket in the blue room". Both must hold at the end, so the
#: block is moved first and the robot goes last.
_YOU_AND_BLOCK = re.compile(
    rf"(?<= )go (?P<you>(?:in|to|into|inside) the [a-z]+ room)(?: ,)? (?:and|with) "
    rf"(?P<block>{A_BLOCK})(?: (?:sitting|standing|lying|placed|put|kept))?"
    r" (?P<where>(?:in|into|inside) the [a-z]+ room)(?= ,| \.|$)"
)

#: ... the block said first: "i want the basket in the blue room and you in the green room"
_BLOCK_AND_YOU_IN = re.compile(
    rf"(?:(?<= )(?:put|take|bring|move|place) |(?<=^ ))(?P<block>{A_BLOCK})"
    r" (?P<where>(?:in|into|to) (?:the )?[a-z]+ room)(?: ,(?: and| then)?| and)"
    r" (?:you|u|yourself|the robot|robot) (?P<you>(?:in|into|to) the [a-z]+ room)(?= ,| \.|$)"
)

#: the robot and a block in one room, said as one state: "you and the basket should both be
#: in the green room" (the block is taken there, and the robot stays)
_YOU_BOTH = re.compile(
    rf"(?<= )(?:you|u|the robot|robot) and (?P<block>{A_BLOCK}) (?:(?:should|must|need to"
    r"|have to|will|would|could|are to) )?(?:both )?(?:be|are|end up|were|to be"
    r"|(?:end|finish)(?: up)?(?: the (?:scene|day|shift|night))?)(?: both)?"
    r"(?: together)? (?P<where>(?:in|inside|at) the [a-z]+ room)(?= ,| \.|$)"
)

#: ... said with no verb, as a note: "robot and basket to green"
_YOU_AND_BLOCK_TO = re.compile(
    rf"^ (?:you|u|the robot|robot) and (?P<block>{A_BLOCK}) (?:both )?"
    rf"(?P<where>(?:to|into) {SOME_ROOM})(?= ,| \.|$)"
)

#: ... the block said first: "basket , robot both end up in blue room"
_BLOCK_AND_YOU_BOTH = re.compile(
    rf"(?<= )(?P<block>{A_BLOCK}) (?:,|and) (?:you|u|the robot|robot) (?:(?:should|must|need to"
    r"|have to|will|are to) )?(?:both )?(?:be|are|end up|go|were|to be)(?: both)?"
    r"(?: together)? (?P<where>(?:in|inside|at) (?:the )?[a-z]+ room)(?= ,| \.|$)"
)

#: a block put in the room "it" is in: "put the basket in the room it is already in" is the
#: room the basket is in (read against the world later)
_ITS_OWN_ROOM = re.compile(
    rf"(?P<head>(?:put|leave|keep|move|take|push|bring) the (?P<block>(?:[a-z]+ )?(?:{OBJECTS}))"
    r" (?:back )?(?:in|into|to) )the room (?:that )?it(?:'s| is| was) (?:already |currently "
    r"|now )?in\b"
)

#: a bare colour after a block moved, where the room would be: "mv chair yellow"
_BARE_COLOR_AFTER_BLOCK = re.compile(
    rf"^ (?P<verb>move|put|take|push|bring|carry) (?P<block>(?:the )?(?:{OBJECTS}))"
    rf" (?P<color>{COLORS})$"
)

#: a state noted with bare colours, as a list of who goes where: "chair green , you red",
#: "basket green , self red ." (the whole command, nothing else)
_NOTED_WHO = rf"(?:the )?(?:(?:{COLORS}) )?(?:{OBJECTS})|you|u|self|yourself|robot"

_NOTED_PLACE = re.compile(rf"(?<= )(?P<who>{_NOTED_WHO}) (?P<color>{COLORS})(?= |$)")

_NOTED_ITEM = rf"(?:{_NOTED_WHO}) (?:{COLORS})"

_NOTED_STATE = re.compile(rf"^ {_NOTED_ITEM}(?: (?:,|and|;|, and) {_NOTED_ITEM})+(?: \.)?$")

#: the robot in one room and a block in another, asked to hold at once: "go to yellow and
#: put the chair in green at the same time" (the block's errand first, so both hold at the
#: end)
_BOTH_AT_ONCE = re.compile(
    rf"^ (?:go|head|walk|move) (?P<you>(?:to|into|in) {SOME_ROOM})"
    r"(?: ,| \.)?(?: and)? (?P<errand>(?:put|leave|take|move|bring|place|push) "
    rf"{A_BLOCK} (?:in|into|to|inside) {SOME_ROOM})(?: ,| \.)?"
    r" (?:at the same time|at once|simultaneously|both at once|2 wishes at once)$"
)

#: a block the robot brings along where it goes: "go to red , and bring the chair with you"
_ALONG_WITH_YOU = re.compile(
    rf"(?<= )(?:go|get|head|walk|come|move) (?P<where>(?:to|into) {SOME_ROOM})"
    r"(?: ,)? (?:and )?(?:bring|take|taking|bringing|carry|carrying)"
    rf" (?P<block>{A_BLOCK}) (?:with you|along(?: with you)?)(?= ,| \.|$)"
)

#: ... or a block to be where the robot is to be with it: "i'd like the basket to end up in
#: the blue room with you" (put there, the robot there too)
_THERE_WITH_YOU = re.compile(
    rf"(?<= )(?:put|take|bring|move|push|carry|get) (?P<block>{A_BLOCK})"
    rf" (?:to end up |to go |to be |back )?(?P<where>(?:in|into|to) {SOME_ROOM}) with you"
    r"(?= ,| \.|$)"
)

#: a block had taken somewhere: "have the red basket sent to the blue room"
_HAVE_IT_SENT = re.compile(
    rf"(?<= )(?:have|get) (?P<block>{A_BLOCK}) (?:sent|taken|moved|brought|delivered|carried"
    r"|put|placed)(?= (?:to|into|in) )"
)

#: ... then the robot meeting it there: "take the bag to the yellow room , and then
#: rendezvous with it there", "..., and wait for it there"
_MEET_IT_THERE = re.compile(
    rf"(?<= )(?P<errand>(?:take|bring|move|carry|push|put|{phrase_alternation(lx.MOVING_VERBS)})"
    rf" {A_BLOCK} (?P<where>(?:to|into|in)"
    rf" {SOME_ROOM}))(?: ,)?(?: and)?(?: then)? (?:wait for it|meet it|meet up with it"
    r"|rendezvous with it|join it|catch up with it)(?: there| in that room)?(?= ,| \.|$)"
)

#: ... or the block taken where it goes, the robot with it: "take the basket into the blue
#: room and you ride along with it", "can the chair go to the blue room with you"
_WITH_IT_ALONG = re.compile(
    r"(?<= )(?:take|bring|move|carry|push|load|get|haul|wheel) (?P<block>"
    rf"{A_BLOCK}) (?P<where>(?:to|into) {SOME_ROOM})(?: ,)? (?:and )?(?:you )?"
    r"(?:(?:go|come|ride|travel|stay|walk)(?: along)? )?with it(?= ,| \.| \?|$)"
)

_GOES_WITH_YOU = re.compile(
    rf"(?<= )(?P<block>{A_BLOCK}) (?:go|come|travel|ride) (?P<where>(?:to|into) {SOME_ROOM})"
    r" with you(?= ,| \.| \?|$)"
)

#: the robot going to a room, then leaving a block "there" (or in that room again): both end
#: up in it ("go to the green room and put the basket there", "... and bring the chair there
#: too", "go to the red room . put the basket in the red room")
_GO_THEN_PUT_THERE = re.compile(
    rf"(?<= )(?:go|head|walk|move|proceed|{phrase_alternation(lx.GOING_VERBS)})"
    rf" (?P<where>(?:to|into|in) (?:the )?(?P<color>{COLORS})"
    r"(?: room)?)(?: ,| \.)? (?:and |then |and then |, then )?(?:also )?"
    r"(?:(?:i|we|you)(?:'ll| will) )?(?:put|leave|drop|place"
    r"|bring|move|push|carry|drag|shove|wheel"
    rf"|take|get) (?P<block>{A_BLOCK}) (?:(?:in )?there|(?:in|into|to|inside) (?:the )?"
    r"(?P=color)(?: room)?)(?: (?:too|to|as well|also))?(?= ,| \.| as a\b| for\b|$)"
)

#: a block let be somewhere is put there: "... and let the red basket settle there with you"
_LET_IT_BE_THERE = re.compile(
    rf"(?<= )let (?P<block>{A_BLOCK}) (?:settle|rest|sit|stay|be|stand)(?P<where> there"
    r"| in (?:the )?[a-z]+(?: room)?)(?: with you| too| as well)?(?= ,| \.|$)"
)


def _shape_of(said: str) -> str:
    """The block a courier's note names, without the room it was said to be in ("basket
    red" is the basket)."""
    words = said.split(" ")
    return " ".join(w for w in words if w not in lx.COLOR_NAMES) if len(words) > 1 else said


def _while_there(match: re.Match[str]) -> str:
    """What :data:`_WHILE_THERE` leaves: an errand said with "while you're at it" ("...
    while you're at it , put the chair in there too") joins the request; anything else the
    robot cannot do goes, and what names a place stays as typed."""
    doing = match.group("doing")
    if says_where(doing.split()):
        return match.group(0)
    if " at it" in match.group(0) and NAMES_A_BLOCK.search(doing):
        return f" and{doing}"
    return ""


def _put_there_too(match: re.Match[str]) -> str:
    """What :data:`_PUT_THERE_TOO` asks: the second block put in the room named."""
    return (
        f"{match.group('before')}{match.group('between')} {match.group('verb')}"
        f" {match.group('block')} in the {match.group('color')} room"
    )


def _also(match: re.Match[str]) -> str:
    """What :data:`_ALSO` asks: the block taken to the same room too, or the robot going
    there last."""
    errand, room, who = match.group("errand"), match.group("room") or "here", match.group("who")
    if room == "here":  # "bring the basket here . the chair too"
        return f"{errand} and {who} here" if NAMES_A_BLOCK.search(who) else match.group(0)
    if who in ("you", "u", "yourself"):
        return f"{errand} , then go to {room}"
    if not NAMES_A_BLOCK.search(errand):  # the robot's errand: the block's first
        return f" take {who} to {room} , then{errand}"
    return f"{errand} and {who} to {room}"


def _both_there(match: re.Match[str]) -> str:
    """The block taken where the robot and it are to be, then the robot going there too."""
    where = match.group("where")
    return f"take {match.group('block')} {where} , then go {where}"


def _block_then_you(match: re.Match[str]) -> str:
    """The block put where it is to be, then the robot going where it is to be."""
    return f"put {match.group('block')} {match.group('where')} , then go {match.group('you')}"


def _noted_place(match: re.Match[str]) -> str:
    """ "chair green" -> "chair to the green room"; "self red" -> "you to the red room"."""
    who = match.group("who")
    who = "you" if who in ("u", "self", "yourself", "robot") else who
    return f"{who} to the {match.group('color')} room"


def said_again_or_there(text: str) -> str:
    """``text`` with a block named before "it" ("chair , bring it here"), a block fetched with
    nowhere said before the robot goes on, what to do "while you're there", a second block
    put "there too" and an errand said again for another block ("... the backpack as well")
    read as plain errands."""
    text = _NAMED_THEN_IT.sub(lambda m: f" {m['verb']} {m['block']}{m['rest']}", text)
    text = _FETCHED_THEN.sub(lambda m: f"bring {m['block']} here", text)
    text = _WHILE_THERE.sub(_while_there, text)
    text = _PUT_THERE_TOO.sub(_put_there_too, text)
    return _ALSO.sub(_also, text)


def picked_and_dropped(text: str) -> str:
    """``text`` with a pick-up and a drop-off ("pickup : basket red , dropoff : green", "pick
    up the chair in red and drop it in blue", "get chair put in yellow room") read as
    taking or putting the block there."""
    text = _PICKUP.sub(
        lambda m: f" take the {_shape_of(m.group('block'))} to {m.group('room')}", text
    )
    text = _DROP_OFF_AT.sub(lambda m: f"take {m.group('block')} to ", text)
    text = _PICK_AND_DROP.sub(lambda m: f"put {m.group('block')} ", text)
    return _GET_THEN_PUT.sub(lambda m: f"put {m['block']} ", text)


def without_blocks_left_be(text: str) -> str:
    """``text`` without a block left as it is ("leave the chair where it is"), with what
    joined it to the rest ("leave it be | and go ...")."""
    left_be = _LEAVE_BE.sub("", text)
    left_be = _LEAVE_ALONE.sub(lambda m: _left_alone(m, left_be), left_be)
    if left_be == text:
        return text
    return re.sub(r"^ (?:,|and|but|then|\.)(?= )", "", left_be)


def with_the_robot(text: str) -> str:
    """``text`` with the robot and a block sent somewhere together ("you and the chair in
    the blue room", "take the basket with you to red", "meet it there") read as the block's
    errand, then the robot's goal; and a state noted block by block ("chair red , you
    green") read as errands."""
    text = _ALONG_WITH_YOU.sub(_both_there, _YOU_BOTH.sub(_both_there, text))
    text = _YOU_AND_BLOCK_TO.sub(_both_there, _THERE_WITH_YOU.sub(_both_there, text))
    text = _HAVE_IT_SENT.sub(lambda m: f"take {m.group('block')}", text)
    text = _MEET_IT_THERE.sub(lambda m: f"{m.group('errand')} , then go {m.group('where')}", text)
    text = _GOES_WITH_YOU.sub(_both_there, _WITH_IT_ALONG.sub(_both_there, text))
    text = _LET_IT_BE_THERE.sub(lambda m: f"put {m.group('block')}{m.group('where')}", text)
    text = _GO_THEN_PUT_THERE.sub(_both_there, _BLOCK_AND_YOU_BOTH.sub(_both_there, text))
    text = _BOTH_AT_ONCE.sub(lambda m: f" {m.group('errand')} , then go {m.group('you')}", text)
    text = _ITS_OWN_ROOM.sub(
        lambda m: f"{m.group('head')}the room the {m.group('block')} is in", text
    )
    if _NOTED_STATE.match(text):
        text = _NOTED_PLACE.sub(_noted_place, text)
    text = _BARE_COLOR_AFTER_BLOCK.sub(
        lambda m: f" {m.group('verb')} {m.group('block')} to the {m.group('color')} room", text
    )
    text = _BLOCK_AND_YOU_IN.sub(_block_then_you, _YOU_AND_BLOCK.sub(_block_then_you, text))
    return _OWN_PLACE.sub(lambda m: f"put {m.group('block')} in ", text)
