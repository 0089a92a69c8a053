"""Shortest plans for temporal goals: search over the world and what the formula still asks.

"Go to the green room but avoid the red room" (``& F C G ! R``) constrains every state of the
run, not only the last one, so a plan is judged by the whole trajectory. Progression
(:func:`draggn.world.ltl.progress`) turns that into ordinary search: after each state the
formula leaves a *residual* -- what the rest of the run must satisfy -- and, in normal form, a
formula has finitely many residuals. The search state is the compiled world state
(:mod:`draggn.planning.compiled`) with the residual, interned to a small int, appended:

* the run starts at the start state, so the first residual is
  ``progress(simplify(formula), atoms of the start)``;
* a state whose residual :func:`~draggn.world.ltl.accepts_empty` ends a plan (the run may
  stop there); a residual ``false`` is a dead end and is never generated;
* A* uses the admissible bounds of :mod:`draggn.planning.temporal_bounds`, so its plans are
  shortest, as plain BFS over the same product (``planner="bfs"``, the reference) finds.

:func:`plan_formula` is the entry point (:func:`draggn.planning.plan` hands formulas to it).
The formula must be bound to the world (:func:`draggn.grounding.temporal.bind_formula`):
"the block" resolved to a block's name.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from draggn.constants import Action, Color, PlanStatus
from draggn.errors import GoalError
from draggn.planning.compiled import (
    INF,
    CompiledLayout,
    SearchState,
    Successors,
    canonical,
    canonical_successors,
    compile_layout,
)
from draggn.planning.limits import search_state_limit, time_limit
from draggn.planning.planner import (
    WASTAR_WEIGHT,
    PlannerName,
    PlanResult,
    check_budget,
    heuristic_walls,
    parse_planner,
)
from draggn.planning.search import Budget, BudgetExceeded, SearchOutcome, astar, bfs
from draggn.planning.temporal_bounds import Bound, ResidualBounds
from draggn.world.ltl import (
    FALSE,
    ROBOT,
    THE_BLOCK,
    Formula,
    Op,
    RoomAtom,
    accepts_empty,
    progress,
    say,
    simplify,
    true_atoms,
)
from draggn.world.state import State


def check_bound(formula: Formula, state: State) -> None:
    """Raise :class:`GoalError` unless every block the formula names is one of ``state``'s."""
    names = [block.name for block in state.blocks]
    for item in sorted(formula.atoms()):
        if item.subject == THE_BLOCK:
            raise GoalError(
                "the formula speaks of 'the block': bind it to the world first "
                "(draggn.grounding.temporal.bind_formula)"
            )
        if not item.is_robot and item.subject not in names:
            listed = ", ".join(names) or "no blocks"
            raise GoalError(f"the formula names block {item.subject!r}; this world has {listed}")


def start_residual(formula: Formula, state: State) -> Formula:
    """What remains of ``formula`` once the run has begun in ``state``."""
    return progress(simplify(formula), true_atoms(state, formula.atoms()))


# ------------------------------------------------------------------------------ the product


class Labels:
    """What a search state makes true, as one small int.

    Only the room colour of each subject the formula speaks of matters, so the label is that
    colour (0: none of the formula's colours) per subject, in mixed radix.
    """

    def __init__(self, compiled: CompiledLayout, state: State, atoms: Iterable[RoomAtom]) -> None:
        by_subject: dict[str, list[RoomAtom]] = {}
        for item in sorted(set(atoms)):
            by_subject.setdefault(item.subject, []).append(item)
        block_index = {block.name: i for i, block in enumerate(state.blocks)}
        room_at = compiled.layout.room_at
        self.positions: list[int] = []
        self.codes: list[tuple[int, ...]] = []
        self.choices: list[list[RoomAtom]] = []
        for subject, items in by_subject.items():
            colors = [item.color for item in items]
            codes = []
            for c in range(compiled.n_cells):
                room = room_at(*compiled.cell(c))
                codes.append(colors.index(room.color) + 1 if room and room.color in colors else 0)
            self.positions.append(0 if subject == ROBOT else 2 + block_index[subject])
            self.codes.append(tuple(codes))
            self.choices.append(items)
        self.size = 1
        for items in self.choices:
            self.size *= len(items) + 1
        self._atoms: dict[int, frozenset[RoomAtom]] = {}

    def labeller(self) -> Callable[[SearchState], int]:
        """The label of a search state (a closure specialised for one subject, the usual case)."""
        if len(self.positions) == 1:
            (position,), (codes,) = self.positions, self.codes
            return lambda s: codes[s[position]]
        pairs = [
            (p, codes, len(items) + 1)
            for p, codes, items in zip(self.positions, self.codes, self.choices, strict=True)
        ]

        def label(s: SearchState) -> int:
            value = 0
            for position, codes, radix in pairs:
                value = value * radix + codes[s[position]]
            return value

        return label

    def atoms(self, label: int) -> frozenset[RoomAtom]:
        """The atoms true in the states with ``label``."""
        known = self._atoms.get(label)
        if known is not None:
            return known
        true: list[RoomAtom] = []
        rest = label
        for items in reversed(self.choices):
            rest, code = divmod(rest, len(items) + 1)
            if code:
                true.append(items[code - 1])
        result = self._atoms[label] = frozenset(true)
        return result


