"""Closed-loop execution: act, watch what really happened, re-plan when the world diverges.

The executor plans with the deterministic planner (unknown doors assumed open, locked doors
closed), then runs the plan one action at a time through the reference dynamics
(:func:`draggn.world.dynamics.sample`, with the caller's seeded generator). After every step
it compares the real state with the plan's prediction; a locked door, a slip, or an external
disturbance (something moved a block: the paper's "wind") makes them differ, and it plans
again from where the world really is. With a :class:`~draggn.planning.mdp.Policy` it follows
the policy instead and re-plans only in states the policy never valued.

:func:`replay` runs a fixed action list open-loop under the same conditions, which is what
the executor is measured against.

The goal may be a bound temporal formula (:class:`~draggn.world.ltl.Formula`, "reach the
green room, never entering the red room"). Then the executor carries the formula's residual
through the states the run really visits -- the start state, the state after every action,
and a state a disturbance made before a step -- stops ``REACHED`` as soon as the run so far
satisfies the formula, gives up ``UNSATISFIABLE`` when the run has broken it (a slip into
an avoided room), and re-plans from the residual, so a new plan never undoes what the run
has done nor cuts through an avoided room. ``success`` means the formula held on the run
(:attr:`ExecutionResult.run`).
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from enum import StrEnum
from typing import Any

from draggn.constants import Action, PlanStatus
from draggn.errors import DraggnError
from draggn.planning.compiled import compile_layout
from draggn.planning.mdp import Policy
from draggn.planning.planner import PlannerName, PlanResult, formula_fields, plan
from draggn.planning.temporal import check_bound, plan_formula
from draggn.world.dynamics import DETERMINISTIC, Dynamics, sample, transitions
from draggn.world.goals import Goal
from draggn.world.ltl import (
    Formula,
    Op,
    accepts_empty,
    holds_on_run,
    progress,
    simplify,
    true_atoms,
)
from draggn.world.objects import Cell
from draggn.world.state import State

#: a callback disturbance: ``(step_index, state) -> new state or None`` before each step
DisturbanceCallback = Callable[[int, State], State | None]


@dataclass(frozen=True, slots=True)
class Disturbance:
    """Move block ``block`` to ``cell`` just before action number ``before_step`` (0-based).

    ``before_step=0`` disturbs the world before the first action.
    """

    before_step: int
    block: str
    cell: Cell

    def apply(self, state: State) -> State:
        """The disturbed state; :class:`LayoutError` if the cell is a wall or taken."""
        return state.with_block_at(self.block, self.cell[0], self.cell[1])


class ExecutionStatus(StrEnum):
    """Why an execution stopped."""

    REACHED = "reached"
    UNSATISFIABLE = "unsatisfiable"
    BUDGET_EXCEEDED = "budget_exceeded"
    MAX_STEPS = "max_steps"
    PLAN_ENDED = "plan_ended"


@dataclass(frozen=True, slots=True)
class ExecutionStep:
    """One executed action and the state it led to, with what happened just before it.

    ``before`` is the state the action started from when a disturbance had just changed the
    world (``disturbed``), else ``None``.
    """

    action: Action
    state: State
    disturbed: bool = False
    replanned: bool = False
    before: State | None = None


@dataclass(frozen=True)
class ExecutionResult:
    """The trace of an execution: start state, every step, and how it ended."""

    goal: Goal | Formula
    initial: State
    steps: tuple[ExecutionStep, ...]
    success: bool
    status: ExecutionStatus
    replans: int
    plans: tuple[tuple[Action, ...], ...] = field(default=(), repr=False)
    #: the world at the end, after any disturbance that came after the last action
    final: State | None = field(default=None, repr=False)
    #: why the planner gave up, in its words, when it did ("no run reaches ...")
    reason: str = ""

    @property
    def actions(self) -> tuple[Action, ...]:
        return tuple(step.action for step in self.steps)

    @property
    def states(self) -> tuple[State, ...]:
        """The start state and the state after every action."""
        return (self.initial, *(step.state for step in self.steps))

    @property
    def run(self) -> tuple[State, ...]:
        """Every state the world was in, in order: :attr:`states` with the states that
        disturbances made (before a step, or after the last one) where they happened."""
        visited = [self.initial]
        for step in self.steps:
            if step.before is not None and step.before != visited[-1]:
                visited.append(step.before)
            visited.append(step.state)
        if self.final is not None and self.final != visited[-1]:
            visited.append(self.final)
        return tuple(visited)

    @property
    def trace(self) -> tuple[tuple[Action, State], ...]:
        """``(action, resulting state)`` pairs in order."""
        return tuple((step.action, step.state) for step in self.steps)

    @property
    def final_state(self) -> State:
        if self.final is not None:
            return self.final
        return self.steps[-1].state if self.steps else self.initial

    def to_dict(self) -> dict[str, Any]:
        data: dict[str, Any] = {
            "goal": str(self.goal),
            "success": self.success,
            "status": self.status.value,
            "reason": self.reason,
            "actions": [a.label for a in self.actions],
            "length": len(self.steps),
            "replans": self.replans,
            "disturbed_at": [i for i, step in enumerate(self.steps) if step.disturbed],
            "replanned_at": [i for i, step in enumerate(self.steps) if step.replanned],
            "final_state": self.final_state.to_dict(),
        }
        if isinstance(self.goal, Formula):
            data |= formula_fields(self.goal)
        return data


def _disturber(
    disturbances: Sequence[Disturbance] | DisturbanceCallback | None,
) -> DisturbanceCallback:
    if disturbances is None:
        return lambda _index, _state: None
    if callable(disturbances):
        return disturbances
    schedule: dict[int, list[Disturbance]] = {}
    for disturbance in disturbances:
        if disturbance.before_step < 0:
            raise DraggnError(f"disturbance step must be >= 0, got {disturbance.before_step}")
        schedule.setdefault(disturbance.before_step, []).append(disturbance)

    def apply(index: int, state: State) -> State | None:
        due = schedule.get(index)
        if not due:
            return None
        for disturbance in due:
            state = disturbance.apply(state)
        return state

    return apply


def _disturbed(disturb: DisturbanceCallback, index: int, state: State) -> tuple[State, bool]:
    """The world after the disturbances due before step ``index``, and whether it changed."""
    after = disturb(index, state)
    if after is None:
        return state, False
    return after, after != state


def _positions(state: State) -> tuple[int, ...]:
    return compile_layout(state.layout).encode(state)


def _predict(state: State, action: Action) -> State:
    (outcome,) = transitions(state, action)
    return outcome.state


class _Tracker:
    """What the executor needs of a goal: is it met, is it lost, and a plan from here.

    A :class:`Goal` is about the current state only; :class:`_FormulaTracker` remembers the
    run so far through its residual.
    """

    def __init__(self, goal: Goal) -> None:
        self.goal = goal

    def visit(self, state: State) -> None:
        """The world is now in ``state`` (nothing to remember for a plain goal)."""

    def reached(self, state: State) -> bool:
        return self.goal.holds(state)

    def broken(self) -> bool:
        return False

    def plan(
        self, state: State, planner: str | PlannerName, max_nodes: int | None, timeout: float | None
    ) -> PlanResult:
        return plan(state, self.goal, planner=planner, max_nodes=max_nodes, timeout=timeout)


class _FormulaTracker(_Tracker):
    """A temporal goal: the residual after the states visited so far (the start included)."""

    def __init__(self, formula: Formula, start: State) -> None:
        self.formula = formula
        self.atoms = formula.atoms()
        self.residual = simplify(formula)
        self.visit(start)

    def visit(self, state: State) -> None:
        self.residual = progress(self.residual, true_atoms(state, self.atoms))

    def reached(self, state: State) -> bool:
        return accepts_empty(self.residual)

    def broken(self) -> bool:
        return self.residual.op is Op.FALSE

    def plan(
        self, state: State, planner: str | PlannerName, max_nodes: int | None, timeout: float | None
    ) -> PlanResult:
        return plan_formula(
            state,
            self.formula,
            planner=planner,
            max_nodes=max_nodes,
            timeout=timeout,
            residual=self.residual,
        )


def _tracker(goal: Goal | Formula, state: State) -> _Tracker:
    """Check the goal's objects against ``state`` (:class:`GoalError`) and track it."""
    if isinstance(goal, Formula):
        check_bound(goal, state)
        return _FormulaTracker(goal, state)
    goal.check_objects(state)
    return _Tracker(goal)


