"""Output spaces: how tasks become target indices for training and logits become predictions.

Two spaces exist. The *factored* space (J-DRAGGN, I-DRAGGN) has one head for the callable
unit and one per binding-argument slot, with every value the schema allows a priori. The
*pair* space (Single-RNN) has one head over the unit-argument pairs seen in training.

Decoding picks the most probable allowed unit, then the most probable *valid* value of each
slot that unit takes; a slot only ever holds values of its own kind (numbers for ``steps``,
room descriptors for rooms), so a movement unit can never receive a room. :class:`Allowed`
narrows this further, e.g. to the room colours present in the current world.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from functools import partial
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from draggn.errors import DataError, GroundingError, ModelError
from draggn.language.schema import (
    ALL_SLOTS,
    PAPER_SLOTS,
    PAPER_UNITS,
    ROOM_DESCRIPTORS,
    CallableUnit,
    Slot,
    Step,
    Task,
    parse_label,
    room_descriptor,
)

#: target value meaning "this head has no label for this example" (a slot the unit lacks)
IGNORE = -100
#: how many other readings a prediction keeps
ALTERNATIVES = 2


@dataclass(frozen=True)
class Alternative:
    """Another reading of a command and its probability."""

    task: Task
    confidence: float

    @property
    def step(self) -> Step:
        return self.task.steps[0]

    def to_json(self) -> dict[str, Any]:
        return {
            "label": self.task.label(),
            "callable_unit": self.step.unit.value,
            "arguments": list(self.step.arguments),
            "says": self.step.surface(),
            "confidence": round(self.confidence, 6),
        }


@dataclass(frozen=True)
class Prediction:
    """One grounded command: the task, and how sure the model is of each part.

    ``confidence`` is the probability of the whole decoded step: for the factored models the
    product of the unit probability and every argument probability; for Single-RNN the
    probability of the chosen pair, whose ``unit_probability`` is the unit's marginal and whose
    ``argument_probabilities`` are each value's probability given the unit (for one-slot
    units their product is again the pair's probability).
    """

    task: Task
    confidence: float
    unit_probability: float
    argument_probabilities: tuple[float, ...]
    #: the next most probable readings, most probable first: what the robot asks about
    #: ("did you mean ...?") when it is unsure of ``task``
    alternatives: tuple[Alternative, ...] = ()

    def to_json(self) -> dict[str, Any]:
        step = self.task.steps[0]
        return {
            "label": self.task.label(),
            "unit": step.unit.value,
            "arguments": list(step.arguments),
            "confidence": self.confidence,
            "unit_probability": self.unit_probability,
            "argument_probabilities": list(self.argument_probabilities),
        }


@dataclass(frozen=True)
class Allowed:
    """What decoding may output; ``None`` means "no restriction" for that part."""

    units: frozenset[CallableUnit] | None = None
    rooms: frozenset[str] | None = None
    steps: frozenset[str] | None = None

    def __post_init__(self) -> None:
        for value in self.rooms or ():
            if value not in ROOM_DESCRIPTORS:
                raise GroundingError(
                    f"unknown room descriptor {value!r}; allowed: {', '.join(ROOM_DESCRIPTORS)}"
                )
        for value in self.steps or ():
            if value not in Slot.STEPS.values:
                raise GroundingError(
                    f"invalid step count {value!r}; allowed: {', '.join(Slot.STEPS.values)}"
                )

    @classmethod
    def for_state(cls, state: Any) -> Allowed:
        """Only the room colours present in ``state``'s layout (a :class:`~draggn.world.State`)."""
        return cls(rooms=frozenset(room_descriptor(room.color) for room in state.layout.rooms))

    def values(self, slot: Slot) -> tuple[str, ...]:
        limit = self.steps if slot is Slot.STEPS else self.rooms
        return tuple(v for v in slot.values if limit is None or v in limit)

    def permits(self, step: Step) -> bool:
        if self.units is not None and step.unit not in self.units:
            return False
        return all(
            value in self.values(slot)
            for slot, value in zip(step.unit.slots, step.arguments, strict=True)
        )


NO_LIMIT = Allowed()


