"""Propositional functions and grounded goals, written in the data's syntax.

A goal is a conjunction of grounded propositions, printed and parsed as a flat token list:
``agentInRoom agent0 room1 blockInRoom block0 room2``. Each proposition knows how to say
itself (``str``) and how to check a state (``holds``), so a goal is data with a verifier.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from enum import StrEnum

from draggn.constants import Color, ObjectKind, Shape
from draggn.errors import GoalError
from draggn.world.layout import Layout
from draggn.world.state import State


class Relation(StrEnum):
    """The relational propositional functions: an object inside a region."""

    AGENT_IN_ROOM = "agentInRoom"
    BLOCK_IN_ROOM = "blockInRoom"
    AGENT_IN_DOOR = "agentInDoor"
    BLOCK_IN_DOOR = "blockInDoor"


#: argument kinds of each relation
RELATION_SIGNATURE: dict[Relation, tuple[ObjectKind, ObjectKind]] = {
    Relation.AGENT_IN_ROOM: (ObjectKind.AGENT, ObjectKind.ROOM),
    Relation.BLOCK_IN_ROOM: (ObjectKind.BLOCK, ObjectKind.ROOM),
    Relation.AGENT_IN_DOOR: (ObjectKind.AGENT, ObjectKind.DOOR),
    Relation.BLOCK_IN_DOOR: (ObjectKind.BLOCK, ObjectKind.DOOR),
}


def _attribute_signatures() -> dict[str, tuple[ObjectKind, str]]:
    """Unary attribute tests: roomIsRed(room), blockIsRed(block), shapeBasket(block), ..."""
    table: dict[str, tuple[ObjectKind, str]] = {}
    for color in Color:
        table[f"roomIs{color.value.capitalize()}"] = (ObjectKind.ROOM, color.value)
        table[f"blockIs{color.value.capitalize()}"] = (ObjectKind.BLOCK, color.value)
    for shape in Shape:
        table[f"shape{shape.value.capitalize()}"] = (ObjectKind.BLOCK, shape.value)
    return table


ATTRIBUTE_TESTS: dict[str, tuple[ObjectKind, str]] = _attribute_signatures()

PREDICATE_ARITY: dict[str, int] = {
    **{relation.value: 2 for relation in Relation},
    **{name: 1 for name in ATTRIBUTE_TESTS},
}


@dataclass(frozen=True, slots=True)
class Proposition:
    """One grounded propositional function, e.g. ``blockInRoom block0 room1``."""

    predicate: str
    args: tuple[str, ...]

    def __post_init__(self) -> None:
        arity = PREDICATE_ARITY.get(self.predicate)
        if arity is None:
            raise GoalError(
                f"unknown predicate {self.predicate!r}; known: {', '.join(PREDICATE_ARITY)}"
            )
        if len(self.args) != arity:
            raise GoalError(
                f"{self.predicate} takes {arity} argument(s), got {len(self.args)}: "
                f"{' '.join(self.args) or '(none)'}"
            )

    def __str__(self) -> str:
        return " ".join((self.predicate, *self.args))

    @property
    def signature(self) -> tuple[ObjectKind, ...]:
        if self.predicate in ATTRIBUTE_TESTS:
            return (ATTRIBUTE_TESTS[self.predicate][0],)
        return RELATION_SIGNATURE[Relation(self.predicate)]

    def check_objects(self, state: State) -> None:
        """Raise :class:`GoalError` naming any argument that is not an object of the right kind."""
        for kind, name in zip(self.signature, self.args, strict=True):
            known = _names_of_kind(state, kind)
            if name not in known:
                raise GoalError(
                    f"{self.predicate}: unknown {kind.value} {name!r}; "
                    f"this world has {', '.join(known) or f'no {kind.value}s'}"
                )

    def holds(self, state: State) -> bool:
        """Whether the proposition is true in ``state`` (objects assumed to exist)."""
        if self.predicate in ATTRIBUTE_TESTS:
            return _attribute_holds(state, self.predicate, self.args[0])
        relation = Relation(self.predicate)
        subject, region_name = self.args
        layout = state.layout
        if relation in (Relation.AGENT_IN_ROOM, Relation.AGENT_IN_DOOR):
            x, y = state.agent.cell
        else:
            x, y = state.block(subject).cell
        if relation in (Relation.AGENT_IN_ROOM, Relation.BLOCK_IN_ROOM):
            return layout.room(region_name).contains(x, y, boundary=False)
        return layout.door(region_name).contains(x, y, boundary=True)


@dataclass(frozen=True, slots=True)
class Goal:
    """A conjunction of grounded propositions; true when every one holds."""

    propositions: tuple[Proposition, ...]

    def __post_init__(self) -> None:
        if not self.propositions:
            raise GoalError("a goal needs at least one proposition")

    @classmethod
    def parse(cls, text: str) -> Goal:
        """Read the data's syntax: predicate names each followed by their arguments."""
        tokens = text.split()
        if not tokens:
            raise GoalError("empty goal; expected e.g. 'blockInRoom block0 room1'")
        propositions: list[Proposition] = []
        position = 0
        while position < len(tokens):
            predicate = tokens[position]
            arity = PREDICATE_ARITY.get(predicate)
            if arity is None:
                raise GoalError(
                    f"unknown predicate {predicate!r} at token {position + 1} of {text!r}; "
                    f"known: {', '.join(PREDICATE_ARITY)}"
                )
            args = tuple(tokens[position + 1 : position + 1 + arity])
            if len(args) != arity or any(a in PREDICATE_ARITY for a in args):
                raise GoalError(
                    f"{predicate} at token {position + 1} of {text!r} needs {arity} argument(s)"
                )
            propositions.append(Proposition(predicate, args))
            position += 1 + arity
        return cls(tuple(propositions))

    @classmethod
    def of(cls, *propositions: Proposition | str) -> Goal:
        """Build a goal from propositions or their text forms."""
        parts: list[Proposition] = []
        for item in propositions:
            parts.extend(cls.parse(item).propositions if isinstance(item, str) else [item])
        return cls(tuple(parts))

    def __str__(self) -> str:
        return " ".join(str(p) for p in self.propositions)

    def __iter__(self) -> Iterator[Proposition]:
        return iter(self.propositions)

    def __len__(self) -> int:
        return len(self.propositions)

    def check_objects(self, state: State) -> None:
        for proposition in self.propositions:
            proposition.check_objects(state)

    def holds(self, state: State) -> bool:
        return all(p.holds(state) for p in self.propositions)

    def bound(self, state: State) -> Goal:
        """This goal after checking that every object it names exists in ``state``."""
        self.check_objects(state)
        return self


