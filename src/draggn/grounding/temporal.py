"""Binding a temporal formula to the world the robot is in.

A formula says rooms by colour and "the block" without naming it, as people do. Bound to a
world, every robot proposition names a colour that exactly one room has, and every block
proposition names a block of that world; a colour no room has, or a block that does not
exist, is a :class:`~draggn.errors.GroundingError` that says what the world has instead.
"""

from __future__ import annotations

from draggn.errors import GroundingError
from draggn.grounding.module import ANY_BLOCK, BlockDescription, resolve_block, resolve_room
from draggn.language.schema import room_descriptor
from draggn.world.ltl import THE_BLOCK, Formula, RoomAtom
from draggn.world.state import State


def bind_formula(
    formula: Formula,
    state: State,
    block: BlockDescription = ANY_BLOCK,
    *,
    lenient: bool = False,
) -> Formula:
    """``formula`` with "the block" replaced by the block ``block`` describes, after checking
    that every colour it names is one room's (``lenient`` is :func:`resolve_block`'s)."""
    for item in sorted(formula.atoms()):
        resolve_room(room_descriptor(item.color), state)
        if not item.is_robot and item.subject != THE_BLOCK:
            names = [b.name for b in state.blocks]
            if item.subject not in names:
                listed = ", ".join(names) or "no blocks"
                raise GroundingError(
                    f"the formula names block {item.subject!r}; this world has {listed}"
                )
    if all(item.subject != THE_BLOCK for item in formula.atoms()):
        return formula
    name = resolve_block(block, state, lenient=lenient).name

    def bind(item: RoomAtom) -> RoomAtom:
        return RoomAtom(item.color, name) if item.subject == THE_BLOCK else item

    return formula.map_atoms(bind)
