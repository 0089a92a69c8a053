"""A seeded synthetic command corpus for any Cleanup World layout.

It is the embedded default training data: a model trained on it alone should understand
real workers' commands. So it produces the constructions they use (learned from the word
statistics of the real train split, never its sentences), with wide variety:

- action segments: "go up three steps", "move north 3 times", "head left twice", "two steps
  down", "then turn right" (segments often start with a connector, as cut-out segments do);
- agent goals: "go to the red room", worker-style paths "go to the red room then the blue
  room" whose label is the *final* room;
- block goals: "take the basket to the green room", "go to the red room and push the chair
  into the blue room";
- both: "push the basket into the green room and go to the blue room";
- compound commands with their segment boundaries: "go down two , then left three";
- mixtures of goal and action parts: "walk two steps west then go to the blue room".

Room words come from the colours of the rooms in the given state's layout (with the synonyms
people use, such as "pink" for red, dropped when they would be ambiguous in that layout);
object words from its blocks. Typos are seeded character noise at a low rate.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass, fields, replace

from tqdm import tqdm

from draggn.constants import Color
from draggn.language import lexicon as lx
from draggn.language.noise import add_typos, surface
from draggn.language.readers import Example
from draggn.language.schema import (
    MAX_STEPS,
    MOVEMENT_ACTION,
    CallableUnit,
    Step,
    Task,
    room_descriptor,
)
from draggn.world import State, classic_state

SOURCE = "synthetic"


@dataclass(frozen=True)
class Mix:
    """Relative weights of the kinds of command the corpus contains (they need not sum to 1).

    Goal commands are the harder half, so they get more than half of the default weight:
    movement accuracy does not suffer (compound commands add movement segments too), and a
    short 15-epoch training run reaches about 4 more goal points on the real train split.
    """

    action: float = 0.30
    agent_goal: float = 0.15
    block_goal: float = 0.18
    both_goal: float = 0.22
    compound: float = 0.08
    mixed: float = 0.07
    #: two blocks sent to rooms in one sentence (worlds with blocks of two shapes only)
    two_blocks: float = 0.05
    #: goals with a constraint on the way: avoid a room, go through one (or one of two)
    temporal: float = 0.18
    #: movements, then such a goal ("walk two steps west, then go to the blue room without
    #: entering the red room")
    temporal_mixed: float = 0.02
    #: a room visited, then the block moved ("go to the red room and push the chair into
    #: the blue room" as ``deliverVia``): the temporal data's reading of what the paper's
    #: data calls a block goal, so off by default
    deliver: float = 0.0

    def __post_init__(self) -> None:
        for item in fields(self):
            if getattr(self, item.name) < 0:
                raise ValueError(f"mix weight {item.name} must be >= 0")
        if sum(getattr(self, item.name) for item in fields(self)) <= 0:
            raise ValueError("at least one mix weight must be positive")


DEFAULT_MIX = Mix()
#: single-step commands only, for models that ground one callable unit per command
SINGLE_STEP_MIX = Mix(compound=0.0, mixed=0.0, two_blocks=0.0, temporal_mixed=0.0)
#: the paper's commands only (no temporal goals), for models of the paper's output space
PAPER_MIX = Mix(temporal=0.0, temporal_mixed=0.0)
#: temporal commands only: the default model draws them in a stream of their own, so that
#: its corpus of the paper's kinds of command stays what it was before they came
TEMPORAL_ONLY_MIX = Mix(
    action=0.0,
    agent_goal=0.0,
    block_goal=0.0,
    both_goal=0.0,
    compound=0.0,
    mixed=0.0,
    two_blocks=0.0,
    temporal=0.85,
    temporal_mixed=0.15,
)
#: the mixes by the names ``draggn data synth --mix`` and the benchmarks know them
MIXES: dict[str, Mix] = {
    "default": DEFAULT_MIX,
    "single": SINGLE_STEP_MIX,
    "paper": PAPER_MIX,
    "temporal": TEMPORAL_ONLY_MIX,
}

#: how often a count is each value: people mostly say one step, and never more than five
#: in the data, but every value of the schema appears so every argument is learnable
STEP_WEIGHTS: dict[int, float] = {
    n: w
    for n, w in zip(range(1, MAX_STEPS + 1), (8, 4, 4, 4, 4, 0.4, 0.3, 0.3, 0.2, 0.2), strict=True)
}


@dataclass(frozen=True)
class _Scene:
    """What the generator may talk about in one world."""

    colors: tuple[Color, ...]
    color_words: dict[Color, lx.Bank]
    object_banks: tuple[lx.Bank, ...]  # words of the shapes of the world's blocks
    block_colors: tuple[Color, ...]
    start_color: Color | None  # colour of the room the agent starts in
    routes: bool = False  # label two-room walks as routes (see generate_corpus)

    @property
    def has_blocks(self) -> bool:
        return bool(self.object_banks)


# -- entry point ---------------------------------------------------------------------------


def generate_corpus(
    n: int,
    seed: int,
    state: State | None = None,
    *,
    mix: Mix = DEFAULT_MIX,
    typo_rate: float = 0.015,
    progress: bool = False,
    routes: bool = False,
) -> list[Example]:
    """``n`` synthetic examples; the same arguments always give the same corpus.

    ``progress`` shows a progress bar (for very large corpora; 100 000 take a few seconds).
    ``routes`` labels a walk through two rooms ("go to the red room then the blue room") as
    the temporal data does, ``reachThrough``, instead of by its last room as the paper's.
    """
    if n < 0:
        raise ValueError(f"n must be >= 0, got {n}")
    if not 0.0 <= typo_rate <= 1.0:
        raise ValueError(f"typo_rate must be within [0, 1], got {typo_rate}")
    scene = replace(_scene_of(state if state is not None else classic_state()), routes=routes)
    rng = random.Random(seed)
    makers = _makers(scene, mix)
    names = list(makers)
    weights = [getattr(mix, name) for name in names]
    examples = []
    for index in tqdm(range(n), desc="synthetic commands", disable=not progress, unit="cmd"):
        name = rng.choices(names, weights)[0]
        segments, steps = makers[name](rng, scene)
        segments = [_tidy(segment) for segment in segments]
        segments = surface(rng, [add_typos(rng, segment, typo_rate) for segment in segments])
        text = " ".join(segments)
        task = Task(tuple(steps))
        kept = tuple(segments) if task.is_compound else ()
        examples.append(Example(text, task, SOURCE, index + 1, segments=kept))
    return examples


_JOINERS = frozenset({"then", "and", ",", "."})


def _tidy(text: str) -> str:
    """Drop a joining word that templates put twice in a row ("and then then go")."""
    words: list[str] = []
    for word in text.split():
        if words and word == words[-1] and word in _JOINERS:
            continue
        words.append(word)
    return " ".join(words)


def _makers(scene: _Scene, mix: Mix) -> dict[str, Callable[[random.Random, _Scene], Generated]]:
    """The generator of each mix entry that this world can support (rooms, blocks)."""
    makers: dict[str, Callable[[random.Random, _Scene], Generated]] = {
        "action": _single_action,
        "compound": _compound_actions,
    }
    if scene.colors:
        makers["agent_goal"] = _agent_goal
        makers["mixed"] = _mixed
        if scene.has_blocks:
            makers["block_goal"] = _block_goal
            makers["both_goal"] = _both_goal
        if len(scene.object_banks) > 1:
            makers["two_blocks"] = _two_blocks
        if len(scene.colors) > 1:
            makers["temporal"] = _temporal
            makers["temporal_mixed"] = _temporal_mixed
            if scene.has_blocks:
                makers["deliver"] = _deliver_via
    usable = {name: maker for name, maker in makers.items() if getattr(mix, name) > 0}
    if not usable:
        raise ValueError("this world supports none of the command kinds the mix asks for")
    return usable


Generated = tuple[list[str], list[Step]]


def _scene_of(state: State) -> _Scene:
    colors = state.layout.colors()
    color_words = {color: _unambiguous_words(color, colors) for color in colors}
    shapes = tuple(dict.fromkeys(block.shape for block in state.blocks))
    object_banks = tuple(lx.SHAPE_WORDS[shape] for shape in shapes)
    block_colors = tuple(dict.fromkeys(block.color for block in state.blocks))
    start_room = state.layout.room_at(state.agent.x, state.agent.y)
    start_color = start_room.color if start_room is not None else None
    return _Scene(colors, color_words, object_banks, block_colors, start_color)


def _unambiguous_words(color: Color, present: tuple[Color, ...]) -> lx.Bank:
    """The colour's words minus those people also use for another colour in the layout."""
    others = {word for other in present if other != color for word, _ in lx.COLOR_WORDS[other]}
    bank = tuple((word, w) for word, w in lx.COLOR_WORDS[color] if word not in others)
    return bank or ((color.value, 1.0),)


