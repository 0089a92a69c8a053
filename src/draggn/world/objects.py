"""The objects of Cleanup World as small frozen dataclasses.

Rooms and doors are static (they belong to a :class:`~draggn.world.layout.Layout`); the agent
and blocks move (they belong to a :class:`~draggn.world.state.State`). All are values: they
hash and compare by content so states built from them can go into sets.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from draggn.constants import Color, Direction, Shape

Cell = tuple[int, int]


@dataclass(frozen=True, slots=True)
class Region:
    """An axis-aligned rectangle of grid cells, bounds inclusive (top >= bottom, right >= left)."""

    name: str
    top: int
    left: int
    bottom: int
    right: int

    def contains(self, x: int, y: int, *, boundary: bool) -> bool:
        """Whether (x, y) lies in the rectangle; with ``boundary=False`` strictly inside."""
        if boundary:
            return self.bottom <= y <= self.top and self.left <= x <= self.right
        return self.bottom < y < self.top and self.left < x < self.right

    def on_boundary(self, x: int, y: int) -> bool:
        """Whether (x, y) is one of the rectangle's edge cells."""
        return self.contains(x, y, boundary=True) and not self.contains(x, y, boundary=False)

    def cells(self) -> list[Cell]:
        """Every cell of the rectangle, boundary included."""
        return [
            (x, y)
            for y in range(self.bottom, self.top + 1)
            for x in range(self.left, self.right + 1)
        ]

    def interior_cells(self) -> list[Cell]:
        """The cells strictly inside the rectangle."""
        return [
            (x, y)
            for y in range(self.bottom + 1, self.top)
            for x in range(self.left + 1, self.right)
        ]

    def boundary_cells(self) -> list[Cell]:
        return [cell for cell in self.cells() if self.on_boundary(*cell)]


@dataclass(frozen=True, slots=True)
class Room(Region):
    """A coloured room; its boundary cells are walls except where a door pierces them."""

    color: Color = Color.BLUE


@dataclass(frozen=True, slots=True)
class Door(Region):
    """A passage through walls, usually a single cell."""


@dataclass(frozen=True, slots=True)
class Agent:
    """The robot: a position and the direction it faces."""

    x: int
    y: int
    direction: Direction = Direction.SOUTH

    name: str = "agent0"

    @property
    def cell(self) -> Cell:
        return (self.x, self.y)

    def moved_to(self, cell: Cell, direction: Direction) -> Agent:
        return replace(self, x=cell[0], y=cell[1], direction=direction)


@dataclass(frozen=True, slots=True)
class Block:
    """A movable object with a colour and a shape (a red basket, a yellow chair, ...)."""

    name: str
    x: int
    y: int
    color: Color = Color.RED
    shape: Shape = Shape.BASKET

    @property
    def cell(self) -> Cell:
        return (self.x, self.y)

    def moved_to(self, cell: Cell) -> Block:
        return replace(self, x=cell[0], y=cell[1])

    def describe(self) -> str:
        """The block in words, as a person would say it: ``"red basket"``."""
        return f"{self.color.value} {self.shape.value}"
