"""The human-readable account of a command result, as ``draggn run`` prints it."""

from __future__ import annotations

from draggn.constants import Outcome
from draggn.language.schema import UnitKind
from draggn.pipeline.execution import describe_goal
from draggn.pipeline.result import CommandResult, GroundedStep
from draggn.world.ascii import render_ascii


def describe_step(index: int, step: GroundedStep) -> list[str]:
    kind = "goal" if step.kind is UnitKind.GOAL else "action"
    lines = [f'  {index}. "{step.text}" -> {step.step}  [{kind}, confidence {step.confidence:.2f}]']
    if step.step.unit.is_temporal or step.keep_out:
        lines.append(f"     meaning: {step.says}")
    if step.goal is not None:
        lines.append(f"     grounded goal: {describe_goal(step.goal)}")
    if step.actions:
        shown = ", ".join(a.label for a in step.actions)
        lines.append(f"     actions ({len(step.actions)}): {shown}")
    if step.message:
        lines.append(f"     {step.message}")
    return lines


def describe_result(result: CommandResult) -> str:
    lines = [f'command: "{result.text}"']
    if result.corrections:
        lines.append("; ".join(str(c) for c in result.corrections))
    if result.ignored:
        shown = ", ".join(f"'{word}'" for word in result.ignored)
        lines.append(f"ignored word(s) it does not know: {shown}")
    if result.kind is not None:
        article = "an" if result.kind.value[0] in "aeiou" else "a"
        lines.append(f"understood as {article} {result.kind.value} command:")
    for index, step in enumerate(result.steps, start=1):
        lines += describe_step(index, step)
    lines.append(f"result: {_verdict(result)}")
    lines.append("")
    lines.append(render_ascii(result.final_state))
    return "\n".join(lines)


def _verdict(result: CommandResult) -> str:
    """The last line: what became of the command, in words."""
    moved = len(result.actions)
    replans = f", {result.replans} re-plan(s)" if result.replans else ""
    outcome = result.outcome
    if outcome is Outcome.DONE:
        return f"done ({moved} action(s){replans})"
    if outcome is Outcome.CUT_SHORT:
        return f"done, but cut short: some moves were blocked ({moved} action(s) tried{replans})"
    if outcome is Outcome.ALREADY_TRUE:
        return "already true: nothing to do"
    shown_above = any(step.message == result.message for step in result.steps)
    reason = "" if shown_above else f" - {result.message or 'the command failed'}"
    label = {Outcome.UNSURE: "unsure, did not move", Outcome.REFUSED: "not done"}
    return f"{label.get(outcome, 'FAILED')}{reason}"