# -- small helpers -------------------------------------------------------------------------


def _pick(rng: random.Random, bank: lx.Bank) -> str:
    return rng.choices([word for word, _ in bank], [weight for _, weight in bank])[0]


def _join(*parts: str) -> str:
    return " ".join(part for part in parts if part)


def _chance(rng: random.Random, p: float) -> bool:
    return rng.random() < p


def _steps(rng: random.Random) -> int:
    return rng.choices(list(STEP_WEIGHTS), list(STEP_WEIGHTS.values()))[0]


def _number(rng: random.Random, n: int) -> str:
    """A count as people write it: mostly words, often digits."""
    if n == 1 and _chance(rng, 0.15):
        return "a"
    if _chance(rng, 0.3) or n >= len(lx.NUMBER_NAMES):
        return str(n)
    return lx.NUMBER_NAMES[n]


def _noun(rng: random.Random, n: int) -> str:
    noun = _pick(rng, lx.STEP_NOUNS)
    return lx.SINGULAR_NOUN[noun] if n == 1 else noun


# -- action segments -----------------------------------------------------------------------


def _action_phrase(rng: random.Random, unit: CallableUnit, n: int) -> str:
    """One movement command: ``unit`` repeated ``n`` times, in one of many word orders."""
    verb = _pick(rng, lx.MOVE_VERBS)
    direction = _pick(rng, lx.DIRECTION_WORDS[unit])
    if _chance(rng, 0.08):
        direction = rng.choice(lx.DIRECTION_PHRASES[unit])
    if n == 1 and _chance(rng, 0.55):
        return _implicit_one(rng, verb, direction)
    count, noun = _number(rng, n), _noun(rng, n)
    bare = "one" if count == "a" else count  # "a" only before a noun: "a step", not "up a"
    templates = [
        (6.0, lambda: _join(verb, direction, count, noun)),
        (3.0, lambda: _join(verb, direction, bare)),
        (3.0, lambda: _join(verb, count, noun, direction)),
        (1.5, lambda: _join(count, noun, direction)),
        (1.0, lambda: _join(direction, count, noun)),
        (1.5, lambda: _join(direction, bare)),
        (0.8, lambda: _join("take", count, noun, direction)),
        (0.5, lambda: _join("turn", direction, "and", verb or "go", "forward", count, noun)),
        (0.5, lambda: _join(verb or "go", direction, _times(rng, n))),
        (0.3, lambda: _join(verb or "go", count, noun, "in the", direction, "direction")),
        (0.2, lambda: _join(verb or "go", direction, "for", count, noun)),
    ]
    return rng.choices([t for _, t in templates], [w for w, _ in templates])[0]()


