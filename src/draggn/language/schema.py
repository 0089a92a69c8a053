"""The semantic representation: callable units with typed binding-argument slots (paper Table 1).

A *task* is a sequence of *steps*; a step is one callable unit with its binding arguments.
Most commands are one step; compound commands ("go down two then left three") are several.

Representation of the agent+block conjunction that the data contains
(``agentInRegion roomIsGreen blockInRegion roomIsBlue``): a compound goal unit
``agentInRoom&blockInRoom`` with **two slots**, ``agent_room`` and ``block_room``. Every slot
has its own value space, and models have one Binding Argument Network per slot, so the
conjunction is one unit with two arguments rather than two units.

Dataset labels convert both ways without loss (:func:`parse_label`, :func:`format_label`):

==============================================  ===============================================
label                                           step
==============================================  ===============================================
``Up 3``                                        goUp(steps=3)
``agentInRegion roomIsRed``                     agentInRoom(agent_room=roomIsRed)
``blockInRegion roomIsGreen``                   blockInRoom(block_room=roomIsGreen)
``agentInRegion roomIsGreen blockInRegion       agentInRoom&blockInRoom(agent_room=roomIsGreen,
roomIsBlue``                                    block_room=roomIsBlue)
``Down 2 | Left 3``                             two steps
==============================================  ===============================================

Labels outside the schema go through :data:`LABEL_ALIASES` (documented there) or are
rejected with a :class:`~draggn.errors.DataError`.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum, StrEnum

from draggn.constants import Action, Color
from draggn.errors import GoalError
from draggn.world import ltl

#: the largest step count a movement unit accepts (the data uses 1-5)
MAX_STEPS = 10

COMPOUND_SEPARATOR = " | "


class Slot(StrEnum):
    """A binding-argument slot; each has its own value space (and its own network)."""

    STEPS = "steps"
    AGENT_ROOM = "agent_room"
    BLOCK_ROOM = "block_room"
    #: the room a temporal goal keeps out of ("... but avoid the red room")
    AVOID_ROOM = "avoid_room"
    #: the room a temporal goal passes through first ("through the blue room to ...")
    VIA_ROOM = "via_room"
    #: the second choice of a route through one of two rooms ("through the red or yellow")
    OR_VIA_ROOM = "or_via_room"

    @property
    def values(self) -> tuple[str, ...]:
        """Every value the slot can take, known a priori (not learned)."""
        return SLOT_VALUES[self]


def room_descriptor(color: Color) -> str:
    """The binding argument naming a room by colour: ``roomIsRed``."""
    return f"roomIs{color.value.capitalize()}"


ROOM_DESCRIPTORS: tuple[str, ...] = tuple(room_descriptor(c) for c in Color)
DESCRIPTOR_COLOR: dict[str, Color] = {room_descriptor(c): c for c in Color}

SLOT_VALUES: dict[Slot, tuple[str, ...]] = {
    Slot.STEPS: tuple(str(n) for n in range(1, MAX_STEPS + 1)),
    **{slot: ROOM_DESCRIPTORS for slot in Slot if slot is not Slot.STEPS},
}


class UnitKind(Enum):
    ACTION = "action"
    GOAL = "goal"


class CallableUnit(StrEnum):
    """Callable units of Cleanup World: four movement units, three lifted goals of the paper,
    and four temporal goals, one per shape of formula in the Gopalan et al. (2018) data."""

    GO_UP = "goUp"
    GO_DOWN = "goDown"
    GO_LEFT = "goLeft"
    GO_RIGHT = "goRight"
    AGENT_IN_ROOM = "agentInRoom"
    BLOCK_IN_ROOM = "blockInRoom"
    AGENT_AND_BLOCK_IN_ROOM = "agentInRoom&blockInRoom"
    #: ``& F a G ! b``: reach a, never entering b
    REACH_AVOIDING = "reachAvoiding"
    #: ``F & v F a``: v, and later a (a route through v, or a sequence)
    REACH_THROUGH = "reachThrough"
    #: ``F & | v w F a``: v or w, and later a
    REACH_THROUGH_EITHER = "reachThroughEither"
    #: ``F & v F X``: v, and later the block in the block room
    DELIVER_VIA = "deliverVia"

    @property
    def kind(self) -> UnitKind:
        return UnitKind.ACTION if self in MOVEMENT_ACTION else UnitKind.GOAL

    @property
    def slots(self) -> tuple[Slot, ...]:
        return UNIT_SLOTS[self]

    @property
    def is_temporal(self) -> bool:
        """Whether the unit constrains the way, not only where things end up."""
        return self in TEMPORAL_UNITS

    @property
    def primitive(self) -> Action:
        """The primitive action a movement unit repeats; ``ValueError`` for goal units."""
        if self not in MOVEMENT_ACTION:
            raise ValueError(f"{self.value} is a goal unit, not a movement")
        return MOVEMENT_ACTION[self]


MOVEMENT_ACTION: dict[CallableUnit, Action] = {
    CallableUnit.GO_UP: Action.NORTH,
    CallableUnit.GO_DOWN: Action.SOUTH,
    CallableUnit.GO_LEFT: Action.WEST,
    CallableUnit.GO_RIGHT: Action.EAST,
}

UNIT_SLOTS: dict[CallableUnit, tuple[Slot, ...]] = {
    **{unit: (Slot.STEPS,) for unit in MOVEMENT_ACTION},
    CallableUnit.AGENT_IN_ROOM: (Slot.AGENT_ROOM,),
    CallableUnit.BLOCK_IN_ROOM: (Slot.BLOCK_ROOM,),
    CallableUnit.AGENT_AND_BLOCK_IN_ROOM: (Slot.AGENT_ROOM, Slot.BLOCK_ROOM),
    CallableUnit.REACH_AVOIDING: (Slot.AGENT_ROOM, Slot.AVOID_ROOM),
    CallableUnit.REACH_THROUGH: (Slot.VIA_ROOM, Slot.AGENT_ROOM),
    CallableUnit.REACH_THROUGH_EITHER: (Slot.VIA_ROOM, Slot.OR_VIA_ROOM, Slot.AGENT_ROOM),
    CallableUnit.DELIVER_VIA: (Slot.VIA_ROOM, Slot.BLOCK_ROOM),
}

TEMPORAL_UNITS: frozenset[CallableUnit] = frozenset(
    {
        CallableUnit.REACH_AVOIDING,
        CallableUnit.REACH_THROUGH,
        CallableUnit.REACH_THROUGH_EITHER,
        CallableUnit.DELIVER_VIA,
    }
)

#: which slots are used by at least one unit, in a fixed order (one network each)
ALL_SLOTS: tuple[Slot, ...] = tuple(Slot)
#: the paper's output space: what models trained on its data alone predict
PAPER_UNITS: tuple[CallableUnit, ...] = tuple(u for u in CallableUnit if not u.is_temporal)
PAPER_SLOTS: tuple[Slot, ...] = (Slot.STEPS, Slot.AGENT_ROOM, Slot.BLOCK_ROOM)

# dataset label words <-> units
DIRECTION_WORD: dict[CallableUnit, str] = {
    CallableUnit.GO_UP: "Up",
    CallableUnit.GO_DOWN: "Down",
    CallableUnit.GO_LEFT: "Left",
    CallableUnit.GO_RIGHT: "Right",
}
WORD_DIRECTION: dict[str, CallableUnit] = {word: unit for unit, word in DIRECTION_WORD.items()}
AGENT_REGION = "agentInRegion"
BLOCK_REGION = "blockInRegion"

#: Labels outside the schema that the data is known to contain, and what they mean. Every
#: entry is deliberate: ``West 3`` is one train row of the standard and unseen splits that
#: uses a compass word where every other row uses ``Left``; ``West`` is west, i.e. ``Left``.
#: The compound data also uses compass words and lower/upper-case direction words.
LABEL_ALIASES: dict[str, str] = {
    "West": "Left",
    "East": "Right",
    "North": "Up",
    "South": "Down",
    # the compound data writes a few direction words in other cases ("DOWN 1", "down 1")
    **{word.lower(): word for word in ("Up", "Down", "Left", "Right")},
    **{word.upper(): word for word in ("Up", "Down", "Left", "Right")},
}


@dataclass(frozen=True, slots=True)
class Step:
    """One callable unit with its binding arguments, aligned with ``unit.slots``."""

    unit: CallableUnit
    arguments: tuple[str, ...]

    def __post_init__(self) -> None:
        slots = self.unit.slots
        if len(self.arguments) != len(slots):
            raise ValueError(
                f"{self.unit.value} takes {len(slots)} argument(s) "
                f"({', '.join(slots)}), got {len(self.arguments)}"
            )
        for slot, value in zip(slots, self.arguments, strict=True):
            if value not in slot.values:
                raise ValueError(
                    f"{value!r} is not a valid {slot.value} for {self.unit.value}; "
                    f"allowed: {', '.join(slot.values)}"
                )
        if self.unit.is_temporal and len(set(self.arguments)) < len(self.arguments):
            raise ValueError(
                f"{self.unit.value} names the rooms of its slots ({', '.join(slots)}) once each; "
                f"got {', '.join(self.arguments)}"
            )

    @property
    def kind(self) -> UnitKind:
        return self.unit.kind

    def argument(self, slot: Slot) -> str:
        return self.arguments[self.unit.slots.index(slot)]

    @property
    def steps(self) -> int:
        """The repetition count of a movement unit."""
        return int(self.argument(Slot.STEPS))

    def primitive_actions(self) -> tuple[Action, ...]:
        """The primitive-action expansion of a movement unit (goUp 3 -> north x 3)."""
        return (self.unit.primitive,) * self.steps

    def label(self) -> str:
        """The dataset's label syntax for this step (a temporal unit's: its formula, in the
        prefix syntax of the Gopalan et al. data)."""
        if self.unit in DIRECTION_WORD:
            return f"{DIRECTION_WORD[self.unit]} {self.steps}"
        if self.unit.is_temporal:
            return self.formula().prefix()
        parts = []
        if Slot.AGENT_ROOM in self.unit.slots:
            parts += [AGENT_REGION, self.argument(Slot.AGENT_ROOM)]
        if Slot.BLOCK_ROOM in self.unit.slots:
            parts += [BLOCK_REGION, self.argument(Slot.BLOCK_ROOM)]
        return " ".join(parts)

    def surface(self) -> str:
        """The step said plainly, as the robot asks "did you mean ...?": "go up 3 steps",
        "take the block to the green room"."""
        if self.unit in DIRECTION_WORD:
            noun = "step" if self.steps == 1 else "steps"
            return f"go {DIRECTION_WORD[self.unit].lower()} {self.steps} {noun}"
        if self.unit.is_temporal:
            return ltl.say(self.formula())
        parts = []
        if Slot.BLOCK_ROOM in self.unit.slots:
            parts.append(
                f"take the block to the {_color_word(self.argument(Slot.BLOCK_ROOM))} room"
            )
        if Slot.AGENT_ROOM in self.unit.slots:
            parts.append(f"go to the {_color_word(self.argument(Slot.AGENT_ROOM))} room")
        return " and ".join(parts)

    def formula(self) -> ltl.Formula:
        """The goal unit's meaning as a temporal formula (lifted: rooms by colour, "the
        block"); the paper's goals are reach-goals, ``agentInRoom(a)`` is ``F a``."""
        if self.kind is not UnitKind.GOAL:
            raise ValueError(f"{self.unit.value} is a movement unit, not a goal")
        place = {slot: ltl.atom(_room_atom(self.argument(slot), slot)) for slot in self.unit.slots}
        unit = self.unit
        if unit is CallableUnit.AGENT_AND_BLOCK_IN_ROOM:
            return ltl.eventually(ltl.conj(place[Slot.AGENT_ROOM], place[Slot.BLOCK_ROOM]))
        if unit is CallableUnit.REACH_AVOIDING:
            reach = ltl.eventually(place[Slot.AGENT_ROOM])
            return ltl.conj(reach, ltl.always(ltl.neg(place[Slot.AVOID_ROOM])))
        if unit is CallableUnit.REACH_THROUGH:
            return _then(place[Slot.VIA_ROOM], place[Slot.AGENT_ROOM])
        if unit is CallableUnit.REACH_THROUGH_EITHER:
            either = ltl.disj(place[Slot.VIA_ROOM], place[Slot.OR_VIA_ROOM])
            return _then(either, place[Slot.AGENT_ROOM])
        if unit is CallableUnit.DELIVER_VIA:
            return _then(place[Slot.VIA_ROOM], place[Slot.BLOCK_ROOM])
        (only,) = place.values()
        return ltl.eventually(only)

    def __str__(self) -> str:
        return f"{self.unit.value}({', '.join(self.arguments)})"


