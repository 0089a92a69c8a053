"""Commands written as data, put in words: ``{"cmd": "move", "dir": "south", "steps": 2}``,
``{"action": "fetch", "object": "basket", "color": "green"}``, ``moves = ["N", "N", "W"]``.

Programmers type a command to a robot the way they would send it one: a JSON object, a
Python dict or list, perhaps bound to a name. The normaliser would turn its marks into
commas ("cmd , move , dir , south , steps , 2"), and the reader would be left to guess which
word says what; a colour meant for the block ("color": "green") would name the room. So a
text that is one such literal as a whole is read by its keys (:data:`_ROLES`) and said as a
sentence: "move 2 steps south", "fetch the green basket", "north , north , west".

The literal is parsed as JSON, else as a Python literal (:func:`ast.literal_eval`, which
evaluates no code), else with its bare words quoted (``{goal: red}``). Anything else, or a
literal with no key this reader knows, is left as typed.
"""

from __future__ import annotations

import ast
import json
import re
from typing import Any

from draggn.language.lexicon import BLOCK_WORDS, COMPASS_LETTERS, HEADING

#: longer texts are no command written as data (and are never parsed)
MAX_LENGTH = 400

#: what a key says, by the key (lower case, "_" and "-" read as spaces)
_ROLES: dict[str, str] = {
    **dict.fromkeys(("action", "cmd", "command", "verb", "do", "op", "task", "type"), "verb"),
    **dict.fromkeys(("dir", "direction", "heading", "way", "towards", "toward"), "way"),
    **dict.fromkeys(("steps", "step", "count", "n", "times", "distance", "num", "amount"), "count"),
    **dict.fromkeys(("object", "obj", "item", "block", "thing", "what", "target object"), "object"),
    **dict.fromkeys(("color", "colour", "object color", "block color", "object colour"), "color"),
    **dict.fromkeys(
        ("room", "to", "destination", "dest", "goal", "target", "where", "location", "place",
         "into", "end", "target room", "goal room", "room to"),
        "room",
    ),
    **dict.fromkeys(
        ("avoid", "not", "except", "exclude", "never", "forbidden", "without"), "avoid"
    ),
    **dict.fromkeys(("via", "through", "thru", "waypoint", "waypoints", "path via"), "via"),
}  # fmt: skip
#: verbs that are keys of their own: {"bring": "bag", "to": "here"}
_VERB_KEYS = frozenset(
    {"go", "goto", "move", "bring", "take", "fetch", "push", "put", "carry", "walk"}
)
#: the whole text: perhaps a name bound to it ("moves = [...]"), a literal, perhaps a ";"
_LITERAL = re.compile(r"^\s*(?:[A-Za-z_]\w*\s*=\s*)?(?P<literal>[\[{].*[\]}])\s*;?\s*$", re.S)
#: a bare word (or words) inside a literal, to be quoted: {goal: red}
_BARE = re.compile(r"[A-Za-z_][\w\- ]*[\w]|[A-Za-z_]")


def as_sentence(text: str) -> str | None:
    """``text`` said as a sentence when it is a command written as data, else ``None``.

    >>> as_sentence('{"cmd":"move","dir":"south","steps":2}')
    'move 2 steps south'
    >>> as_sentence('moves = ["N","N","W"]')
    'north , north , west'
    """
    if len(text) > MAX_LENGTH:
        return None
    match = _LITERAL.match(text)
    if match is None:
        return None
    value = _parsed(match.group("literal"))
    said = _said(value) if isinstance(value, (dict, list)) else None
    return said or None


def _parsed(literal: str) -> Any:
    """The literal's value: as JSON, as a Python literal, or with its bare words quoted."""
    try:
        return json.loads(literal)
    except ValueError:
        pass
    try:
        return ast.literal_eval(literal)
    except (ValueError, SyntaxError, TypeError, MemoryError, RecursionError):
        pass
    quoted = _BARE.sub(lambda m: json.dumps(m.group(0).strip()), re.sub("[\"']", "", literal))
    try:
        return json.loads(quoted)
    except (ValueError, RecursionError):
        return None


def _said(value: Any) -> str:
    """A literal's value in words: a dict as one errand, a list as its items in turn."""
    if isinstance(value, dict):
        return _errand(value)
    if isinstance(value, list):
        items = [said for said in map(_said, value) if said]
        # errands one after another; single words (ways, rooms) as a list the reader walks
        joint = " , then " if any(" " in item for item in items) else " , "
        return joint.join(items)
    word = str(value).strip()
    return COMPASS_LETTERS.get(word.lower(), word)


def _errand(fields: dict[Any, Any]) -> str:
    """One dict as one errand, its fields read by their keys' roles (:data:`_ROLES`)."""
    said: dict[str, str] = {}
    for key, value in fields.items():
        name = re.sub(r"[_\-]+", " ", str(key)).strip().lower()
        if name in _VERB_KEYS:
            said["verb"] = "go" if name == "goto" else name
            role = _role_of_value(str(value).lower())
        else:
            role = _ROLES.get(name, "")
        if role and value not in (None, ""):
            said[role] = _said(value)
    if not said.keys() - {"verb", "color"}:  # a colour alone says no errand
        return ""
    return _in_order(said)


def _role_of_value(value: str) -> str:
    """What the value of a verb's own key names: a way, a block, or a room."""
    if value in HEADING or value in COMPASS_LETTERS:
        return "way"
    return "object" if set(value.split()) & BLOCK_WORDS else "room"


def _in_order(said: dict[str, str]) -> str:
    """The errand's words in an English order: verb, count and way, block, room, route."""
    words: list[str] = []
    verb = said.get("verb", "")
    if "object" in said:
        words += [verb or "take", "the", said.get("color", ""), said["object"]]
    elif "way" in said or "count" in said:
        words += [verb or "go"]
    else:
        words += [verb if verb in ("go", "walk") else "go"]
    if "count" in said:
        words += [said["count"], "steps"]
    words.append(said.get("way", ""))
    if "room" in said:
        room = re.sub(r"\s+room$", "", said["room"])
        words += ["here"] if room.lower() in ("here", "me") else ["to", "the", room, "room"]
    if "via" in said:
        words += ["through", "the", said["via"], "room"]
    if "avoid" in said:
        words += ["but", "avoid", "the", re.sub(r"\s+room$", "", said["avoid"]), "room"]
    return " ".join(w for w in words if w)