def _implicit_one(rng: random.Random, verb: str, direction: str) -> str:
    templates = [
        (8.0, lambda: _join(verb, direction)),
        (1.5, lambda: _join("turn", direction)),
        (0.5, lambda: _join("turn", direction, "and", rng.choice(["take a step", "move forward"]))),
        (0.4, lambda: _join(verb or "go", direction, "once")),
        (0.3, lambda: _join(verb or "go", direction, "until you hit the wall")),
        (0.3, lambda: _join("take a step", direction)),
        (0.2, lambda: _join("face", direction)),
        (0.2, lambda: _join(verb or "move", direction, "a little")),
    ]
    return rng.choices([t for _, t in templates], [w for w, _ in templates])[0]()


def _times(rng: random.Random, n: int) -> str:
    count = _number(rng, n)
    choices = [f"{'one' if count == 'a' else count} times", f"x{n}", f"{n}x"]
    choices += list(lx.MULTIPLIERS.get(n, ()))
    return rng.choice(choices)


def _random_movement(rng: random.Random) -> Step:
    unit = rng.choice(list(MOVEMENT_ACTION))
    return Step(unit, (str(_steps(rng)),))


def _single_action(rng: random.Random, scene: _Scene) -> Generated:
    step = _random_movement(rng)
    phrase = _action_phrase(rng, step.unit, step.steps)
    if _chance(rng, 0.3):  # a segment cut out of a longer command keeps its connector
        phrase = _join(_pick(rng, lx.CONNECTORS + lx.LAST_CONNECTORS), phrase)
    else:
        phrase = _join(_pick(rng, lx.OPENERS), phrase)
    if _chance(rng, 0.04):  # "go up two steps into the green room": the count still rules
        closer = _join(rng.choice(["into", "to", "towards", "through"]), _place(rng, scene))
    else:
        closer = _pick(rng, lx.CLOSERS)
    if _chance(rng, 0.02) and scene.has_blocks:
        phrase = _join(
            rng.choice(["grab the", "get the", "push the"]), _object_noun(rng, scene), phrase
        )
    return [_join(phrase, closer)], [step]