class Residuals:
    """Residual formulas interned to small ints, with their progressions memoised.

    ``false`` is always id 0, so a successor whose residual is 0 is a dead end.
    """

    def __init__(self, labels: Labels) -> None:
        self.labels = labels
        self.formulas: list[Formula] = []
        self.accepting: list[bool] = []
        self._ids: dict[str, int] = {}
        self._moves: dict[int, int] = {}
        self.intern(FALSE)

    def intern(self, formula: Formula) -> int:
        known = self._ids.get(formula.key)
        if known is not None:
            return known
        index = self._ids[formula.key] = len(self.formulas)
        self.formulas.append(formula)
        self.accepting.append(accepts_empty(formula))
        return index

    def step(self, residual: int, label: int) -> int:
        """The residual after a state with ``label``, from residual ``residual``."""
        key = residual * self.labels.size + label
        known = self._moves.get(key)
        if known is None:
            after = progress(self.formulas[residual], self.labels.atoms(label))
            known = self._moves[key] = self.intern(after)
        return known


@dataclass(frozen=True)
class Product:
    """One temporal planning problem: the product's start, successors, goal test, bounds."""

    compiled: CompiledLayout
    start: SearchState
    residuals: Residuals
    successors: Successors
    blocked: frozenset[int]
    bounds: ResidualBounds

    def is_goal(self) -> Callable[[SearchState], bool]:
        accepting = self.residuals.accepting
        return lambda s: accepting[s[-1]]

    def heuristic(self) -> Callable[[SearchState], int]:
        """The admissible bound of the state's residual, built on first use per residual."""
        built: dict[int, Bound] = {}
        formulas = self.residuals.formulas
        bounds = self.bounds

        def heuristic(s: SearchState) -> int:
            residual = s[-1]
            bound = built.get(residual)
            if bound is None:
                bound = built[residual] = bounds.residual(formulas[residual])
            return bound(s)

        return heuristic


def build_product(state: State, formula: Formula, residual: Formula) -> Product:
    """The product for runs from ``state`` that must satisfy ``residual`` after it."""
    compiled = compile_layout(state.layout)
    world_start = canonical(compiled, compiled.encode(state))
    locked = compiled.locked_cells(state.locks)
    blocked = heuristic_walls(locked, (world_start[0], *world_start[2:]))
    labels = Labels(compiled, state, formula.atoms() | residual.atoms())
    residuals = Residuals(labels)
    start = (*world_start, residuals.intern(residual))
    world = canonical_successors(compiled, locked)
    label = labels.labeller()
    step = residuals.step

    def successors(s: SearchState) -> list[tuple[int, SearchState]]:
        residual = s[-1]
        out = []
        for action, t in world(s[:-1]):
            after = step(residual, label(t))
            if after:  # 0 is false: the run broke the formula
                out.append((action, (*t, after)))
        return out

    bounds = ResidualBounds(state, compiled, blocked)
    return Product(compiled, start, residuals, successors, blocked, bounds)


# ---------------------------------------------------------------------------------- planning


def plan_formula(
    state: State,
    formula: Formula,
    *,
    planner: str | PlannerName = PlannerName.ASTAR,
    max_nodes: int | None = None,
    timeout: float | None = None,
    residual: Formula | None = None,
) -> PlanResult:
    """A shortest plan whose run from ``state`` satisfies the bound ``formula``.

    ``residual`` is for an executor that is already under way: what remains of ``formula``
    after the run so far, which ends in ``state`` (default: the run starts here,
    :func:`start_residual`). ``planner`` is ``astar`` (default), ``bfs`` (the reference) or
    ``wastar`` (plans at most :data:`WASTAR_WEIGHT` times the shortest); ``max_nodes`` and
    ``timeout`` give ``BUDGET_EXCEEDED`` as for :func:`draggn.planning.plan`. No satisfying
    run gives ``UNSATISFIABLE`` with the reason in words. A formula naming "the block" or a
    block the world lacks raises :class:`GoalError`.
    """
    name = parse_planner(planner)
    check_budget(max_nodes, timeout)
    check_bound(formula, state)
    started = time.perf_counter()
    with time_limit(timeout):
        return _plan_formula(state, formula, name, max_nodes, timeout, residual, started)