class FactoredSpace:
    """Unit head + one head per slot; sizes fixed by the schema, not learned.

    A model trained on the paper's data predicts the paper's units and slots
    (:data:`PAPER_UNITS`, :data:`PAPER_SLOTS`), so its networks are the paper's; one whose
    data has temporal commands predicts every unit (:meth:`for_steps`).
    """

    def __init__(
        self,
        units: Sequence[CallableUnit] = PAPER_UNITS,
        slots: Sequence[Slot] = PAPER_SLOTS,
    ) -> None:
        self.units: tuple[CallableUnit, ...] = tuple(units)
        self.slots: tuple[Slot, ...] = tuple(slots)
        missing = {slot for unit in self.units for slot in unit.slots} - set(self.slots)
        if missing:
            raise ModelError(f"output space lacks the slots {sorted(missing)} its units take")

    @classmethod
    def for_steps(cls, steps: Iterable[Step]) -> FactoredSpace:
        """The paper's space, or every unit when some training step is temporal."""
        if any(step.unit.is_temporal for step in steps):
            return cls(tuple(CallableUnit), ALL_SLOTS)
        return cls()

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> FactoredSpace:
        """Read :meth:`to_json`; a config without ``units`` (older models) is the paper's."""
        if "units" not in data and "slots" not in data:
            return cls()
        units, slots = data.get("units"), data.get("slots")
        try:
            return cls(
                tuple(CallableUnit(u) for u in _strings(units, "units")),
                tuple(Slot(s) for s in _strings(slots, "slots")),
            )
        except ValueError as error:
            raise ModelError(f"model config 'outputs': {error}") from None

    @property
    def head_sizes(self) -> tuple[int, ...]:
        return (len(self.units), *(len(slot.values) for slot in self.slots))

    def encode(self, step: Step) -> list[int]:
        if step.unit not in self.units:
            raise DataError(f"{step} is outside this model's output space")
        row = [self.units.index(step.unit)]
        for slot in self.slots:
            row.append(
                slot.values.index(step.argument(slot)) if slot in step.unit.slots else IGNORE
            )
        return row

    def to_json(self) -> dict[str, Any]:
        if self.units == PAPER_UNITS and self.slots == PAPER_SLOTS:
            return {"kind": "factored"}
        return {
            "kind": "factored",
            "units": [unit.value for unit in self.units],
            "slots": [slot.value for slot in self.slots],
        }

    def decode(self, logits: Sequence[ArrayLike], allowed: Allowed) -> list[Prediction]:
        """Predictions from every head's (B, V) scores (NumPy arrays or CPU tensors)."""
        unit_mask = np.array([self._unit_permitted(u, allowed) for u in self.units])
        if not unit_mask.any():
            raise GroundingError("no callable unit is allowed, so nothing can be predicted")
        unit_probs = _masked_softmax(logits[0], unit_mask)  # (B, U)
        unit_best = unit_probs.argmax(axis=1)  # (B,)
        slot_probs, slot_best = [], []
        for slot, slot_logits in zip(self.slots, logits[1:], strict=True):
            allowed_values = allowed.values(slot)
            mask = np.array([v in allowed_values for v in slot.values])
            probs = _masked_softmax(slot_logits, mask) if mask.any() else _array(slot_logits)
            slot_probs.append(probs)
            slot_best.append(probs.argmax(axis=1))
        predictions = []
        for row, unit_index in enumerate(unit_best.tolist()):
            unit = self.units[unit_index]
            arguments, argument_probs = [], []
            values = self._best_values(row, unit, slot_probs, slot_best)
            for slot, value_index in zip(unit.slots, values, strict=True):
                arguments.append(slot.values[value_index])
                argument_probs.append(float(slot_probs[self.slots.index(slot)][row, value_index]))
            unit_p = float(unit_probs[row, unit_index])
            confidence = unit_p
            for p in argument_probs:
                confidence *= p
            step = Step(unit, tuple(arguments))
            others = self._alternatives(row, step, unit_probs, slot_probs, slot_best)
            predictions.append(
                Prediction(Task((step,)), confidence, unit_p, tuple(argument_probs), others)
            )
        return predictions

    def _alternatives(
        self,
        row: int,
        chosen: Step,
        unit_probs: np.ndarray,
        slot_probs: list[np.ndarray],
        slot_best: list[np.ndarray],
    ) -> tuple[Alternative, ...]:
        """The best readings other than ``chosen``: each runner-up unit with its best values,
        and ``chosen``'s unit with one slot at its second-best value."""
        candidates: dict[Step, float] = {}
        for unit_index in _top(unit_probs[row], ALTERNATIVES + 1):
            unit = self.units[unit_index]
            values = self._best_values(row, unit, slot_probs, slot_best)
            candidates[self._step(unit, values)] = self._joint(
                row, unit, values, unit_probs, slot_probs
            )
        chosen_values = [
            chosen.unit.slots[k].values.index(value) for k, value in enumerate(chosen.arguments)
        ]
        for position, slot in enumerate(chosen.unit.slots):
            ranked = _top(slot_probs[self.slots.index(slot)][row], 3)
            for runner_up in (v for v in ranked if v != chosen_values[position]):
                values = list(chosen_values)
                values[position] = runner_up
                if _distinct_rooms(chosen.unit, values):
                    step = self._step(chosen.unit, values)
                    candidates[step] = self._joint(row, chosen.unit, values, unit_probs, slot_probs)
                    break
        candidates.pop(chosen, None)
        ranked_steps = sorted(candidates.items(), key=lambda item: -item[1])[:ALTERNATIVES]
        return tuple(Alternative(Task((step,)), p) for step, p in ranked_steps if p > 0)

    def _best_values(
        self,
        row: int,
        unit: CallableUnit,
        slot_probs: list[np.ndarray],
        slot_best: list[np.ndarray],
    ) -> list[int]:
        """The most probable value of each of ``unit``'s slots; for a temporal unit the most
        probable assignment whose rooms all differ ("reach the green room, never entering
        the green room" means nothing), found jointly over the allowed values."""
        independent = [int(slot_best[self.slots.index(slot)][row]) for slot in unit.slots]
        if _distinct_rooms(unit, independent):
            return independent
        tables = [slot_probs[self.slots.index(slot)][row] for slot in unit.slots]
        best, best_p = independent, -1.0
        for values in itertools.product(*(range(len(table)) for table in tables)):
            if len(set(values)) < len(values):
                continue
            p = math.prod(float(table[v]) for table, v in zip(tables, values, strict=True))
            if p > best_p:
                best, best_p = list(values), p
        return best

    def _step(self, unit: CallableUnit, values: list[int]) -> Step:
        return Step(unit, tuple(slot.values[v] for slot, v in zip(unit.slots, values, strict=True)))

    def _joint(
        self,
        row: int,
        unit: CallableUnit,
        values: list[int],
        unit_probs: np.ndarray,
        slot_probs: list[np.ndarray],
    ) -> float:
        p = float(unit_probs[row, self.units.index(unit)])
        for slot, value in zip(unit.slots, values, strict=True):
            p *= float(slot_probs[self.slots.index(slot)][row, value])
        return p

    @staticmethod
    def _unit_permitted(unit: CallableUnit, allowed: Allowed) -> bool:
        if allowed.units is not None and unit not in allowed.units:
            return False
        if unit.is_temporal:  # its rooms differ, so the world needs as many
            return all(len(allowed.values(slot)) >= len(unit.slots) for slot in unit.slots)
        return all(allowed.values(slot) for slot in unit.slots)