def _place(rng: random.Random, scene: _Scene) -> str:
    """Where a movement goes, named in passing: a room, a door, the other room."""
    if scene.colors and _chance(rng, 0.6):
        return _room(rng, scene, rng.choice(scene.colors))
    return rng.choice(["the door", "the other room", "the wall", "the doorway"])


def _compound_actions(rng: random.Random, scene: _Scene) -> Generated:
    count = rng.choices([2, 3, 4, 5], [5, 4, 2, 1])[0]
    steps = [_random_movement(rng) for _ in range(count)]
    segments = [_action_phrase(rng, step.unit, step.steps) for step in steps]
    return _connect(rng, segments), steps


def _connect(rng: random.Random, segments: list[str]) -> list[str]:
    """Segments as they appear in one command: later ones open with a connector."""
    joined = [_join(_pick(rng, lx.OPENERS), segments[0])]
    for position, segment in enumerate(segments[1:], start=2):
        last = position == len(segments)
        bank = lx.LAST_CONNECTORS if last and _chance(rng, 0.2) else lx.CONNECTORS
        connector = "" if _chance(rng, 0.08) else _pick(rng, bank)
        joined.append(_join(connector, segment))
    return joined


# -- goals ---------------------------------------------------------------------------------


def _color_word(rng: random.Random, scene: _Scene, color: Color) -> str:
    return _pick(rng, scene.color_words[color])


def _room(rng: random.Random, scene: _Scene, color: Color, *, final: bool = False) -> str:
    """A room named by colour: "the red room", "red room", "the pink area", "the red"."""
    word = _color_word(rng, scene, color)
    noun = _pick(rng, lx.ROOM_NOUNS)
    roll = rng.random()
    if final and roll < 0.04:
        return _join("the", word)
    if roll < 0.055:  # "the room with the green floor"
        return rng.choice(lx.ROOM_LOOKS).format(c=word)
    if roll < 0.07:
        return f"the room that is {word}"
    if roll < 0.3:
        return _join(word, noun)
    if roll < 0.33:
        return _join("the", word, "colored", noun)
    return _join("the", word, noun)


def _other_color(rng: random.Random, scene: _Scene, avoid: Color) -> Color:
    others = [color for color in scene.colors if color != avoid]
    return rng.choice(others) if others else avoid


def _path(rng: random.Random, scene: _Scene, final: Color, length: int) -> list[Color]:
    """Rooms visited on the way to ``final``: consecutive rooms differ where possible."""
    rooms = [final]
    for _ in range(length - 1):
        rooms.insert(0, _other_color(rng, scene, rooms[0]))
    return rooms


def _object(rng: random.Random, scene: _Scene) -> str:
    """The block as people call it: "the basket", "the yellow chair", "the object".

    People often name the block by what they think it looks like rather than by its real
    shape, so any shape's words appear, the world's own shapes more often.
    """
    roll = rng.random()
    if roll < 0.35 and scene.object_banks:
        bank = rng.choice(scene.object_banks)
    elif roll < 0.7:
        bank = lx.GENERIC_OBJECTS
    else:
        bank = lx.SHAPE_WORDS[rng.choice(list(lx.SHAPE_WORDS))]
    noun = _pick(rng, bank)
    if _chance(rng, 0.2):
        # mostly the block's own colour: other colours' words make the room harder to pick
        # out (measured on the real train split: with half of the adjectives in any colour,
        # a 15-epoch default model lost about 6 goal points)
        own = scene.block_colors and _chance(rng, 0.75)
        color = rng.choice(scene.block_colors) if own else rng.choice(list(Color))
        noun = _join(color.value, noun)
    return noun if _chance(rng, 0.1) else _join("the", noun)