def _room_atom(descriptor: str, slot: Slot) -> ltl.RoomAtom:
    subject = ltl.THE_BLOCK if slot is Slot.BLOCK_ROOM else ltl.ROBOT
    return ltl.RoomAtom(DESCRIPTOR_COLOR[descriptor], subject)


def _followed_by(reach: ltl.Formula, rest: ltl.Formula) -> ltl.Formula:
    """Reach goal ``reach`` (``F ...``), then ``rest`` from where it was reached: for
    ``F (b & F c)`` that is where ``c`` is reached, so ``F (b & F (c & rest))``."""
    (target,) = reach.args
    if target.op is ltl.Op.AND and target.args[-1].op is ltl.Op.EVENTUALLY:
        *others, later = target.args
        return ltl.eventually(ltl.make_and([*others, _followed_by(later, rest)]))
    return ltl.eventually(ltl.conj(target, rest))


def _then(first: ltl.Formula, second: ltl.Formula) -> ltl.Formula:
    """``F (first & F second)``: first, and later second."""
    return ltl.eventually(ltl.conj(first, ltl.eventually(second)))


def step_for_formula(formula: ltl.Formula) -> Step:
    """The callable unit and binding arguments of a formula of one of the units' shapes.

    Operands of ``&`` match in either order (``& G ! R F C`` is ``reachAvoiding``); those of
    ``|`` keep theirs, as they fill two slots. A formula of no unit's shape is a
    ``ValueError`` naming the shapes there are.
    """
    step = _match_formula(formula)
    if step is None:
        raise ValueError(
            f"formula {formula.prefix()!r} has no callable unit; the shapes are F a, "
            "F X (block), F (a & X), & F a G ! b, F & a F b, F & | a b F c, F & a F X"
        )
    return step