class PairSpace:
    """One head over the steps (unit-argument pairs) seen in training, in a fixed order."""

    def __init__(self, pairs: Sequence[Step]):
        if not pairs:
            raise ModelError("a Single-RNN needs at least one unit-argument pair to predict")
        self.pairs: tuple[Step, ...] = tuple(pairs)
        self._index = {step: i for i, step in enumerate(self.pairs)}
        if len(self._index) != len(self.pairs):
            raise ModelError("the Single-RNN pair list contains duplicates")
        # for each pair: the pairs with its unit, and per argument position the pairs with its
        # unit and value (0/1 matrices: a whole batch's marginals are one product each)
        self._same_unit = _pair_matrix(self.pairs, lambda a, b: a.unit is b.unit)  # (P, P)
        positions = max(len(step.arguments) for step in self.pairs)
        self._same_value = [
            _pair_matrix(self.pairs, partial(_same_argument, position=k)) for k in range(positions)
        ]

    @classmethod
    def from_steps(cls, steps: Iterable[Step]) -> PairSpace:
        return cls(sorted(set(steps), key=lambda s: (s.unit.value, s.arguments)))

    @property
    def head_sizes(self) -> tuple[int, ...]:
        return (len(self.pairs),)

    def encode(self, step: Step) -> list[int]:
        try:
            return [self._index[step]]
        except KeyError:
            raise DataError(f"{step} is not among the Single-RNN's training pairs") from None

    def to_json(self) -> dict[str, Any]:
        return {"kind": "pairs", "pairs": [step.label() for step in self.pairs]}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> PairSpace:
        pairs = data.get("pairs")
        if not isinstance(pairs, list) or not all(isinstance(p, str) for p in pairs):
            raise ModelError("model config 'outputs.pairs' must be a list of label strings")
        steps = []
        for label in pairs:
            try:
                task = parse_label(label)
            except ValueError as error:
                raise ModelError(f"model config pair {label!r}: {error}") from None
            if task.is_compound:
                raise ModelError(f"model config pair {label!r} is compound; pairs are one step")
            steps.append(task.steps[0])
        return cls(steps)

    def decode(self, logits: Sequence[ArrayLike], allowed: Allowed) -> list[Prediction]:
        """Predictions from the pair head's (B, P) scores (a NumPy array or a CPU tensor)."""
        mask = np.array([allowed.permits(step) for step in self.pairs])
        if not mask.any():
            raise GroundingError("no unit-argument pair the model knows is allowed here")
        probs = _masked_softmax(logits[0], mask)  # (B, P)
        best = probs.argmax(axis=1)  # (B,)
        rows = np.arange(probs.shape[0])
        joint = probs[rows, best]  # (B,)
        unit_marginal = (probs @ self._same_unit.T)[rows, best]  # P(unit of best) (B,)
        # per argument position: P(unit and value of best) (B,)
        value_marginals = [(probs @ same.T)[rows, best] for same in self._same_value]
        predictions = []
        for row, index in enumerate(best.tolist()):
            step = self.pairs[index]
            unit_p = float(unit_marginal[row])
            argument_probs = tuple(
                float(value_marginals[k][row]) / max(unit_p, 1e-30)
                for k in range(len(step.arguments))
            )
            others = tuple(
                Alternative(Task((self.pairs[i],)), float(probs[row, i]))
                for i in _top(probs[row], ALTERNATIVES + 1)
                if i != index and probs[row, i] > 0
            )[:ALTERNATIVES]
            predictions.append(
                Prediction(Task((step,)), float(joint[row]), unit_p, argument_probs, others)
            )
        return predictions