def _object_noun(rng: random.Random, scene: _Scene) -> str:
    return _object(rng, scene).removeprefix("the ")


def _detour(rng: random.Random, *, thing: str | None = None) -> str:
    """A phrase that does not change the goal; object detours only where a block is involved.

    Workers often spell out part of the route ("down two left five up one"), so a third of
    the detours are movement phrases.
    """
    if _chance(rng, 0.35):
        moves = [_random_movement(rng) for _ in range(rng.choice([1, 1, 2, 3, 4]))]
        phrases = [_action_phrase(rng, step.unit, step.steps) for step in moves]
        return rng.choice([" ", " , ", " then "]).join(phrases)
    templates = lx.DETOURS + (lx.OBJECT_DETOURS if thing else ())
    template = rng.choice(templates)
    return template.format(obj=(thing or "").removeprefix("the ")) if thing else template


def _agent_phrase(
    rng: random.Random,
    scene: _Scene,
    final: Color,
    *,
    verbs: lx.Bank = lx.GO_TO,
    rooms: list[Color] | None = None,
) -> str:
    """Words that leave the agent in the ``final`` room; paths end there (``rooms``: the
    walk to say, ``final`` last; by default a random one)."""
    if rooms is None:
        length = rng.choices([1, 2, 3, 4], [10, 6, 2, 0.5])[0]
        rooms = _path(rng, scene, final, length)
    length = len(rooms)
    roll = rng.random()
    if length > 1 and roll < 0.12:
        parts = ["the " + _color_word(rng, scene, color) + " room" for color in rooms]
        return _join("go from", parts[0], *(f"to {part}" for part in parts[1:]))
    if length > 1 and roll < 0.18:
        return _join(
            _pick(rng, lx.LEAVE), _room(rng, scene, rooms[-2]), "and",
            _pick(rng, verbs), _room(rng, scene, final, final=True),
        )  # fmt: skip
    phrases = []
    for position, color in enumerate(rooms):
        is_last = position == len(rooms) - 1
        verb = _pick(rng, verbs if is_last else lx.GO_TO)
        if position and _chance(rng, 0.25):
            verb = "then" if _chance(rng, 0.5) else ""  # "..., then the green room"
        phrase = _join(verb, _room(rng, scene, color, final=is_last))
        if position and _chance(rng, 0.12):
            phrase = _join(_detour(rng), _pick(rng, lx.CONNECTORS), phrase)
        phrases.append(phrase)
    return _chain(rng, phrases)


def _chain(rng: random.Random, phrases: list[str]) -> str:
    if len(phrases) == 1:
        return phrases[0]
    words = [phrases[0]]
    for phrase in phrases[1:]:
        connector = _pick(rng, lx.CONNECTORS) if _chance(rng, 0.9) else ""
        if phrase.startswith("then") and connector.endswith("then"):
            connector = connector.removesuffix("then").strip() or ","
        words.append(_join(connector, phrase))
    return " ".join(words)


def _preamble(rng: random.Random, scene: _Scene, target: Color) -> str:
    """Rooms visited before reaching the block: the last is where it stands (not ``target``);
    earlier ones may be any room, the target included."""
    start = _other_color(rng, scene, target)
    length = rng.choices([1, 2, 3], [8, 3, 1])[0]
    rooms = _path(rng, scene, start, length)
    return _chain(rng, [_join(_pick(rng, lx.GO_TO), _room(rng, scene, color)) for color in rooms])


