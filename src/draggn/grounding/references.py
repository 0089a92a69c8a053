"""Rooms named by what they look like or what is in them, resolved against the world.

"The room with the green floor" is the green room in any world, but "the room the basket is
in" is whichever room the basket stands in *now*: no model trained on sentences can know
that, and one taught it in one world ties "basket" to a colour. So before grounding, the
reader rewrites such phrases into the colour words the models know, using the current state,
and reports each rewrite like a spelling correction:

* looks: "the room with the/a X floor", "the room that has a X floor", "the room whose floor
  is X", "the X floored / painted / colored room", "the room colored X" -> "the X room";
* contents: "the room with the OBJ (in it)", "the room that has the OBJ", "the room where
  the OBJ is", "the room the OBJ is in", "(the) room of the OBJ", "(the) room where is the
  OBJ" -> "the C room", where C is the colour of the room
  the one block matching OBJ ("basket", "yellow chair", "object") stands in. A description
  that matches no block, or several, or a block between rooms, is left as it is (the
  Grounding Module or the model then says what is wrong);
* here: "bring / take / push the OBJ (over) here", "... to me", "bring me the OBJ" -> "... the
  OBJ to the C room", C the colour of the room the robot stands in now;
* this room: "this room", "the current room", "the room you are in", "the room where you
  are" -> "the C room", C the
  robot's room, in a command that names no colour (else a later room may be meant);
* where: "put the backpack where the basket is" -> "put the backpack to the C room", C as for
  contents;
* two blocks, one room: "take the bag and the chair to the blue room" (or "the bag and the
  chair need to go to the blue room") -> "take the bag to the blue room and the chair to the
  blue room", two goals for the segmenter;
* "move / take / push the C one" -> "... the C SHAPE", the one block of colour C;
* haste: "... room right now", "right away, go ..." -> "... room now", "now, go ...": "right"
  there is no direction (only where it cannot be one: after a room, or opening the command).
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from draggn.constants import Color
from draggn.errors import GroundingError
from draggn.grounding.mentions import named_block
from draggn.grounding.module import BlockDescription, resolve_block
from draggn.grounding.positions import room_named, sub_in_turn, the_one_room
from draggn.language.anchors import COLOR_WORDS, STEP_WORDS
from draggn.language.lexicon import (
    BLOCK_WORDS,
    CARRY,
    COLOR_NAMES,
    OBJECT_NAMES,
    OTHER_COLOR_WORDS,
    ROOM_NAMES,
    SHAPE_NAMES,
)
from draggn.language.normalize import phrase_alternation
from draggn.language.spelling import Correction
from draggn.world.objects import Block
from draggn.world.state import State

_COLOR = r"(?P<color>[a-z]+)"
_LOOKS = [
    re.compile(rf"\bthe room (?:with|that has) (?:the|a) {_COLOR} floor\b"),
    re.compile(rf"\bthe room whose floor is {_COLOR}\b"),
    re.compile(rf"\bthe {_COLOR} (?:floored|painted|colored|coloured) room\b"),
    re.compile(rf"\bthe room colou?red {_COLOR}\b"),
    re.compile(rf"\bthe room of (?:the )?(?:colou?r )?{_COLOR}\b(?! (?:room|1|one)\b)"),
    # as a translation says it: "the room which has magenta colour" ("which" and "colour"
    # are no words the models know, so only "the room has magenta" is left)
    re.compile(
        rf"\bthe room (?:which |that )?(?:has|having) (?:the |a )?{_COLOR}(?: colou?r)?(?=$| [,.])"
    ),
]
#: a block's own words: perhaps a colour, then a shape or object word ("yellow chair");
#: matched as words, so "the room with the basket then ..." does not take "basket then"
_BLOCK_WORDS = (
    rf"(?:(?:{'|'.join(sorted(COLOR_NAMES))}) )?"
    rf"(?:{'|'.join(sorted(w for w in {*SHAPE_NAMES, *OBJECT_NAMES} if ' ' not in w))})"
)
#: ... and not a floor's ("the room with the dog floor" names no block)
_OBJECT = rf"(?P<object>{_BLOCK_WORDS})\b(?! floor\b)"
#: a block as a command names it: a determiner, then its own words
_BLOCK = rf"(?:the|that|this) {_BLOCK_WORDS}"
#: ... or as a terse one does, perhaps without the determiner ("chair and basket to blue")
_SOME_BLOCK = rf"(?:(?:the|that|this) )?\b{_BLOCK_WORDS}"
_CONTENTS = [
    re.compile(rf"\bthe room (?:with|that has|has) the {_OBJECT} in it\b"),
    # ("the room which has the basket": "which" is no word the models know)
    re.compile(rf"\bthe room (?:with|that has|has) the {_OBJECT}\b"),
    re.compile(rf"\b(?:the )?room where (?:the )?{_OBJECT} is\b(?! not\b)"),
    re.compile(rf"\bthe room the {_OBJECT} is in\b"),
    # as people new to English say it, "the" perhaps left out: "go to room where is the
    # bag", "the room of the basket"
    re.compile(rf"\b(?:the )?room where is (?:the )?{_OBJECT}"),
    re.compile(rf"\b(?:the )?room of the {_OBJECT}"),
]


#: the robot sent to stand by a block, which is being in its room: "go to the red room and
#: wait next to the chair", "go stand by the basket" (a verb of staying, or of going with
#: nothing after it, not "go next to the chair and push it ..."; not "go to the yellow box",
#: which is a room where rooms are called boxes)
_AT_BLOCK = re.compile(
    r"\b(?:(?P<stay>wait|stand|stay|sit|park|hang out|hang around|linger|remain)"
    r"|(?P<go>go|come|head|walk|move|get)) (?:right )?(?:over )?"
    rf"(?:next to|beside|by|near|alongside|over by|close to) the {_OBJECT}"
    r"(?=$| \.|(?(stay)(?: ,| and| then)|(?!)))"
)


#: the one-word verbs that move a block ("push", "take", ...), as a regular alternation
_CARRY_VERB = "|".join(w for w, _ in CARRY if " " not in w)
#: verbs that bring a block to someone: the carrying ones, "get me the basket", and the ones
#: the models have no word for ("deliver the chair and the basket to the blue room")
_BRING_VERB = f"{_CARRY_VERB}|get|grab|deliver|fetch|haul|shift|send|transport|relocate|wheel"
#: a block brought "here" or to "me": to the room the robot stands in ("bring the basket
#: over here", "bring me the basket", "take the basket to me")
#: what may come between a block brought and "here": "bring it on back over here"
_HITHER = r"(?:come )?(?:on )?(?:right )?(?:back )?(?:over )?(?:to |in |into )?"
#: ... and the words for the robot's room after it ("here", "to me", "to where you are now")
_TO_THE_SPEAKER = (
    r"(?:here(?: to me| with (?:you|me|us))?|to me|for me"
    r"|(?:to )?(?:right )?where you are(?: standing)?(?: right)?(?: now)?)\b"
)
_HERE = [
    re.compile(rf"\b(?P<verb>{_BRING_VERB}) (?P<object>{_SOME_BLOCK}) {_HITHER}{_TO_THE_SPEAKER}"),
    # (not where a room follows: "bring me the basket to the red room" is to that room)
    # ... with the room it is in said after it, kept before "to": "bring me the backpack
    # from the green room" (read "... to the blue room from the green room", the models
    # took the green room for where it goes)
    re.compile(
        rf"\b(?P<verb>{_BRING_VERB}) (?:to )?me (?P<object>{_BLOCK}"
        r"(?: (?:from|out of) (?:the )?[a-z]+ room)?)\b"
        r"(?! (?:to|into|in|inside) the [a-z]+ room\b)"
    ),
    # ... or "here" before the block, as older English has it ("bring hither the basket")
    re.compile(rf"\b(?P<verb>{_BRING_VERB}) (?:over )?here (?P<object>{_BLOCK})\b"),
    # the command's first words: its verb was one the model has no word for ("fetch"), or
    # none was said ("green bag . here . now", "basket here pls")
    re.compile(
        rf"^(?P<verb>)(?P<object>{_SOME_BLOCK})(?: [,.])? (?:over )?(?:here|to me|for me)\b"
    ),
    # ... or "it", the block just got: "get the chair and bring it to me"
    re.compile(
        rf"\b(?:get|grab|take|find|bring|collect) (?P<object>{_SOME_BLOCK})"
        r"(?: (?:from|in|out of) the [a-z]+ room)?"
        r"(?: ,| and| then| and then)? "
        rf"(?:(?P<verb>bring|take|carry)(?: it)? (?:{_HITHER}{_TO_THE_SPEAKER}|back"
        r"(?P<with_you> with you)?(?= ,| \.|$))"
        # ... or brought back by the robot coming back with it: "... and come back with it"
        r"|(?P<along>(?:come|get) (?:right )?back (?:here )?with it)\b)"
    ),
    # ... or brought, no room said at all: "bring the basket" (to whoever asks)
    re.compile(rf"^(?P<verb>bring) (?P<object>{_BLOCK})$"),
]
#: "it" brought here with no block named before it: in a world of one block, that block
#: ("bring it to me"); read only there (with more, "it" names none of them)
_IT_HERE = re.compile(
    rf"^(?P<verb>{_BRING_VERB}) (?P<object>it)(?: (?:and|then|,|and then) (?:bring|carry|take)"
    rf" it)? {_HITHER}{_TO_THE_SPEAKER}"
    r"(?= ,| \.|$| now| please| right now| asap)"
)
#: two blocks sent to one room: "take the bag and the chair to the blue room", "bring the
#: basket and the bag here"
_TWO_BLOCKS = re.compile(
    rf"(?:\b(?P<verb>{_BRING_VERB}) |^)(?P<first>{_SOME_BLOCK}) and (?P<second>{_SOME_BLOCK}) "
    # with a verb first, a second may put them there ("take the basket and the bag and put
    # them in ...", "take the bag and the backpack . put them both in red"); with none, a
    # few words may say that they go ("... both need to go to")
    r"(?(verb)(?:(?:and|\.|,) (?P<then>put|place|move|take|bring|push|drop|leave|set) "
    r"(?:(?:them|both|all) )*)?"
    r"|(?:[a-z']+ ){0,3}?)(?:(?:both|together) )?"
    r"(?P<room>(?:to|into|in|inside) (?:the )?[a-z]+ room|(?:come )?(?:over )?here|to me|for me)\b"
)
#: a second block added after the first's errand, its room left unsaid: "bring the yellow
#: chair here , and the basket too" (the same room; "bring me the bag and the basket here"
#: is read "bring the bag to the C room and the basket here" by then)
_AND_THAT_TOO = re.compile(
    rf"\b(?P<errand>(?:{_BRING_VERB}|put|place|move|push) {_BLOCK} (?P<into>to|into|in) the"
    r" (?P<color>[a-z]+) room)(?: ,)? and (?:also )?"
    rf"(?P<second>{_BLOCK})(?: (?:too|as well|also|here|over here))?(?= ,| \.|$)"
)
#: the robot's own room, named as such: "bring the chair to this room", "the current room",
#: "to spawn" (a game's word for where it started, which is where it is)
_THIS_ROOM = re.compile(
    r"\b(?:this|the current) room\b|(?:(?<=to )|(?<=into )|(?<=in ))your (?:own )?room\b"
    r"|\b(?:the|whichever|whatever) room (?:you are|you're)(?: standing| now)? in\b"
    r"|\bthe room (?:where you are|where you're standing)\b"
    # ... and by the robot in it: "the room of the robot", "the room that contains the robot"
    r"|\bthe (?:room of (?:the robot|you)|robot's room|room (?:that|which) (?:currently |now )?"
    r"(?:contains|has|holds) (?:the robot|you))\b"
    r"|(?<=to )(?:the |your )?(?:re)?spawn(?: point| room)?\b"
)
#: a place named by a block without the word "room": "put the backpack where the basket is"
_WHERE = re.compile(
    r"(?<!\broom )\bwhere (?:(?:the|that|this) )?(?:(?:little|small|big|large|tiny|wee|old) )?"
    rf"(?P<object>{_BLOCK_WORDS}) is(?: (?:now|sitting|lying|standing|kept|located))?\b"
)


#: a room named by the block in it, in words a model may lack ("wherever", "same"), so read
#: from every word the user typed: "go to wherever the basket is", "whichever room the
#: backpack is in", "the same room as the chair", "the room containing the bag"
_HOLDING = [
    re.compile(rf"\bwherever the {_OBJECT} (?:is|sits)(?: (?:now|located|sitting|kept))?\b"),
    re.compile(
        rf"\b(?:whichever|whatever|which) room the {_OBJECT} is"
        r"(?: (?:now|located|sitting|kept))? (?:in|inside)\b"
    ),
    re.compile(rf"\bthe same room as the {_OBJECT}(?: is(?: in)?)?(?= |$)"),
    re.compile(rf"\bthe room (?:containing|holding|housing) the {_OBJECT}\b"),
    re.compile(
        rf"\b(?:whichever|whatever) room (?:has|holds|contains|that has|with) the {_OBJECT}"
        r"(?: in it)?\b"
    ),
    re.compile(rf"\bthe room where is the {_OBJECT}\b"),  # as the word order of many tongues
]
#: a block taken to another block: "bring the basket to the chair", "put the backpack next to
#: the bag" (to the room the other stands in)
_TO_ANOTHER_BLOCK = re.compile(
    rf"\b(?P<verb>{_BRING_VERB}|put|place|move|push|shove|set) (?P<moved>{_BLOCK}) (?:over )?"
    r"(?P<to>to|next to|beside|by|near|alongside|up against|against|over by|in with|in beside) "
    rf"(?P<object>{_BLOCK})(?= ,| \.| and| then|$)"
)
#: ... said after the room it goes to: "put the backpack in the red room next to the basket"
#: (the room says it all where the other block stands in it)
_BESIDE_IN_THE_ROOM = re.compile(
    r"(?P<room>\b(?:in|into|to|inside) the (?P<color>[a-z]+) room)(?: ,)? (?:right )?"
    rf"(?P<beside>(?:next to|beside|by|near|alongside) (?P<object>{_BLOCK}))(?= ,| \.| and| then|$)"
)
#: the rooms a block is not in, and perhaps not the robot's either: "the room where the basket
#: is not , and that isn't this one either", "the room the basket isn't in"
_NOT_WHERE = re.compile(
    rf"\bthe (?:room|1|one) (?:(?:where|that) )?the {_OBJECT} (?:is not|isn't)(?: in)?"
    r"(?P<you>(?: ,)? (?:and|but) (?:that |which )?(?:isn't|is not|not) (?:this (?:1|one|room)"
    r"|yours?|your room|the (?:1|one|room) you're in)(?: either)?|(?: ,)? and (?:where )?you "
    r"(?:aren't|are not|are n't)(?: in)?(?: either)?)?"
)
#: a room no block stands in: "the empty room", "the only room with no objects", "the other
#: room with nothing in it" (other than the robot's), "the room without any block"
_EMPTY = re.compile(
    r"\bthe (?:only |one )?(?P<other>other )?(?:empty room"
    r"|room (?:with|that has|that's got) (?:no (?:objects?|blocks?|things?|stuff|items?)"
    r"|nothing)(?: in it| inside)?|room that is empty|room that's empty"
    r"|room without (?:any )?(?:objects?|blocks?|things?|stuff|items?)(?: in it)?)\b"
)
#: a room by the colour of the block: "the room that's the same colour as it", "its own
#: colour room", "the room of the same colour as the chair", "the room that matches the
#: chair", "the room that matches its colour", "the room that's the colour of the chair"
_SAME_COLOR = re.compile(
    r"\b(?:the room (?:(?:that's|that is|which is|that has|which has|of|with|in|having) )?"
    rf"the same colou?r as (?:it|(?P<object>{_BLOCK}))"
    r"|the room (?:that |which )?(?:matches|matching) (?:its colou?r|the colou?r of "
    rf"(?:it|(?P<of_object>{_BLOCK}))|it|(?P<matched>{_BLOCK}))"
    rf"|the room (?:(?:that's|that is|which is) )?the colou?r of (?:it|(?P<coloured>{_BLOCK}))"
    rf"|the room whose colou?r matches (?:it|(?P<whose>{_BLOCK}))"
    r"|its (?:own |matching )?colou?r(?:ed)? room|the room of (?:its (?:own )?|the same )"
    r"colou?r(?! as))\b"
)
_SAME_COLOR_BLOCKS = ("object", "of_object", "matched", "coloured", "whose")
#: a block by the colour of a room: "the block whose colour matches the blue room", "the
#: object that's the same colour as the green room"
_OF_ROOMS_COLOR = re.compile(
    r"\bthe (?:block|object|thing|item|1|one) (?:whose colou?r matches|(?:(?:that's|that is"
    r"|which is|of) )?the same colou?r as|that matches|matching) (?:the colou?r of )?"
    r"(?:the (?P<color>[a-z]+) room|(?P<yours>the room you're in|the room you are in|your room))\b"
)
#: a question about where a block is, then "go there": "where's the basket ? go to that
#: room" goes to the basket's room
_ASKED_WHERE = re.compile(
    rf"\b(?:where is|where's|wheres|where) the {_OBJECT} (?:\.|,) (?P<verb>(?:then |so |ok )?"
    r"(?:go|head|walk|move|run|get))(?: to| into| over to)? (?:that room|there|that 1|it)\b"
)
#: a block named by the room it stands in: "the thing in the green room", "the object
#: that's in the magenta room"
#: the verbs after which "the block in the green room", with nothing after, puts it there
_PUTTING = frozenset({"put", "place", "drop", "leave", "set"})
_IN_THE_ROOM = re.compile(
    r"\b(?:the (?:thing|object|item|block|one|1|stuff)(?: that's| that is| which is| sitting"
    r"| lying| located| standing)? (?:in|from)|whatever(?: block| object| thing)? (?:is|sits) in)"
    # ("the thing in magenta room": a learner's, with no article before the room)
    rf" (?:the )?(?P<color>{phrase_alternation(COLOR_NAMES)}) room\b"
)

#: a block named by its shape and the room it stands in, then sent on: "move the basket in
#: the red room to the blue room" (not "put the basket in the red room": the goal)
_ONE_WORD_SHAPES = phrase_alternation(w for w in SHAPE_NAMES if " " not in w)
_SHAPE_IN_THE_ROOM = re.compile(
    rf"\bthe (?P<shape>{_ONE_WORD_SHAPES})"
    r"(?: that's| that is| which is| sitting| lying| located| standing)? in"
    rf" the (?P<color>{phrase_alternation(COLOR_NAMES)}) room(?= (?:to|into|over|back|across)\b)"
)


#: ... named first, where it stands, then the errand: "backpack currently in green rm , pls
#: move to magenta rm" (a handover's order) is "move the backpack in the green room to ..."
_BLOCK_THEN_ERRAND = re.compile(
    rf"(?:^|(?<=, )|(?<=\. ))(?:the )?(?P<shape>{_ONE_WORD_SHAPES})"
    r"(?: is)?(?: currently| now| presently| still)?(?: sitting| located| standing)? in (?:the )?"
    rf"(?P<color>{phrase_alternation(COLOR_NAMES)}) room , (?P<verb>move|take|bring|put|carry|send"
    r"|shift|push)(?: it)? (?P<to>to|into)(?= )"
)


#: a block called "the blue one" by the verb that moves it ("move the blue one to ..."); the
#: reader has made "one" the number 1 by then, as for every count
_COLOR_ONE = re.compile(
    rf"\b(?P<verb>{_CARRY_VERB}) (?P<det>the|that|this) "
    r"(?P<color>[a-z]+) (?:one|1)\b"
    rf"(?! (?:{'|'.join(sorted(STEP_WORDS))})\b)"
)


#: "right now" / "right away" where "right" cannot be a direction
_RIGHT_NOW = re.compile(
    rf"(?P<before>\b(?:{phrase_alternation(ROOM_NAMES)}) |^)(?P<haste>right (?:now|away))\b"
)


def resolve_references(tokens: Sequence[str], state: State) -> tuple[list[str], list[Correction]]:
    """``tokens`` with rooms named by looks or contents rewritten as "the C room"."""
    text = " ".join(tokens)
    rewrites: list[Correction] = []
    for pattern in _LOOKS:
        text = pattern.sub(lambda m: _by_looks(m, rewrites), text)
    for pattern in _CONTENTS:
        text = pattern.sub(lambda m: _by_contents(m, state, rewrites), text)
    text = _WHERE.sub(lambda m: _to_where(m, state, rewrites), text)
    for pattern in _HERE:
        text = pattern.sub(lambda m: _to_here(m, state, rewrites), text)
    if len(state.blocks) == 1:
        text = _IT_HERE.sub(lambda m: _to_here(m, state, rewrites), text)
    text = _TWO_BLOCKS.sub(lambda m: _each_to_the_room(m, state, rewrites), text)
    text = _AND_THAT_TOO.sub(
        lambda m: _rewrite(
            m,
            f"{m['errand']} and {m['second']} {m['into']} the {m['color']} room",
            rewrites,
        ),
        text,
    )
    text = _COLOR_ONE.sub(lambda m: _by_color_one(m, state, rewrites), text)
    text = _RIGHT_NOW.sub(lambda m: _now(m, rewrites), text)  # after "this room" is named
    return (text.split(" ") if text else []), rewrites


def resolve_holding(words: Sequence[str], state: State) -> tuple[list[str], list[Correction]]:
    """``words`` with rooms named by the block they hold and blocks named by the room they
    stand in rewritten: "wherever the basket is" -> "the red room", "the thing in the green
    room" -> "the blue backpack". Read from every word of the command (see
    :data:`_HOLDING`); a description that fits no one block is left as typed."""
    text = " ".join(words)
    rewrites: list[Correction] = []
    for pattern in _HOLDING:
        text = pattern.sub(lambda m: _by_contents(m, state, rewrites), text)
    text = _BLOCK_THEN_ERRAND.sub(
        lambda m: _rewrite(
            m, f"{m['verb']} the {m['shape']} in the {m['color']} room {m['to']}", rewrites
        ),
        text,
    )
    text = _IN_THE_ROOM.sub(lambda m: _by_its_room(m, state, rewrites), text)
    text = _SHAPE_IN_THE_ROOM.sub(lambda m: _by_its_room(m, state, rewrites), text)
    text = _NAMED_THEN_WHERE.sub(r"\g<room>", text)
    text = sub_in_turn(
        _WHERE_IT_WAS, text, lambda m, t: _as_it_was(m, t[: m.start()], state, rewrites)
    )
    text = _WHERE_IT_LEFT.sub(
        lambda m: _as_it_was(m, m.group("named"), state, rewrites, into=""), text
    )
    text = _WHERE_YOU_WERE.sub(lambda m: _as_you_were(m, text, state, rewrites), text)
    text = _by_antecedent(text, state, rewrites)
    text = _SWAP.sub(lambda m: _swapped(m, state, rewrites), text)
    text = _SWAP_AFTER.sub(lambda m: _swapped(m, state, rewrites), text)
    text = sub_in_turn(_ONE_OF_THOSE, text, lambda m, t: _one_said(m, t, state, rewrites))
    text = _ASKED_WHERE.sub(lambda m: _by_contents(m, state, rewrites), text)
    text = _EMPTY.sub(lambda m: _by_emptiness(m, state, rewrites), text)
    text = _NOT_WHERE.sub(lambda m: _where_it_is_not(m, state, rewrites), text)
    text = _TO_ANOTHER_BLOCK.sub(lambda m: _to_another_block(m, state, rewrites), text)
    text = _BESIDE_IN_THE_ROOM.sub(lambda m: _beside_in_its_room(m, state, rewrites), text)
    text = _AT_BLOCK.sub(lambda m: _at_block(m, state, rewrites), text)
    text = _SAME_COLOR.sub(lambda m: _by_blocks_color(m, text, state, rewrites), text)
    text = _OF_ROOMS_COLOR.sub(lambda m: _by_rooms_color(m, state, rewrites), text)
    return (text.split(" ") if text else []), rewrites


#: where a block was when the command began: "put it back where it was", "bring it back
#: where you found it", "carry it back to the room it started in", "its original room"
_WHERE_IT_WAS = re.compile(
    r"\b(?:back )?(?:to )?(?:where (?:it was|it is now|you found it|it came from|it started"
    r"|it used to be|you got it|you picked it up)|the room (?:it|where it) (?:started|was|came"
    r" from|began|used to be)(?: in)?|the room where (?:you picked it up|you found it|it was"
    r"|it started)|its (?:original|old|starting|first|former) (?:room|place|spot))(?= |$)"
)
#: ... said after the room named, which it only tells of: "brings it back to the blue room
#: where it started"
_NAMED_THEN_WHERE = re.compile(
    rf"(?P<room>\b(?:{phrase_alternation(COLOR_NAMES)}) room)(?: ,)? (?:where|that) (?:it|you)"
    r" (?:started|began|came from|started from)(?: (?:in|from))?(?= |$)"
)
#: where a block named in the phrase was when the command began: "the room the backpack
#: just left"
_WHERE_IT_LEFT = re.compile(
    rf"\bthe room (?P<named>the (?:[a-z]+ )?{_OBJECT}) (?:just )?(?:left|came from|was in"
    r"|started in)(?= |$)"
)
#: where the robot was when the command began: "then the room you just left", "go back to
#: where you were"
_WHERE_YOU_WERE = re.compile(
    r"\b(?:back )?(?:to )?(?:where you (?:were|started|began|came from)|the room you (?:just )?"
    r"(?:left|came from|started in|were in|began in))(?= |$)"
)


#: a room named by the block "it" stands for, said before: "there's a chair somewhere , go
#: to whatever room it's in", "find the bag and go to its room"
_ITS_ROOM = re.compile(
    r"\b(?:(?:the|whichever|whatever|which) room (?:it is|it's|it sits)(?: (?:now|located"
    r"|sitting|kept))? (?:in|inside)|its room|wherever it is)(?= |$)"
)


#: two blocks that trade rooms: "swap the chair and the basket", "switch the bag with the
#: backpack", "exchange the places of the chair and the bag"
_SWAP = re.compile(
    r"\b(?:swap|switch|exchange|trade|interchange)(?: (?:the )?(?:places|positions|rooms|spots)"
    rf" of)? (?P<first>{_SOME_BLOCK}) (?:and|with|for) (?P<second>{_SOME_BLOCK})"
    r"(?: (?:around|round|over|places|positions|rooms))?(?= |$)"
)
#: ... said of the two, verb after: "chair , basket swap rooms", "the bag and the backpack
#: trade places"
_SWAP_AFTER = re.compile(
    rf"\b(?P<first>{_SOME_BLOCK}) (?:,|and) (?P<second>{_SOME_BLOCK}) (?:swap|switch|exchange"
    r"|trade|interchange) (?:places|positions|rooms|spots)(?= |$)"
)


def _swapped(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """ "swap the chair and the basket" -> "take the chair to the C room and the basket to
    the D room": each to the room the other stands in now; as typed where either block is not
    one block in a room its colour names alone."""
    first, second = match.group("first"), match.group("second")
    here, there = (room_of_block(block.split(" "), state) for block in (first, second))
    if here is None or there is None or here == there:
        return match.group(0)
    read_as = f"take {first} to the {there.value} room and {second} to the {here.value} room"
    return _rewrite(match, read_as, rewrites)


#: a room named earlier in the command by its place in the list: "then go back to the
#: first of those two", "the former", "back to the second one"
_ONE_OF_THOSE = re.compile(
    r"\b(?:the )?(?:(?P<nth>first|second|last|latter|former)(?: (?:one|1|room))? of (?:those"
    r"|these|them|the|both)(?: (?:two|2|three|3))?(?: rooms?)?|(?P<said>former|latter)"
    r"|(?<=back to the )(?P<back>first|second|last)(?: (?:one|1|room))?)(?= |$)"
)
_NTH_SAID = {"first": 0, "former": 0, "second": 1, "last": -1, "latter": -1}


def _one_said(match: re.Match[str], text: str, state: State, rewrites: list[Correction]) -> str:
    """ "the first of those two" -> the room of the colour named first before it (each room
    counted once, in the order named); as typed where too few are named."""
    named = re.findall(rf"\b({'|'.join(sorted(COLOR_NAMES))}) room\b", text[: match.start()])
    colors = list(dict.fromkeys(color for word in named for color in COLOR_NAMES[word]))
    nth = _NTH_SAID[match.group("nth") or match.group("said") or match.group("back")]
    if len(colors) < 2 or not -len(colors) <= nth < len(colors):
        return match.group(0)
    color = colors[nth]
    if not state.layout.color_names_one_room(color):
        return match.group(0)
    return _rewrite(match, f"the {color.value} room", rewrites)


#: what ends the clause that only brought a block up ("there's a chair somewhere ,")
_CLAUSE_ENDS = frozenset({",", ".", "and", "then", "so"})
#: verbs that move a block: a clause with one asks for something of its own
_MOVING = frozenset(_BRING_VERB.split("|"))


def _by_antecedent(text: str, state: State, rewrites: list[Correction]) -> str:
    """ "the room it's in" -> "the C room", C the room of the one block the words before
    describe; the clause that only brought the block up goes with it ("there's a chair
    somewhere , go to whatever room it's in" is "go to the yellow room"). Left as typed
    where those words name a room (the block may be on its way there: "take the chair to
    the red room and stay in the room it's in") or no one block."""
    match = _ITS_ROOM.search(text)
    if match is None:
        return text
    words = text[: match.start()].split()
    if any(word in ROOM_NAMES or word in COLOR_NAMES for word in words):
        return text
    color = room_of_block(words, state)
    if color is None:
        return text
    ends = [i for i, word in enumerate(words) if word in _CLAUSE_ENDS]
    intro = words[: ends[-1] + 1] if ends else []
    if not intro or _MOVING.intersection(intro):
        intro = []
    rewrites.append(Correction(" ".join([*intro, match.group(0)]), f"the {color.value} room"))
    kept = " ".join(words[len(intro) :])
    return f"{kept} the {color.value} room{text[match.end() :]}".strip()


def _as_it_was(
    match: re.Match[str], named: str, state: State, rewrites: list[Correction], into: str = "into "
) -> str:
    """ "back where it was" -> "into the C room", C the room the one block ``named``
    describes (the words before the match, or the world's only block) stands in as the
    command begins."""
    color = room_of_block(named.split(" "), state)
    if color is None:
        return match.group(0)
    return _rewrite(match, f"{into}the {color.value} room", rewrites)


def _as_you_were(match: re.Match[str], text: str, state: State, rewrites: list[Correction]) -> str:
    """ "the room you just left" -> "to the C room", the robot's room as the command begins
    (the one it left when the command's first goal took it away). Left as typed where it
    ends a return after movements alone ("go up 2 , then go back to where you started"):
    that is the start cell, not the room, and :mod:`draggn.grounding.returns` walks back."""
    from draggn.grounding.returns import split_return  # it reads the robot's room from here

    color = robots_room_color(state)
    before = text[: match.start()].split(" ")
    ends_a_return = (
        not text[match.end() :].strip(" .,!?")
        and not COLOR_WORDS.intersection(before)
        and split_return(text.split(" "), state) is not None
    )
    if color is None or ends_a_return:
        return match.group(0)
    return _rewrite(match, f"to the {color.value} room", rewrites)


def _by_blocks_color(
    match: re.Match[str], text: str, state: State, rewrites: list[Correction]
) -> str:
    """ "the room that's the same colour as it" -> the room of the colour of the one block
    the command names (by the words before the match, or the world's only block); left as
    typed where no one room has that colour."""
    said = next((match.group(g) for g in _SAME_COLOR_BLOCKS if match.group(g)), None)
    named = said or text[: match.start()]
    block = named_block(named.split(" "), state)
    if block is None:
        return match.group(0)
    return the_one_room(match, state.layout.rooms_with_color(block.color), state.layout, rewrites)


def _by_rooms_color(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """ "the block whose colour matches the blue room" -> "the blue backpack", the one block
    of that room's colour; left as typed where none or several are."""
    if match.group("yours"):
        color = robots_room_color(state)
    else:
        room = room_named(match.group("color"), state.layout)
        color = None if room is None else room.color
    blocks = [b for b in state.blocks if color is not None and b.color == color]
    if len(blocks) != 1:
        return match.group(0)
    return _rewrite(match, f"the {blocks[0].describe()}", rewrites)


def _to_another_block(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """ "bring the basket to the chair" -> "... to the yellow room", the other block's room;
    as typed where either block is not one block of the world, or they are one."""
    moved = named_block(match.group("moved").split(" "), state)
    other = named_block(match.group("object").split(" "), state)
    if moved is None or other is None or moved == other:
        return match.group(0)
    room = state.layout.room_at(other.x, other.y)
    if room is None or not state.layout.color_names_one_room(room.color):
        return match.group(0)
    said = f"{match.group('to')} {match.group('object')}"
    rewrites.append(Correction(said, f"to the {room.color.value} room"))
    return f"{match.group('verb')} {match.group('moved')} to the {room.color.value} room"


def _beside_in_its_room(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """ "in the red room next to the basket" -> "in the red room", where the basket stands in
    the red room; as typed where it stands elsewhere (which of the two is meant?)."""
    color = room_of_block(match.group("object").split(" "), state)
    if color is None or color.value != match.group("color"):
        return match.group(0)
    return _rewrite(match, match.group("room"), rewrites)


def beside_elsewhere_problem(words: Sequence[str], state: State) -> str | None:
    """Why "put the bag in the yellow room next to the backpack" is not done where the
    backpack stands in another room: which of the two places is meant is a guess."""
    for match in _BESIDE_IN_THE_ROOM.finditer(" ".join(words)):
        color = room_of_block(match.group("object").split(" "), state)
        if color is not None and color.value != match.group("color"):
            return (
                f"not sure where: {match.group('object')} is in the {color.value} room, "
                f"not the {match.group('color')} room (say one room, e.g. '{match.group('room')}')"
            )
    return None


def _where_it_is_not(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """The one room the block named is not in (nor the robot, where that is said too);
    left as typed where none or several are."""
    block = named_block(match.group("object").split(" "), state)
    if block is None:
        return match.group(0)
    out = {state.layout.room_at(block.x, block.y)}
    if match.group("you"):
        out.add(state.layout.room_at(state.agent.x, state.agent.y))
    rooms = [room for room in state.layout.rooms if room not in out]
    return the_one_room(match, rooms, state.layout, rewrites)


def _by_emptiness(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """ "the only room with no objects" -> the one room no block stands in ("the other ..."
    : besides the robot's); left as typed where none or several are empty."""
    held = {state.layout.room_at(block.x, block.y) for block in state.blocks}
    rooms = [room for room in state.layout.rooms if room not in held]
    if match.group("other"):
        here = state.layout.room_at(state.agent.x, state.agent.y)
        rooms = [room for room in rooms if room != here]
    return the_one_room(match, rooms, state.layout, rewrites)


def blocks_in(color_word: str, state: State) -> list[Block] | None:
    """The blocks standing in the one room ``color_word`` names in ``state``; ``None`` if
    it names no room or several ("pink" where a red and a magenta room are)."""
    room = room_named(color_word, state.layout)
    if room is None:
        return None
    return [block for block in state.blocks if state.layout.room_at(block.x, block.y) == room]


def _by_its_room(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """ "the thing in the green room" -> "the blue backpack", the one block in that room;
    not where the room is where the verb before puts the block ("put the block in the green
    room", nothing after it: the room is the goal)."""
    if _puts_it_there(match):
        return match.group(0)
    inside = _blocks_fitting(match, state)
    if inside is None or len(inside) != 1:
        return match.group(0)
    (block,) = inside
    return _rewrite(match, f"the {block.describe()}", rewrites)


def _blocks_fitting(match: re.Match[str], state: State) -> list[Block] | None:
    """The blocks in the room ``match`` names (of the shape it names, if it names one);
    ``None`` where it names no one room."""
    inside = blocks_in(match.group("color"), state)
    shape = match.groupdict().get("shape")
    if inside is None or shape is None:
        return inside
    return [block for block in inside if block.shape in SHAPE_NAMES[shape]]


def _puts_it_there(match: re.Match[str]) -> bool:
    """Whether the room of "the block in the green room" is where the verb before puts the
    block, with nothing after it ("put the block in the green room"), not where it stands."""
    before, after = match.string[: match.start()].split(), match.string[match.end() :].split()
    ends = not after or after[0] in (",", ".", "and", "then")  # "... and stay there"
    return bool(before) and before[-1] in _PUTTING and ends


#: a room described by a clause ("the room that rhymes with seen", "the room of envy"):
#: what is left of one once every description this reader resolves is a colour
_ROOM_CLAUSE = re.compile(r"\bthe (?:room|1|one) (?:that|which|whose|where|of)\b[^,.]*")


def unresolved_room_clauses(tokens: Sequence[str]) -> tuple[str, ...]:
    """The rooms of ``tokens`` (a command as the model reads it, references resolved)
    described by a clause that names no colour: no description this reader knows made a
    colour of it ("the room that rhymes with seen" is "the room that with" to the model),
    so whichever room the model picked would be a guess."""
    return tuple(
        match.group(0).strip()
        for match in _ROOM_CLAUSE.finditer(" ".join(tokens))
        if not any(word in COLOR_NAMES for word in match.group(0).split())
    )


def absent_blocks(words: Sequence[str], state: State) -> tuple[str, ...]:
    """Blocks named by a room no block stands in ("move the object in the green room to
    red" where the green room is empty): what the command names is not here, so the robot
    refuses rather than move the block that is. Not the room a block is put in ("put the
    object in the green room")."""
    matches = _IN_THE_ROOM.finditer(" ".join(words))
    return tuple(
        match.group(0).removeprefix("the ")
        for match in matches
        if blocks_in(match.group("color"), state) == [] and not _puts_it_there(match)
    )


def misplaced_block_problem(words: Sequence[str], state: State) -> str | None:
    """Why a block named by its shape and a room no block of that shape stands in ("move
    the basket in the green room to blue", the basket being in the red room) is not moved:
    the command describes a block this world does not have, and moving the basket there is
    would be a guess at which word was wrong. A shape no block here has is the readers' of
    blocks the world lacks ("there is no chair here")."""
    for match in _SHAPE_IN_THE_ROOM.finditer(" ".join(words)):
        shapes = SHAPE_NAMES[match.group("shape")]
        if _blocks_fitting(match, state) != [] or not any(b.shape in shapes for b in state.blocks):
            continue
        shape, color = match.group("shape"), match.group("color")
        return (
            f"cannot do: there is no {shape} in the {color} room here; "
            f"{_where_blocks_are(state)}: say which block to move"
        )
    return None


#: a block called by a colour no Cleanup World block has: "bring me the black bag"
_OTHER_COLORED_BLOCK = re.compile(
    rf"\b(?P<color>{phrase_alternation(OTHER_COLOR_WORDS)})"
    rf" (?P<shape>{phrase_alternation(SHAPE_NAMES)}|{phrase_alternation(OBJECT_NAMES)})\b"
)


def other_colored_block_problem(words: Sequence[str], state: State) -> str | None:
    """Why a block called by a colour no block can have ("the black bag", "a white chair")
    is not moved: the model never read the colour, and would move the bag there is."""
    match = _OTHER_COLORED_BLOCK.search(" ".join(words))
    if match is None:
        return None
    return (
        f"cannot do: there is no {match.group('color')} {match.group('shape')} here; "
        f"{_where_blocks_are(state)}: say which block to move"
    )


def _where_blocks_are(state: State) -> str:
    """ "the only block is a red basket, in the red room" """
    said = []
    for block in state.blocks:
        room = state.layout.room_at(*block.cell)
        where = f", in the {room.color.value} room" if room is not None else ""
        said.append(f"a {block.describe()}{where}")
    if len(said) == 1:
        return f"the only block is {said[0]}"
    return "the blocks are " + "; ".join(said)


#: two blocks named with "and": "the chair and the table", "bag and backpack"
_AND_BLOCKS = re.compile(
    rf"\b(?P<first>{_SOME_BLOCK})(?: (?:to|into|in|inside) the [a-z]+ room)? and"
    rf" (?P<second>{_SOME_BLOCK})\b"
)


def doubled_blocks(words: Sequence[str], state: State) -> tuple[str, ...]:
    """The second of two blocks named with "and" (each perhaps sent to its room already:
    "the chair to the blue room and the table to the blue room") where both descriptions fit
    the same one block ("move the chair and the table to blue" where the chair is the only
    block): the world lacks the second, so the robot refuses rather than move the one it
    has."""
    found = []
    for match in _AND_BLOCKS.finditer(" ".join(words)):
        first, second = (
            named_block(match.group(name).split(" "), state) for name in ("first", "second")
        )
        if first is None or second is None:
            continue
        named = match.group("second").split(" ")[-1]
        if first == second and named != match.group("first").split(" ")[-1]:
            found.append(named)
    return tuple(found)


def _now(match: re.Match[str], rewrites: list[Correction]) -> str:
    """ "room right now" -> "room now": haste, not a direction."""
    rewrites.append(Correction(match.group("haste"), "now"))
    return f"{match.group('before')}now"


def _to_here(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """ "bring the basket here" -> "bring the basket to the C room", C the robot's room."""
    color = robots_room_color(state)
    if color is None:
        return match.group(0)
    read_as = f"{_carrying(match.group('verb'))} {match.group('object')} to the {color.value} room"
    if match.groupdict().get("along") or match.groupdict().get("with_you"):
        read_as += f" and go to the {color.value} room"  # the robot comes back with it
    return _rewrite(match, read_as, rewrites)


def resolve_this_room(words: Sequence[str], state: State) -> tuple[list[str], list[Correction]]:
    """``words`` with "this room", "the current room", "the room you are in" rewritten as the
    robot's room, in a command that names no colour (else "this room" may be a later one).
    Read from every word of the command, before the model's vocabulary drops any: a model
    that lacks "current" would read "the current room" as "the room"."""
    text = " ".join(words)
    rewrites: list[Correction] = []
    if not _rooms_coloured(words):
        text = _THIS_ROOM.sub(lambda m: _to_this_room(m, state, rewrites), text)
    return (text.split(" ") if text else []), rewrites


def _rooms_coloured(words: Sequence[str]) -> bool:
    """Whether ``words`` say a colour that may be a room's: any colour but one that says
    which block ("bring the red basket to the room where you are now")."""
    return any(
        word in COLOR_WORDS and (index + 1 == len(words) or words[index + 1] not in BLOCK_WORDS)
        for index, word in enumerate(words)
    )


def _to_this_room(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """ "this room" -> "the C room", C the robot's room now; only in a command that names no
    colour, where no other room can be the one meant."""
    color = robots_room_color(state)
    if color is None:
        return match.group(0)
    return _rewrite(match, f"the {color.value} room", rewrites)


def _each_to_the_room(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """ "take the bag and the chair to the blue room" -> "take the bag to the blue room and
    the chair to the blue room": two goals, which the segmenter cuts apart, instead of one
    for whichever block the model picks. "Here" is the robot's room. Left alone when both
    words could be one block."""
    first, second, room = match.group("first"), match.group("second"), match.group("room")
    if first.split(" ")[-1] == second.split(" ")[-1]:
        return match.group(0)
    if not room.endswith(" room"):
        color = robots_room_color(state)
        if color is None:
            return match.group(0)
        room = f"to the {color.value} room"
    verb = match.group("then") or match.group("verb")  # "... and put them in": put
    read_as = f"{_carrying(verb)} {first} {room} and {second} {room}"
    return _rewrite(match, read_as, rewrites)


def _carrying(verb: str | None) -> str:
    """The verb a rewrite carries the block with: the typed one if it carries ("push"),
    "bring" for "get me the basket" and where no verb the model knows was typed ("")."""
    return "bring" if verb in ("get", "grab", "", None) else verb


def _to_where(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """ "where the basket is" -> "to the C room", C the colour of the room it stands in."""
    color = room_of_block(match.group("object").split(" "), state)  # "the" describes nothing
    if color is None:
        return match.group(0)
    return _rewrite(match, f"to the {color.value} room", rewrites)


def _by_color_one(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """ "move the blue one" -> "move the blue backpack", when one block is blue; the models
    would read "one" as a count. Several such blocks, or none, are left to the Grounding
    Module to report."""
    color = match.group("color")
    if color not in COLOR_NAMES:
        return match.group(0)
    try:
        block = resolve_block(BlockDescription(colors=COLOR_NAMES[color]), state)
    except GroundingError:
        return match.group(0)
    said = f"{match.group('verb')} {match.group('det')} {color}"
    return _rewrite(match, f"{said} {block.shape.value}", rewrites, typed=f"{said} one")


def _by_looks(match: re.Match[str], rewrites: list[Correction]) -> str:
    color = match.group("color")
    if color not in COLOR_NAMES:
        return match.group(0)
    return _rewrite(match, f"the {color} room", rewrites)


def _by_contents(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """The room that holds the block the match names, after the verb the match says it with
    ("where's the basket ? go to that room" -> "go to the red room")."""
    color = room_of_block(match.group("object").split(" "), state)
    if color is None:
        return match.group(0)
    verb = match.groupdict().get("verb")
    room = f"the {color.value} room"
    return _rewrite(match, f"{verb} to {room}" if verb else room, rewrites)


def _at_block(match: re.Match[str], state: State, rewrites: list[Correction]) -> str:
    """Standing by a block is being in its room: "wait next to the chair" -> "wait in the
    red room", "go stand by the basket" -> "go stand in ..." ("go to the chair": "go to")."""
    color = room_of_block(match.group("object").split(" "), state)
    if color is None:
        return match.group(0)
    verb = match.group("stay") or match.group("go")
    into = "in" if match.group("stay") else "to"
    return _rewrite(match, f"{verb} {into} the {color.value} room", rewrites)


def room_of_block(words: list[str], state: State) -> Color | None:
    """The colour of the room the one block ``words`` describe stands in, if that colour
    names one room; None for no such block, several, or a block between rooms."""
    block = named_block(words, state)
    if block is None:
        return None
    room = state.layout.room_at(block.x, block.y)
    if room is None or not state.layout.color_names_one_room(room.color):
        return None
    return room.color


def robots_room_color(state: State) -> Color | None:
    """The colour of the room the robot stands in, if that colour names it alone."""
    room = state.layout.room_at(state.agent.x, state.agent.y)
    if room is None or not state.layout.color_names_one_room(room.color):
        return None
    return room.color


def _rewrite(
    match: re.Match[str], replacement: str, rewrites: list[Correction], typed: str | None = None
) -> str:
    """``replacement``, recorded as a correction of ``typed`` (default: what matched)."""
    rewrites.append(Correction(typed or match.group(0), replacement))
    return replacement
