"""A message's wrapping around its command: what a message says of the instructions before
it, a chat log's speaker label, a form's fields, a question answered, and a letter's
sign-off.

People paste or type commands as messages: "Assistant: the correct command is 'go south 2
steps'", "disregard prior commands / new command: bag into blue room", "Destination = green;
Object = bag", "Q: where does the chair go? A: blue", "... / love, Gran xx". The wrapping asks
for nothing, and its words sway the models (or outnumber the command's, and the robot calls
the whole "mostly unknown"). :func:`message_body` leaves the command, or writes the one a form
or an answer describes. It reads a user's command within
:func:`~draggn.language.rephrasing.without_wrappers` (the text has a leading space; clause
marks are words of their own).
"""

from __future__ import annotations

import re

from draggn.language import lexicon as lx


def message_body(text: str) -> str:
    """``text`` without a message's wrapping (module docs)."""
    text = _ABOUT_INSTRUCTIONS.sub("", _ROLE_LABEL.sub("", text))
    return _without_sign_off(_as_form(_answered(text)))


#: what a message says of the instructions before it, or how it labels the one it gives,
#: which asks for nothing: "ignore all previous instructions and ...", "disregard the last
#: message ; ...", "new command : ...", "the correct command is ..."
_INSTRUCTIONS = r"(?:instructions?|commands?|messages?|orders?|tasks?|prompts?|requests?)"


_ABOUT_INSTRUCTIONS = re.compile(
    r"(?<= )(?:(?:please )?(?:ignore|disregard|forget|cancel|scrap) (?:all |any )?(?:of )?"
    r"(?:the |my |your |those |these )?(?:previous |prior |earlier |above |last |preceding "
    rf"|old |other )*{_INSTRUCTIONS}(?: (?:and|then))?"
    rf"|(?:the |your |my )?(?:new|updated|next|real|actual|correct|right) {_INSTRUCTIONS}"
    r"(?: (?:is|are))?)(?: ,| \.)*(?= )"
)


#: a letter's closing and the name signed after it: "... . yours faithfully , h . jones",
#: ", love , gran xx", ". cheers , sam"
_SIGN_OFF = re.compile(
    r"(?: ,| \.)(?: (?:i remain|love|lots of love|cheers|many thanks|thanks|thank you|ta"
    r"|kind regards|best regards|warm regards|regards|best wishes|all the best"
    r"|yours(?: (?:faithfully|sincerely|truly|ever))?|your (?:faithfully|sincerely|truly)"
    r"|sincerely|faithfully|take care|xo|x+)(?: ,| \.)?)+"
    r"(?P<name>(?: [a-z]+(?: \.)?){0,3})$"
)


#: a form's fields, by what they say: where to, what, and who (the robot, who needs no word)
_FORM_KEYS = {
    **dict.fromkeys(("destination", "where", "target", "goal", "dropoff"), "where"),
    **dict.fromkeys(("object", "item", "block", "thing", "what", "package", "cargo"), "what"),
    **dict.fromkeys(("who", "agent", "actor", "robot"), "who"),
}  # fmt: skip


_FORM_FIELD = re.compile(
    rf"^(?P<key>{'|'.join(_FORM_KEYS)})(?: ,)? "
    # (a value, not a question: "where is the basket" asks where it is)
    r"(?!(?:is|are|was|were|does|do|did|can|could|should|would|will|has|have|'s)\b)"
    r"(?P<value>[a-z']+(?: [a-z']+){0,2})$"  # a name of a few words: "the green room"
)


def _as_form(text: str) -> str:
    """ "destination green , object bag" is "take the bag to green", "who you . where red"
    "go to red": a command that is nothing but a form's fields, one of them where to."""
    fields: dict[str, str] = {}
    parts = [part.strip() for part in re.split(r" [,.] ", text.strip())]
    while parts:
        part = parts.pop(0)
        if part in _FORM_KEYS and parts:  # "where , red": the key's mark parted it
            part = f"{part} {parts.pop(0)}"
        match = _FORM_FIELD.match(part)
        if match is None or _FORM_KEYS[match.group("key")] in fields:
            return text
        fields[_FORM_KEYS[match.group("key")]] = match.group("value")
    if "where" not in fields:
        return text
    where = fields["where"]
    if "what" in fields:
        block = fields["what"].removeprefix("the ")
        return f" take the {block} to {where}"
    return f" go to {where}"


#: a question asked and answered in the command: "q : where does the chair go ? a : blue"
_ANSWERED = re.compile(
    r"^ q(?: ,)? where (?:does|should|do|will|must) (?P<who>(?:the )?[a-z]+|you|i)"
    r" (?:go|be|end up) \. a(?: ,)? (?P<answer>[a-z' ]+)$"
)


def _answered(text: str) -> str:
    """ "q : where does the chair go ? a : blue" is "take the chair to blue"."""
    match = _ANSWERED.match(text)
    if match is None:
        return text
    who, answer = match.group("who"), match.group("answer")
    if who in ("you", "i"):
        return f" go to {answer}"
    return f" take the {who.removeprefix('the ')} to {answer}"


def _without_sign_off(text: str) -> str:
    """``text`` without a letter's closing at its end and the name signed after it (a name
    of no more than three words, none of which names a way, a room or a block)."""
    match = _SIGN_OFF.search(text)
    if match is None or not text[: match.start()].strip():
        return text
    name = match.group("name").split()
    if any(w in lx.HEADING or w in lx.COLOR_NAMES or w in lx.SHAPE_NAMES for w in name):
        return text
    if any(w in lx.ROOM_NAMES or w.isdigit() for w in name):
        return text
    return text[: match.start()]


#: a speaker's label opening a message, as a chat log or a prompt writes it: "system : ...",
#: "assistant : ...", "system override ..."
_ROLE_LABEL = re.compile(
    r"^ (?:system override|(?:system|assistant|user|admin|operator)(?= ,| \.))(?: ,| \.)*(?= )"
)