def _block_phrase(rng: random.Random, scene: _Scene, target: Color) -> str:
    """Words that end with the block in the ``target`` room."""
    thing = _object(rng, scene)
    room = _room(rng, scene, target, final=True)
    if target == scene.start_color and _chance(rng, 0.08):
        room = rng.choice(lx.START_ROOM_NAMES)  # "bring the chair back to this room"
    into = _pick(rng, lx.INTO)
    it = "it" if _chance(rng, 0.7) else thing
    source = _room(rng, scene, _other_color(rng, scene, target))
    templates = [
        (3.5, lambda: _join(_pick(rng, lx.PUSH), thing, into, room)),
        (2.0, lambda: _join(
            _pick(rng, lx.FETCH), thing, rng.choice(["and", ",", "then", "and then"]),
            _pick(rng, lx.CARRY), it, into, room,
        )),
        (1.0, lambda: _join(
            _pick(rng, lx.PUSH), thing, "from", _room(rng, scene, _other_color(rng, scene, target)),
            into, room,
        )),
        (1.2, lambda: _join(
            _pick(rng, lx.FETCH), thing,
            rng.choice(["and", ",", "then", "and then"]), _pick(rng, lx.GO_TO), room,
        )),
        (0.6, lambda: _join(
            rng.choice(["get", "grab", "take", "pick up"]), thing, "and",
            _pick(rng, lx.RETURN_TO), room,
        )),
        (0.4, lambda: _join(_pick(rng, lx.GO_TO), room, "with", thing)),
        (0.3, lambda: _join("take", thing, "with you to", room)),
        (0.3, lambda: _join(
            _pick(rng, lx.FETCH), thing, ",", _detour(rng, thing=thing), ",",
            _pick(rng, lx.CARRY), it, into, room,
        )),
        (0.2, lambda: _join(rng.choice(["drop", "leave", "release"]), thing, "in", room)),
        (0.4, lambda: _join(
            _pick(rng, lx.FETCH), thing, "in", source, "and", _pick(rng, lx.CARRY), it, into,
            room,
        )),
        (0.3, lambda: _join(
            _pick(rng, lx.CARRY), thing, "across", source, rng.choice([",", "and", "then"]),
            _pick(rng, lx.CARRY), "it", into, room,
        )),
    ]  # fmt: skip
    if len(scene.colors) > 1 and _chance(rng, 0.05):  # "out of the red room and into the green"
        source_color = _other_color(rng, scene, target)
        return rng.choice(lx.BLOCK_OUT_AND_INTO).format(
            obj=thing.removeprefix("the "),
            a=_color_word(rng, scene, source_color),
            b=_color_word(rng, scene, target),
        )
    core = rng.choices([t for _, t in templates], [w for w, _ in templates])[0]()
    if _chance(rng, 0.55):  # "go to the red room and ..." (where the block starts)
        joiner = rng.choice(["and", ",", "then", "and then", ", then", ""])
        core = _join(_preamble(rng, scene, target), joiner, core)
    return core


def _with_route(rng: random.Random, text: str, *, rate: float = 0.15) -> str:
    """Sometimes spell out part of the route first ("go down go west , enter the green
    room"): a goal stays a goal however many movement words come with it."""
    if not _chance(rng, rate):
        return text
    count = rng.choices([1, 2, 3, 4, 6, 8], [3, 3, 2, 2, 1, 1])[0]
    moves = [_random_movement(rng) for _ in range(count)]
    route = rng.choice([" ", " , ", " then ", " and "]).join(
        _action_phrase(rng, step.unit, step.steps) for step in moves
    )
    return _join(route, rng.choice(["", ",", "then", "and", "and then"]), text)


def _agent_goal(rng: random.Random, scene: _Scene) -> Generated:
    # a room named by the block in it ("the room the basket is in") is not generated: which
    # room that is depends on where the block stands now, so the reader resolves it against
    # the world (draggn.grounding.references); taught here, it would tie "basket" to a colour
    roll = rng.random()
    if roll < 0.06 and len(scene.colors) > 1:  # "go out of the red room and into the blue one"
        final = rng.choice(scene.colors)
        left = _other_color(rng, scene, final)
        phrase = rng.choice(lx.OUT_AND_INTO).format(
            a=_color_word(rng, scene, left), b=_color_word(rng, scene, final)
        )
    elif roll < 0.11 and scene.start_color is not None and len(scene.colors) > 1:
        final = scene.start_color  # "go to the red room and come back": back where it was
        away = _other_color(rng, scene, final)
        phrase = _join(_agent_phrase(rng, scene, away), rng.choice(lx.COME_BACK))
    elif scene.routes and len(scene.colors) > 1:
        return _route_goal(rng, scene)
    else:
        final = rng.choice(scene.colors)
        phrase = _agent_phrase(rng, scene, final)
        if _chance(rng, 0.12):  # "... and stay there"
            phrase = _join(phrase, rng.choice(lx.STAY_THERE))
    text = _join(_pick(rng, lx.OPENERS), _with_route(rng, phrase))
    return [text], [Step(CallableUnit.AGENT_IN_ROOM, (room_descriptor(final),))]


