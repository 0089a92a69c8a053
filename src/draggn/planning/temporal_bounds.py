"""Admissible heuristics for temporal goals: a lower bound on the steps a residual still needs.

The temporal planner searches pairs (world state, residual), the residual being what the
formula still asks of the rest of the run (:func:`draggn.world.ltl.progress`). A* needs, per
residual, a bound on the number of further actions any satisfying continuation takes. Every
action moves the agent at most one cell along the free-cell graph, so bounds about the robot
are distances, computed once per residual as tables over cells:

* ``need(phi, A)[c]``: a lower bound on the last index ``n`` of a run ``s0 .. sn`` whose
  agent starts at ``c`` and stays in the cells ``A``, on which ``phi`` holds (read at ``s0``).
  A state formula (no ``F``/``G``) needs 0 where it holds and is impossible elsewhere; ``|``
  takes the least of its parts, ``&`` the largest; ``F psi`` is ``need(psi)`` spread over
  ``A`` by distance (``min over c' of d_A(c, c') + need(psi)[c']``); ``G psi`` needs at least
  what ``psi`` needs now. A conjunct ``G psi`` with ``psi`` a state formula confines the whole
  run to the cells where ``psi`` holds, so the other conjuncts are bounded inside that region:
  "reach green, never entering red" measures the way round the red room, and is infinite
  (a dead end, pruned) when there is none.
* the residual is read from the *next* state on, one step away: its bound is
  ``1 + min over the cells one step from c (or c) of need(residual)``, or 0 when the run may
  end here (:func:`draggn.world.ltl.accepts_empty`).

Block propositions depend on where blocks are, not only the agent: ``F (block in R)`` uses
the planner's admissible goal heuristic for ``blockInRoom`` (:mod:`draggn.planning.goal_model`),
``F (p & q)`` the larger of the bounds of ``F p`` and ``F q``, ``F (p | q)`` the smaller,
anything else 0. Distances ignore blocks, which can only lengthen a way, so every bound stays
admissible; ``tests/planning/test_temporal_planning.py`` checks A* lengths against BFS.
"""

from __future__ import annotations

import heapq
from collections.abc import Callable, Sequence

from draggn.planning.compiled import INF, CompiledLayout, SearchState
from draggn.planning.goal_model import GoalModel, heuristic_bytes, make_heuristic
from draggn.planning.limits import check_deadline
from draggn.world.ltl import Formula, Op, RoomAtom, accepts_empty
from draggn.world.state import State

Bound = Callable[[SearchState], int]
Table = tuple[int, ...]


def _zero(_s: SearchState) -> int:
    return 0


def _one(_s: SearchState) -> int:
    return 1


def _infinite(_s: SearchState) -> int:
    return INF


def is_state_formula(formula: Formula) -> bool:
    """Whether ``formula`` speaks of one state only (no ``F`` or ``G`` inside)."""
    if formula.op in (Op.EVENTUALLY, Op.ALWAYS):
        return False
    return all(is_state_formula(arg) for arg in formula.args)


def robot_only(formula: Formula) -> bool:
    return all(item.is_robot for item in formula.atoms())