def _match_formula(formula: ltl.Formula) -> Step | None:
    if formula.op is ltl.Op.AND:
        for reach, keep_out in _orders(formula):
            target, avoided = _reach_target(reach), _avoided(keep_out)
            if target is not None and target.is_robot and avoided is not None:
                return _step(CallableUnit.REACH_AVOIDING, target, avoided)
        return None
    if formula.op is not ltl.Op.EVENTUALLY:
        return None
    inner = formula.args[0]
    if inner.op is ltl.Op.ATOM and inner.atom is not None:
        unit = CallableUnit.AGENT_IN_ROOM if inner.atom.is_robot else CallableUnit.BLOCK_IN_ROOM
        return _step(unit, inner.atom)
    if inner.op is not ltl.Op.AND:
        return None
    for now, later in _orders(inner):
        step = _match_sequence(now, later)
        if step is not None:
            return step
    return None


def _match_sequence(now: ltl.Formula, later: ltl.Formula) -> Step | None:
    """``now & F later`` (a route or a sequence), or ``a & X`` (both at once)."""
    target = _reach_target(later)
    if now.op is ltl.Op.ATOM and now.atom is not None and now.atom.is_robot:
        if target is not None:
            unit = CallableUnit.REACH_THROUGH if target.is_robot else CallableUnit.DELIVER_VIA
            return _step(unit, now.atom, target)
        if later.op is ltl.Op.ATOM and later.atom is not None and not later.atom.is_robot:
            return _step(CallableUnit.AGENT_AND_BLOCK_IN_ROOM, now.atom, later.atom)
    if now.op is ltl.Op.OR and target is not None and target.is_robot:
        choices = [arg.atom for arg in now.args]
        if len(choices) == 2 and all(c is not None and c.is_robot for c in choices):
            first, second = (c for c in choices if c is not None)
            return _step(CallableUnit.REACH_THROUGH_EITHER, first, second, target)
    return None