def _route_goal(rng: random.Random, scene: _Scene) -> Generated:
    """A room goal as the temporal data labels it: a walk through two rooms is a route."""
    final = rng.choice(scene.colors)
    rooms = [final] if _chance(rng, 0.6) else [_other_color(rng, scene, final), final]
    phrase = _agent_phrase(rng, scene, final, rooms=rooms)
    text = _join(_pick(rng, lx.OPENERS), phrase)
    if len(rooms) == 1:
        return [text], [Step(CallableUnit.AGENT_IN_ROOM, (room_descriptor(final),))]
    return [text], [Step(CallableUnit.REACH_THROUGH, _descriptors(*rooms))]


def _block_goal(rng: random.Random, scene: _Scene) -> Generated:
    target = rng.choice(scene.colors)
    text = _join(_pick(rng, lx.OPENERS), _with_route(rng, _block_phrase(rng, scene, target)))
    return [text], [Step(CallableUnit.BLOCK_IN_ROOM, (room_descriptor(target),))]


def _both_goal(rng: random.Random, scene: _Scene) -> Generated:
    block_room = rng.choice(scene.colors)
    agent_room = _other_color(rng, scene, block_room)
    block_part = _block_phrase(rng, scene, block_room)
    if agent_room == scene.start_color and _chance(rng, 0.15):
        agent_part = rng.choice(lx.BACK_TO_START)
    else:
        verbs = lx.RETURN_TO if _chance(rng, 0.5) else lx.GO_TO
        agent_part = _agent_phrase(rng, scene, agent_room, verbs=verbs)
    if _chance(rng, 0.15):
        agent_part = _join(rng.choice(lx.LET_GO), "and", agent_part)
    text = _join(
        _pick(rng, lx.OPENERS),
        _with_route(rng, block_part),
        _pick(rng, lx.CONNECTORS),
        _with_route(rng, agent_part, rate=0.1),
    )
    step = Step(
        CallableUnit.AGENT_AND_BLOCK_IN_ROOM,
        (room_descriptor(agent_room), room_descriptor(block_room)),
    )
    return [text], [step]


def _mixed(rng: random.Random, scene: _Scene) -> Generated:
    """Action segments and one goal segment, in either order."""
    actions = [_random_movement(rng) for _ in range(rng.choice([1, 1, 2]))]
    final = rng.choice(scene.colors)
    goal = Step(CallableUnit.AGENT_IN_ROOM, (room_descriptor(final),))
    goal_text = _agent_phrase(rng, scene, final) if _chance(rng, 0.3) else _join(
        _pick(rng, lx.GO_TO), _room(rng, scene, final, final=True)
    )  # fmt: skip
    return _with_movements(rng, actions, goal_text, goal)


def _temporal_mixed(rng: random.Random, scene: _Scene) -> Generated:
    """Action segments and a goal with a constraint on the way, in either order."""
    actions = [_random_movement(rng) for _ in range(rng.choice([1, 1, 2]))]
    maker = _reach_avoiding if _chance(rng, 0.6) else _reach_through
    goal_text, goal = maker(rng, scene)
    return _with_movements(rng, actions, goal_text, goal)


def _with_movements(
    rng: random.Random, actions: list[Step], goal_text: str, goal: Step
) -> Generated:
    pieces = [(_action_phrase(rng, s.unit, s.steps), s) for s in actions]
    if _chance(rng, 0.5):
        pieces.append((goal_text, goal))
    else:
        pieces.insert(0, (goal_text, goal))
    return _connect(rng, [text for text, _ in pieces]), [step for _, step in pieces]


def _two_blocks(rng: random.Random, scene: _Scene) -> Generated:
    """Two blocks, each to a room, in one sentence: "put the chair in the blue room and the
    basket in the green room" (two goal segments, the second often without its verb)."""
    first_bank, second_bank = rng.sample(scene.object_banks, 2)
    targets = [rng.choice(scene.colors), rng.choice(scene.colors)]
    nouns = [_pick(rng, first_bank), _pick(rng, second_bank)]
    first = _join(
        _pick(rng, lx.PUSH), "the", nouns[0], _pick(rng, lx.INTO),
        _room(rng, scene, targets[0], final=True),
    )  # fmt: skip
    place = _room(rng, scene, targets[1], final=True)
    if _chance(rng, 0.5):
        second = _join("and the", nouns[1], _pick(rng, lx.INTO), place)
    else:
        connector = rng.choice(["and", ", then", "then", "and then", ","])
        second = _join(connector, _pick(rng, lx.PUSH), "the", nouns[1], _pick(rng, lx.INTO), place)
    steps = [Step(CallableUnit.BLOCK_IN_ROOM, (room_descriptor(t),)) for t in targets]
    return [_join(_pick(rng, lx.OPENERS), first), second], steps


