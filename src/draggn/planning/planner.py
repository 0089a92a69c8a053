"""The planner API: a state and a grounded goal in, a :class:`PlanResult` out.

Deterministic dynamics: unknown door locks count as open, locked doors as closed (as
:func:`draggn.world.dynamics.transitions` treats them). The plan is a shortest one. A goal
may also be a bound temporal formula (:class:`~draggn.world.ltl.Formula`), which
:func:`draggn.planning.temporal.plan_formula` plans for.
"""

from __future__ import annotations

import time
from collections.abc import Iterable
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

from draggn.constants import Action, PlanStatus
from draggn.errors import DraggnError
from draggn.planning.compiled import (
    INF,
    CompiledLayout,
    SearchState,
    Successors,
    canonical,
    canonical_successors,
    compile_layout,
)
from draggn.planning.goal_model import GoalModel, Heuristic, compile_goal, make_heuristic
from draggn.planning.limits import search_state_limit, time_limit
from draggn.planning.search import Budget, BudgetExceeded, astar, bfs
from draggn.world.dynamics import transitions
from draggn.world.goals import Goal
from draggn.world.ltl import Formula, say
from draggn.world.state import State


class PlannerName(StrEnum):
    """Search algorithms :func:`plan` offers.

    ``astar`` and ``bfs`` return shortest plans; ``wastar`` (weighted A*, weight
    :data:`WASTAR_WEIGHT`) trades that for speed on hard multi-block goals: its plans are at
    most that many times longer than the shortest.
    """

    ASTAR = "astar"
    BFS = "bfs"
    WASTAR = "wastar"


#: heuristic weight of ``wastar``: plans at most this many times the shortest length
WASTAR_WEIGHT = 2.0


@dataclass(frozen=True)
class PlanResult:
    """What a planner call found, and what it cost.

    ``actions`` is empty and ``length`` is ``None`` unless ``status`` is ``SOLVED``;
    ``reason`` explains an unsatisfiable or over-budget answer in words. ``goal`` is a
    temporal formula when the plan was made for one (:meth:`to_dict` then says it as
    ``ltl``, ``ltl_readable`` and ``ltl_words``).
    """

    goal: Goal | Formula
    status: PlanStatus
    actions: tuple[Action, ...]
    expanded: int
    seconds: float
    planner: PlannerName
    reason: str = ""
    start: State | None = field(default=None, compare=False, repr=False)

    @property
    def solved(self) -> bool:
        return self.status is PlanStatus.SOLVED

    @property
    def length(self) -> int | None:
        return len(self.actions) if self.solved else None

    def states(self) -> list[State]:
        """The predicted trajectory: the start state and one state per action."""
        if self.start is None:
            return []
        return replay_deterministic(self.start, self.actions)

    def to_dict(self) -> dict[str, Any]:
        """The JSON form printed by ``draggn plan --json``."""
        data: dict[str, Any] = {
            "goal": str(self.goal),
            "status": self.status.value,
            "actions": [a.label for a in self.actions],
            "length": self.length,
            "expanded": self.expanded,
            "seconds": self.seconds,
            "planner": self.planner.value,
            "reason": self.reason,
        }
        if isinstance(self.goal, Formula):
            data |= formula_fields(self.goal)
        return data


def formula_fields(formula: Formula) -> dict[str, str]:
    """How results say a temporal goal in JSON: the data's prefix syntax, infix, words."""
    return {"ltl": formula.prefix(), "ltl_readable": formula.readable(), "ltl_words": say(formula)}


@dataclass(frozen=True)
class Problem:
    """A goal compiled for one state: what search needs, prepared once."""

    compiled: CompiledLayout
    start: SearchState
    model: GoalModel
    successors: Successors
    heuristic: Heuristic
    #: cells the heuristic's distance tables treat as walls (see :func:`heuristic_walls`)
    blocked: frozenset[int]


def heuristic_walls(locked: frozenset[int], occupied: Iterable[int]) -> frozenset[int]:
    """The locked door cells distance tables may treat as walls, given the occupied cells.

    Nothing can enter a locked door, so distances may treat it as a wall, unless something
    already stands in one (then the plain free-cell distances keep the bound admissible).
    """
    return frozenset() if locked.intersection(occupied) else locked


def prepare(state: State, goal: Goal, max_nodes: int | None = None) -> Problem:
    """Check the goal's objects (:class:`GoalError` naming any unknown one) and compile.

    ``max_nodes`` (the search's node budget) also caps the heuristic's set-up work, so a
    small budget on a large world is not spent before the search starts; the deadline of a
    :func:`~draggn.planning.limits.time_limit` is checked throughout.
    """
    goal.check_objects(state)
    compiled = compile_layout(state.layout)
    start = canonical(compiled, compiled.encode(state))
    locked = compiled.locked_cells(state.locks)
    model = compile_goal(goal, state, compiled)
    blocked = heuristic_walls(locked, (start[0], *start[2:]))
    heuristic = make_heuristic(model, compiled, blocked, max_nodes)
    return Problem(
        compiled, start, model, canonical_successors(compiled, locked), heuristic, blocked
    )