def _orders(formula: ltl.Formula) -> list[tuple[ltl.Formula, ltl.Formula]]:
    if len(formula.args) != 2:
        return []
    first, second = formula.args
    return [(first, second), (second, first)]


def _reach_target(formula: ltl.Formula) -> ltl.RoomAtom | None:
    if formula.op is ltl.Op.EVENTUALLY and formula.args[0].op is ltl.Op.ATOM:
        return formula.args[0].atom
    return None


def _avoided(formula: ltl.Formula) -> ltl.RoomAtom | None:
    if formula.op is not ltl.Op.ALWAYS or formula.args[0].op is not ltl.Op.NOT:
        return None
    inner = formula.args[0].args[0]
    if inner.op is ltl.Op.ATOM and inner.atom is not None and inner.atom.is_robot:
        return inner.atom
    return None


def _step(unit: CallableUnit, *atoms: ltl.RoomAtom) -> Step | None:
    if any(item.subject not in (ltl.ROBOT, ltl.THE_BLOCK) for item in atoms):
        return None
    return Step(unit, tuple(room_descriptor(item.color) for item in atoms))


def _color_word(descriptor: str) -> str:
    return DESCRIPTOR_COLOR[descriptor].value


def said_keeping_out(step: Step, keep_out: tuple[Color, ...] = ()) -> str:
    """The step said plainly, with the rooms it keeps out of besides what its unit says:
    "take the block to the green room, never entering the yellow room"."""
    kept = " or ".join(f"the {color.value} room" for color in keep_out)
    return f"{step.surface()}, never entering {kept}" if kept else step.surface()


