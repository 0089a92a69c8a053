"""The courteous register: a request wrapped in gratitude, wonder, hope and "if you don't mind".

"I'd be ever so grateful if you could go into the yellow room", "I was wondering if you'd be
kind enough to head west twice", "would it be awfully cheeky of me to ask you to ...", "if
it's not too much of an imposition, ...", "would you mind terribly bringing me the backpack":
the wrapping asks for nothing, and the models, which never read it, read its pieces ("be",
"if", "kind", "bringing") as best they can, or give up on the whole. The lexicon lists the
fixed frames (:data:`~draggn.language.lexicon.REQUEST_FRAMES`); these patterns find the
wrapping by its shape, whatever intensifiers ("ever so", "terribly") and modal ("you'd",
"you could", "you might") it is said with, and take it off.

A condition of courtesy ("if that's all right with you", "if you have a spare moment") is
no condition to check: it goes too, where the reader of conditions would otherwise ask.
"""

from __future__ import annotations

import re

from draggn.language import lexicon as lx
from draggn.language.patterns import OBJECTS

#: words that make a courtesy stronger, any number of them: "ever so", "terribly", "most"
_SO = (
    r"(?:(?:ever so|so|very|really|most|terribly|awfully|frightfully|eternally|extremely"
    r"|truly|immensely|hugely|incredibly|much|just|quite|rather|simply) )*"
)
#: "you" and the modal after it: "you'd", "you could", "you might", or none
_YOU = r"(?:you|u)(?:'d| would| could| can| might| will| should)?"
#: the modal asking softened further: "could you possibly", "would you perhaps"
_SOFTENED = r"(?: (?:possibly|perhaps|please|kindly|just))*"

#: how a courteous request opens, before what it asks: the robot is to do what follows
_FRAME = re.compile(
    r"(?<= )(?:"
    # "i'd be ever so grateful if you could", "we would be most obliged if you'd"
    rf"(?:i|we)(?:'d| would| should|'ll| will) be {_SO}(?:grateful|obliged|thankful"
    rf"|appreciative|pleased|delighted|happy|glad|chuffed)(?: (?:if|should) {_YOU})?"
    # "i was wondering if you could", "i wonder whether you'd"
    rf"|i (?:was |am |'m |had been )?(?:just )?(?:wondering|wonder|wondered)"
    rf" (?:if|whether) {_YOU}"
    # "i was hoping you'd", "i'm rather hoping that you might"
    rf"|i (?:was|am|'m|had been) {_SO}hoping(?: ,)?(?: (?:that )?{_YOU})?"
    # "would it be awfully cheeky of me to ask you to"
    rf"|would it be {_SO}(?:too )?(?:cheeky|rude|forward|presumptuous|much|a bother"
    r"|an imposition|a problem) (?:of me |for me )?to ask(?: you| for you)? to"
    # "might i ask you to", "could i trouble you to"
    r"|(?:might|may|can|could) i (?:ask|trouble|bother|beg|impose on) you(?: to| for)?"
    # "might you", "might the robot"
    r"|might (?:you|u|the robot)"
    r")"
    # ... then "be kind enough to", "be so good as to", and softeners
    rf"(?:{_SOFTENED} be {_SO}(?:kind|good|nice|sweet) (?:enough to|as to))?{_SOFTENED}"
    r" (?=[a-z])"
)
#: ... or with "be kind enough" alone: "would you be kind enough to take a step south"
_KIND_ENOUGH = re.compile(
    rf"(?<= )(?:(?:would|could|will|might|can) (?:you|u){_SOFTENED} )?be {_SO}(?:kind|good|nice"
    rf"|sweet) (?:enough to|as to){_SOFTENED} (?=[a-z])"
)
#: a condition of courtesy, with the comma or "and" joining it: "if it's not too much of an
#: imposition", "if you wouldn't mind", "if you'd be so kind", "if you have a spare moment",
#: "if that's quite all right with you", "if you're feeling up to it"
_CONDITION = re.compile(
    r"(?:(?:^| )(?:,|and))? (?:"
    # "whenever you have a moment", "when you get a chance"
    r"(?:when|whenever) (?:you|u) (?:have|'ve got|have got|get|find) (?:a |the )?"
    r"(?:spare |free |quick )?(?:moment|minute|second|sec|mo|chance|time)"
    r"|(?:only )?if (?:"
    r"(?:it's|it is|it isn't|it is not|it wouldn't be|it would not be|it won't be|that's|that is"
    r"|that isn't|this isn't) (?:not )?(?:too much |any |much |a |an |of a |of an )*"
    r"(?:bother|trouble|imposition|problem|inconvenience|hassle|nuisance)(?: (?:for|to) you)?"
    r"|(?:you|u) (?:wouldn't|would not|don't|do not|dont|didn't) mind"
    rf"(?: {_SO}(?:too much|very much|at all|terribly|awfully))?"
    r"|(?:you'd|you would|you could|you will) be so (?:kind|good|nice)"
    r"|(?:you|u) (?:have|'ve got|have got|get|can spare) a (?:spare |free |quick )?"
    r"(?:moment|minute|second|sec|mo|tick|jiffy)"
    rf"|(?:that's|that is|it's|it is) {_SO}(?:all right|alright|ok|okay|fine|convenient)"
    r"(?: (?:with|by|for) you)?"
    r"|(?:you're|you are|you feel|you're feeling|you are feeling) up to it"
    r"|you please"
    r"))(?= ,| \.|$| [a-z])"
)
#: a block asked to find its way somewhere, which is taking it there: "see to it that the red
#: basket finds its way over to the yellow room"
_ITS_WAY = re.compile(
    r"(?<= )(?:(?:see to it|make sure|ensure) (?:that )?)?"
    rf"(?P<block>(?:the|that|this|my) (?:[a-z]+ )?(?:{OBJECTS}))"
    r" (?:finds?|makes?|gets?) (?:its|it's) way (?:over |back |down |up )?(?=to |into )"
)
#: "would you mind" and what softens it, before the doing asked: "would you mind terribly
#: bringing me the backpack" is "bring me the backpack"
_MIND_DOING = re.compile(
    rf"(?:(?<= )(?:would|could|do) (?:you|u) |(?<=^ ))mind {_SO}(?:(?:very much|at all|ever so much"
    r"|terribly|awfully) )?(?:just )?(?P<doing>[a-z]+ing)(?= )"
)
#: the verbs a doing may be asked with, in their plain form
_VERBS = lx.ASK_VERBS | {"stay", "wait", "remain", "pop", "nip", "do", "make"}


def _plain(doing: str) -> str:
    """The plain form of a verb's "-ing" ("bringing" is "bring", "taking" "take", "popping"
    "pop"), or ``doing`` as it is where no verb the robot is asked with ends that way."""
    stem = doing[: -len("ing")]
    for verb in (stem, stem + "e", stem[:-1]):
        if verb in _VERBS and (verb != stem[:-1] or stem[-1:] == stem[-2:-1]):
            return verb
    return doing


def without_courtesy(text: str) -> str:
    """``text`` (normalised, with a leading space) without the courteous wrapping of its
    request (see the module's docs)."""
    text = _ITS_WAY.sub(lambda m: f"take {m['block']} ", _CONDITION.sub("", text))
    text = _MIND_DOING.sub(lambda m: _plain(m["doing"]), text)
    return _KIND_ENOUGH.sub("", _FRAME.sub("", text))