OutputSpace = FactoredSpace | PairSpace


def _strings(value: Any, key: str) -> list[str]:
    if not isinstance(value, list) or not value or not all(isinstance(v, str) for v in value):
        raise ModelError(f"model config 'outputs.{key}' must be a non-empty list of names")
    return value


def _distinct_rooms(unit: CallableUnit, values: Sequence[int]) -> bool:
    """Whether a temporal unit's rooms all differ (other units may repeat a room)."""
    return not unit.is_temporal or len(set(values)) == len(values)


def _same_argument(a: Step, b: Step, position: int) -> bool:
    return (
        a.unit is b.unit
        and len(a.arguments) > position
        and a.arguments[position] == b.arguments[position]
    )


def _pair_matrix(pairs: Sequence[Step], related: Callable[[Step, Step], bool]) -> np.ndarray:
    return np.array([[float(related(a, b)) for b in pairs] for a in pairs], dtype=np.float32)


def _array(scores: ArrayLike) -> np.ndarray:
    """(B, V) scores as float32 NumPy (a CPU tensor shares its memory, nothing is copied)."""
    return np.asarray(scores, dtype=np.float32)


def _masked_softmax(logits: ArrayLike, mask: np.ndarray) -> np.ndarray:
    """Softmax over the allowed entries only (disallowed ones get probability 0)."""
    masked = np.where(mask, _array(logits), np.float32(-np.inf))
    shifted = np.exp(masked - masked.max(axis=1, keepdims=True))
    return shifted / shifted.sum(axis=1, keepdims=True)


def _top(probs: np.ndarray, count: int) -> list[int]:
    """The indices of the ``count`` largest entries of a row, largest first (ties: lower
    index first)."""
    return [int(i) for i in np.argsort(-probs, kind="stable")[:count]]
