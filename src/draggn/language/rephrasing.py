"""What people say around and instead of what they ask, read as what they ask.

A model reads every word it knows. The thanks and frames a request is wrapped in ("could you
kindly ..., thanks"), what is taken back ("go to the red room, no wait, the green one"), the
sounds people make while they think ("go to the, um, the green room"), what is set aside for
what is meant ("not to the blue room, put the basket in the green room") and wishes for where a
block should be ("I need the chair in the red room") all sway its reading, or leave it with
pieces that mean something else. These functions rewrite the reader's words (normalised, with
"," and "." as words) into the request they make, before a model reads them:
:func:`without_wrappers` (and :func:`without_pauses`) and :func:`said_again`; what is taken
back is :mod:`draggn.language.taking_back`'s. They read a user's command only; the training
corpus is read as it is.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Sequence

from draggn.constants import Action
from draggn.language import errands, places, politeness, registers, steps_said
from draggn.language import lexicon as lx
from draggn.language.anchors import COUNTED_WAY, STEP_NOUN_FORMS, WAYS, says_where
from draggn.language.messages import message_body
from draggn.language.normalize import phrase_alternation
from draggn.language.own_sides import from_the_side_faced
from draggn.language.patterns import (
    A_BLOCK,
    CLAUSE_OPENERS,
    COLORS,
    NAMES_A_BLOCK,
    OBJECTS,
    READ_MARKS,
    SOME_ROOM,
)
from draggn.language.repeats import last_movement, said_in_full
from draggn.language.rooms_over import rooms_counted

_COURTESY = re.compile(
    rf"(?:(?:^| )(?:,|and))? (?:{phrase_alternation((*lx.COURTESIES, *lx.MANNERS))})(?= |$)"
)
#: "please" as the last word, which ends nothing a later rule reads to the end of the command
_LAST_PLEASE = re.compile(r"(?: ,| \.)? please$")
#: the end of a list said as its last item: "... . step 3 : you're done !"
_DONE_AT_END = re.compile(
    r"(?: ,| \.| and| then)* (?:you're|you are|we're|we are) (?:done|finished|all set)$"
)
_REQUEST_FRAME = re.compile(rf"(?<= )(?:{phrase_alternation(lx.REQUEST_FRAMES)})(?= |$)")
#: "on" after a verb of going, before the way: "mosey on over to green", "go on down to red"
_GO_ON = re.compile(
    rf"(?<= )(?P<verb>go|get|come|head|move|walk|run|{phrase_alternation(lx.GOING_VERBS)})"
    r"(?: yourself)? on"
    r"(?= (?:over|down|up|into|in|to|through|across|back)\b)"
)
#: "stay there with it" ("beside it"): the block is there already, "with it" says no more
_THERE_WITH = re.compile(rf"(?<= there) (?:with|beside|next to|by) {A_BLOCK}(?= |$)")
#: ... nor after staying: "push the chair into yellow and stay with it" is "... wait there"
#: (nor after staying in the room it names: "... and stay in green with it")
_STAY_WITH = re.compile(
    r"(?<= )(?P<stay>(?:stay|remain|wait)(?P<room> (?:in|inside|at) the [a-z]+ room)?)"
    rf" with {A_BLOCK}(?= ,| \.|$)"
)
#: why the user asks, which asks for nothing more: "... so I can see you", "... to help me"
_PURPOSE = re.compile(
    r" (?:so (?:that )?(?:i|we) (?:can|could|know|see)|to help (?:me|us)|because|since"
    # ... or why the robot should be gone: ", i need you out of the way of the window"
    r"|, (?:i|we) (?:need|want) (?:you )?out of (?:the|my|our) way"
    r"|, (?:i|we) need to get (?:past|by|through)|, you're (?:in|blocking) (?:my|the|our) way"
    # ... or with "as" after a comma: ", as i am expecting guests there this evening"
    r"|, as (?:i|we) (?:am|are|'m|'re|have|will|shall|need|want)"
    # ... or to show someone: ", just to show me how it works", "for my grandson to find"
    r"|, (?:just |only )?to (?:show|prove|see|test|check|try)"
    r"|(?<=room )for (?:my|our|the) [a-z]+ to (?:find|see|use|have)"
    # ... or what the room is to the user: "... green room please that is where i keep ..."
    r"|(?<=room ) ?(?:please )?(?:that's|that is|thats) where (?:i|we) )\b"
    r"[^,.]*?(?= ,| \.|$)"
)
#: what the user tells about a block after the request, which asks for nothing more:
#: "bring the basket to the green room , it's been sitting in red forever"
_TOLD_AFTER = re.compile(
    r" , (?:(?:it's|it has|it is|it was|it's just|they've|they have|they are|they're"
    r"|there's|there is|there are)"
    r"(?: been| just| always)*|(?:she|he|they|i) (?:said|says|told me|mentioned)(?: so| that)?"
    # ... or about something else, not a room or block of its: ", the sun's nicer there",
    # ", the blue backpack's in there with my binoculars"
    rf"|(?:the|my|our) (?:[a-z]+ )?[a-z]+'s(?! (?:room|{phrase_alternation(lx.SHAPE_NAMES)})\b))"
    r" [^,.]*?(?= ,| \.|$)"
)
#: ... or where the speaker is, or what someone there needs, when the command has said the
#: room to go to: "go wait in the yellow room , i'm in a meeting in green", "put the chair in
#: the green room , the client needs a seat there" (not a block's: ", the chair needs to go
#: to yellow" is an errand)
_SPEAKER_ASIDE = re.compile(
    r" , (?:(?:i'm|im|i am|we're|we are) (?:in|at|with|on|busy|stuck)"
    rf"|the (?!(?:{phrase_alternation(lx.SHAPE_NAMES)}|{phrase_alternation(lx.OBJECT_NAMES)})"
    r"\b)[a-z]+ (?:needs|wants|is waiting|will need|would like)"
    # ... or what else is there: ", the quilting frame is in there"
    rf"|the (?:(?!(?:{phrase_alternation(lx.BLOCK_WORDS)})\b)[a-z]+ ){{1,2}}(?:is|are) "
    r"(?:in|over|up|down|out) there"
    # ... or what the speaker left there: ", i left my needles there"
    r"|(?:i|we) (?:left|forgot|dropped) (?:my|our|the|a) (?:[a-z]+ ){1,2}(?:there|in there)"
    # ... or what others there are doing: ", the kids are building a fort in there"
    rf"|the (?:(?!(?:{phrase_alternation(lx.BLOCK_WORDS)})\b)[a-z]+ ){{1,2}}(?:is|are) [a-z]+ing"
    # ... or when the speaker comes: ", i'll come fetch you just now"
    r"|(?:i'll|i will|we'll|we will|i'm going to|i'm gonna) (?:come|be|see|catch|meet|find"
    r"|fetch|collect|join)"
    # ... or what someone named likes or wants there: ", grandma likes to sit in there"
    rf"|(?:my |our )?(?!(?:{phrase_alternation(lx.BLOCK_WORDS)}|you|u|i|we|it|he|she|they"
    r"|that|this|there|then|and|so)\b)[a-z]+ (?:wants|needs|likes|loves|prefers|would like)"
    r"(?= (?:you|u|to|it|the|that|a) [^,.]*\b(?:there|in there|it)(?= ,| \.|$)))"
    r"\b[^,.]*?(?= ,| \.|$)"
)
#: ... or that the room is the robot's own, which the colour has said: "bring the chair to
#: the blue room , that's where you are"
_YOURS_ALREADY = re.compile(
    r"(?<= room)(?: ,)? (?:that's|thats|that is|which is|it's|where) where you are"
    r"(?: standing| right now| now)?(?= ,| \.|$)"
)


#: ... or that it is where the robot began, which the colour has said: "come back to the blue
#: room where you started"
_WHERE_YOU_BEGAN = re.compile(
    r"(?<= room) (?:where|that|which) you (?:started|began|started from|started in|came from"
    r"|were before|were at first)(?= ,| \.|$)"
)
#: ... and what the speaker does meanwhile: "wait for me in the green room while i pay"
_MEANWHILE = re.compile(r"(?: ,)? while (?:i|we)(?:'m| am| are)? [^,.]*?(?= ,| \.|$)")
#: how the speaker feels, after the request: "bring me the chair , my feet are killing me"
_FEELING = re.compile(
    rf" , my (?:(?!(?:{phrase_alternation(lx.BLOCK_WORDS)})\b)[a-z]+ ){{1,2}}"
    r"(?:is|are|hurts?|aches?)\b[^,.]*?(?= ,| \.|$)"
)
#: how long the robot stays where it was sent: "stay there till the pudding's ready", "wait
#: in the green room until the speech is over" (not "until you reach ...", a way's end)
_STAYING_VERB = phrase_alternation(lx.STAYING_VERBS)
_STAYS_UNTIL = re.compile(
    rf"(?P<stay>\b(?:{_STAYING_VERB})\b[^,.]*?)(?: ,)? (?:until|till|til|'til)"
    r" (?!you (?:reach|get|hit|come|arrive|see|find|bump)\b)[^,.]*?(?= ,| \.|$)"
)
#: a block said again by its colour, between commas: "push my crafting bag , the green one ,
#: into the blue room" is the green bag
_BLOCK_SAID_AGAIN = re.compile(
    rf"\b(?P<noun>{phrase_alternation(w for w in lx.BLOCK_WORDS if ' ' not in w and w != 'one')})"
    rf" , the (?P<color>{phrase_alternation(lx.COLOR_NAMES)}) (?:1|one) ,(?= )"
)
#: where something of the speaker's is, said of a room its colour names: "pop along to the
#: green room where my stash of wool is"
_WHERE_MINE_IS = re.compile(
    rf"\b(?P<room>(?:{phrase_alternation(lx.COLOR_NAMES)}) room) where (?:my|our|your|his|her"
    r"|their) [^,.]*? (?:is|are"
    r"|lives|live|sits|sit|stays)(?= ,| \.|$)"
)
#: ... or what was just done there, which asks nothing of the robot: ", just hosed it down",
#: ", i mopped it up" (a word of the past, and "it" or "them" with its particle)
_JUST_DONE = re.compile(
    r" , (?:(?:i|we|they|someone|he|she) )?(?:just |only )?[a-z]+ed (?:it|them|that)"
    r"(?: down| up| out| off| over)?(?= ,| \.|$)"
)
#: where the robot ends up, said after a movement that says it already: "move seven steps
#: west , so that you end up against the wall" (after "move the basket", it is the goal)
_SO_THAT_YOU = re.compile(r"(?: ,)? so (?:that )?(?:you|it)\b[^,.]*?(?= ,| \.|$)")
#: the ways of wanting something ("i need", "we'd love"), said before what is wanted
_WANTING = (
    r"(?:(?:i|we) (?:need|want|wanna|'d like|d like|have need of)|(?:i'd|we'd|i would|we would)"
    r" (?:like|love|prefer))(?: to see)?"
)
#: "I need you in the green room", "I want that you are in green room", "I'd like to see you
#: in the red room": go there
_NEED_YOU_IN = re.compile(
    rf"(?<= )(?:{_WANTING}|(?:he|she|they|the [a-z]+|my [a-z]+) (?:wants|needs|would like"
    r"|'d like)) (?:that )?(?:you|u) (?:are |be |to be |to end up |end up )?"
    r"(?:standing |sitting |waiting )?(?=in |at |inside )"
)


#: a block "on" a room, as people new to English say it: "put chair on blue room" is in it
#: ("check on the red room" is a saying: visit it; "negative on the red room" a radio's no)
_ON_A_ROOM = re.compile(
    r"(?<= )(?<! check )(?<! negative )on "
    rf"(?=(?:the )?(?:{phrase_alternation(lx.COLOR_NAMES)}) room\b)"
)
#: a place named by what it is like, then by its colour: "the room nobody likes , the green
#: one", "the sky room , blue", "where it's warm , the red room": the colour names it
_NOT_A_COLOR = rf"(?!(?:{COLORS}|to|into|in|onto|the|and|then)\b)[a-z']+"
_NAMED_AFTER = re.compile(
    rf"(?<= )(?P<to>(?:to|into|in) )?(?:(?:the|a) (?:{_NOT_A_COLOR} ){{0,4}}?(?:room|1|one|place"
    rf"|spot)(?: (?:{_NOT_A_COLOR}|the|in|of|on|at)){{0,8}}"
    rf"|(?P<where>where)(?: {_NOT_A_COLOR}){{1,5}}) , (?:the )?"
    rf"(?P<color>{COLORS})(?: room| 1| one)?(?= ,| \.|$)"
)


#: "go at" a room, as a learner or a translation says "go to": "going at the magenta room"
_GO_AT = re.compile(rf"(?<= )(?:go|going|goes) at (?={SOME_ROOM}\b)")
_ANY_COLOR = re.compile(rf"\b(?:{COLORS})\b")
#: how a robot stays where a goal left it, said more ways than the corpus has: "..., and
#: just hang out there for a bit" is "... and wait there"
_STAYING = re.compile(
    rf"(?<= )(?:, )?(?:and |then |and then )(?:just )?(?:{phrase_alternation(lx.STAYING_VERBS)})"
    r"(?: (?:there|here|in it|in there|inside))?"
    rf"(?: (?:{phrase_alternation(lx.STAYING_FOR)}))*(?= ,| \.|$)"
)
#: a stay said again as not leaving: "stay in the blue room , don't move from here", "camp in
#: the blue room don't leave", "go inside the green room and don't go out" (read as it is,
#: "don't leave" keeps the robot out of a room)
_NOT_LEAVING = re.compile(
    rf"(?P<stay>\b(?:(?P<staying>{_STAYING_VERB})|go|get|head|walk)\b[^,.]*?"
    rf"\b(?:room|here|there|{COLORS}))"
    # (after going, only joined by "and": "go inside the green room and don't go out")
    r"(?(staying)(?: ,| \.)?(?: and)?| and) (?:don't|do not|never) (?:move|leave|budge"
    r"|go anywhere|wander off"
    r"|get out|go out|come out)(?: (?:from|out of) (?:here|there|it|the room)| else)?"
    r"(?: until i (?:say|say so|tell you|come back|get back)| till i (?:say|say so|tell you))?"
    r"(?= ,| \.|$)"
)
#: staying in a room, said as the corpus says it: "stay in the yellow room" is "wait in ..."
#: (the models, taught "stay there", read "stay in" unsurely)
_STAY_IN_ROOM = re.compile(
    rf"(?<= )(?:stay|remain) (?=(?:in|inside) (?:the )?(?:{COLORS})(?: room| 1| one)?(?= |$))"
)
#: a room set against the one meant, which asks for nothing: "go to the green room , not the
#: red one" (with a verb, "not going into the red room" keeps out of it, and stays); or as a
#: sentence of its own: "the red room . red . not blue"
_CONTRAST = re.compile(
    rf" [,.] (?:and )?not (?:to |into |in )?(?:the (?:{COLORS}) (?:room|1|one)(?: one)?"
    rf"|(?:{COLORS}))(?= ,| \.|$)"
)
#: ... unless a room was left just before it: "get the basket out of the red room , and not
#: into the green room" says where it is not to go (:mod:`draggn.grounding.leaving`)
_LEFT_BEFORE = re.compile(
    r"(?:out of|outside|away from|leave|exit|vacate) (?:the )?[a-z]+(?: room| 1| one)?$"
)
#: people's ways of saying "never" and "enter" that the corpus lacks ("set foot in")
_SAYINGS = re.compile(rf"(?<= )(?:{phrase_alternation(lx.SAYINGS)})(?= |$)")
#: a route's first room said with "via" and a comma after it: "go via green , then red" is
#: going there first ("go via green to red" is read as it is)
_VIA_FIRST = re.compile(
    rf"(?:(?<= )(?:go|head|move|walk|travel) via|(?<=^ )via) (?={SOME_ROOM} , )"
)
#: what a room is like, said after it is named: "the red room , which is the wide room along
#: the bottom" (the colour has said which room)
_WHICH_IS = re.compile(r"(?<= room) , which (?:is|lies|sits)\b[^,.]*?(?= ,| \.|$)")
#: ... or what the blocks are, said between commas: "everything movable , which i think is
#: only the chair , goes to green" (the commas go with it)
_WHICH_ASIDE = re.compile(
    r" , which (?:i think |i guess |i believe |probably )?(?:is|are)\b[^,.]*? ,(?= )"
)
#: "2" for "to", as phones type it: "drag it up 2 the blue room", "chair 2 grn" (never
#: before a count of steps, nor after a name's kind: "push block 2 into ...")
_TWO_AS_TO = re.compile(
    r"(?<= )(?<!block )(?<!object )(?<!room )2"  # "block 2" is a name
    rf"(?= (?:the )?(?:[a-z]+ ){{0,2}}?(?:room|{COLORS})\b)"
    rf"(?! (?:{phrase_alternation(STEP_NOUN_FORMS)})\b)"
    # ... and "2 me": no count of anyone ("bring it 2 me")
    r"|(?<= )2(?= me(?: |$))"
)
#: ... but not "the block 2 the yellow room": a name has no "the" before it and one after
_THE_BLOCK_TWO_THE = re.compile(r"(?<= the block )2(?= the )")
#: a room set aside before the one meant, which asks for nothing: "not to the blue room ,
#: put the basket in the green room", "don't go up , go down one step", "instead of going
#: left , just go up", "skip the red room ; ..." (not a way kept out of: "don't go through
#: the red room , ..." keeps out of it, and stays)
_SET_ASIDE = re.compile(
    r"^ (?:not|don't|dont|do not|instead of|rather than|skip|forget about|forget"
    r"|never mind)\b(?P<aside>[^,.]{0,40}?) (?:,|\.)(?= )"
)
_A_WAY_THROUGH = frozenset(
    {"through", "thru", "via", "pass", "passing", "past", "enter", "entering", "cross",
     "crossing", "into", "by", "anywhere", "near"}
)  # fmt: skip
#: a direction set against the one meant, after a movement: "go down one step , not up", "go
#: south two times but not east", "..., dont go east"
_NOT_THAT_WAY = re.compile(
    r"(?: ,)? (?:and |but )?(?:not|don't|do not|never)(?: go| move| step| walk| head)?"
    rf"(?: to the| the)? (?:{WAYS})(?= ,| \.|$)"
    # (not before the way meant instead: "..., but not the east , do west instead")
    rf"(?! , (?:do |go |make it |just )?(?:the )?(?:{WAYS})\b)"
)
#: a count said as how many times, after the way it counts: "left twice" is "left 2 times"
#: (which the models read far more surely)
_TIMES_SAID = {
    word: f"{n} time" if n == 1 else f"{n} times"
    for n, words in lx.MULTIPLIERS.items()
    for word in words
}
_TIMES = re.compile(rf"(?<= )(?P<way>{WAYS}) (?P<times>{'|'.join(_TIMES_SAID)})(?= |$)")
#: ... said before the way: "thrice west , then stop"
_TIMES_FIRST = re.compile(
    rf"(?<= )(?P<times>{'|'.join(_TIMES_SAID)}) (?P<way>{WAYS})(?= ,| \.| then| and|$)"
)
#: "yellow is where I want you", "the red room is where you should be": go there
_WHERE_I_WANT = re.compile(
    rf"(?<= )(?P<cleft>(?:it's|it is) )?(?:the )?(?P<color>{COLORS})(?: room| 1| one)?"
    # "green room is where ...", "green room , that's where ...", "it's the red room (that) ..."
    r"(?(cleft)(?: that)?| (?:is where|, that's where|, that is where))"
    r"(?: (?:i|we) (?:want|need|'d like|would like) (?:you|u)(?: to (?:be|go|end up))?"
    r"|(?: (?:you|u|it|the robot))?(?: (?:should|must|need to|have to|ought to|are to|will))?"
    r" (?:be going|be heading(?: for| to)?|be|go|end up|stay|head(?: for| to)?|belong))"
    r"(?= ,| \.|$)"
)
#: a block to be moved, said in the passive: "the basket is to be taken to green", "a lamp is
#: to be brought into red", "the chair needs moving to blue" (an unknown thing is then named
#: where a block is, and found missing)
_MOVED = (
    r"(?:brought|taken|moved|moving|carried|pushed|put|placed|got|gotten|delivered|transferred"
    r"|transported|relocated|conveyed|shifted|hauled|returned|sent|wheeled|dragged)"
    r"(?: over| back)?(?= (?:to|into|in|inside)\b)"
)
_PASSIVE = re.compile(
    r"(?<= )(?P<block>(?:the|a|an|that) (?:[a-z]+ )?[a-z]+)"
    r" (?:is|are|needs|need|has|have|shall|should|must|will|gets|get)"
    rf" (?:to be |got to be |be |being |been )?{_MOVED}"
    # ... or, in a headline, a bare shape opening it, with no verb of being: "chair relocated
    # to green room"
    rf"|(?<=^ )(?P<bare>(?:[a-z]+ )?(?:{phrase_alternation(lx.SHAPE_NAMES)})) {_MOVED}"
)
#: the robot wanted somewhere: "the robot is wanted down in the red room"
_WANTED_IN = re.compile(r"(?<= )(?:is|are) (?:wanted|needed|expected) (?:down |up |over )?(?=in )")
#: someone the robot must not wake or disturb, and where: "my husband is napping in the
#: green room", "the kids are asleep in green" (a block "resting" somewhere is no one)
_SOMEONE_IN = (
    rf"(?:(?!(?:{phrase_alternation(lx.BLOCK_WORDS)})\b)[a-z']+ ){{1,2}}(?:is|are|'s)"
    r" (?:asleep|sleeping|napping|taking a nap|having a nap|on a call|on the phone"
    r"|in a meeting) in (?:the )?"
    rf"(?P<slept>{COLORS})(?: room)?"
)
#: ... and told not to wake them: "don't wake the baby in the green room" (read before a
#: leading "don't" sets the room aside as no goal, :func:`_set_aside`)
_DONT_WAKE = re.compile(
    r"(?<= )(?:don't|dont|do not|never|try not to) (?:wake|disturb|bother|wake up)"
    rf" (?:the |my |our )?[a-z']+ (?:up )?in (?:the )?(?P<color>{COLORS})(?: room)?"
    r"(?= ,| \.|$| so | and )"
)
#: a room as the floor a game says is lava: "green is lava , don't touch it" keeps out of
#: it, and so does a room closed or someone asleep in it
_LAVA = re.compile(
    rf"(?<= )(?:{_SOMEONE_IN}|"
    rf"(?:access to )?(?:the )?(?P<color>{COLORS})(?: room)? is (?:lava|off limits|off-limits"
    r"|a no-go(?: zone| area)?|a no go(?: zone| area)?|no-go|out of bounds|forbidden"
    r"|not for (?:us|you)(?: today| now| tonight)?"
    r"|closed to you|not allowed|restricted|strictly restricted"
    # ... or shut for the day, as a room being cleaned or slept in is
    r"|(?:closed|shut|locked)(?: for (?:cleaning|repairs?|maintenance|refurbishment|renovation"
    r"|the day|today))?(?: today| now)?"
    r"|(?:being|still being|getting) (?:cleaned|mopped|painted|vacuumed|hoovered|scrubbed"
    r"|repaired|renovated|decorated|fumigated)"
    r"|(?:still )?wet|under (?:repair|construction)|out of order|occupied)"
    r"(?: for (?:you|us|the robot|robots|now|today))?)(?: ,)?"
    r"(?: (?:so )?(?:don't|dont|do not|never) (?:touch|enter|step in|go in)(?: it| there)?)?"
    r"(?= ,| \.|$| so | and )"
)
#: the robot shown off as "it", opening a command where no block was named: "watch this : it
#: goes to the green room and then comes back" ("it goes *in* the green room" is a block's)
_IT_GOES = re.compile(
    r"^ (?:watch this ,? |watch ,? |look ,? |see ,? )?it "
    r"(?=(?:goes|go|will go|walks|walk|heads|head|drives|drive) (?:to|into|through|over to) )"
)
#: "an" for "and" before a verb, as a Scot types it: "get tae the green room an bring the bag"
_AN_AND = re.compile(
    r"(?<= )an (?=(?:bring|take|go|put|move|come|stay|wait|push|get|bide|then)\b"
    # ... or before a second block's errand: "the backpack in magenta an the basket in yellow"
    rf"|the (?:(?:{COLORS}) )?(?:{phrase_alternation(lx.SHAPE_NAMES)})\b)"
)
#: blocks listed and then said together: "backpack and basket , both to magenta room"
_BOTH_TO = re.compile(r"(?<= and )(?P<last>[a-z]+) , (?:both|all) (?=(?:to|into|in) )")
#: a movement of no steps, which asks for none: "3 steps south , 0 east , 0 west"
_NO_STEPS = re.compile(
    r"(?: ,| and| then)? 0 (?:(?:steps?|squares?|spaces?|paces?) )?"
    r"(?:north|south|east|west|up|down|left|right)(?= ,| \.|$)"
)
#: a room that holds a block, said with a word the models lack: "the room which have the
#: chair" (the readers of rooms by their contents know "that has")
_ROOM_WHICH_HAS = re.compile(
    r"(?<= room )(?:which|that|who) (?:have|has|contains|contain|holds|hold)(?= (?:the|a) )"
)
#: a block said to need to go somewhere, which is asking to take it there: "the chair in the
#: red room needs to go to the yellow room"
_BLOCK_NEEDS_TO_GO = re.compile(
    r"^ (?P<block>(?:the|that|this|my|our) "
    rf"(?:(?:{COLORS}) )?(?:{phrase_alternation(lx.BLOCK_WORDS)})"
    rf"(?: (?:in|from) the (?:{COLORS}) room)?) (?:needs|has|ought|wants|is going) to"
    r" (?:go|get|be moved|be taken|be put|move) (?=(?:to|into|in|over to|back to) )"
)
#: a request buried in a long sentence of something else ("so I was thinking about this
#: earlier ... but anyway what I really need is for you to push the basket over into the green
#: room if that's not too much trouble and then we can all relax"): its frame, and where the
#: explanation after it begins
_BURIED_FRAME = re.compile(
    r"\b(?:what (?:i|we) (?:really |actually )?(?:need|want|'d like|would like|'d love) is"
    r"(?: for you)? to|what (?:i'd|we'd) (?:really )?(?:like|love) is(?: for you)? to"
    r"|is for you to|(?:i'd|i would|we'd|we would) (?:like|love) you to"
    r"|(?:i|we) (?:want|need) you to|(?:could|can|would) you(?: maybe| please| just)*"
    r"|if you could|so please) "
)
_AFTER_THE_REQUEST = re.compile(
    r" (?:because|so (?:that )?(?:i|we|it|they|people|she|he|everyone)\b|so it's|and then"
    r" (?:hopefully|we|i|people)\b|that would be|and i'll|and i said|and that's|when you get"
    r" the chance|when you're done|before (?:they|she|he|we|i)\b|if that's|for now)"
)
#: the fewest words of a sentence that buries its request
_BURIED_LENGTH = 25
#: "no" before a room, after a request: "red room but no green" keeps out of green
_BUT_NO = re.compile(rf"(?<= )(?P<but>but|and|just) no (?=(?:the )?(?:{COLORS})\b)")
#: "ten" between two rooms, which counts nothing there: "then" slipped ("go to yellow tgen
#: red", where the corrector reads "tgen" as "ten", one letter from both)
_TEN_BETWEEN_ROOMS = re.compile(
    rf"(?P<room>\b(?:{COLORS})(?: room)?) 10 (?=(?:the )?(?:{COLORS})\b(?! \d))"
)
#: ... or as a sentence of its own, a room and nothing more: "to red rm . no grn ." keeps
#: out of green (with a mark after "no", "red . no , green" is a second thought)
_SENTENCE_NO = re.compile(rf"(?<= \. )no (?=(?:the )?(?:{COLORS})(?: room)?(?: \.|$))")
#: what says the user is correcting as they go, before such a sentence: "magenta . no actually
#: red . no magenta" goes back to magenta
_CORRECTING = re.compile(r"\b(?:no|actually|i mean|i meant|wait)\b")


def _kept_out_of(match: re.Match[str]) -> str:
    """ "no" read as keeping out of the room it names (:data:`_SENTENCE_NO`), unless the user
    was correcting themselves before, when it is one more correction."""
    return match[0] if _CORRECTING.search(match.string[: match.start()]) else "avoid "


#: ... or said as a sign says it: "red room , no green allowed" (else "no" takes back the red)
_NONE_ALLOWED = re.compile(
    rf"(?<= )no (?P<room>(?:the )?(?:{COLORS})(?: room)?) (?:allowed|permitted|zone)(?= ,| \.|$)"
)
#: "right ," opening a request for a room or a block, as the British say "well then": "right ,
#: nip down to the red room" took a step right first ("right , down , right" are ways, and
#: so is "right , then go to red")
_RIGHT_OPENER = re.compile(
    r"^ (?:right|alright|all right|righty|righto)(?: then| so| ok| okay)? (?:,|\.)"
    r"(?! (?:then|and then|after that|next)\b)"
    rf"(?=[^,.]*\b(?:room|rooms|{phrase_alternation(lx.BLOCK_WORDS)}|{COLORS})\b)"
)
#: the way to where the robot is, which "here" says better: "bring the basket up here"
_WAY_HERE = re.compile(
    r"(?<= )(?P<back>back )?(?:up|down|over) (?=here(?= ,| \.|$| (?:to|for) me\b))"
)
#: "right back" before the way back is "at once", not a step right: "then step right back
#: east", "right back to where you were"
_RIGHT_BACK = re.compile(rf"(?<= )right (?=back (?:{WAYS}|to where|where)\b)")
#: where counted steps back end, said after them: "then back east one to where you
#: started" (the steps say it; without a way, "go back to where you were" names the room)
_STEPS_BACK_WHERE = re.compile(
    rf"(?<= )(?P<steps>{COUNTED_WAY})"
    r" (?:to )?where you (?:were|started|began|came from)(?= ,| \.|$)"
)
#: a command opened by the room it goes through: "go via the green room and then to the red
#: one" is "go through ..." (after the room gone to, "go to red via green", "..., but go via
#: red", it stays; with a comma after the room, "go via green , then red", :data:`_VIA_FIRST`
#: makes it the route's first visit)
_THROUGH_FIRST = re.compile(
    r"(?<=^ )(?P<verb>go|head|walk|move|travel|proceed|run)"
    rf" (?:via(?= the (?:{COLORS}) room(?! ,))"
    # "over" as a German speaker's "über": "go over the red room in(to) the yellow room"
    rf"|over(?= the (?:{COLORS}) room (?:in|into|to) the (?:{COLORS}) room))"
)
#: "hold" where a movement ends is staying there, no holding of a thing: "step south twice
#: and hold", and "hold it" too where no block is named before it ("pick up the basket and
#: hold it" holds the basket)
_HOLD_THERE = re.compile(
    r"(?<= )(?:and |then |, )(?:hold(?: still| short| steady| fast| your position| position"
    r"|(?P<it> it))?(?: there| here| at the (?:door|doorway|gate))?(?: on arrival)?"
    r"(?: for (?:a count of |a )?(?:\d+|[a-z]+)(?: seconds?| secs?| minutes?| counts?)?)?"
    r"|hit your marks?(?: there)?|stage (?:there|here))(?= ,| \.|$)"
)
#: where the robot ends up, named after a movement that got it there: "head south 3 and stop ,
#: that's your drop point", "go west 4 , that's the green yard"
_THATS_THE_PLACE = re.compile(r" , (?:that's|thats|that is) (?:your|the|where) [^,.]*$")
#: a likeness said after a command, which asks for nothing more: "hold still as a kestrel",
#: ", like a woodpecker hopping up a trunk", "avoid yellow like the plague"
_LIKENESS = re.compile(
    r"(?: ,)? (?:like|as) (?:a|an) [a-z]+(?: [a-z]+){0,5}$"
    # ("like the plague", not "i'd like the chair")
    r"|(?<!'d)(?<!would)(?<! i)(?<! we)(?<! you)(?<! they) like the [a-z]+$"
)
#: ... or said of the verb, before what it asks: "move like a knight : 2 squares south"
_MOVE_LIKE = re.compile(
    r"(?<= )(?P<verb>go|move|walk|run|step|head|travel|march) like (?:a|an) [a-z]+(?= , )"
)
#: ... and a longer one after a comma: ", like a bee working one patch then the next", ",
#: same as moving a swarm into a new hive box", ", like putting a queen back in her colony"
_SIMILE = re.compile(
    r" , (?:just |much |kind of |sort of |a bit |a little |rather )?"
    r"(?:like|as if|as though|same as|the same as|just as)"
    r" [^,.]*$"
)
#: a count said out loud up to the one meant: "one , two , three , four , five steps south"
_COUNTED_OUT = re.compile(r"(?<= )1 , 2(?: , \d+)+(?= )")
#: a count of moves said again after them: "go down , down , down , down - that's 4 down"
_SAID_AGAIN_COUNT = re.compile(
    r" (?:,|\.|-)? ?(?:that's|that is|thats) (?:\d+|a total of \d+)(?: [a-z]+){0,2}$"
)
#: a way said before a room with no "to": "go down the red room" is going down to it (else
#: "down" is a step); and the robot carried, as a Southerner says it, goes ("carry yourself
#: down to that yellow room")
_WAY_TO_THE_ROOM = re.compile(rf"(?<= )(?P<way>down|up|over) (?=the (?:{COLORS}) room(?: ,| \.|$))")
_CARRY_YOURSELF = re.compile(
    r"(?<= )(?:carry|haul|drag|bring|take|move|shift|park|hustle) yourself(?= )"
)
#: an urging opener ("go on , get yourself down to the yellow room") and a route's next leg
#: said with "on" ("and then on over to the red one")
_GO_ON_OPENER = re.compile(r"^ go on ,(?= )")
_THEN_ON_TO = re.compile(r"(?<= )(?P<then>then|and then) on (?:over )?to (?=(?:the|that) )")
#: a Northerner's "t'" for "the" before a room ("nip down t' red room"), its mark gone
_NORTHERN_THE = re.compile(rf"(?<= )t'?(?= (?:{COLORS}|room)\b)")
#: one step, then "another one": two ("take a step south , then another one")
_ANOTHER_STEP = re.compile(
    rf"(?<= )(?:a|1) step (?P<way>{WAYS}) , (?:then |and )+another"
    r"(?: 1| step)?(?= ,| \.|$)"
)
#: a trucker's "back it up" before a way and a count: going, not reversing a block
_BACK_IT_UP = re.compile(
    r"(?<= )back (?:it|her|'er) up(?= (?:\d+|[a-z]+ (?:north|south|east|west)))"
)
#: a route going on from where it got: "first go to red room , then from there go to green"
#: "stay for the yellow room", as Nigerian English says "stay in": where to wait
_STAY_FOR = re.compile(
    rf"(?<= )(?P<verb>stay|wait|remain) for (?P<room>(?:the )?(?:{COLORS})(?: room)?)"
    r"(?= ,| \.| and| then|$)"  # not "wait for the red room to be cleaned"
)
#: where something is to end, said of the robot's run: "end the scene in yellow", "finish the
#: tour in the green room" (the run is the robot's)
_END_THE_RUN = re.compile(
    r"(?<= )(?:end|finish|wrap up|wrap) (?:the|this|our|your) (?:scene|shot|take|day|tour|run"
    r"|trip|route|session|lesson|show|walk|round)(?= (?:in|at|inside)\b)"
)
#: a room crossed is a room gone through: "cross red , then land in yellow"
_CROSS = re.compile(rf"(?<= )(?:cross|traverse)(?: over| through)? (?=(?:the )?(?:{COLORS})\b)")
#: ... and waiting in a room after an errand is ending there: "chair to yellow room then
#: wait in blue room" (read as surely as "then go to blue room")
_THEN_WAIT_IN = re.compile(
    rf"(?<= )(?P<then>then|and then|, then) (?:wait|stay|remain|hang out) in (?=(?:the )?"
    rf"(?:{COLORS})(?: room)?(?: ,| \.|$))"
)
#: a count taken back: "go down 3 , wait no , make it 2" ("make it to the red room" reaches)
_MAKE_IT_COUNT = re.compile(
    r"(?<=[,.]) make it(?= (?:just |only )?(?:\d+|once|twice|thrice)(?: |$))"
)
#: ... and "go and stay in the yellow room" is going there
_GO_AND_STAY = re.compile(
    rf"(?<= )(?:go|come|head) and (?:stay|wait|remain) (?:in|at) (?=(?:the )?(?:{COLORS})\b)"
)
_FROM_THERE = re.compile(r"(?<= )(?P<then>then|and then|next) from there(?= )")
#: the room beside the robot's, said as a neighbour's house is: "bounce to the room next
#: door" (which one, where there are several, the robot asks)
_NEXT_DOOR = re.compile(r"(?<= )the (?:room|1) next door(?! to\b)(?= |$)")
#: a room "done", as a cleaner's round does it: "do the green room , then the red room"
_ROOM_DONE = re.compile(rf"(?<= )do (?=the (?:{COLORS}) room\b)")
#: a room skipped is kept out of: "green then yellow , skip red", "the yellow room is mid ,
#: skip it" ("skip to red" is a way of going, and is left alone)
_SKIPPED = re.compile(
    rf"(?:(?<= )(?:the )?(?P<color>{COLORS})(?: room)? is (?:[a-z']+ ){{1,3}}?, skip it"
    r"(?: fr| please| pls)?"
    rf"|(?<= )(?:skip|skipping) (?:the )?(?P<named>{COLORS})(?: room)?)"
    r"(?: tonight| today| this time)?(?= ,| \.| and| then|$)"
)
#: what ends a short forbidding word's phrase of emphasis ("do not , under any
#: circumstances , pass through green"): its marks, once the phrase is gone
_BARE_NEGATION_MARK = re.compile(r"(?<= )(not|never|don't|dont)\s+,(?:\s+,)*(?= )")
#: a shape word typed as two words, the second a shape word itself: "the back pack", "the
#: hand bag" (never "be in" as "bin")
_SHAPE_IN_TWO = re.compile(
    r"(?<= )(?:"
    + "|".join(
        rf"{re.escape(word[:cut])} {re.escape(word[cut:])}"
        for word in lx.SHAPE_NAMES
        for cut in range(2, len(word) - 1)
        if word[cut:] in lx.SHAPE_NAMES
    )
    + r")(?= |$)"
)
#: a room said again in other words: "the bottom room , the big wide one , and ..."
_APPOSITION = re.compile(
    r"(?<= room) , the (?:[a-z']+ ){0,3}?(?:1|one)"
    # ... or where it lies: "go to the green room , the one on the left , please"
    r"(?: (?:on|to|at) the (?:left|right|top|bottom|far side|other side)| up top| down below)?"
    r"(?= ,| and| \.|$)"
)
#: a block said again by its colour: "the chair , the yellow one , in the green room" is
#: "the yellow chair in the green room"
_BLOCK_APPOSITION = re.compile(
    rf"\bthe (?P<shape>{phrase_alternation(lx.SHAPE_NAMES)}) , the (?P<color>{COLORS}) 1"
    r"(?: ,)?(?= )"
)
#: a direction on the way to a room, which the room says better: "go *down* to the red
#: room", "then *up* into the green room" (read as a movement, it wins over the room)
_WAY_TO_ROOM = re.compile(
    r"(?<= )(?:up|down|north|south|east|west|left|right|upstairs|downstairs)"
    r"(?: here| there)? "  # "then back up here to blue"
    rf"(?=(?:to|into|towards?) (?:the )?(?:[a-z]+ )?(?:{COLORS})\b)"
)


_SHAPE_NAMES = phrase_alternation(lx.SHAPE_NAMES)
#: the block first, as Singapore's English puts it: "the yellow chair can bring come here or
#: not?" is "bring the yellow chair come here" (the question's "or not" asks for nothing);
#: or with a comma after it, as a learner may: "chair , please bring to here"
_TOPIC_FIRST = re.compile(
    rf"^ (?P<block>the (?:[a-z]+ )?(?:{phrase_alternation(lx.BLOCK_WORDS)})) can (?:you )?"
    r"(?P<verb>bring|take|push|move|put|carry|send|fetch|get)(?= )"
    rf"|^ (?P<said>(?:the )?(?:[a-z]+ )?(?:{phrase_alternation(lx.BLOCK_WORDS)})) ,"
    r" (?:please )?(?:can you )?(?:please )?(?P<then>bring|take|push|move|put|carry|fetch)"
    r"(?= (?:to|into|in|here)\b)"
)
_OR_NOT_ASKED = re.compile(r"^(?P<asked>.* can .*) or not(?= \.|$)")
#: a block named without "the" after the room that has it: "the room that has green bag"
_HAS_BARE_BLOCK = re.compile(
    r"(?<= room )(?P<has>that has|which has|that contains|which contains|containing|with)"
    rf" (?=(?:{COLORS}) (?:{_SHAPE_NAMES})\b)"
)
#: "off to the yellow room with you": the robot sent off, no block with it (but "the basket
#: to end up in the blue room with you" is both there)
_OFF_WITH_YOU = re.compile(r"(?<= room) with you(?= \.$|$)")
#: a second block named without "the" after a first with it: "the blue backpack and yellow
#: chair both put into red room"
_SECOND_BARE_BLOCK = re.compile(
    rf"(?P<first>\bthe (?:[a-z]+ )?(?:{_SHAPE_NAMES})) and (?=(?:{COLORS}) (?:{_SHAPE_NAMES})\b)"
)
#: a learner's way back: ", after come back blue room" is ", then come back to the blue room"
_AFTER_COMING_BACK = re.compile(r"(?<= ), after (?=(?:come|go|walk|get) back\b)")
_BACK_ROOM = re.compile(
    rf"(?<= )(?P<back>(?:come|go|walk|get) back )(?=(?:the )?(?:{COLORS}) room\b)"
)
#: "go north but one pace": older English's "but" is "only" before a count after a way
_BUT_A_COUNT = re.compile(
    rf"(?<= )(?P<way>{WAYS}) but (?=(?:\d+|a) (?:{phrase_alternation(STEP_NOUN_FORMS)})\b)"
)
#: someone else's words passed on before the request: "my son says go to the yellow room .
#: no wait he says green" (the request is theirs; "no wait" still takes back)
_PASSED_ON = re.compile(
    r"(?:(?<=^)|(?<= \.)|(?<= ,)|(?<= wait)) (?:(?:my|our|the) [a-z]+|he|she|they)"
    r" (?:says|said|wants|asks)(?: (?:to|that))?(?= (?:go|take|bring|put|move|push|get|walk"
    rf"|head|visit|avoid|{COLORS}|the)\b)"
)
#: a block or a room named with its colour after it: "the basket of crimson hue" (crimson is
#: red by then), "the room of a green colour", "the chair of blue": the colour's, as any
_OF_A_COLOR = re.compile(
    rf" the (?P<thing>{_SHAPE_NAMES}|room) of (?:an? |the )?(?P<color>{COLORS})"
    r"(?: (?:hue|colour|color|shade|tint|tone))?(?= |$)"
)
#: how long a room is kept, which asks for nothing more: "hang out in magenta for a bit",
#: "stay in the green room , until i say", "wait there for now" (the spans of
#: :data:`~draggn.language.lexicon.STAYING_FOR`)
_KEPT_FOR = re.compile(
    rf"(?<= )(?P<place>{COLORS}|room|there|here)(?: (?:,|\.))?(?: (?:"
    rf"{phrase_alternation(lx.STAYING_FOR)}))+(?= ,| \.| and| then|$)"
)
#: the other room asked for, then named: "not that one , the other room . the green one" is
#: the green room (what the robot did before is no room to keep out of)
_OTHER_NAMED = re.compile(
    r"(?<= )(?:not (?:that|this) (?:1|one|room) , )?the other (?:room|1|one) [,.] (?:the )?"
    rf"(?P<color>{COLORS})(?: room| 1| one)?(?= ,| \.|$)"
)
#: where the speaker is, then "come here": "i'm in the yellow room , come here" is going there
_COME_WHERE_I_AM = re.compile(
    rf"^ (?:i'm|im|i am|we're|we are) (?:in|at) the (?P<color>{COLORS}) room (?:,|\.|so|and)"
    r"(?: so)? (?:please )?(?:come|get|get over) (?:over )?(?:here|to me)(?= ,| \.| now| please|$)"
)
#: staying "here" in the room it names: "stay right where you are in the blue room"
_STAY_HERE_IN = re.compile(
    r"(?<= )(?P<stay>stay|wait|remain) (?:right )?here (?=(?:in|inside) the [a-z]+ room\b)"
)
#: the next room of a route said with "after that" after it: "head to the green room , and
#: the blue room after that"
_ROOM_AFTER_THAT = re.compile(
    rf"(?: ,)? and (?:then )?(?P<room>the (?:{COLORS}) room|(?:{COLORS})) after that"
    r"(?= ,| \.|$)"
)
#: the robot named as who stays at the end: "... then you wait in the yellow room", "... but
#: you stay in red" (the robot ends there: "and wait in red"; "and you go to ..." the models
#: know)
_YOU_NEXT = re.compile(
    r"(?<= )(?P<join>and then|then|and|but) (?:you|u) (?P<verb>stay|wait|remain)\b"
)
#: a room said over and over with nothing between: "yellow room yellow room yellow room"
_ROOM_OVER_AND_OVER = re.compile(rf"(?<= )(?P<room>(?:the )?(?:{COLORS}) room)(?: (?P=room))+\b")
#: ... or with "after" before it, as a learner says "and then": "first visit the magenta room
#: and after the yellow one"
_AND_AFTER = re.compile(
    rf"(?: ,)? and after (?P<room>(?:the )?(?:{COLORS})(?: room| 1| one)?)(?= ,| \.|$)"
)
#: where the block fetched is now, said after the errand: "fetch my backpack please , it's in
#: the green room" (where it is, not where it goes)
_FETCHED_FROM = re.compile(
    rf"(?P<errand>(?<= )(?:bring|fetch|get|grab) (?:the|my|our) (?:[a-z]+ )?(?:{OBJECTS}))"
    r"(?: please)? , (?:it's|it is|its|that's) (?:in|over in|down in|up in|sitting in) the"
    rf" (?:{COLORS}) room(?= ,| \.|$)"
)
#: a block the speaker needs here: "i need the basket here" brings it
_NEEDED_HERE = re.compile(
    r"(?<= )(?:i|we) (?:need|want|'d like|would like|must have) "
    rf"(?P<block>(?:the|my|our|that) (?:[a-z]+ )?(?:{OBJECTS})) (?=(?:over )?here\b)"
)
#: a question asked in frustration, which asks for nothing: "..., is that so hard ?", "...
#: . are you even listening"
_FRUSTRATED = re.compile(
    r"(?: ,| \.)? (?:is (?:that|it|this) (?:so |really |that |too )?(?:hard|difficult"
    r"|complicated|much to ask)|how hard (?:is|can) (?:that|it|this)(?: be)?"
    r"|are you (?:even )?(?:listening|paying attention|deaf|serious|kidding me)"
    r"|(?:do|did|can) you (?:even )?(?:hear|understand) me)(?= ,| \.|$)"
)
#: waiting for more orders, which is waiting: "... and wait for further instructions"
_FURTHER_ORDERS = re.compile(
    r"(?<= )(?P<wait>wait|stand by|hold) for (?:further|more|new|my next|the next)"
    r"(?: instructions?| orders?| commands?| word)?(?= ,| \.|$)"
)
#: laughter between words of a chat, a sentence's end: "im on my lunch break lol just go"
_LAUGHED = re.compile(rf"(?<=[a-z]) (?:{phrase_alternation(lx.LAUGHTER)})(?: [,.])?(?= [a-z])")
#: the block "it" meant, said after it: "bring it here . the basket i mean", "take it to
#: green , i mean the chair"
_IT_MEANT = re.compile(
    r"(?<= )it(?P<said>(?: [a-z']+)+?) (?:\.|,) (?:(?P<first>i mean|i meant) )?"
    rf"(?P<block>the (?:[a-z]+ )?(?:{OBJECTS}))(?(first)|(?: ,)? (?:i mean|i meant))(?= ,| \.|$)"
)
#: two blocks named with "and", each perhaps with its article and colour
_PAIR = rf"(?:the )?(?:[a-z]+ )?(?:{OBJECTS}) and (?:the )?(?:[a-z]+ )?(?:{OBJECTS})"
#: "both" or "together" said after the two blocks it counts, which adds nothing: "the
#: backpack and the chair both put into red", "... together go to green"
_PAIR_BOTH = re.compile(rf"(?<= )(?P<pair>{_PAIR}) (?:both|together)(?= [a-z])")
#: ... or "it", "them" ("off to the room with you" sends no block: see _OFF_WITH_YOU)
_A_BLOCK_SAID = re.compile(rf"\b(?:{OBJECTS}|it|them)\b")
#: a block to be found is a place to go, the room it stands in: "go find the basket" (at
#: the end: "look for the chair . when you find it , ..." says what to do with it)
_FIND_IT = re.compile(
    rf"(?<= )(?:go |come )?(?:and )?(?:find|locate|look for|search for|track down)"
    rf" (?P<block>(?:the |my |your )(?:[a-z]+ )?(?:{OBJECTS}))(?= and (?:stay|wait)\b| \.$|$)"
)
#: a time to wait or to let pass, which the robot has no clock for: "first wait 5 seconds ,
#: then ...", "in 10 minutes , ..." (its count is no count of steps); a wait with nothing
#: after it stays a wait, without its time ("go to red and wait for a bit": it stays there)
_A_WHILE = re.compile(
    r"(?<= )(?:(?:first|just) )?(?:(?P<wait>wait|pause|hold on|hang on|stand by|sit tight)"
    r"(?: for)?|in|after) (?:\d+|a few|a couple of|a|an|some|several)(?: more)? (?:seconds?"
    r"|secs?|minutes?|mins?|moments?|hours?|hrs?|bit|while)(?P<next> ,| \.| then| and)?(?= |$)"
)
#: a deadline, which the robot has no clock for either: "... in under a minute", "by 5pm
#: sharp", "within 2 minutes", "by lunchtime" (at a clause's end; "up by 5" is a count)
_DEADLINE = re.compile(
    r"(?<= )(?:(?:in (?:under|less than|no more than)|within|in|by|before) (?:\d+|a|an|one)"
    r"(?: and a half)? (?:seconds?|secs?|minutes?|mins?|hours?|hrs?|pm|am|o'clock)"
    r"|by (?:noon|midday|midnight|lunch|lunchtime|tonight|tomorrow|the end of the day|eod))"
    r"(?: sharp| tops| max| flat)?(?= ,| \.|$)"
)
#: a block no words describe, which is the one block of a world of one ("take a block to red",
#: "move one of the blocks to green", "bring something to yellow"), or one to ask about in a
#: world of more; "something yellow" is the yellow one
_SOME_BLOCK = re.compile(
    r"(?<= )(?P<verb>(?:bring|take|move|push|put|carry|get|shove|drag|place) )?"
    r"(?:(?:one|1) of the (?:blocks|objects|things|items)|a block|an object|an item"
    r"|any (?:old )?(?:block|object|thing|item)|something|anything|whatever (?:block|object))"
    rf"(?: (?P<color>{COLORS}))?(?= (?:to|into|in|over|up|down|back)\b)"
)
#: what not to forget, which is what to do: "don't forget the backpack , it goes to blue",
#: "don't forget to take the chair"
_DONT_FORGET = re.compile(
    r"(?<= )(?:don't|dont|do not) forget (?:about (?=the )|to (?=[a-z])|(?=the ))"
)
#: a block named, then "it" as the subject after a comma: "the backpack , it goes to blue"
_SUBJECT_AGAIN = re.compile(
    rf"(?<= )(?P<block>the (?:[a-z]+ )?(?:{OBJECTS})) , it "
    r"(?=(?:goes|go|belongs|should|needs|must|has to|can go)\b)"
)


#: where a block should be, said as a wish: "i need the chair in the red room", "the bag
#: should be in the green room", "the basket belongs in the blue room": put it there
_WISH = re.compile(
    rf"(?<= )(?:{_WANTING} (?P<wished>{A_BLOCK}(?: and {A_BLOCK})?)"
    r"(?: (?:moved|put|taken|brought)(?: over| back)?)?(?: (?:together|both))?(?: up| down)?"
    rf"|(?P<owed>the (?:[a-z]+ )?(?:{OBJECTS})|(?<=\. )it)"
    # ("it belongs to young thomas" is whose it is)
    r" (?:(?:should|must|needs to|has to|ought to) (?:be|go|end up)|belongs(?! to ))"
    r"(?: (?:sitting|standing|lying|placed|kept))?)"
    r" (?=(?:in|into|inside|to) |(?:over )?here(?: |$))"
)
#: a state hoped for, which asks for it: "it would be lovely if the basket were in the
#: green room", "i wish the chair was in ...", "ideally the robot would be sitting in the red
#: room", "it'd be nice if you stopped by the red room": the frame goes, the state is asked
_HOPE = re.compile(
    r"(?:^| )(?:(?:it )?(?:would|'d|will|'ll) be (?:so |really |very )?"
    r"(?:nice|lovely|great|good|awesome|cool|ideal|perfect|wonderful|amazing|helpful|best) if"
    r"|it'd be (?:so |really |very )?(?:nice|lovely|great|good|awesome|cool|ideal|perfect"
    r"|wonderful|amazing|helpful|best) if|i wish|i'd love it if|i would love it if|ideally"
    r"|hopefully|i hope|the (?:ideal|best|perfect|dream) (?:outcome|result|scenario|situation"
    r"|ending|end state) (?:is|would be)(?: that| for)?|what (?:i|we) (?:want|need|'d like"
    r"|would like) is(?: that| for)?|all (?:i|we) (?:want|need) is(?: that| for)?"
    r"|(?:at|in|by) the end(?: of (?:it|this|all this|the day))?(?: ,)?"
    # "wouldn't it be funny if ...", "how cool would it be if ...", "is there any way ...",
    # "my kid would be thrilled to see ...", "you know what would make my day ? ..."
    r"|(?:wouldn't|would|won't) it be (?:so |really |very |just )?(?:funny|fun|cool|great|nice"
    r"|something|amazing|awesome|lovely|wonderful|hilarious|neat|sweet) if"
    r"|how (?:cool|great|nice|fun|awesome|amazing|funny|neat) would it be if"
    r"|is there (?:any|some) way(?: that)?"
    r"|(?:i|we|(?:my|our) [a-z]+)(?: would|'d) (?:be [a-z]+|love|like|enjoy) to see"
    r"|(?:you know )?what would (?:really )?make my (?:day|week|year)(?: is)?(?: ,| \.)?)(?= )"
)
_HOPED_BLOCKS = re.compile(
    rf"^ (?P<blocks>{A_BLOCK}(?: and {A_BLOCK})*) (?:were|was|is|are|would be|could be"
    r"|will be|got|ended up|end up|would end up|could end up|to be|to end up)(?: both| all)?"
    r"(?: (?:sitting|standing|lying|placed|put|kept))? (?=(?:in|into|inside|at|right where) )"
)
_HOPED_ROBOT = re.compile(
    r"^ (?:you|u|the robot|it)(?: (?P<by>stopped by|dropped by|swung by|popped by|went to"
    r"|came to|visited)(?= )|(?: (?:were|was|are|is|would be|could be|will be|would end up"
    r"|ended up|got|went|came|to be|to end up))?(?: (?:sitting|standing|waiting|parked"
    r"|hanging out|sat|stood))?(?= (?:in|inside|at) ))"
)
#: a sentence that vouches for the one before, asking nothing: "... ? i think that's right"
#: ("right" there is no direction)
_VOUCHED = re.compile(
    r" (?:,|\.)(?: (?:i think|i guess|i believe|i'm pretty sure|i'm sure|yes|yeah|yep))?"
    r" (?:that's|that is|that should be) (?:right|correct)(?= ,| \.|$)"
)
#: one thing first and another "after that", said at the end: "pass through yellow first and
#: end up in green after that" is "... , then ..."
_FIRST_AND_AFTER = re.compile(
    r" first(?: ,)? and (?:then )?(?P<then>[^,.]*?) (?:after that|afterwards|after|later"
    r"|next)(?= ,| \.|$)"
)
#: who the request is said to, first: "right , class : ...", "okay team , ..." ("right"
#: there is no way to go)
_VOCATIVE = re.compile(
    r"^ (?:(?:right|ok|okay|alright|all right|now|so|listen)(?: ,)? )?(?:class|everyone"
    r"|everybody|folks|guys|team|kids|children|buddy|pal|mate|my friend|little robot)"
    r"(?: ,| \.)(?= )"
)
#: "now" opening a sentence after another, as a teacher goes on: "go to red . good . now
#: green" ("... . now" alone urges: :data:`_URGING`)
_NOW_NEXT = re.compile(r"(?<=[a-z])(?: \.)+ now (?=[a-z])(?!stop\b)")
#: a room to reach said as a time, and what to do there: "when you get to yellow , keep
#: going to red" is "go to yellow , then ..."
_WHEN_THERE = re.compile(
    r"^ (?:when|once|after) (?:you|u|you've|you have) (?:get|arrive|reach|come|are|have reached"
    r"|reached|got|been|been to|been in|visited)"
    rf"(?: to| at| in| into)? (?P<room>{SOME_ROOM}) ,(?: then)? (?=[a-z])"
)
#: a radio operator's call sign and acknowledgement before the order, and its sign-off
#: after: "bravo , hold position in yellow , over", "copy , fall back to green . out"
_NATO = (
    "alpha|bravo|charlie|delta|echo|foxtrot|golf|hotel|india|juliet|kilo|lima|mike|november"
    "|oscar|papa|quebec|romeo|sierra|tango|uniform|victor|whiskey|xray|yankee|zulu"
)
_RADIO_OPEN = re.compile(
    r"^ (?:(?:copy|copy that|roger|roger that|affirmative|wilco)(?: ,| \.) )?"
    rf"(?:(?:{_NATO})(?: unit| team| squad| leader| 1| 2)?(?: ,| \.) )?"
)
_RADIO_CLOSE = re.compile(
    r"(?: ,| \.) (?:over and out|over|out|roger|how copy|copy|stand by|standing by)"
    r"(?:(?: ,| \.) (?:over and out|over|out))?$"
)
#: the robot addressed in the third person, as a formal order does: "the agent shall ...",
#: "the robot is hereby directed to the magenta room" ("to" a place: go there)
_ADDRESSED = re.compile(
    r"^\s+(?:[,.] )?(?:the )?(?:robot|agent|automaton|device|unit|machine)(?: is)?"
    r" (?:to(?= [a-z]+ (?:to|into|the|itself|yourself)\b)|shall|must|will)"
    r"(?: hereby| forthwith)? (?=[a-z])"
)
_DIRECTED = re.compile(
    r"(?<= )(?:(?:the )?(?:robot|agent|automaton|device|unit|machine) )?(?:is|are) "
    r"(?:hereby )?(?:directed|enjoined|instructed|ordered|required|requested|commanded|asked)"
    r" to (?P<place>the )?"
)
#: "both" before the two blocks it counts: "relocate both the bag and the backpack to ..."
_BOTH_BLOCKS = re.compile(
    rf"(?<= )both (?=(?:the )?(?:[a-z]+ )?(?:{OBJECTS}) and (?:the |a |my )?(?:[a-z]+ )?"
    rf"(?:{OBJECTS})\b)"
)  # (not "both baskets and bring them": what it counts is one shape, for the count's check)
#: praise said as a sentence of its own between a lesson's steps: "go to red . good . now
#: green"
_PRAISE = re.compile(
    r"(?<= [,.]) (?:good|good job|well done|nice work|nice job|great job|perfect|excellent"
    r"|nice|very good)(?= [,.]|$)"
)
#: a room taken back by the one it is to be "made": "bring the chair to blue ... hmm , make it
#: yellow actually" is "bring the chair to yellow"
_MAKE_IT = re.compile(
    r"(?: ,| \.)(?: (?:hmm|hm|um|no|wait|actually|sorry|or)(?: ,)?)* (?:make it|make that"
    rf"|change it to|change that to) (?:the )?(?P<color>{COLORS})(?: room| 1| one)?"
    r"(?: (?:actually|instead|please))?(?= ,| \.|$)"
)
#: rooms alone with "to" between, as a route is noted: "yellow to red" ("seq: yellow -> red")
_BARE_ROUTE = re.compile(
    rf"^ (?P<rooms>{SOME_ROOM}(?: to {SOME_ROOM})+)"
    r"(?= ,|$)"
)
#: the room on the way said after or before the goal: "on your way to yellow , drop the chair
#: in green", "go to red , and on the way pass through green": the one on the way first
_ON_THE_WAY = re.compile(
    rf"^ on (?:your|the) way (?:to|into) (?P<goal>{SOME_ROOM})(?: ,)?"
    r" (?:please )?(?P<first>[^.]+)$"
    rf"|^ (?P<goal2>(?:go|head|walk) to {SOME_ROOM})(?: ,)? (?:and )?on the"
    r" way(?: ,)? (?P<first2>[^,.]+)$"
    # ... or after the room on the way: "get to the green room , swing by red on the way"
    rf"|^ (?P<goal3>(?:i want you to |i'd like you to )?(?:go|head|walk|get|end up)"
    rf" (?:to|in|into) {SOME_ROOM})(?: ,| \.)? (?:and )?"
    r"(?P<first3>(?:go to"
    rf"|pass through|go through|stop by|swing by|visit|stop at|pop into) {SOME_ROOM})"
    r" on (?:the|your) way(?: there)?$"
    # ... or the way through it said after the goal: "proceed to green room , route via red"
    # (with its verb: ", via the green room" alone is the models' way through, one goal)
    rf"|^ (?P<goal4>(?:go|head|walk|get|proceed) to {SOME_ROOM}) , (?:and )?(?:go|going"
    rf"|route|routing) (?:via|through) (?P<first4>{SOME_ROOM})$"
    # ... or the room on the way said first: "pop into red on your way to yellow"
    rf"|^ (?P<first5>[a-z]+(?: in| by| over)? (?:to|into|in|by|at) {SOME_ROOM})"
    rf" on (?:the|your) way (?:to|into|over to) (?P<goal5>{SOME_ROOM})$"
)
#: two rooms to visit, and which first: "visit green and yellow , green first"
_WHICH_FIRST = re.compile(
    rf"^ (?:visit|go to) (?:the )?(?P<a>{COLORS})(?: room)? and (?:the )?(?P<b>{COLORS})"
    rf"(?: rooms?)? , (?:the )?(?P<first>{COLORS})(?: room| 1| one)? first$"
)
#: an order passed on from someone else: "my boss says : go to the green room", "the note
#: reads - basket to blue", "sarah told me to tell you : ...", "... says , quote , walk west
#: two steps , unquote"
_REPORTED = re.compile(
    r"^ (?:(?:my|the|our|your) )?(?:[a-z]+ ){0,2}?(?:says|said|told me(?: to tell you)?"
    r"|asked me to tell you|wants me to tell you|wrote|writes|reads|read)(?: that)?(?: ,| :)?"
    r"(?: quote)?(?: ,)? (?=[a-z])"
)
_UNQUOTE = re.compile(r"(?: ,)? (?:unquote|end quote)$")
#: what the robot did before, told, then asked again: "(the log says) you went south 3 times
#: . do that again" is "go south 3 times" (nothing was done in this command to repeat)
_DONE_BEFORE = re.compile(
    r"^ (?:you|u|it|the robot) (?:went|walked|moved|stepped|headed|ran)(?P<how> [^.]+?) \."
    r"(?: (?:now|so|please|ok|okay))? (?:do (?:that|it|the same)|repeat (?:that|it))(?: again)?$"
)
#: a moment asked for before the request, by someone busy with something else: "hang on...
#: ok go into the green room", "one sec . ok . red room"
_PAUSED_FIRST = re.compile(
    r"^ (?:hang on|hold on|one sec|one second|just a sec|just a second|wait a sec"
    r"|wait a second|one moment|just a moment|give me a sec|gimme a sec|1 sec|1 second)"
    r"(?: [,.])+(?: (?:ok|okay|right|alright|so)(?: [,.])*)?(?= [a-z])"
)
#: the robot told it is already where it was sent, as an aside: "go to the blue room ... ah
#: you are already there , ok stay in blue room"
_ALREADY_THERE = re.compile(
    r"(?: ,| \.)? (?:you're|you are|youre|ur|u r|you're already|you are already)"
    r"(?: already)? (?:there|here|in it|in there|in that room)(?= ,| \.|$)"
)
#: a room or a thing found missing while typing, then another meant: "go to the pink room ,
#: oh there isnt one , ok the red one then" is "..., no , the red one" (a correction)
_NONE_THERE = re.compile(
    r" [,.] (?:wait |hmm |hm |ah |oh )*there (?:is no|'s no|isn't|is not|isnt|are no|aren't)"
    r"(?: a| an| any)?(?: [a-z]+)?(?: room| one| 1| rooms)?(?: here)?(?: [,.])"
    r"(?: (?:ok|okay|so|then|i mean|just|well|hmm))*(?= (?:the |go |to |into )?[a-z])"
)
#: two rooms, the first said "first" and the second "after that": "green room first ,
#: magenta after that" is a route
_FIRST_THEN_AFTER = re.compile(
    rf"^ (?:(?P<lead>first) )?(?:go to |visit )?(?P<first>{SOME_ROOM})(?(lead)| first)"
    r"(?: ,| \.)? (?:and )?(?:then )?"
    rf"(?:go to |visit )?(?P<then>{SOME_ROOM}) (?:after that|afterwards|next|second|after)"
    r"(?= ,| \.|$)"
)
#: a block asked for as something to have: "can i have the chair" is "bring me the chair"
_CAN_I_HAVE = re.compile(
    r"^ (?:can|could|may) (?:i|we) (?:please )?(?:have|get|borrow)(?: back)?"
    r" (?=(?:the|that|this|my) )"
)
#: a block fetched, and nothing more said: "fetch basket", "bring the chair pls" is to here
_FETCHED_ALONE = re.compile(
    rf"^ (?:fetch|bring) (?:the |that |my )?(?P<block>(?:[a-z]+ )?(?:{OBJECTS}))"
    r"(?: (?:please|pls|plz|now))?$"
)
#: a block's colour said after its noun, as Romance languages order them, before where it
#: goes: "bring the chair yellow here" is the yellow chair ("move the chair green" alone is
#: to the green room)
_NOUN_THEN_COLOR = re.compile(
    rf"(?<= the )(?P<shape>{_SHAPE_NAMES}) (?P<color>{COLORS})"
    r"(?= (?:here|to|into|over|back|for)\b| , (?:put|take|bring|move|push|carry) it\b)"
    # ... or brought to the user, which says where it goes: "bring me the bag verde and ..."
    rf"|(?<= me the )(?P<shape2>{_SHAPE_NAMES}) (?P<color2>{COLORS})(?= and\b| ,|$)"
)
#: where a block moved is now, said after its errand: "put the yellow chair in the green room ,
#: the chair is very ugly there in red" (a reason, not a second room)
_WHERE_IT_IS_NOW = re.compile(
    rf"(?: ,| \.) (?:the|that|this) (?P<noun>{OBJECTS}) (?:is|looks|'s|seems|sits|stands)"
    rf"(?: [a-z']+)*? in (?:the )?(?:{COLORS})(?: room)?(?: [a-z']+)*$"
)


#: a block set aside at the end that no errand named: "put the chair in the blue room , the
#: bag too , but not the basket" asks nothing of the basket
_NOT_THAT_BLOCK = re.compile(
    rf"(?: ,)? (?:but|and) not (?:the |that )?(?P<noun>{OBJECTS})(?: though| please)?$"
)


def _not_that_block(match: re.Match[str]) -> str:
    """Nothing for a block set aside (:data:`_NOT_THAT_BLOCK`) that the words before it do
    not name, where they name another; the words as typed otherwise."""
    before = match.string[: match.start()]
    named = NAMES_A_BLOCK.search(before) is not None
    return "" if named and not re.search(rf"\b{match['noun']}\b", before) else match[0]


def _where_it_is_now(match: re.Match[str]) -> str:
    """Nothing for a block's place said after its errand (:data:`_WHERE_IT_IS_NOW`); the
    words as typed where no errand before it names that block."""
    before = match.string[: match.start()]
    errand = re.search(rf"\b(?:put|take|move|bring|push|carry|get)\b.*\b{match['noun']}\b", before)
    return "" if errand else match[0]


#: someone beside the user who wants something done, said by the user: "my son wants the
#: robot to bring the red basket over to him", "my daughter wants it to visit the red room"
_ON_BEHALF = re.compile(
    r"^ (?:my|our) (?:little |youngest |eldest |older |younger )?(?:son|daughter|kid|kids|child"
    r"|children|boy|girl|grandson|granddaughter|grandkids|nephew|niece|brother|sister"
    r"|husband|wife|partner|friend|mum|mom|dad|mother|father|grandma|grandpa)"
    r" (?:wants|would like|would love|wishes|asks|is asking|says)(?: for)?"
    r"(?: (?P<doer>the robot|it|you|robot) to)?(?= )"
)
#: ... a thing wanted, with no one said to do it: "my son wants the basket in the green room"
#: (not "my grandma wants to sit in the blue room")
_A_THING_WANTED = re.compile(r" (?:the|a|an|that|this|his|her|their|both|all|every)\b")
#: the one wanting, with the user, named after such a start: "... over to him", "bring her"
_FOR_THEM = re.compile(r"(?<= )(?:(?P<to>to|for) )?(?:him|her|them)(?= |$)")


def _on_behalf(text: str) -> str:
    """A wish of someone beside the user as the user's own: "my son wants the robot to bring
    the basket to him" is "i want you to bring the basket to me" (the one who wants it is
    where the user is)."""
    said = _ON_BEHALF.match(text)
    if said is None or not (said["doer"] or _A_THING_WANTED.match(text, said.end())):
        return text
    rest = _FOR_THEM.sub(lambda m: f"{m['to']} me" if m["to"] else "me", text[said.end() :])
    return (" i want you to" if said["doer"] else " i want") + rest


#: the user's leave to start, which is no condition the robot must check: "whenever ur ready
#: go to the green room", "when you're ready , ..."
_WHEN_READY = re.compile(
    r"^ (?:when|whenever|once) (?:you're|youre|you are|your|ur|u r|u are|you)"
    r" (?:ready|like|want|can)(?: ,)?(?= [a-z])"
)
#: "up here", "down here", "over here": here, where the way is the user's view of it ("bring
#: the basket up here and then ...")
_UP_HERE = re.compile(r"(?<= )(?:up|down|over) here(?= |$)")
#: waiting for the user in a room is being in it: "wait for me at red room"
_WAIT_FOR_ME = re.compile(
    rf"(?<= )wait for (?:me|us) (?:at|in|inside) (?=(?:the )?(?:{COLORS})(?: room)?(?: |$))"
)
#: an insistence before what is asked on the way: "make sure you pass through red"
_MAKE_SURE = re.compile(
    r"(?<= )make sure (?:that )?(?:you |u )?(?:to )?"
    r"(?=(?:pass|visit|stop by|swing by)\b)"
)
#: the robot wanted back with the user: "and then i need you back in here with me"
_BACK_WITH_ME = re.compile(
    r"(?<= )(?:i need|i want|i'd like) (?:you|u) back(?: in| over)?(?: here)?(?: with me)?"
    r"(?= ,| \.|$)"
    # ... or told to come back to the user: "and then come back up to me"
    r"|(?<= )come back (?:up |down |over )?to me(?= ,| \.|$)"
)
#: the robot asked to join the user somewhere: "and come down to join me there" is going
#: there ("down" is no step: read as one, the robot stepped down)
_JOIN_ME = re.compile(r"(?<= )(?:come|go|head)(?: down| up| over)? to join (?:me|us)(?= there\b)")
#: a block got, then brought somewhere as "it": "get the block !! bring it to me"
_GOT_THEN_BROUGHT = re.compile(
    rf"(?<= )(?:get|grab|fetch|find|pick up) (?P<block>(?:the |that |this )?(?:[a-z]+ )?"
    rf"(?:{OBJECTS}))(?: up)? (?:\.|,|and|and then|then)(?: then)? (?:bring|take|carry) it"
    r"(?P<rest> (?:to me|here|back here|back to me|to (?:the )?[a-z]+ room))(?= ,| \.|$)"
)
#: a room called a square of its colour, as a map shows it: "go to the green square on the
#: upper left" (a square alone, with a count, is a step: "2 squares left")
_COLOR_SQUARE = re.compile(rf"(?<= the )(?P<color>{COLORS}) square(?= |$)(?! room\b)")
#: a hedge before the request it softens: "i think put the basket in the blue room" (after a
#: wish is read as a request), "maybe go to the green room"; before anything else ("i think
#: the chair is red") it is kept, and the robot says the words tell rather than ask
_HEDGE = re.compile(
    r"(?<= )(?:i think|i guess|i suppose|i believe|i reckon|i'd say|maybe|perhaps|probably)"
    rf"(?: that)?(?: ,)? (?=(?:{'|'.join(sorted(lx.ASK_VERBS | {'put'}))}) )"
)
#: someone who wants to watch the robot do it, which asks for it: "my daughter wants to watch
#: you drive into the red room", "we'd love to see you push the chair to blue"
_WATCHING = re.compile(
    r"(?<= )(?:(?:i|we|everyone|everybody|they|he|she|(?:my|our|the) [a-z]+(?: [a-z]+)?)"
    r" (?:really )?(?:wants?|wanna|would (?:really )?(?:like|love)|can't wait|is dying"
    r"|are dying)|(?:i'd|we'd|they'd|he'd|she'd) (?:really )?(?:like|love))"
    r" to (?:see|watch) (?:you|u) "
    rf"(?=(?:{'|'.join(sorted(lx.ASK_VERBS | {'put'}))}) )"
)
#: a way said of a room gone to, "the" and no "to" after it: "go up the green room first ,
#: then come back down the blue one" goes to those rooms (read as a way, "down the blue 1" was
#: a step down); a room called "the C one" there is the C room
_ALONG_TO_ROOM = re.compile(
    rf"(?<= )(?P<verb>go|come|come back|head|walk|run|get|pop|nip) (?:up|down|over|along|across)"
    rf" the (?P<color>{COLORS}) (?:room|1|one)(?= ,| \.|$| first\b| then\b| and\b)"
)
#: staying in another room after a block's errand, which is going there after it: "push the
#: chair into the blue room and stay in the green room"
_ERRAND_THEN_STAY = re.compile(
    rf"(?<= )(?:,? )?and (?:then )?(?:stay|wait|remain) in the (?P<color>{COLORS}) room"
    r"(?= ,| \.|$)"
)
#: a narrator telling what the robot does, which asks for it: "the robot fetches the blue
#: backpack and brings it back to the blue room" (its verbs as asked, see :func:`_narrated`)
_NARRATOR = re.compile(
    # (not "it": "it goes in the green room" tells where a block goes)
    r"^ (?:then |now |next )?(?:the robot|robot|the bot|our robot|the little robot) "
    rf"(?=(?:{phrase_alternation(lx.THIRD_PERSON_VERBS)}) )"
)
_NARRATED_VERB = re.compile(rf"(?<= )(?:{phrase_alternation(lx.THIRD_PERSON_VERBS)})(?= )")
#: ... or the robot doing something: "ideally you'd pass through yellow first"
#: what the robot is hoped to have done: "... if you took one step east" (but "visited" and
#: "went to", which say a room, are :data:`_HOPED_ROBOT`'s)
_HOPED_PAST = {
    "took": "take", "moved": "move", "walked": "walk", "stepped": "step", "pushed": "push",
    "brought": "bring", "carried": "carry", "put": "put", "placed": "put", "dragged": "drag",
}  # fmt: skip
_HOPED_DONE = re.compile(rf"^ (?:you|u|the robot) (?P<verb>{'|'.join(_HOPED_PAST)})(?= )")
_HOPED_DOING = re.compile(
    rf"^ (?:you'd|you would|u would|the robot would|it would|you will|you'll|you could"
    r"|u could|you can|the robot could) "
    rf"(?=(?:{'|'.join(sorted(lx.ASK_VERBS - {'be'}))}) )"
)
#: a threat, which asks for what it threatens the robot not to do: "i swear if you don't
#: get to the green room ..." (only as the whole command: "if you don't ..., go ..." is a
#: condition, not a threat)
_THREAT = re.compile(r"^ if (?:you|u) (?:don't|dont|do not) (?=[^,.]*$)")
#: a room to be in before another, said with "before": "go to the red room before the
#: green room", "... before it ends up in the red room": the first, then the other
_BEFORE_GOING = (
    r" before (?:(?:you|it|the robot|going|you go|it goes) )?(?:ever |even )?(?:(?:go|goes"
    r"|going|head|heads"
    r"|heading|end up|ends up|ending up|get|gets|getting|reach|reaches|reaching|visit|visits"
    r"|visiting|enter|enters|entering|arrive|arrives|arriving) )?(?:to |in |into |at )?"
    r"(?P<then>the [a-z]+ room|(?:"
    rf"{COLORS})(?= ,| \.|$))"
)
#: ... or as a way kept out of until then: "go to green before you ever enter red" is to
#: reach green without entering red (the robot stops there)
_BEFORE_EVER = re.compile(
    rf"(?P<first>.*\b(?:room|{COLORS})\b.*?) before (?:you|it|the robot) (?:ever|even) "
    r"(?:go|goes|enter|enters|visit|visits|step|steps|walk|walks|set foot)"
    rf"(?: to| into| in| inside)? (?P<then>{SOME_ROOM})(?= ,| \.|$)"
)
_BEFORE_ROOM = re.compile(rf"(?P<first>.*\b(?:room|{COLORS})\b.*?){_BEFORE_GOING}(?= ,| \.|$)")
#: ... said first: "before you go to the red room , stop by the yellow room"
_BEFORE_SAID_FIRST = re.compile(
    r"^ before (?:you |u |it )?(?:go|goes|head|get|reach|enter)(?: to| into)?"
    rf" (?P<then>(?:the )?(?:{COLORS})(?: room)?) , (?P<first>[^,.]*\b(?:room|{COLORS})\b"
    r"[^,.]*)(?= \.|$)"
)
#: a visit asked for first, after the goal: "go to the yellow room , but go to the magenta
#: room first", "... but first visit magenta"
_VISITING = (
    r"(?:(?:go|head|walk|get) (?:(?:to|into|in|by) )?|visit |pass through |go through "
    r"|stop (?:in|at|by) |drop by |swing by |pop into |call (?:in|into|at) )?"
)
_BUT_FIRST = re.compile(
    rf"^ (?P<goal>(?:go|head|walk|move|get|run)(?: over)? (?:to|into) {SOME_ROOM}) (?:, )?but"
    rf" +(?:first (?:you )?{_VISITING}(?P<said_first>{SOME_ROOM})"
    r"|(?:(?:you )?(?:must|have to|need to) )?"
    rf"{_VISITING}(?P<first>(?:the )?(?:{COLORS})(?: room| 1| one)?) (?:first|before|beforehand))"
    r"(?= ,| \.|$)"
)
#: a visit on the way, said first: "stop by the green room on the way to the red room"
_VISIT_ON_THE_WAY = re.compile(
    rf"^ +(?:go|head|walk|get) (?:to|into) (?P<first>{SOME_ROOM}) on (?:the|your) way (?:to|into)"
    rf" (?P<then>{SOME_ROOM})(?= ,| \.| \?| !|$)"
)
#: ... or said first: "before you go to the red room , visit the green room"
_BEFORE_FIRST = re.compile(rf"^{_BEFORE_GOING} , (?P<first>[^,.]*\b(?:room|{COLORS})\b[^,.]*)$")
#: the robot said to have been somewhere by then: "the robot will have been to the magenta
#: room before ..." is "go to the magenta room"
_BEEN = re.compile(
    r"(?<= )(?:(?:the robot|you|it) )?(?:will |should |must )?have been (?:to|in)(?= )"
)
#: a block called by what it is for or how it is made: "the thing you sit on" is the chair
#: (:data:`~draggn.language.lexicon.SHAPE_USES`), "the woven thing" the basket
_THING = r"(?:thing|one|1|object|item|stuff)"
_BY_USE = re.compile(
    rf"(?<= )the {_THING} (?:that )?(?:you|we|people|u) (?:use to |can |usually |normally )?"
    rf"(?P<use>{phrase_alternation(lx.SHAPE_USES)})(?= |$)"
)
_BY_MAKING = re.compile(rf"(?<= )the (?P<making>{phrase_alternation(lx.SHAPE_MAKINGS)}) {_THING}\b")
#: "go warm up in the red room": in the room, where "up" is no direction
_IDLE_UP = re.compile(
    rf"(?<= )(?:go |come )?(?:{phrase_alternation(lx.IDLE_UP_VERBS)}) up(?= (?:in|inside|at) the )"
)
#: word orders of people new to English, read in the order the models know:
#: "room red" and "room of the green" are "the red room", "the green room"
_ROOM_THEN_COLOR = re.compile(
    r"(?<= )(?:the )?(?:room (?:designated |called |named |labelled |labeled |marked "
    rf"|colou?red |painted )?(?P<color>{COLORS})(?! (?:room|1|{OBJECTS})\b)"
    rf"|room of (?:the )?(?P<of>{COLORS})(?: colou?r)?(?= ,| \.|$))(?= |$)"
)
#: the verb last: "the yellow room you visit", "green room go", "to green room go"
_VERB_LAST = re.compile(
    rf"(?<= )(?:for |to |in |into )?(?P<room>(?:the )?(?:{COLORS}) room) (?:you |u )?"
    r"(?:must |should |have to |need to )?(?:to )?(?P<verb>go|visit|enter|reach|leave|exit)"
    r"(?= ,| \.|$)"
)
#: "robot , room red , you go there": the room, then the request to go there
_ROOM_THEN_THERE = re.compile(
    rf"^ (?:, )?(?P<room>the (?:{COLORS}) room) (?:,|\.) (?:you |u |now |just )?"
    r"(?:go|head|move|walk|get) (?:over )?there$"
)
#: "chair , yellow room , put": the verb that ends the command moved to its start
_PUT_LAST = re.compile(
    rf"^ (?P<what>(?:the )?(?:[a-z]+ )?(?:{OBJECTS})(?: ,)? (?:in |to |into )?(?:the )?"
    rf"(?:{COLORS}) room)(?: ,)? (?P<verb>put|take|bring|move|carry)(?: it)?$"
)
#: "basket here bring", "the red basket to me bring": the block brought, the verb last
_HERE_LAST = re.compile(
    rf"^ (?:[a-z]+ )?(?:, )?(?P<what>(?:the )?(?:[a-z]+ )?(?:{OBJECTS})) (?:here|to me|over here)"
    r" (?:bring|take|carry|fetch|give)(?: please)?$"
)
#: "green room not enter", "the yellow room you must avoid": keep out of it, the room said
#: first (as German or Russian word order has it)
_ROOM_NOT_ENTERED = re.compile(
    rf"(?<= )(?:the )?(?P<color>{COLORS}) room (?:(?:not|no|never|don't) (?:enter|go in|go into"
    r"|visit|go)|(?:you (?:must|should|have to|need to) )?(?:avoid|not enter|never enter"
    r"|stay out of))"
    r"(?= ,| \.|$)"
)
#: "no to red room enter": keep out of it
_NO_ENTER = re.compile(
    rf"(?<= )(?:no|not|never) (?:to |in |into )?(?:the )?(?P<color>{COLORS}) room"
    r" (?:enter|go|go in|go into)(?= ,| \.|$)"
)
#: a clause that only urges ("green room . go .", "red room . now"), after one that says
#: where: it asks for nothing more
_URGING = re.compile(
    r" (?:,|\.) (?:go|now|go now|move|move it|hurry|hurry up|quick|asap|chop chop|already"
    rf"|go go|do it|do it now|{phrase_alternation(lx.URGINGS)})(?= ,| \.|$)"
)
#: "mind popping over to the green room", the "would you" left out
_MIND = re.compile(r"^ mind (?=[a-z]+ing )")
#: a claim asked about, then a request on it: "the chair is in the yellow room , right .
#: if so push it ..." is "if the chair is in the yellow room , push it ..." (for the reader
#: of conditions to check)
_IF_SO = re.compile(
    r"^ (?P<claim>[^.,]+?)(?: ,)? (?:right|correct|yes|yeah|isn't it|is it|no)"
    r" \.(?: if so)?(?: ,)? "
)
#: ... or asked as a question: "is the basket in red ? if so , move it to green" ("if not":
#: unless it is)
_IS_IT_SO = re.compile(
    r"^ (?:is|are) (?P<subject>(?:the |that |your )?[a-z]+(?: [a-z]+)?|you) (?P<where>(?:still )?"
    r"(?:in|inside) [^.,]+) \. (?:(?P<so>if so|then)|(?P<not>if not|otherwise))(?: ,)? "
)
#: the room to visit first, said after the goal: "go to the yellow room , first stopping by
#: the green room", "take the basket to red , but first visit green"
_FIRST_AFTER = re.compile(
    rf"^ (?P<goal>[^,.]*\broom) , (?:but |and )?first (?:of all )?(?:stopping by|stop by"
    r"|going to|go to|visiting|visit|passing through|pass through|going through|through)"
    rf" (?P<via>the (?:{COLORS}) room)$"
)
#: the end of one errand said as a time: "once you're done there , head over to ...",
#: "and when you've finished with that , ..." is "and then ..."
_ONCE_DONE = re.compile(
    r"(?: ,)?(?: and| then| and then)? (?:once|when|after) (?:you're|you are|you have|you've"
    r"|youve|you|that's|that is|this is|it's|it is) (?:done|finished|through|over|there|in there"
    r"|arrived|get there)"
    r"(?: there| here| with that| with it| in there)?(?: ,)?(?= )"
)
#: staying said in words the corpus lacks, before the room to stay in: "then you can rest
#: in the green room", "chill in the red room" (read as "wait", which it has)
_STAY_IN = re.compile(
    rf"(?<= )(?:{phrase_alternation(set(lx.STAYING_VERBS) - {'stay', 'wait', 'remain'})})"
    rf" (?=(?:in|inside|at) (?:the |(?:{COLORS})(?: |$)))"
)
#: "the same direction" as the movement before: "2 steps south , then 3 more in the same
#: direction"; and a count said again for emphasis (", precisely 2 ,") says no more
_SAME_WAY = re.compile(r"(?<= )(?:in the same direction|the same way)(?= ,| \.|$)")
_SAID_EXACTLY = re.compile(r" , (?:precisely|exactly|just|only) \d+(?= ,)")
#: two blocks and where they go, with no verb or article: "backpack and bag into blue"
_TWO_BARE = re.compile(
    rf"^ (?P<first>{_SHAPE_NAMES}) and (?P<second>{_SHAPE_NAMES}) (?:in|into|to|inside) "
)
#: "make the basket be in the green room": put it there
_MAKE_BE = re.compile(
    rf"(?<= )make (?P<made>{A_BLOCK}) (?:be|go|end up|stay) (?=(?:in|into|inside|to) )"
)
#: the request after a wish, which asks for what the wish said: "..., so please drag it
#: over there", "... . could you move it"
_DO_IT = re.compile(
    r" (?:,|\.)(?: so)?(?: (?:could|can|would|will) you)?(?: (?:please|perhaps|maybe|just))*"
    r" (?:move|put|take|bring|shove|drag|push|get|carry|do)"
    r" (?:it|that|them)(?: over)?(?: there)?(?: for me)?(?= ,| \.|$)"
)


#: the block first, its verb after: "basket you bring to blue room", "the bag go out to
#: blue", "the chair must go in the yellow room"
_A_ROOM = rf"(?:the )?(?:{COLORS}) room"
_BLOCK_THEN_VERB = re.compile(
    rf"(?<= )(?P<block>{_PAIR}|(?:the )?(?:[a-z]+ )?(?:{OBJECTS})) (?:(?:you|u) )?"
    r"(?:(?P<verb>bring|take|put|move|carry|push)|(?:must |should |has to |needs to )?go(?:es)?"
    rf"(?: out| over| back)?) (?P<where>(?:to|in|into) {_A_ROOM})(?= ,| \.|$)"
)
#: the robot's own part said first, with "you", before a block's: "you go red room , basket
#: ...": the block's first, the robot's last, where it ends up
_YOU_FIRST = re.compile(
    rf"^ (?:you|u) go (?:to |into |in )?(?P<room>{_A_ROOM}) ,? (?:and )?(?:then )?"
    rf"(?P<rest>(?:take|bring|put|move|carry|push) [^.]*\b(?:{OBJECTS})\b[^.]* {_A_ROOM})$"
)
#: where things should end, listed with the robot first: "robot in red , then chair in
#: yellow", "you in green and the chair in yellow" (a checklist's boxes): the block's
#: errand first, the robot's last, where it ends
_STATES = re.compile(
    rf"(?:^|(?<= ,)|(?<= \.)) (?:(?:post|send|get|put|take|place) (?=yourself))?"
    r"(?:the robot|robot|you|u|me|bot|agent|the agent|yourself) (?:in|at|inside"
    rf"|to) (?P<room>{SOME_ROOM}) (?:,(?: then| and)?|and) (?P<block>(?:the )?(?:[a-z]+ )?"
    rf"(?:{OBJECTS}))"
    rf" (?:in|at|inside|to) (?P<where>{SOME_ROOM})(?= \.|$)"
)
#: where the robot is to stay, said after a block's errand: "... and you remain in the blue
#: room", "... , and you stay in the green room"
_YOU_STAY = re.compile(
    r"(?: ,)? and (?:then )?(?:you|u) (?:remain|stay|wait|be|stand|end up|finish|go)"
    rf" (?:in|at|inside|to|into) (?P<room>{_A_ROOM})(?= ,| \.|$)"
)


#: words that put a clause first or last whatever its place in the command ("last of all ,
#: end up in the green room , but before anything else , pop into the red room")
_FIRST_MARK = re.compile(
    r"\b(?:before anything else|before all else|first of all|first thing|to begin with"
    r"|to start with)\b"
)
_LAST_MARK = re.compile(r"\b(?:last of all|lastly|last thing|at the very end|to finish)\b")
#: what joins a clause to the one before, dropped where clauses are put in their order
_JOINERS = re.compile(r"^(?:(?:but|and|then|so|,)\s+)+")


def _in_said_order(text: str) -> str:
    """``text`` with its clauses in the order their words put them: those marked first
    (:data:`_FIRST_MARK`), then the others as typed, then those marked last, each after
    "then"; as typed where no clause is marked."""
    if not (_FIRST_MARK.search(text) or _LAST_MARK.search(text)):
        return text
    clauses: list[tuple[int, str]] = []
    rank = 1
    for part in re.split(r" [,.] ", text.strip()):
        part = _JOINERS.sub("", part.strip())
        if _FIRST_MARK.search(part):
            rank = 0
        elif _LAST_MARK.search(part):
            rank = 2
        said = _JOINERS.sub("", _LAST_MARK.sub("", _FIRST_MARK.sub("", part)).strip())
        if said:
            clauses.append((rank, said))
            rank = 1
    ordered = [said for _, said in sorted(clauses, key=lambda clause: clause[0])]
    return " " + " , then ".join(ordered)


def _in_english_order(text: str) -> str:
    """``text`` in the word order the models know where it is a learner's (see
    :data:`_ROOM_THEN_COLOR`, :data:`_VERB_LAST`, :data:`_PUT_LAST`, :data:`_NO_ENTER`)."""
    text = _ROOM_THEN_COLOR.sub(lambda m: f"the {m.group('color') or m.group('of')} room", text)
    text = _NO_ENTER.sub(lambda m: f"never enter the {m.group('color')} room", text)
    text = _ROOM_NOT_ENTERED.sub(lambda m: f"never enter the {m.group('color')} room", text)
    # ("first the yellow room you visit": the models know "go to" best)
    text = _VERB_LAST.sub(
        lambda m: f"{'leave' if m['verb'] in ('leave', 'exit') else 'go to'} {m['room']}", text
    )
    text = _HERE_LAST.sub(
        lambda m: f" bring {'' if m['what'].startswith('the ') else 'the '}{m['what']} here", text
    )
    text = _ROOM_THEN_THERE.sub(lambda m: f" go to {m.group('room')}", text)
    text = _BLOCK_THEN_VERB.sub(
        lambda m: f"{m.group('verb') or 'take'} {m.group('block')} {m.group('where')}", text
    )
    stay = _YOU_STAY.search(text)
    if stay is not None and NAMES_A_BLOCK.search(text[: stay.start()]):
        text = text[: stay.start()] + f" , then go to {stay.group('room')}" + text[stay.end() :]
    text = _STATES.sub(
        lambda m: f" put {m.group('block')} in {m.group('where')} , then go to {m.group('room')}",
        text,
    )
    text = _YOU_FIRST.sub(lambda m: f" {m.group('rest')} , then go to {m.group('room')}", text)
    return _PUT_LAST.sub(lambda m: f" {m.group('verb')} {m.group('what')}", text)


def _way_before(text: str, typed: str) -> str:
    """The way of the last movement of ``text`` ("south" in "2 steps south , then 3 more
    the same way"); ``typed`` where there is none."""
    movement = last_movement(text)
    return typed if movement is None else movement[0]


#: a block taken along where the robot goes: "(on your way to yellow) pick up the chair and
#: take it with you"
_CARRIED_ALONG = re.compile(
    rf"(?:pick up|pick|get|grab|take|fetch|collect) (?P<block>{A_BLOCK})(?: up)?(?: ,)?"
    r" (?:and )?(?:take|bring|carry) it (?:with you|along(?: with you)?)"
)


#: a room visited on the way, said as the corpus says a visit
_VISITED = re.compile(r"^(?:pass through|go through|stop by|swing by|visit|stop at|pop into)\b")


def _on_the_way(match: re.Match[str]) -> str:
    """What :data:`_ON_THE_WAY` asks: the errand on the way, then the room it was on the way
    to ("pass through green" on the way is a visit)."""
    goal = match.group("goal")
    if goal is not None:
        if carried := _CARRIED_ALONG.fullmatch(match.group("first")):
            return f" take {carried.group('block')} to {goal} and wait there"
        return f" {_VISITED.sub('go to', match.group('first'))} , then go to {goal}"
    if match.group("goal4") is not None:
        return f" go to {match.group('first4')} , then {match.group('goal4')}"
    if match.group("goal5") is not None:
        first = re.sub(r"^.*? (?=(?:the )?[a-z]+(?: room)?$)", "", match.group("first5"))
        return f" go to {first} , then go to {match.group('goal5')}"
    first = _VISITED.sub("go to", match.group("first2") or match.group("first3"))
    return f" {first} , then {match.group('goal2') or match.group('goal3')}"


def _which_first(match: re.Match[str]) -> str:
    """ "visit green and yellow , green first" is "go to green , then go to yellow"."""
    first, a, b = match.group("first"), match.group("a"), match.group("b")
    if first not in (a, b):
        return match.group(0)
    other = b if first == a else a
    return f" go to the {first} room , then go to the {other} room"


def _as_condition(match: re.Match[str]) -> str:
    """What :data:`_IS_IT_SO` asks: "if the basket is in red , ..." ("unless" for "if not")."""
    subject = match.group("subject")
    verb = "are" if subject == "you" else "is"
    opener = "if" if match.group("so") else "unless"
    return f" {opener} {subject} {verb} {match.group('where')} , "


def _in_order_before(text: str) -> str:
    """``text`` with rooms said with "before" in the order they are to be reached
    (:data:`_BEFORE_FIRST`, :data:`_BEFORE_EVER`, :data:`_BEFORE_ROOM`)."""
    text = _BEFORE_FIRST.sub(lambda m: f" {m.group('first')} , then go to {m.group('then')}", text)
    text = _BEFORE_SAID_FIRST.sub(lambda m: f" {m['first']} , then go to {m['then']}", text)
    text = _BEFORE_EVER.sub(lambda m: f"{m.group('first')} avoiding {m.group('then')}", text)
    return _BEFORE_ROOM.sub(lambda m: _first_then(m["first"], m["then"]), text)


def _first_then(first: str, then: str) -> str:
    """A room to reach after ``first``: ", then go to" it, or, after a room passed through,
    "to reach" it ("pass through green before you reach red" as the corpus says it)."""
    if first.split()[:2] == ["pass", "through"]:
        return f"{first} to reach {then}"
    return f"{first} , then go to {then}"


def _made(text: str) -> str:
    """``text`` with :data:`_MAKE_IT` read: the last colour said before it made the one it
    names, the mark gone; as typed if no colour comes before."""
    match = _MAKE_IT.search(text)
    if match is None:
        return text
    before = text[: match.start()].split(" ")
    colors = [i for i, word in enumerate(before) if word in lx.COLOR_NAMES]
    if not colors:
        return text
    before[colors[-1]] = match.group("color")
    return " ".join(before) + text[match.end() :]


def _hoped_for(text: str) -> str:
    """``text`` with a state hoped for (:data:`_HOPE`) asked for: "it would be great if the
    chair and the basket were both in the blue room" is "put the chair and the basket in the
    blue room", "ideally the robot would be sitting in the red room" "go in the red room",
    "it'd be nice if you stopped by the red room" "go to the red room". A hope of no state
    the robot can make is left as it was."""
    match = _HOPE.search(text)
    if match is None:
        return text
    rest = text[match.end() :]
    blocks = _HOPED_BLOCKS.match(rest)
    if blocks is not None:
        return f"{text[: match.start()]} put {blocks.group('blocks')} {rest[blocks.end() :]}"
    doing = _HOPED_DOING.match(rest)
    if doing is not None:  # "ideally you'd pass through yellow first ...": pass through it
        return f"{text[: match.start()]} {rest[doing.end() :]}"
    done = _HOPED_DONE.match(rest)
    if done is not None:  # "how cool would it be if you took one step east": take it
        return f"{text[: match.start()]} {_HOPED_PAST[done.group('verb')]}{rest[done.end() :]}"
    robot = _HOPED_ROBOT.match(rest)
    if robot is not None:
        going = "go to" if robot.group("by") else "go"
        return f"{text[: match.start()]} {going}{rest[robot.end() :]}"
    return text


def _the_block_meant(match: re.Match[str]) -> str:
    """ "take a block" -> "take the block"; "something yellow" -> "the yellow block"."""
    color = f"{match.group('color')} " if match.group("color") else ""
    return f"{match.group('verb') or ''}the {color}block"


def _no_while(match: re.Match[str]) -> str:
    """A wait before what comes next goes; one at the end stays, without its time."""
    if match.group("wait") is not None and match.end() == len(match.string):
        return match.group("wait")
    return {" then": "then", " and": "and"}.get(match.group("next") or "", "")


def _granting(match: re.Match[str]) -> str:
    return f"put {match.group('wished') or match.group('owed')} "


#: words a pause may part from the words they lead ("go to the , um , the green room"): a
#: mark after one of them is a pause, and the word said again after it is said once
_LEADING_WORDS = frozenset({"the", "a", "an", "to", "into", "onto"})  # not "go in ."
#: words after "whatever" that make it name something: "whatever is in the red room"
_WHATEVER_NAMES = frozenset({"is", "sits", "block", "object", "thing", "item"})
#: words that join what follows to what went before, left with nothing after them
_DANGLING = frozenset({"then", "and"})


def without_pauses(words: Sequence[str]) -> list[str]:
    """``words`` without hesitations (:data:`~draggn.language.lexicon.HESITATIONS`) and the
    pauses they leave: "in the , um , the green room" is "in the green room", "uh , so ,
    the chair" is "so , the chair". A mark after a mark is one mark (a sentence's end if
    either ends one); none is left at the start or the end. A clause said again, longer,
    after a hesitation was begun again: "go west , uh , go west once" is "go west once"."""
    kept: list[str] = []
    hesitated: set[int] = set()  # where in ``kept`` a hesitation was dropped
    for index, word in enumerate(words):
        following = words[index + 1] if index + 1 < len(words) else ""
        # "whatever room it's in" chooses a room: no interjection before a room's noun
        # ... nor before what it names: "push whatever is in the magenta room"
        chooses = following in lx.ROOM_NAMES or following in _WHATEVER_NAMES
        chooses = chooses or following == "you"  # "whatever you do", a saying read later
        if word in lx.HESITATIONS or (word in lx.INTERJECTIONS and not chooses):
            hesitated.add(len(kept))
            continue
        if word in READ_MARKS:
            if kept and kept[-1] in READ_MARKS:
                kept[-1] = "." if "." in (word, kept[-1]) else ","
            elif kept and kept[-1] not in _LEADING_WORDS:
                kept.append(word)
            elif kept:
                hesitated.add(len(kept))  # a pause: "go to the , go to the red room"
            continue
        if kept[-1:] == [word] and word in _LEADING_WORDS:
            continue  # "the the green room"
        kept.append(word)
    while kept and kept[-1] in READ_MARKS:
        kept.pop()
    return _begun_again(kept, hesitated)


def _begun_again(words: list[str], hesitated: set[int]) -> list[str]:
    """``words`` without a clause that a hesitation cut off and the next clause says again,
    from its first word, with more ("go west , uh , go west once": the robot goes once), or
    a phrase cut off after a leading word and begun again ("go to the , uh , go to the red
    room": read as typed, "go to the go to the red room")."""
    for at in sorted(hesitated, reverse=True):
        if 0 < at < len(words) and words[at - 1] in _LEADING_WORDS:
            opened = max((i for i in range(at) if words[i] in READ_MARKS), default=-1)
            cut_off = words[opened + 1 : at]
            if words[at : at + len(cut_off)] == cut_off and len(words) > at + len(cut_off):
                del words[opened + 1 : at]
            continue
        mark = at if at < len(words) and words[at] in READ_MARKS else at - 1
        if not 0 < mark < len(words) - 1 or words[mark] not in READ_MARKS:
            continue
        opened = max((i for i in range(mark) if words[i] in READ_MARKS), default=-1)
        closed = next((i for i in range(mark + 1, len(words)) if words[i] in READ_MARKS), None)
        cut_off, again = words[opened + 1 : mark], words[mark + 1 : closed]
        longer = len(again) > len(cut_off) and set(cut_off) <= set(again)
        if cut_off and ((longer and again[0] == cut_off[0]) or _recounted(cut_off, again)):
            del words[opened + 1 : mark + 1]
    return words


def _recounted(cut_off: Sequence[str], again: Sequence[str]) -> bool:
    """Whether ``again``, said after a hesitation, counts again the movement ``cut_off`` made:
    the same one way, another count ("2 cells right , er , 1 cell right" is one cell; with
    no hesitation, two movements)."""

    def way_and_count(clause: Sequence[str]) -> tuple[set[Action], list[str]]:
        ways = {lx.HEADING[w] for w in clause if w in lx.HEADING}
        return ways, [w for w in clause if w.isdigit()]

    (ways, counts), (ways_again, counts_again) = way_and_count(cut_off), way_and_count(again)
    one_count = len(counts) == len(counts_again) == 1 and counts != counts_again
    return len(ways) == 1 and ways == ways_again and one_count


def said_again(words: list[str]) -> list[str]:
    """``words`` without a direction said alone and then again as a movement of its own:
    "right , 1 square to the right" and "west . go west 3 steps" are the movement said in
    full (read as two, the robot would go once more); "left , then 2 steps left" goes on, and
    stays."""
    for index, word in enumerate(words):
        alone = (index == 0 or words[index - 1] in READ_MARKS) and word in lx.HEADING
        if not alone or words[index + 1 : index + 2] not in ([","], ["."]):
            continue
        clause = list(itertools.takewhile(lambda w: w not in CLAUSE_OPENERS, words[index + 2 :]))
        counted = any(w.isdigit() or w in STEP_NOUN_FORMS for w in clause)
        if clause and clause[0] not in CLAUSE_OPENERS and word in clause and counted:
            return words[:index] + words[index + 2 :]
    return words


_THE_OTHER = re.compile(r"\bthe (?:other|remaining)\b")


def _without_emphasis(words: list[str]) -> list[str]:
    """``words`` without sentences that only say again a counted movement's count or way:
    "go west 4 times . 4 . west" is "go west 4 times" (the robot would go west once more);
    "left . left ." says no count, and each is a step; "go west 2 times . west , west" cheers
    the count on, as often as it said. A room's colour said again alone after the sentence
    that named it says no more either: "the green room . green" is the green room."""
    kept: list[str] = []
    said: set[str] = set()
    most = 0
    named: set[str] = set()  # the colours of the sentence before
    for sentence in " ".join(words).split(" . "):
        parts = sentence.split()
        ways = [w for w in parts if w in lx.HEADING]
        echoed = all(w in said or w in READ_MARKS for w in parts) and len(ways) <= most
        if said and parts and echoed:
            continue
        colors = {w for w in parts if w in lx.COLOR_NAMES}
        if len(named) == 1 and colors == named and set(parts) <= {*colors, "the", "room"}:
            continue
        named = colors
        counted = [w for w in parts if w.isdigit()]
        most = max(map(int, counted), default=0)
        said = {*counted, *(w for w in parts if w in lx.HEADING)} if counted else set()
        kept += [".", *parts] if kept else parts
    return kept


#: verbs of going, which with "in" keep out of a room set aside
_GOING_IN = frozenset({"go", "walk", "step", "move", "head", "get", *lx.GOING_VERBS})


def _keeps_out(aside: Sequence[str]) -> bool:
    """Whether a clause set aside keeps out of a way: a way through ("don't go through the
    red room"), or going in ("don't go in the yellow room", "dont walk inside green"; "not in
    the yellow room , in the green room" is only the room set aside)."""
    if _A_WAY_THROUGH.intersection(aside):
        return True
    return bool(_GOING_IN.intersection(aside)) and bool({"in", "inside"}.intersection(aside))


def _moves(text: str) -> bool:
    """Whether ``text`` says a way to move ("go south 2 times", before "but not east")."""
    return any(word in lx.HEADING for word in text.split())


def _set_aside(text: str) -> str:
    """``text`` without a leading clause that sets a room or way aside for the one meant
    (:data:`_SET_ASIDE`), when what follows says where to go and the clause keeps out of no
    way through."""
    match = _SET_ASIDE.match(text)
    if match is None or _keeps_out(match.group("aside").split()):
        return text
    rest = re.sub(r"^ (?:just |but |instead )+", " ", text[match.end() :])
    if _THE_OTHER.search(rest):  # what was set aside says which is "the other"
        return text
    return rest if says_where(rest.split()) else text


def _buried_request(text: str) -> str:
    """The request of a long sentence that buries it among other things (see
    :data:`_BURIED_FRAME`): from after its last frame to where an explanation begins; the
    text as typed where it is short, has a mark in it, or no frame past its opening."""
    words = text.split()
    if len(words) < _BURIED_LENGTH or any(w in (",", ".") for w in words):
        return text
    frames = [m for m in _BURIED_FRAME.finditer(text) if says_where(text[m.end() :].split())]
    if not frames or len(text[: frames[-1].start()].split()) < _BURIED_FRAME_AFTER:
        return text
    request = text[frames[-1].end() :]
    tail = _AFTER_THE_REQUEST.search(request)
    return " " + (request[: tail.start()] if tail else request).strip()


#: the fewest words before the frame of a buried request (one near the start is no burial)
_BURIED_FRAME_AFTER = 6


def _last_counted(match: re.Match[str]) -> str:
    """The last of numbers counted out one by one ("1 , 2 , 3"), as typed where they do not
    count up by one."""
    numbers = [int(n) for n in match.group(0).split(" , ")]
    return str(numbers[-1]) if numbers == list(range(1, len(numbers) + 1)) else match.group(0)


def _after_where(pattern: re.Pattern[str], text: str) -> str:
    """``text`` without the matches of ``pattern`` that follow words saying where to go
    (they ask for nothing more: ". go", ", it's been there for ages"); others are kept."""
    return pattern.sub(lambda m: "" if says_where(text[: m.start()].split()) else m.group(0), text)


def _after_a_room(pattern: re.Pattern[str], text: str) -> str:
    """``text`` without the matches of ``pattern`` that follow a room named by its colour
    ("come to me , i'm in the green room" names where to go in the aside, and keeps it)."""
    return pattern.sub(
        lambda m: "" if any(w in lx.COLOR_NAMES for w in text[: m.start()].split()) else m[0],
        text,
    )


def _stay_after_errand(match: re.Match[str], text: str) -> str:
    """ ", then go to the C room" after a block's errand to another room; as typed else."""
    before = text[: match.start()]
    if not NAMES_A_BLOCK.search(before) or f" {match['color']} room" in before:
        return match.group(0)
    return f", then go to the {match['color']} room"


def _narrated(text: str) -> str:
    """``text`` told as a story of the robot ("the robot goes to the red room and waits")
    as asked of it ("go to the red room and wait"); unchanged if it opens otherwise."""
    told = _NARRATOR.sub(" ", text)
    if told == text:
        return text
    return _NARRATED_VERB.sub(lambda m: lx.THIRD_PERSON_VERBS[m.group(0)], told)


def without_wrappers(words: Sequence[str]) -> list[str]:
    """``words`` without the thanks and conditions a request is wrapped in
    (:data:`~draggn.language.lexicon.COURTESIES`, with the "and" or comma joining them) and
    without the frames it opens with (:data:`~draggn.language.lexicon.REQUEST_FRAMES`). Their
    words ask for nothing, yet the ones the models do know are read: "red room , please & thank
    you" is "red room , please and you", and "you" sways the reading to another room."""
    texted = [lx.TEXTED.get(word, word) for word in without_pauses(words)]
    text = steps_said.bearings_said(steps_said.without_beats(" " + " ".join(texted)))
    text = _PAUSED_FIRST.sub(" ", _COLOR_SQUARE.sub(r"\g<color> room", text))
    text = _ALREADY_THERE.sub("", _NONE_THERE.sub(" , no ,", text))
    text = _FIRST_THEN_AFTER.sub(lambda m: f" go to {m['first']} , then go to {m['then']}", text)
    text = _CAN_I_HAVE.sub(" bring me ", text)
    text = _FETCHED_ALONE.sub(lambda m: f" bring the {m['block']} here", text)
    text = _NOT_THAT_BLOCK.sub(_not_that_block, _WHERE_IT_IS_NOW.sub(_where_it_is_now, text))
    text = _NOUN_THEN_COLOR.sub(
        lambda m: f"{m['color'] or m['color2']} {m['shape'] or m['shape2']}", text
    )
    text = _on_behalf(_WHEN_READY.sub(" ", text))
    text = _MAKE_SURE.sub("", _WAIT_FOR_ME.sub("wait in ", _UP_HERE.sub("here", text)))
    text = _JOIN_ME.sub("go", _BACK_WITH_ME.sub("come back here", text))
    text = _GOT_THEN_BROUGHT.sub(lambda m: f" bring {m['block']}{m['rest']}", text)
    text = places.from_my_side(text)
    text = _narrated(_LAUGHED.sub(" .", text))
    text = _FRUSTRATED.sub("", _KEPT_FOR.sub(r"\g<place>", text))
    text = _FURTHER_ORDERS.sub(r"\g<wait>", text)
    text = _ROOM_AFTER_THAT.sub(lambda m: f" , then go to {m['room']}", text)
    text = _AND_AFTER.sub(lambda m: f" , then go to {m['room']}", text)
    text = _ROOM_OVER_AND_OVER.sub(r"\g<room>", text)
    text = places.rooms_as_seen(text)
    text = _YOU_NEXT.sub(lambda m: f"{m['join'].replace('but', 'and')} {m['verb']}", text)
    text = _FETCHED_FROM.sub(
        lambda m: re.sub(r"^\S+ (?:the|my|our) ", "bring the ", m["errand"]), text
    )
    text = _NEEDED_HERE.sub(lambda m: f"bring {m['block']} ", text)
    text = _COME_WHERE_I_AM.sub(lambda m: f" go to the {m['color']} room", text)
    text = _OTHER_NAMED.sub(lambda m: f"go to the {m['color']} room", text)
    text = _OF_A_COLOR.sub(lambda m: f" the {m['color']} {m['thing']}", text)
    text = _PAIR_BOTH.sub(r"\g<pair>", text)
    text = _IT_MEANT.sub(lambda m: f"{m['block']}{m['said']}", text)
    text = _OR_NOT_ASKED.sub(r"\g<asked>", text)
    text = _TOPIC_FIRST.sub(lambda m: f" {m['verb'] or m['then']} {m['block'] or m['said']} ", text)
    text = _BUT_A_COUNT.sub(r"\g<way> ", text)
    text = _BACK_ROOM.sub(r"\g<back>to ", _AFTER_COMING_BACK.sub(", then ", text))
    text = _ERRAND_THEN_STAY.sub(lambda m: _stay_after_errand(m, text), text)
    text = _ALONG_TO_ROOM.sub(lambda m: f"{m['verb']} to the {m['color']} room", text)
    text = _DONT_FORGET.sub("", _RIGHT_OPENER.sub("", text))
    text = _BUT_NO.sub(lambda m: f"{m['but']} not ", _ROOM_WHICH_HAS.sub("that has", text))
    text = _NONE_ALLOWED.sub(r"avoid \g<room>", _SENTENCE_NO.sub(_kept_out_of, text))
    text = _TEN_BETWEEN_ROOMS.sub(r"\g<room> then ", text)
    text = _BLOCK_NEEDS_TO_GO.sub(lambda m: f" take {m['block']} ", text)
    text = _buried_request(text)
    text = message_body(text)
    text = registers.shown_by_going(from_the_side_faced(registers.room_nouns_said(text)))
    text = places.the_map_named(_PASSED_ON.sub("", text))
    text = rooms_counted(_GO_ON.sub(lambda m: m.group("verb"), text))
    text = _GO_AT.sub("go to ", text)
    text = _NAMED_AFTER.sub(
        lambda m: (
            f"{m.group('to') or ('to ' if m.group('where') else '')}the {m.group('color')} room"
        ),
        text,
    )
    text = _SOME_BLOCK.sub(_the_block_meant, text)
    text = _COURTESY.sub("", _hoped_for(politeness.without_courtesy(text)))
    text = _WHICH_ASIDE.sub("", text)
    text = _DONE_AT_END.sub("", _LAST_PLEASE.sub("", text))
    text = _NOW_NEXT.sub(" . then ", _PRAISE.sub("", _VOCATIVE.sub("", text)))
    if _REPORTED.match(text):
        text = _UNQUOTE.sub("", _REPORTED.sub(" ", text))
    text = _DONE_BEFORE.sub(lambda m: f" go{m.group('how')}", text)
    text = _made(text)
    text = errands.said_again_or_there(text)
    text = _BARE_ROUTE.sub(
        lambda m: " go to " + " , then go to ".join(m.group("rooms").split(" to ")), text
    )
    text = _ON_THE_WAY.sub(_on_the_way, text)
    text = _WHICH_FIRST.sub(_which_first, text)
    text = errands.picked_and_dropped(text)
    text = _WHEN_THERE.sub(lambda m: f" go to {m.group('room')} , then ", text)
    text = _IS_IT_SO.sub(_as_condition, text)
    text = _DONT_WAKE.sub(lambda m: f"avoid the {m['color']} room", text)
    text = _set_aside(_THREAT.sub(" ", _IF_SO.sub(lambda m: f" if {m.group('claim')} , ", text)))
    text = _FIRST_AFTER.sub(lambda m: f" go to {m.group('via')} , then {m.group('goal')}", text)
    text = _in_said_order(text)
    text = _IDLE_UP.sub("go", _ONCE_DONE.sub(" and then", text))
    text = _FIRST_AND_AFTER.sub(lambda m: f" , then {m.group('then')}", text)
    text = _STAY_IN.sub("wait ", text)
    text = _BY_USE.sub(lambda m: f"the {lx.SHAPE_USES[m.group('use')].value}", text)
    text = _BY_MAKING.sub(lambda m: f"the {lx.SHAPE_MAKINGS[m.group('making')].value}", text)
    text = _WHERE_I_WANT.sub(lambda m: f"go to the {m.group('color')} room", text)
    text = _WANTED_IN.sub("go ", text)
    text = _PASSIVE.sub(lambda m: f"take {m.group('block') or m.group('bare')}", text)
    text = registers.rules_said(text)
    text = _LAVA.sub(lambda m: f"avoid the {m['color'] or m['slept']} room", text)
    text = _ROOM_DONE.sub("visit ", _THROUGH_FIRST.sub(r"\g<verb> through", text))
    text = _FROM_THERE.sub(r"\g<then>", _WAY_HERE.sub(lambda m: m["back"] or "", text))
    text = _STEPS_BACK_WHERE.sub(r"\g<steps>", _RIGHT_BACK.sub("", text))
    text = _NO_STEPS.sub("", _BOTH_TO.sub(r"\g<last> ", _IT_GOES.sub(" ", text)))
    text = _AN_AND.sub("and ", text)
    text = _after_where(_SAID_AGAIN_COUNT, _after_where(_LIKENESS, text))
    text = _MOVE_LIKE.sub(lambda m: m.group("verb"), text)
    text = _after_where(_SIMILE, text)
    text = _COUNTED_OUT.sub(_last_counted, text)
    text = _after_where(_THATS_THE_PLACE, text)
    text = _BACK_IT_UP.sub("go", text)
    text = _NORTHERN_THE.sub("the", text)
    text = _WAY_TO_THE_ROOM.sub(lambda m: f"{m['way']} to ", text)
    text = _CARRY_YOURSELF.sub("go", text)
    text = _THEN_ON_TO.sub(lambda m: f"{m['then']} go to ", _GO_ON_OPENER.sub("", text))
    text = _ANOTHER_STEP.sub(lambda m: f"2 steps {m['way']}", text)
    text = _HOLD_THERE.sub(
        lambda m: m[0] if m["it"] and NAMES_A_BLOCK.search(text[: m.start()]) else "and wait",
        text,
    )
    text = _NEXT_DOOR.sub("the room next to this room", text)
    text = _STAY_FOR.sub(lambda m: f"{m['verb']} in {m['room']}", text)
    text = _GO_AND_STAY.sub("go to ", text)
    text = _MAKE_IT_COUNT.sub(" make that", text)
    text = _THEN_WAIT_IN.sub(lambda m: f"{m['then']} go to ", text)
    text = _END_THE_RUN.sub("finish", text)
    text = _CROSS.sub("go through ", text)
    text = _FIND_IT.sub(lambda m: f"go to the room with {m.group('block')}", text)
    text = _SKIPPED.sub(lambda m: f"avoid the {m.group('color') or m.group('named')} room", text)
    text = errands.without_blocks_left_be(text)
    text = _NEED_YOU_IN.sub("go ", text)
    text = registers.end_state_wished(text)
    text = _BEEN.sub("go to", text)
    if " before " in text:  # (the patterns scan the whole text: only where they may match)
        text = _in_order_before(text)
    text = errands.with_the_robot(text)
    text = _ON_A_ROOM.sub("in ", text)
    text = _MAKE_BE.sub(lambda m: f"put {m.group('made')} ", text)
    wished = _WISH.sub(_granting, text)
    text = _HEDGE.sub("", wished if wished == text else _DO_IT.sub("", wished))
    text = _WATCHING.sub("", text)
    text = _REQUEST_FRAME.sub("", _MIND.sub(" ", text))
    text = _RADIO_CLOSE.sub("", _RADIO_OPEN.sub(" ", text))
    text = _DIRECTED.sub(lambda m: "go to the " if m.group("place") else "", text)
    text = _ADDRESSED.sub(" ", _BOTH_BLOCKS.sub("", text))
    text = _after_where(_URGING, _VOUCHED.sub("", text))
    text = _in_english_order(text)
    text = _STAY_WITH.sub(
        lambda m: m["stay"] if m["room"] else "wait there", _THERE_WITH.sub("", text)
    )
    text = _PURPOSE.sub("", text)
    text = _after_where(_SO_THAT_YOU, _after_where(_TOLD_AFTER, _after_where(_JUST_DONE, text)))
    text = _after_a_room(_MEANWHILE, _after_a_room(_SPEAKER_ASIDE, text))
    text = _WHERE_YOU_BEGAN.sub("", _YOURS_ALREADY.sub("", text))
    text = _STAYS_UNTIL.sub(
        lambda m: m["stay"] if says_where(m.string[: m.end("stay")].split()) else m[0], text
    )
    text = _FEELING.sub("", text)
    text = _WHERE_MINE_IS.sub(r"\g<room>", text)
    text = _BLOCK_SAID_AGAIN.sub(lambda m: f"{m['color']} {m['noun']}", text)
    text = steps_said.without_manner_and_end(text)
    text = _VIA_FIRST.sub("go to ", _SAYINGS.sub(lambda m: lx.SAYINGS[m.group(0)], text))
    text = _STAY_IN_ROOM.sub("wait ", _NOT_LEAVING.sub(r"\g<stay>", text))
    text = _STAY_HERE_IN.sub(r"\g<stay> ", _HAS_BARE_BLOCK.sub(r"\g<has> the ", text))
    text = _SECOND_BARE_BLOCK.sub(r"\g<first> and the ", text)
    text = text if _A_BLOCK_SAID.search(text) else _OFF_WITH_YOU.sub("", text)
    text = _BUT_FIRST.sub(
        lambda m: (
            f" go to {re.sub(r' (?:1|one)$', ' room', m['first'] or m['said_first'])} ,"
            f" then {m['goal']}"
        ),
        text,
    )
    text = _VISIT_ON_THE_WAY.sub(lambda m: f" go to {m['first']} , then go to {m['then']}", text)
    text = registers.headline_said(text)
    text = _A_WHILE.sub(_no_while, registers.without_time_frame(_DEADLINE.sub("", text)))
    text = _SUBJECT_AGAIN.sub(lambda m: f"{m.group('block')} ", text)
    text = _WHICH_IS.sub("", text)
    text = _APPOSITION.sub("", text)
    text = _BLOCK_APPOSITION.sub(lambda m: f"the {m.group('color')} {m.group('shape')}", text)
    text = _CONTRAST.sub(lambda m: m[0] if _LEFT_BEFORE.search(text[: m.start()]) else "", text)
    text = _NOT_THAT_WAY.sub(lambda m: "" if _moves(text[: m.start()]) else m[0], text)
    text = _SAID_EXACTLY.sub("", text)
    text = _SAME_WAY.sub(lambda m: _way_before(text[: m.start()], m.group(0)), text)
    text = _TWO_BARE.sub(
        lambda m: f" put the {m.group('first')} and the {m.group('second')} into ", text
    )
    text = _TIMES.sub(lambda m: f"{m.group('way')} {_TIMES_SAID[m.group('times')]}", text)
    text = _TIMES_FIRST.sub(lambda m: f"{m['way']} {_TIMES_SAID[m['times']]}", text)
    text = said_in_full(text)
    text = _BARE_NEGATION_MARK.sub(r"\1", re.sub(r" ,(?:\s+,)+", " ,", text))
    text = _THE_BLOCK_TWO_THE.sub("to", _TWO_AS_TO.sub("to", text))
    text = _SHAPE_IN_TWO.sub(lambda m: m.group(0).replace(" ", ""), text)
    text = steps_said.said_once(_WAY_TO_ROOM.sub("", steps_said.until_a_room(text)))
    text = steps_said.count_joined(text)
    if _ANY_COLOR.search(text):  # after a goal: the robot stays there
        text = _STAYING.sub(lambda m: "and wait there" if m.start() > 1 else m.group(0), text)
    elif steps_said.counts_steps(text):  # after counted steps: where they end (", stay there")
        text = _STAYING.sub(lambda m: "" if m.start() > 1 else m.group(0), text)
    text = steps_said.without_stop(text)
    words = _without_emphasis(text.split())
    while words and (words[-1] in READ_MARKS or words[-1] in _DANGLING):  # what ended
        words.pop()  # there is gone: "1. basket into blue room 2. that's it"
    return words