def true_propositions(state: State) -> list[str]:
    """Every relational proposition that holds in ``state``, in a stable order."""
    layout = state.layout
    result: list[str] = []
    movers: list[tuple[str, str, tuple[int, int]]] = [("agent", state.agent.name, state.agent.cell)]
    movers += [("block", b.name, b.cell) for b in state.blocks]
    for kind, name, (x, y) in movers:
        result += [
            f"{kind}InRoom {name} {room.name}"
            for room in layout.rooms
            if room.contains(x, y, boundary=False)
        ]
        result += [
            f"{kind}InDoor {name} {door.name}"
            for door in layout.doors
            if door.contains(x, y, boundary=True)
        ]
    return result


def _names_of_kind(state: State, kind: ObjectKind) -> list[str]:
    layout: Layout = state.layout
    if kind is ObjectKind.AGENT:
        return [state.agent.name]
    if kind is ObjectKind.BLOCK:
        return [b.name for b in state.blocks]
    if kind is ObjectKind.ROOM:
        return [r.name for r in layout.rooms]
    return [d.name for d in layout.doors]


def _attribute_holds(state: State, predicate: str, name: str) -> bool:
    kind, value = ATTRIBUTE_TESTS[predicate]
    if kind is ObjectKind.ROOM:
        return state.layout.room(name).color.value == value
    block = state.block(name)
    if predicate.startswith("shape"):
        return block.shape.value == value
    return block.color.value == value
