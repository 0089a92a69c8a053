"""Small vocabularies of Cleanup World as enums, with their maps in one place.

Every other module names directions, actions, colours and shapes through these enums, so a
typo is an ``AttributeError`` at import time rather than a silent mismatch at run time.
"""

from __future__ import annotations

from enum import Enum, IntEnum, StrEnum


class Direction(IntEnum):
    """A compass direction; x grows east and y grows north."""

    NORTH = 0
    SOUTH = 1
    EAST = 2
    WEST = 3

    @property
    def delta(self) -> tuple[int, int]:
        """The (dx, dy) of one step in this direction."""
        return DIRECTION_DELTAS[self]

    @property
    def opposite(self) -> Direction:
        return OPPOSITE_DIRECTION[self]

    @classmethod
    def parse(cls, text: str) -> Direction:
        """Read a direction name such as ``"south"`` (case-insensitive)."""
        try:
            return cls[text.strip().upper()]
        except KeyError:
            allowed = ", ".join(d.name.lower() for d in cls)
            raise ValueError(f"unknown direction {text!r}; allowed: {allowed}") from None


DIRECTION_DELTAS: dict[Direction, tuple[int, int]] = {
    Direction.NORTH: (0, 1),
    Direction.SOUTH: (0, -1),
    Direction.EAST: (1, 0),
    Direction.WEST: (-1, 0),
}

OPPOSITE_DIRECTION: dict[Direction, Direction] = {
    Direction.NORTH: Direction.SOUTH,
    Direction.SOUTH: Direction.NORTH,
    Direction.EAST: Direction.WEST,
    Direction.WEST: Direction.EAST,
}


class Action(IntEnum):
    """The agent's primitive actions, numbered as the Gymnasium action space."""

    NORTH = 0
    SOUTH = 1
    EAST = 2
    WEST = 3
    PULL = 4

    @property
    def direction(self) -> Direction | None:
        """The direction a move goes in, or ``None`` for ``pull``."""
        return None if self is Action.PULL else Direction(int(self))

    @property
    def label(self) -> str:
        """The lower-case name used on the command line and in JSON (``"north"``)."""
        return self.name.lower()

    @classmethod
    def parse(cls, text: str) -> Action:
        """Read an action name such as ``"west"`` or ``"pull"`` (case-insensitive)."""
        try:
            return cls[text.strip().upper()]
        except KeyError:
            allowed = ", ".join(a.label for a in cls)
            raise ValueError(f"unknown action {text!r}; allowed: {allowed}") from None

    @classmethod
    def parse_sequence(cls, text: str) -> tuple[Action, ...]:
        """Read a comma-separated list such as ``"south,west,pull"``."""
        parts = [part for part in (p.strip() for p in text.split(",")) if part]
        actions = []
        for position, part in enumerate(parts, start=1):
            try:
                actions.append(cls.parse(part))
            except ValueError as error:
                raise ValueError(f"action {position}: {error}") from None
        return tuple(actions)


MOVE_ACTIONS: tuple[Action, ...] = (Action.NORTH, Action.SOUTH, Action.EAST, Action.WEST)


class Color(StrEnum):
    """Colours that rooms and blocks can have (those of the original BURLAP domain)."""

    BLUE = "blue"
    GREEN = "green"
    MAGENTA = "magenta"
    RED = "red"
    YELLOW = "yellow"

    @classmethod
    def parse(cls, text: str) -> Color:
        try:
            return cls(text.strip().lower())
        except ValueError:
            allowed = ", ".join(c.value for c in cls)
            raise ValueError(f"unknown colour {text!r}; allowed: {allowed}") from None


class Shape(StrEnum):
    """Shapes a block can have (those of the original BURLAP domain)."""

    CHAIR = "chair"
    BAG = "bag"
    BACKPACK = "backpack"
    BASKET = "basket"

    @classmethod
    def parse(cls, text: str) -> Shape:
        try:
            return cls(text.strip().lower())
        except ValueError:
            allowed = ", ".join(s.value for s in cls)
            raise ValueError(f"unknown shape {text!r}; allowed: {allowed}") from None


class DoorLock(IntEnum):
    """State of a lockable door, as in BURLAP: unknown until first entered."""

    UNKNOWN = 0
    UNLOCKED = 1
    LOCKED = 2


class ObjectKind(StrEnum):
    """Object classes of the object-oriented MDP."""

    AGENT = "agent"
    BLOCK = "block"
    ROOM = "room"
    DOOR = "door"


class PlanStatus(StrEnum):
    """Outcome of a planner call."""

    SOLVED = "solved"
    UNSATISFIABLE = "unsatisfiable"
    BUDGET_EXCEEDED = "budget_exceeded"


class CommandKind(Enum):
    """What a grounded command turned out to be."""

    ACTION = "action"
    GOAL = "goal"
    COMPOUND = "compound"


class Outcome(StrEnum):
    """How a command ended, as a person would want it told (the page's colours follow it).

    ``DONE``: the robot did what it understood. ``CUT_SHORT``: it did, but a wall or a block
    stopped some moves. ``ALREADY_TRUE``: the goal held before it moved, so nothing was done.
    ``UNSURE``: it was not sure enough of its reading to act, and asks. ``REFUSED``: it did not
    understand the command, or the world has no such thing. ``FAILED``: it understood, but could
    not carry it out (an unreachable goal).
    """

    DONE = "done"
    CUT_SHORT = "cut_short"
    ALREADY_TRUE = "already_true"
    UNSURE = "unsure"
    REFUSED = "refused"
    FAILED = "failed"


#: RGB triples used by the PNG/GIF renderer, chosen to match the paper's figure.
COLOR_RGB: dict[Color, tuple[int, int, int]] = {
    Color.BLUE: (96, 140, 230),
    Color.GREEN: (110, 200, 110),
    Color.MAGENTA: (215, 100, 215),
    Color.RED: (230, 100, 100),
    Color.YELLOW: (235, 215, 90),
}
