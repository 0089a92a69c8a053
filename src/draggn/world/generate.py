"""Seeded random Cleanup Worlds: rooms that tile a square grid, doors, blocks and the agent.

Rooms come from a guillotine partition of the grid: starting from one room covering the whole
``side`` x ``side`` grid, the largest room that can still be cut is split by a straight wall
into two rooms sharing that wall, and a one-cell door is put in the new wall. The splits form
a tree and every split adds a door between its two halves, so every room is reachable from
every other. A cut never lands where it would wall up an existing door. Blocks go in free
room interiors (avoiding the cells in front of doors, where a block plugs the doorway, and
corners, from which only ``pull`` can free it, when there is room), the agent in a room.

Everything is drawn from the one ``random.Random`` passed in, so a seed fixes the world. The
result is checked by the layout-file validator before it is returned.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

from draggn.constants import Color, Direction, Shape
from draggn.errors import LayoutError
from draggn.world.io import DEFAULT_LIMITS, LayoutLimits, validate_state
from draggn.world.layout import Layout
from draggn.world.objects import Agent, Block, Cell, Door, Room
from draggn.world.state import State

#: attempts at a full partition before giving up (each attempt draws fresh cuts)
MAX_ATTEMPTS = 200
MIN_SIDE = 5


@dataclass(frozen=True, slots=True)
class _Rect:
    """A room-to-be: inclusive wall bounds, as :class:`Room`."""

    top: int
    left: int
    bottom: int
    right: int

    @property
    def area(self) -> int:
        return (self.top - self.bottom - 1) * (self.right - self.left - 1)


def default_side(n_rooms: int) -> int:
    """A grid side that leaves rooms of a few cells across: 9 (the classic size) or more."""
    return max(9, 4 * math.ceil(math.sqrt(max(n_rooms, 1))) + 1)


def random_world(
    rng: random.Random,
    n_rooms: int,
    n_blocks: int,
    side: int | None = None,
    limits: LayoutLimits = DEFAULT_LIMITS,
) -> State:
    """A random valid world of ``n_rooms`` rooms tiling a ``side`` x ``side`` grid.

    Raises :class:`LayoutError` when the request is impossible (too many rooms or blocks for
    the grid) after :data:`MAX_ATTEMPTS` partitions, or over ``limits`` (checked first, from
    the numbers alone: ``--side 100000`` must not start cutting a ten-billion-cell grid).
    """
    if n_rooms < 1:
        raise LayoutError(f"random world: n_rooms must be at least 1, got {n_rooms}")
    if n_blocks < 0:
        raise LayoutError(f"random world: n_blocks must be at least 0, got {n_blocks}")
    side = default_side(n_rooms) if side is None else side
    if side < MIN_SIDE:
        raise LayoutError(f"random world: side must be at least {MIN_SIDE}, got {side}")
    limits.check_cells("random world", side, side)
    # n_rooms - 1 doors: one per cut
    limits.check_objects("random world", n_rooms, n_rooms - 1, n_blocks)
    for _ in range(MAX_ATTEMPTS):
        partition = _partition(rng, n_rooms, side)
        if partition is None:
            continue
        rects, door_cells = partition
        layout = _layout(rng, rects, door_cells, side, n_rooms, n_blocks)
        state = _populate(rng, layout, n_blocks)
        if state is None:
            continue
        validate_state(state, source=f"random world {layout.name}", limits=limits)
        return state
    raise LayoutError(
        f"random world: could not fit {n_rooms} room(s) and {n_blocks} block(s) in a "
        f"{side} x {side} grid after {MAX_ATTEMPTS} attempts; use a larger side"
    )


# -- partition --------------------------------------------------------------------------------


def _partition(
    rng: random.Random, n_rooms: int, side: int
) -> tuple[list[_Rect], list[Cell]] | None:
    """Cut the grid into ``n_rooms`` rectangles, with one door cell per cut; None if stuck."""
    rects = [_Rect(side - 1, 0, 0, side - 1)]
    doors: list[Cell] = []
    while len(rects) < n_rooms:
        options = [(r, cuts) for r in rects if (cuts := _cuts(r, doors))]
        if not options:
            return None
        largest = max(r.area for r, _ in options)
        rect, cuts = rng.choice([option for option in options if option[0].area == largest])
        axis, position = rng.choice(_balanced(rect, cuts))
        first, second, door = _split(rng, rect, axis, position)
        rects.remove(rect)
        rects += [first, second]
        doors.append(door)
    return rects, doors


def _cuts(rect: _Rect, doors: list[Cell]) -> list[tuple[str, int]]:
    """Every wall line that leaves both halves an interior and seals no existing door."""
    cuts: list[tuple[str, int]] = []
    for x in range(rect.left + 2, rect.right - 1):
        if not any(dx == x and dy in (rect.top, rect.bottom) for dx, dy in doors):
            cuts.append(("x", x))
    for y in range(rect.bottom + 2, rect.top - 1):
        if not any(dy == y and dx in (rect.left, rect.right) for dx, dy in doors):
            cuts.append(("y", y))
    return cuts


def _balanced(rect: _Rect, cuts: list[tuple[str, int]]) -> list[tuple[str, int]]:
    """The cuts across the longer side that keep at least 2/3 of the best balance.

    Without this preference a partition is mostly one-cell slivers; with it, rooms look like
    rooms while positions stay random.
    """
    width, height = rect.right - rect.left, rect.top - rect.bottom
    preferred = "x" if width >= height else "y"
    same_axis = [cut for cut in cuts if cut[0] == preferred] or cuts

    def balance(cut: tuple[str, int]) -> int:
        axis, position = cut
        low, high = (rect.left, rect.right) if axis == "x" else (rect.bottom, rect.top)
        return min(position - low, high - position)

    best = max(balance(cut) for cut in same_axis)
    return [cut for cut in same_axis if 3 * balance(cut) >= 2 * best]


def _split(rng: random.Random, rect: _Rect, axis: str, position: int) -> tuple[_Rect, _Rect, Cell]:
    if axis == "x":
        west = _Rect(rect.top, rect.left, rect.bottom, position)
        east = _Rect(rect.top, position, rect.bottom, rect.right)
        return west, east, (position, rng.randrange(rect.bottom + 1, rect.top))
    south = _Rect(position, rect.left, rect.bottom, rect.right)
    north = _Rect(rect.top, rect.left, position, rect.right)
    return south, north, (rng.randrange(rect.left + 1, rect.right), position)


def _layout(
    rng: random.Random,
    rects: list[_Rect],
    door_cells: list[Cell],
    side: int,
    n_rooms: int,
    n_blocks: int,
) -> Layout:
    # Rooms read in rows from the north-west, as a person scanning the picture would name them.
    ordered = sorted(rects, key=lambda r: (-r.top, r.left))
    colors = _room_colors(rng, len(ordered))
    rooms = tuple(
        Room(f"room{i}", r.top, r.left, r.bottom, r.right, color=color)
        for i, (r, color) in enumerate(zip(ordered, colors, strict=True))
    )
    doors = tuple(
        Door(f"door{i}", y, x, y, x) for i, (x, y) in enumerate(sorted(door_cells, key=_row_key))
    )
    name = f"random-{n_rooms}rooms-{n_blocks}blocks-{side}"
    return Layout(name, width=side, height=side, rooms=rooms, doors=doors)


def _room_colors(rng: random.Random, n_rooms: int) -> list[Color]:
    """Distinct colours while they last, so "the red room" names one room in small worlds."""
    palette = list(Color)
    distinct = rng.sample(palette, min(n_rooms, len(palette)))
    return distinct + [rng.choice(palette) for _ in range(n_rooms - len(distinct))]


def _row_key(cell: Cell) -> tuple[int, int]:
    return (-cell[1], cell[0])


# -- objects ----------------------------------------------------------------------------------


def _populate(rng: random.Random, layout: Layout, n_blocks: int) -> State | None:
    """Blocks and agent in room interiors; None if the rooms have too few cells."""
    interior = [cell for room in layout.rooms for cell in room.interior_cells()]
    if len(interior) < n_blocks + 1:
        return None
    door_fronts = {
        (x + dx, y + dy)
        for door in layout.doors
        for x, y in door.cells()
        for dx, dy in (d.delta for d in Direction)
    }
    good = [c for c in interior if c not in door_fronts and not _is_corner(layout, c)]
    pool = good if len(good) >= n_blocks else interior
    block_cells = rng.sample(pool, n_blocks)
    taken = set(block_cells)
    blocks = tuple(
        Block(f"block{i}", x, y, rng.choice(list(Color)), rng.choice(list(Shape)))
        for i, (x, y) in enumerate(block_cells)
    )
    agent_cell = rng.choice([c for c in interior if c not in taken])
    agent = Agent(agent_cell[0], agent_cell[1], rng.choice(list(Direction)))
    return State(layout, agent, blocks)


def _is_corner(layout: Layout, cell: Cell) -> bool:
    """Whether walls touch ``cell`` along both axes, so no push can get a block out."""
    x, y = cell
    vertical = layout.is_wall(x, y + 1) or layout.is_wall(x, y - 1)
    horizontal = layout.is_wall(x + 1, y) or layout.is_wall(x - 1, y)
    return vertical and horizontal