@dataclass(frozen=True, slots=True)
class Task:
    """A grounded-in-language task: one step, or several for a compound command."""

    steps: tuple[Step, ...]

    def __post_init__(self) -> None:
        if not self.steps:
            raise ValueError("a task needs at least one step")

    @property
    def is_compound(self) -> bool:
        return len(self.steps) > 1

    @property
    def kinds(self) -> frozenset[UnitKind]:
        return frozenset(step.kind for step in self.steps)

    def label(self) -> str:
        return COMPOUND_SEPARATOR.join(step.label() for step in self.steps)

    def primitive_actions(self) -> tuple[Action, ...] | None:
        """The whole expansion when every step is a movement, else ``None``."""
        if UnitKind.GOAL in self.kinds:
            return None
        return tuple(a for step in self.steps for a in step.primitive_actions())

    def formula(self) -> ltl.Formula | None:
        """What the goal steps mean done one after another, as one formula: reach goals
        ``F a``, ``F b`` then ``F c & G !d`` are ``F (a & F (b & (F c & G !d)))``, so that "go
        to the red room, then to the green room" as two steps means the temporal data's
        ``F (red & F green)``. ``None`` for a movement step, or when a step before the last
        is not a reach goal (what "then" would mean after a constraint is no formula here).
        """
        if UnitKind.ACTION in self.kinds:
            return None
        *earlier, last = (step.formula() for step in self.steps)
        route = last
        for reach in reversed(earlier):
            if reach.op is not ltl.Op.EVENTUALLY:
                return None
            route = _followed_by(reach, route)
        return route

    def __str__(self) -> str:
        return " ; ".join(str(step) for step in self.steps)