def parse_planner(name: str | PlannerName) -> PlannerName:
    try:
        return PlannerName(str(name).strip().lower())
    except ValueError:
        allowed = ", ".join(p.value for p in PlannerName)
        raise DraggnError(f"unknown planner {name!r}; allowed: {allowed}") from None


def check_budget(max_nodes: int | None, timeout: float | None) -> None:
    """Raise :class:`DraggnError` for a negative node budget or a non-positive timeout."""
    if max_nodes is not None and max_nodes < 0:
        raise DraggnError(f"max_nodes must be at least 0, got {max_nodes}")
    if timeout is not None and timeout <= 0:
        raise DraggnError(f"timeout must be positive seconds, got {timeout}")


def plan(
    state: State,
    goal: Goal | Formula,
    *,
    planner: str | PlannerName = PlannerName.ASTAR,
    max_nodes: int | None = None,
    timeout: float | None = None,
) -> PlanResult:
    """A shortest plan from ``state`` to ``goal`` under deterministic dynamics.

    (``planner="wastar"``: a plan at most :data:`WASTAR_WEIGHT` times the shortest.)

    ``max_nodes`` caps expanded nodes (and the heuristic's set-up, see :func:`prepare`) and
    ``timeout`` the wall-clock seconds of the whole call, compiling the layout and building
    the heuristic included; either running out gives ``BUDGET_EXCEEDED``. Exhausting the
    reachable states gives ``UNSATISFIABLE``. A goal naming an unknown object raises
    :class:`GoalError`. A bound temporal formula is planned for by
    :func:`draggn.planning.temporal.plan_formula`.
    """
    if isinstance(goal, Formula):
        from draggn.planning.temporal import plan_formula  # it builds on this module

        return plan_formula(state, goal, planner=planner, max_nodes=max_nodes, timeout=timeout)
    name = parse_planner(planner)
    check_budget(max_nodes, timeout)
    started = time.perf_counter()
    with time_limit(timeout):
        return _plan_goal(state, goal, name, max_nodes, timeout, started)


def _plan_goal(
    state: State,
    goal: Goal,
    name: PlannerName,
    max_nodes: int | None,
    timeout: float | None,
    started: float,
) -> PlanResult:
    """:func:`plan` for a conjunctive goal, inside the call's time limit."""

    def result(
        status: PlanStatus, actions: tuple[int, ...], expanded: int, reason: str
    ) -> PlanResult:
        return PlanResult(
            goal,
            status,
            tuple(Action(a) for a in actions),
            expanded,
            time.perf_counter() - started,
            name,
            reason,
            state,
        )

    try:
        problem = prepare(state, goal, max_nodes)
        if problem.model.impossible is not None:
            return result(PlanStatus.UNSATISFIABLE, (), 0, problem.model.impossible)
        if name is not PlannerName.BFS and problem.heuristic(problem.start) >= INF:
            return result(PlanStatus.UNSATISFIABLE, (), 0, _stranded(problem, state))
        budget = Budget(max_nodes, timeout, search_state_limit(len(problem.start)))
        is_goal = problem.model.goal_test()
        if name is PlannerName.BFS:
            outcome = bfs(problem.start, problem.successors, is_goal, budget)
        else:
            weight = WASTAR_WEIGHT if name is PlannerName.WASTAR else 1.0
            outcome = astar(
                problem.start, problem.successors, is_goal, problem.heuristic, budget, weight
            )
    except BudgetExceeded as stop:
        return result(PlanStatus.BUDGET_EXCEEDED, (), stop.expanded, stop.reason)
    if outcome.actions is None:
        return result(
            PlanStatus.UNSATISFIABLE,
            (),
            outcome.expanded,
            f"no reachable state satisfies the goal ({outcome.expanded} states expanded)",
        )
    return result(PlanStatus.SOLVED, outcome.actions, outcome.expanded, "")


def _stranded(problem: Problem, state: State) -> str:
    """Which object cannot get where the goal wants it (the heuristic said: nowhere)."""
    compiled, start, model, walls = problem.compiled, problem.start, problem.model, problem.blocked
    agent_target = model.agent_target
    if agent_target is not None and compiled.distances(agent_target, walls)[start[0]] >= INF:
        return f"{state.agent.name} cannot reach its target region from where it stands"
    for index, cells in model.block_targets:
        name = state.blocks[index].name
        cell = start[2 + index]
        if cell in cells:
            continue
        if compiled.distances(cells, walls)[cell] >= INF:
            return f"{name} cannot be moved into its target region from where it is"
        if compiled.distances(frozenset((cell,)), walls)[start[0]] >= INF:
            return f"{state.agent.name} cannot get next to {name} to move it"
    return "the goal cannot be reached from this state (static check)"


def replay_deterministic(state: State, actions: tuple[Action, ...] | list[Action]) -> list[State]:
    """The trajectory of ``actions`` under the reference deterministic dynamics.

    Uses :func:`transitions` (not :func:`step`) so that locked doors stop moves.
    """
    trajectory = [state]
    for action in actions:
        (outcome,) = transitions(trajectory[-1], action)
        trajectory.append(outcome.state)
    return trajectory