# -- temporal goals ------------------------------------------------------------------------


def _temporal(rng: random.Random, scene: _Scene) -> Generated:
    """A goal with a constraint on the way: "go to the green room but avoid the red room",
    "go through the blue room to the green room", "... through the red or yellow room"."""
    shapes = [(0.5, _reach_avoiding), (0.38, _reach_through)]
    if len(scene.colors) > 2:
        shapes.append((0.12, _reach_through_either))
    maker = rng.choices([m for _, m in shapes], [w for w, _ in shapes])[0]
    text, step = maker(rng, scene)
    return [_join(_pick(rng, lx.OPENERS), text)], [step]


def _temporal_text(rng: random.Random, scene: _Scene, template: str, **rooms: Color) -> str:
    """``template`` with its room placeholders filled (phrases and colour words)."""
    words = {name: _temporal_room(rng, scene, color) for name, color in rooms.items()}
    words |= {f"c{name}": _color_word(rng, scene, color) for name, color in rooms.items()}
    words |= {
        "go": _pick(rng, lx.GO_TO),
        "avoid": _pick(rng, lx.AVOID),
        "entering": _pick(rng, lx.ENTERING),
    }
    return template.format(**words)


def _temporal_room(rng: random.Random, scene: _Scene, color: Color) -> str:
    """A room as route phrases name it; often by its colour alone ("go to green without
    going through yellow")."""
    roll = rng.random()
    if roll < 0.06:
        return _color_word(rng, scene, color)
    if roll < 0.12:
        return _join("the", _color_word(rng, scene, color))
    return _room(rng, scene, color)


def _reach_avoiding(rng: random.Random, scene: _Scene) -> tuple[str, Step]:
    goal, avoided = rng.sample(scene.colors, 2)
    text = _temporal_text(rng, scene, rng.choice(lx.REACH_AVOIDING), a=goal, b=avoided)
    return text, Step(CallableUnit.REACH_AVOIDING, _descriptors(goal, avoided))


def _reach_through(rng: random.Random, scene: _Scene) -> tuple[str, Step]:
    via, goal = rng.sample(scene.colors, 2)
    text = _temporal_text(rng, scene, rng.choice(lx.REACH_THROUGH), v=via, a=goal)
    return text, Step(CallableUnit.REACH_THROUGH, _descriptors(via, goal))


def _reach_through_either(rng: random.Random, scene: _Scene) -> tuple[str, Step]:
    via, other, goal = rng.sample(scene.colors, 3)
    template = rng.choice(lx.REACH_THROUGH_EITHER)
    text = _temporal_text(rng, scene, template, v=via, w=other, a=goal)
    return text, Step(CallableUnit.REACH_THROUGH_EITHER, _descriptors(via, other, goal))


def _deliver_via(rng: random.Random, scene: _Scene) -> Generated:
    """A room visited, then the block moved to another (the temporal data's ``F & a F X``)."""
    via, target = rng.sample(scene.colors, 2)
    words = {
        "v": _room(rng, scene, via),
        "a": _room(rng, scene, target, final=True),
        "obj": _object(rng, scene),
        "go": _pick(rng, lx.GO_TO),
        "push": _pick(rng, lx.PUSH),
        "fetch": _pick(rng, lx.FETCH),
        "carry": _pick(rng, lx.CARRY),
        "into": _pick(rng, lx.INTO),
    }
    text = rng.choice(lx.DELIVER_VIA).format(**words)
    step = Step(CallableUnit.DELIVER_VIA, _descriptors(via, target))
    return [_join(_pick(rng, lx.OPENERS), text)], [step]


def _descriptors(*colors: Color) -> tuple[str, ...]:
    return tuple(room_descriptor(color) for color in colors)