def parse_step_label(text: str, *, aliases: dict[str, str] | None = None) -> Step:
    """Read one label (no ``|``) such as ``Up 3`` or ``agentInRegion roomIsRed``.

    Raises ``ValueError`` with a message saying what was wrong and what is allowed.
    """
    table = LABEL_ALIASES if aliases is None else aliases
    tokens = text.split()
    if not tokens:
        raise ValueError("empty label")
    head = table.get(tokens[0], tokens[0])
    if head in WORD_DIRECTION:
        if len(tokens) != 2 or not tokens[1].isdigit():
            raise ValueError(f"movement label {text!r} must be '<Direction> <N>', e.g. 'Up 3'")
        return Step(WORD_DIRECTION[head], (str(int(tokens[1])),))
    return _parse_goal_step(text, tokens)


def _parse_goal_step(text: str, tokens: list[str]) -> Step:
    if len(tokens) % 2 or len(tokens) > 4:
        raise ValueError(_unknown_label_message(text))
    rooms: dict[str, str] = {}
    for predicate, descriptor in zip(tokens[::2], tokens[1::2], strict=True):
        if predicate not in (AGENT_REGION, BLOCK_REGION) or predicate in rooms:
            raise ValueError(_unknown_label_message(text))
        if descriptor not in ROOM_DESCRIPTORS:
            raise ValueError(
                f"unknown room descriptor {descriptor!r} in label {text!r}; "
                f"allowed: {', '.join(ROOM_DESCRIPTORS)}"
            )
        rooms[predicate] = descriptor
    if AGENT_REGION in rooms and BLOCK_REGION in rooms:
        return Step(
            CallableUnit.AGENT_AND_BLOCK_IN_ROOM, (rooms[AGENT_REGION], rooms[BLOCK_REGION])
        )
    if AGENT_REGION in rooms:
        return Step(CallableUnit.AGENT_IN_ROOM, (rooms[AGENT_REGION],))
    return Step(CallableUnit.BLOCK_IN_ROOM, (rooms[BLOCK_REGION],))


def _unknown_label_message(text: str) -> str:
    directions = ", ".join(WORD_DIRECTION)
    return (
        f"label {text!r} is outside the schema; expected '<Direction> <N>' ({directions}), "
        f"'{AGENT_REGION} <room>', '{BLOCK_REGION} <room>', or both goal parts"
    )


def parse_label(text: str, *, aliases: dict[str, str] | None = None) -> Task:
    """Read a whole label, compound parts joined by ``|``: ``Down 2 | Left 3``.

    A part that starts with a temporal connective is a formula in prefix syntax
    (``& F C G ! R``); it ends where the formula does, so its own ``|`` (or) is no separator.
    """
    tokens = text.split()
    steps: list[Step] = []
    position = 0
    while True:
        if position < len(tokens) and tokens[position] in ltl.PREFIX_OPERATORS:
            try:
                formula, position = ltl.parse_prefix_tokens(tokens, position)
            except GoalError as error:
                raise ValueError(f"label {text!r}: {error}") from None
            steps.append(step_for_formula(formula))
            if position < len(tokens) and tokens[position] != "|":
                raise ValueError(
                    f"label {text!r}: the formula ends before {' '.join(tokens[position:])!r}"
                )
        else:
            end = tokens.index("|", position) if "|" in tokens[position:] else len(tokens)
            steps.append(parse_step_label(" ".join(tokens[position:end]), aliases=aliases))
            position = end
        if position >= len(tokens):
            return Task(tuple(steps))
        position += 1  # the separator


def format_label(task: Task) -> str:
    return task.label()


def all_steps() -> list[Step]:
    """Every valid step of the schema, for exhaustive tests and output spaces."""
    steps: list[Step] = []
    for unit in CallableUnit:
        combos: list[tuple[str, ...]] = [()]
        for slot in unit.slots:
            combos = [(*c, v) for c in combos for v in slot.values]
        if unit.is_temporal:  # its rooms differ
            combos = [combo for combo in combos if len(set(combo)) == len(combo)]
        steps += [Step(unit, combo) for combo in combos]
    return steps