def _succeeded(goal: Goal | Formula, run: Sequence[State], reached: bool) -> bool:
    """A goal succeeds when reached; a formula when it held on the whole run."""
    if isinstance(goal, Formula):
        return holds_on_run(goal, run)
    return reached


def execute(
    state: State,
    goal: Goal | Formula,
    *,
    dynamics: Dynamics = DETERMINISTIC,
    rng: random.Random | None = None,
    disturbances: Sequence[Disturbance] | DisturbanceCallback | None = None,
    max_steps: int | None = None,
    max_replans: int = 100,
    policy: Policy | None = None,
    planner: str | PlannerName = PlannerName.ASTAR,
    max_nodes: int | None = 500_000,
    timeout: float | None = None,
    fallback: bool = True,
) -> ExecutionResult:
    """Drive the world from ``state`` to ``goal``, re-planning whenever it diverges.

    ``rng`` draws stochastic outcomes (default ``random.Random(0)``); ``max_steps`` caps
    executed actions (default: ten times the grid's cell count); ``max_replans`` caps
    re-plans; ``max_nodes``/``timeout`` bound each planner call. With ``fallback``, a
    planner call that runs out of budget is retried once with weighted A* (``wastar``,
    same budget), so hard multi-block goals still get a (near-shortest) plan. A goal naming
    an unknown object raises :class:`GoalError` before anything moves. ``goal`` may be a
    bound temporal formula (see the module docstring); a ``policy`` is for goals only.
    """
    if policy is not None and isinstance(goal, Formula):
        raise DraggnError("a policy is made for a goal, not for a temporal formula")
    tracker = _tracker(goal, state)
    generator = rng or random.Random(0)
    disturb = _disturber(disturbances)
    cap = max_steps if max_steps is not None else 10 * state.layout.width * state.layout.height
    steps: list[ExecutionStep] = []
    plans: list[tuple[Action, ...]] = []
    replans = 0
    current = state
    queue: list[Action] = []
    need_plan = True
    status: ExecutionStatus | None = None
    reason = ""
    while status is None:
        current, disturbed = _disturbed(disturb, len(steps), current)
        if disturbed:
            tracker.visit(current)
        need_plan = need_plan or disturbed
        if tracker.broken():
            status = ExecutionStatus.UNSATISFIABLE
            break
        if tracker.reached(current):
            status = ExecutionStatus.REACHED
            break
        if len(steps) >= cap:
            status = ExecutionStatus.MAX_STEPS
            break
        replanned = False
        # a policy knows what to do in every state it valued, disturbed or not
        action = None if policy is None else policy.action(current)
        from_policy = action is not None
        if action is None:
            if need_plan or not queue:
                if plans or policy is not None:
                    if replans >= max_replans:
                        status = ExecutionStatus.BUDGET_EXCEEDED
                        break
                    replans += 1
                    replanned = True
                result = _plan_with_fallback(
                    tracker, current, planner, max_nodes, timeout, fallback
                )
                if result.status is not PlanStatus.SOLVED:
                    status = (
                        ExecutionStatus.UNSATISFIABLE
                        if result.status is PlanStatus.UNSATISFIABLE
                        else ExecutionStatus.BUDGET_EXCEEDED
                    )
                    reason = result.reason
                    break
                plans.append(result.actions)
                queue = list(result.actions)
                need_plan = False
                if not queue:  # the planner found the goal true: cannot happen past the check
                    status = ExecutionStatus.REACHED
                    break
            action = queue.pop(0)
        predicted = _predict(current, action)
        # (the same one outcome where nothing slips or locks: drawn again, it is the same
        # state, and the generator is not asked for a number either way)
        actual = (
            predicted if dynamics.deterministic else sample(current, action, generator, dynamics)
        )
        steps.append(
            ExecutionStep(action, actual, disturbed, replanned, current if disturbed else None)
        )
        tracker.visit(actual)
        if from_policy:
            queue, need_plan = [], False  # any fallback plan is stale once the policy acts
        else:
            need_plan = actual is not predicted and _positions(actual) != _positions(predicted)
        current = actual
    trace = ExecutionResult(
        goal, state, tuple(steps), False, status, replans, tuple(plans), current, reason
    )
    success = _succeeded(goal, trace.run, status is ExecutionStatus.REACHED)
    return replace(trace, success=success)


