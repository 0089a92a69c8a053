"""Planning: grounded goals to plans and policies, and closed-loop execution.

* :func:`plan` — shortest plans (A* or BFS) under deterministic dynamics, with budgets;
* :func:`plan_formula` — shortest plans whose run satisfies a temporal formula ("reach the
  green room, never entering the red room"), which :func:`plan` and :func:`execute` accept
  as a goal too;
* :func:`solve_mdp` — policies for stochastic worlds (value iteration or RTDP);
* :func:`execute` — closed-loop execution that re-plans when the world diverges, and
  :func:`replay`, its open-loop counterpart;
* :mod:`draggn.planning.pddl` — the world and a goal as PDDL, for external planners.

>>> from draggn.world import Goal, classic_state
>>> result = plan(classic_state(), Goal.parse("blockInRoom block0 room1"))
>>> result.status.value, result.length
('solved', 12)
>>> wind = [Disturbance(before_step=5, block="block0", cell=(7, 1))]
>>> run = execute(classic_state(), Goal.parse("blockInRoom block0 room1"), disturbances=wind)
>>> run.success, run.replans
(True, 1)
"""

from draggn.planning.execute import (
    Disturbance,
    ExecutionResult,
    ExecutionStatus,
    ExecutionStep,
    execute,
    replay,
    run_actions,
)
from draggn.planning.mdp import MdpMethod, Policy, rtdp, solve_mdp, value_iteration
from draggn.planning.planner import PlannerName, PlanResult, plan, replay_deterministic
from draggn.planning.temporal import plan_formula

__all__ = [
    "Disturbance",
    "ExecutionResult",
    "ExecutionStatus",
    "ExecutionStep",
    "MdpMethod",
    "PlanResult",
    "PlannerName",
    "Policy",
    "execute",
    "plan",
    "plan_formula",
    "replay",
    "replay_deterministic",
    "rtdp",
    "run_actions",
    "solve_mdp",
    "value_iteration",
]
