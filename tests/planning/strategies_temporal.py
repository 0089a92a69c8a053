"""Shared by the temporal planning tests: formulas of the data's shapes for a world, a run's
rooms, and the reference planner over the reference dynamics."""

from __future__ import annotations

from collections import deque
from collections.abc import Callable

from hypothesis import strategies as st

from draggn.constants import Action, Color
from draggn.world import State, transitions
from draggn.world.ltl import (
    Formula,
    RoomAtom,
    accepts_empty,
    always,
    atom,
    conj,
    disj,
    eventually,
    neg,
    progress,
    simplify,
    true_atoms,
)


def _robot(color: Color) -> Formula:
    return atom(RoomAtom(color))


#: the shapes of the Gopalan et al. formulas, over robot rooms a, b, c and a block room X
SHAPES: dict[str, Callable[[Formula, Formula, Formula, Formula], Formula]] = {
    "F a": lambda a, b, c, x: eventually(a),
    "& F a G ! b": lambda a, b, c, x: conj(eventually(a), always(neg(b))),
    "F & a F b": lambda a, b, c, x: eventually(conj(a, eventually(b))),
    "F & | a b F c": lambda a, b, c, x: eventually(conj(disj(a, b), eventually(c))),
    "F & a F X": lambda a, b, c, x: eventually(conj(a, eventually(x))),
    "& F X G ! a": lambda a, b, c, x: conj(eventually(x), always(neg(a))),
}
#: the shapes that need a block
BLOCK_SHAPES = frozenset({"F & a F X", "& F X G ! a"})


def shape_formula(shape: str, colors: tuple[Color, Color, Color, Color], block: str) -> Formula:
    """``shape`` with a, b, c the robot in rooms of the first three colours and X ``block``
    in a room of the fourth."""
    a, b, c = (_robot(color) for color in colors[:3])
    x = atom(RoomAtom(colors[3], block))
    return SHAPES[shape](a, b, c, x)


@st.composite
def formulas_for(draw: st.DrawFn, state: State) -> Formula:
    """A formula of one of :data:`SHAPES` over the colours of ``state``'s rooms."""
    shapes = sorted(SHAPES) if state.blocks else sorted(set(SHAPES) - BLOCK_SHAPES)
    shape = draw(st.sampled_from(shapes))
    room_colors = sorted({room.color for room in state.layout.rooms})
    colors = tuple(draw(st.sampled_from(room_colors)) for _ in range(4))
    block = state.blocks[0].name if state.blocks else "block0"
    return shape_formula(shape, colors, block)  # type: ignore[arg-type]


def robot_colors(states: list[State]) -> list[Color | None]:
    """The colour of the room the robot is in at each state of a run (None: no room)."""
    colors = []
    for state in states:
        room = state.layout.room_at(*state.agent.cell)
        colors.append(None if room is None else room.color)
    return colors


def reference_shortest(state: State, formula: Formula) -> int | None:
    """The fewest actions of a run satisfying ``formula``, by breadth-first search over the
    reference dynamics (every action, full states) and progression; None if there is none.

    Independent of the compiled tables, canonical states and bounds the planner uses.
    """
    atoms = formula.atoms()
    start = (state, progress(simplify(formula), true_atoms(state, atoms)))
    if start[1].key == "false":
        return None
    if accepts_empty(start[1]):
        return 0
    seen = {(state, start[1].key)}
    frontier = deque([(start, 0)])
    while frontier:
        (current, residual), depth = frontier.popleft()
        for action in Action:
            (outcome,) = transitions(current, action)
            after = progress(residual, true_atoms(outcome.state, atoms))
            key = (outcome.state, after.key)
            if after.key == "false" or key in seen:
                continue
            if accepts_empty(after):
                return depth + 1
            seen.add(key)
            frontier.append(((outcome.state, after), depth + 1))
    return None