def _plan_formula(
    state: State,
    formula: Formula,
    name: PlannerName,
    max_nodes: int | None,
    timeout: float | None,
    residual: Formula | None,
    started: float,
) -> PlanResult:
    """:func:`plan_formula` inside the call's time limit (set-up included)."""
    remaining = start_residual(formula, state) if residual is None else simplify(residual)

    def result(status: PlanStatus, outcome: SearchOutcome, reason: str = "") -> PlanResult:
        actions = tuple(Action(a) for a in outcome.actions or ())
        elapsed = time.perf_counter() - started
        return PlanResult(formula, status, actions, outcome.expanded, elapsed, name, reason, state)

    if remaining.op is Op.FALSE:
        broken = "the start state" if residual is None else "the run so far"
        return result(
            PlanStatus.UNSATISFIABLE,
            SearchOutcome(None, 0),
            f"{broken} already breaks the formula, which asks to {say(formula)}",
        )
    if accepts_empty(remaining):
        return result(PlanStatus.SOLVED, SearchOutcome((), 0))
    try:
        product = build_product(state, formula, remaining)
        heuristic = product.heuristic()
        if name is not PlannerName.BFS and heuristic(product.start) >= INF:
            reason = _why_unreachable(product, remaining, formula)
            return result(PlanStatus.UNSATISFIABLE, SearchOutcome(None, 0), reason)
        budget = Budget(max_nodes, timeout, search_state_limit(len(product.start)))
        if name is PlannerName.BFS:
            outcome = bfs(product.start, product.successors, product.is_goal(), budget)
        else:
            weight = WASTAR_WEIGHT if name is PlannerName.WASTAR else 1.0
            outcome = astar(
                product.start, product.successors, product.is_goal(), heuristic, budget, weight
            )
    except BudgetExceeded as stop:
        return result(PlanStatus.BUDGET_EXCEEDED, SearchOutcome(None, stop.expanded), stop.reason)
    if outcome.actions is None:
        return result(
            PlanStatus.UNSATISFIABLE,
            outcome,
            f"no run from here can {say(formula)} ({outcome.expanded} states expanded)",
        )
    return result(PlanStatus.SOLVED, outcome)


def _why_unreachable(product: Product, residual: Formula, formula: Formula) -> str:
    """Words for a residual whose bound is infinite at the start: which target cannot be
    reached, and whether only the rooms to avoid stand in the way."""
    parts = residual.args if residual.op is Op.AND else (residual,)
    avoided = sorted({color for part in parts for color in _avoided_colors(part)})
    tables = product.bounds.tables
    agent = product.start[0]
    for part in parts:
        if part.op is not Op.EVENTUALLY or part.args[0].op is not Op.ATOM:
            continue
        target = part.args[0].atom
        assert target is not None
        if not tables.room_cells(target):
            return f"this world has no {target.color.value} room the robot can get into"
        if not target.is_robot:
            if product.bounds.block_into(target)(product.start) >= INF:
                return f"{target.subject} cannot be moved into the {target.color.value} room"
            continue
        anywhere = tables.spread(tables.need(part.args[0], tables.free), tables.free)
        if anywhere[agent] >= INF:
            return f"the robot cannot reach the {target.color.value} room from where it stands"
        if avoided and tables.residual(residual)[agent] >= INF:
            rooms = " or ".join(color.value for color in avoided)
            return f"no run reaches the {target.color.value} room without entering the {rooms} room"
    return f"no run from here can {say(formula)}"


def _avoided_colors(part: Formula) -> list[Color]:
    """The robot's rooms a conjunct ``G !room`` (or ``G (!a & !b)``) forbids."""
    if part.op is not Op.ALWAYS:
        return []
    inner = part.args[0]
    literals = inner.args if inner.op is Op.AND else (inner,)
    colors: list[Color] = []
    for literal in literals:
        if literal.op is Op.NOT and literal.args[0].atom is not None:
            item = literal.args[0].atom
            if item.is_robot:
                colors.append(item.color)
    return colors