class CellTables:
    """Distance-based bounds about the robot, per cell, cached on the compiled layout.

    ``blocked`` cells (locked doors nothing can enter) count as walls, as in the goal
    heuristic; the cache key includes them.
    """

    def __init__(self, compiled: CompiledLayout, blocked: frozenset[int]) -> None:
        self.compiled = compiled
        self.blocked = blocked
        self.free = frozenset(
            c for c in range(compiled.n_cells) if compiled.free(c) and c not in blocked
        )

    def room_cells(self, item: RoomAtom) -> frozenset[int]:
        """Free interior cells of the rooms of the atom's colour (doorways are in none)."""
        key = ("temporal", "room", item.color)
        cells = self.compiled.tables.get(key)
        if cells is None:
            layout = self.compiled.layout
            cells = frozenset().union(
                *(
                    self.compiled.region_indices(room.interior_cells())
                    for room in layout.rooms_with_color(item.color)
                )
            )
            self.compiled.tables.put(key, cells)
        assert isinstance(cells, frozenset)
        return cells & self.free

    def cells(self, formula: Formula) -> frozenset[int]:
        """The free cells where a robot state formula holds."""
        op = formula.op
        if op is Op.TRUE:
            return self.free
        if op is Op.FALSE:
            return frozenset()
        if op is Op.ATOM:
            assert formula.atom is not None
            return self.room_cells(formula.atom)
        if op is Op.NOT:
            return self.free - self.cells(formula.args[0])
        parts = [self.cells(arg) for arg in formula.args]
        if op is Op.AND:
            return frozenset.intersection(*parts)
        return frozenset.union(*parts)

    def need(self, formula: Formula, allowed: frozenset[int]) -> Table:
        """``need(formula, allowed)`` of the module docstring, for a robot-only formula."""
        key = ("temporal", "need", self.blocked, formula.key, allowed)
        table = self.compiled.tables.get(key)
        if table is None:
            check_deadline("building the temporal bounds")
            table = self.compiled.tables.put(key, self._need(formula, allowed))
        return table

    def _need(self, formula: Formula, allowed: frozenset[int]) -> Table:
        op = formula.op
        if is_state_formula(formula):
            return self._where(self.cells(formula) & allowed)
        if op is Op.AND:
            narrowed = allowed
            for arg in formula.args:
                if arg.op is Op.ALWAYS and is_state_formula(arg.args[0]):
                    narrowed = narrowed & self.cells(arg.args[0])
            return tuple(map(max, *(self.need(arg, narrowed) for arg in formula.args)))
        if op is Op.OR:
            return tuple(map(min, *(self.need(arg, allowed) for arg in formula.args)))
        inner = formula.args[0]
        if op is Op.EVENTUALLY:
            return self.spread(self.need(inner, allowed), allowed)
        if is_state_formula(inner):  # G psi: psi everywhere on the run
            return self._where(self.cells(inner) & allowed)
        return self.need(inner, allowed)

    def _where(self, cells: frozenset[int]) -> Table:
        return tuple(0 if c in cells else INF for c in range(self.compiled.n_cells))

    def spread(self, costs: Sequence[int], allowed: frozenset[int]) -> Table:
        """``min over c' of d(c, c') + costs[c']``, walking only through ``allowed`` cells
        (Dijkstra from every finite entry at once)."""
        check_deadline("building the temporal bounds")
        dist = [cost if c in allowed else INF for c, cost in enumerate(costs)]
        heap = [(d, c) for c, d in enumerate(dist) if d < INF]
        heapq.heapify(heap)
        near = self.compiled.near
        while heap:
            d, c = heapq.heappop(heap)
            if d > dist[c]:
                continue
            step = d + 1
            for other in near[c]:
                if step < dist[other] and other in allowed:
                    dist[other] = step
                    heapq.heappush(heap, (step, other))
        return tuple(dist)

    def residual(self, formula: Formula) -> Table:
        """The bound on further actions for a robot-only residual, per current agent cell."""
        key = ("temporal", "residual", self.blocked, formula.key)
        table = self.compiled.tables.get(key)
        if table is None:
            check_deadline("building the temporal bounds")
            table = self.compiled.tables.put(key, self._residual(formula))
        return table

    def _residual(self, formula: Formula) -> Table:
        n_cells = self.compiled.n_cells
        if accepts_empty(formula):
            return (0,) * n_cells
        need = self.need(formula, self.free)
        near = self.compiled.near
        table = []
        for c in range(n_cells):
            best = min((need[o] for o in near[c]), default=INF)
            best = min(best, need[c])
            table.append(INF if best >= INF else 1 + best)
        return tuple(table)


class ResidualBounds:
    """Builds the admissible bound of each residual for one planning problem."""

    def __init__(self, state: State, compiled: CompiledLayout, blocked: frozenset[int]) -> None:
        self.tables = CellTables(compiled, blocked)
        self.compiled = compiled
        self.blocked = blocked
        self.block_index = {block.name: i for i, block in enumerate(state.blocks)}

    def residual(self, formula: Formula) -> Bound:
        """A lower bound on the actions still needed so that ``formula`` holds on the run
        after the current state."""
        if accepts_empty(formula):
            return _zero
        if robot_only(formula):
            table = self.tables.residual(formula)
            return lambda s: table[s[0]]
        op = formula.op
        if op in (Op.AND, Op.OR):
            parts = [self.residual(arg) for arg in formula.args]
            combine = max if op is Op.AND else min
            return lambda s: max(1, combine(part(s) for part in parts))
        if op is Op.EVENTUALLY:
            reach = self.reach(formula.args[0])
            return lambda s: max(1, reach(s))
        return _one

    def reach(self, formula: Formula) -> Bound:
        """A lower bound on the last index of a run from the current state on which
        ``F formula`` holds."""
        if robot_only(formula):
            tables = self.tables
            table = tables.spread(tables.need(formula, tables.free), tables.free)
            return lambda s: table[s[0]]
        op = formula.op
        if op is Op.ATOM:
            assert formula.atom is not None
            return self.block_into(formula.atom)
        if op in (Op.AND, Op.OR):
            parts = [self.reach(arg) for arg in formula.args]
            combine = max if op is Op.AND else min
            return lambda s: combine(part(s) for part in parts)
        if op in (Op.EVENTUALLY, Op.ALWAYS):
            return self.reach(formula.args[0])
        if op is Op.FALSE:
            return _infinite
        return _zero

    def block_into(self, item: RoomAtom) -> Bound:
        """The goal heuristic of ``blockInRoom`` for a block proposition (cached)."""
        index = self.block_index[item.subject]
        cells = self.tables.room_cells(item)
        if not cells:
            return _infinite
        tables = self.compiled.tables
        key = ("temporal", "block", self.blocked, index, cells)
        bound = tables.get(key)
        if bound is None:
            model = GoalModel(None, ((index, cells),), None)
            bound = make_heuristic(model, self.compiled, self.blocked)
            tables.put(key, bound, heuristic_bytes(self.compiled, 1))
        return bound