def _plan_with_fallback(
    tracker: _Tracker,
    state: State,
    planner: str | PlannerName,
    max_nodes: int | None,
    timeout: float | None,
    fallback: bool,
) -> PlanResult:
    result = tracker.plan(state, planner, max_nodes, timeout)
    if fallback and result.status is PlanStatus.BUDGET_EXCEEDED:
        quick = tracker.plan(state, PlannerName.WASTAR, max_nodes, timeout)
        if quick.status is not PlanStatus.BUDGET_EXCEEDED:
            return quick
    return result


def run_actions(
    state: State,
    actions: Sequence[Action],
    *,
    dynamics: Dynamics = DETERMINISTIC,
    rng: random.Random | None = None,
    disturbances: Sequence[Disturbance] | DisturbanceCallback | None = None,
) -> list[ExecutionStep]:
    """Carry out ``actions`` blindly, each disturbance just before its step (no goal)."""
    generator = rng or random.Random(0)
    disturb = _disturber(disturbances)
    current = state
    steps: list[ExecutionStep] = []
    for index, action in enumerate(actions):
        before, disturbed = _disturbed(disturb, index, current)
        current = sample(before, action, generator, dynamics)
        started_from = before if disturbed else None
        steps.append(ExecutionStep(action, current, disturbed, before=started_from))
    return steps


def replay(
    state: State,
    goal: Goal | Formula,
    actions: Sequence[Action],
    *,
    dynamics: Dynamics = DETERMINISTIC,
    rng: random.Random | None = None,
    disturbances: Sequence[Disturbance] | DisturbanceCallback | None = None,
) -> ExecutionResult:
    """Run ``actions`` open-loop (no watching, no re-planning) under the same conditions.

    A goal succeeds when it holds at the end, a temporal formula when it held on the run.
    """
    _tracker(goal, state)
    disturb = _disturber(disturbances)
    steps = run_actions(state, actions, dynamics=dynamics, rng=rng, disturbances=disturb)
    # as in execute(): a disturbance due "before" the step after the last one still happens
    current, _ = _disturbed(disturb, len(steps), steps[-1].state if steps else state)
    trace = ExecutionResult(
        goal, state, tuple(steps), False, ExecutionStatus.PLAN_ENDED, 0, (tuple(actions),), current
    )
    success = _succeeded(goal, trace.run, isinstance(goal, Goal) and goal.holds(current))
    status = ExecutionStatus.REACHED if success else ExecutionStatus.PLAN_ENDED
    return replace(trace, success=success, status=status)
