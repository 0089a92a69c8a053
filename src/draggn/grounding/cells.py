"""Places given as the map's coordinates: "go to cell (2,6)", "move to x=3, y=6", "push
block0 to (7,7)", "agent0 goto pos(1,1)".

Engineers read the grid's coordinates off a map (x from the left, y from the bottom, as
:mod:`draggn.world` counts them). No model reads numbers as places, and the normaliser would
make "(2,6)" two counts. The reader finds the cell in the world before anything else reads
the text: a floor cell of a room is that room ("the green room"; the goals are rooms, so the
robot ends somewhere in it), reported like a spelling correction. A cell that is a wall, a
door or off the map is no room: :func:`cell_problem` says so, and the robot does not move.
"""

from __future__ import annotations

import re

from draggn.language.spelling import Correction
from draggn.world.state import State

#: a pair of coordinates, perhaps named as a cell: "(2,6)", "cell (5, 2)", "pos(1,1)",
#: "coords (1,1)", "x=3, y=6", "X: 9 Y: 2"
_CELL = re.compile(
    r"(?:\b(?:the )?(?:cell|coords?|coordinates?|pos|position|point|square|tile|location|spot)"
    r"\s*)?(?:\(\s*(?P<x>\d{1,3})\s*,\s*(?P<y>\d{1,3})\s*\)"
    r"|\bx\s*[=:]\s*(?P<x2>\d{1,3})\s*,?\s*(?:and\s+)?y\s*[=:]\s*(?P<y2>\d{1,3})\b)",
    re.IGNORECASE,
)


def _cells(text: str) -> list[tuple[re.Match[str], int, int]]:
    return [
        (
            match,
            int(match.group("x") or match.group("x2")),
            int(match.group("y") or match.group("y2")),
        )
        for match in _CELL.finditer(text)
    ]


def resolve_cells(text: str, state: State) -> tuple[str, list[Correction]]:
    """``text`` with each pair of coordinates that is a floor cell of a room read as that
    room ("the green room"), and each reported."""
    rewrites: list[Correction] = []
    for match, x, y in reversed(_cells(text)):
        room = _room_of(x, y, state)
        if room is None:
            continue
        read = f"the {room} room"
        rewrites.append(Correction(match.group(0).strip(), read))
        text = f"{text[: match.start()]} {read} {text[match.end() :]}"
    return text, rewrites[::-1]


def cell_problem(text: str, state: State) -> str | None:
    """Why a pair of coordinates in ``text`` is no place to go: off the map, a wall, or a
    door (which lies between two rooms); ``None`` where every one is a room's floor."""
    layout = state.layout
    for match, x, y in _cells(text):
        if _room_of(x, y, state) is not None:
            continue
        if not layout.in_grid(x, y):
            where = f"off the map (it is {layout.width} x {layout.height})"
        elif layout.door_at(x, y) is not None:
            where = "a door, between two rooms"
        else:
            where = "a wall"
        return (
            f"cannot do: the cell ({x}, {y}) in '{match.group(0).strip()}' is {where}; name "
            "a cell on a room's floor, or the room (e.g. 'go to the red room')"
        )
    return None


def _room_of(x: int, y: int, state: State) -> str | None:
    """The colour of the room whose floor (x, y) is, where its colour names it alone."""
    layout = state.layout
    if not layout.in_grid(x, y) or layout.is_wall(x, y) or layout.door_at(x, y) is not None:
        return None
    room = layout.room_at(x, y)
    if room is None or not layout.color_names_one_room(room.color):
        return None
    return room.color.value
