"""Planning: grounded goals to plans and policies, and closed-loop execution."""

from draggn.planning.planner import PlannerName, PlanResult, plan, replay_deterministic

__all__ = ["PlanResult", "PlannerName", "plan", "replay_deterministic"]
