"""Calibration: is a prediction's confidence the chance that it is right?

A robot that says "confidence 0.99" should be wrong about once in a hundred such commands,
or the "not understood" threshold (:attr:`PredictorSettings.min_confidence`) means nothing.
Two tools:

* :func:`reliability` bins predictions by confidence and compares each bin's mean confidence
  with its accuracy; the *expected calibration error* (ECE) is the count-weighted mean gap.
  :func:`plot_reliability` draws the diagram.
* :func:`~draggn.models.decoding.fit_temperature` finds the one softmax temperature that
  maximises the likelihood of held-out labels (temperature scaling, Guo et al. 2017).
  Training fits it on the validation split when there is one; it changes confidences only,
  never which task is predicted.
* :func:`fit_log_odds_scale` does the same for a reading's final confidence, per kind of
  reading: the one factor on its log-odds that maximises the likelihood of held-out
  right/wrong outcomes (Platt scaling with no offset). A model trained on clean synthetic
  sentences is as sure of the crowd's goal sentences as of its own; the factor, fit on real
  goal sentences it never trained on, says how much less sure it should be
  (:attr:`~draggn.models.config.GroundingConfig.goal_confidence_scale`). With no offset the
  factor leaves 0.5 where it is, so a threshold of 0.5 acts on the same readings.

Nothing here imports PyTorch: the predictor reads :data:`DEFAULT_MIN_CONFIDENCE`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from draggn.errors import ModelError
from draggn.models.figures import pyplot_agg, save_figure


@dataclass(frozen=True)
class ConfidenceBin:
    """Predictions with confidence in ``(lower, upper]`` (the first bin includes 0)."""

    lower: float
    upper: float
    count: int
    confidence: float
    accuracy: float

    def to_json(self) -> dict[str, Any]:
        return {
            "lower": self.lower, "upper": self.upper, "count": self.count,
            "confidence": self.confidence, "accuracy": self.accuracy,
        }  # fmt: skip


#: the confidence below which the predictor asks instead of acting, by default: with
#: calibrated confidence, act when the reading is more likely right than wrong. Chosen on
#: the real train split, which the default model never trains on (Monte Carlo dropout, 16
#: masks): above 0.5 the robot acts on 97% of those commands, 5.5% of them wrong (mostly
#: commands whose words contradict their label); 0.8 would cut that to 4.1% but make it ask
#: about a third of the goal commands, most of which it reads right (docs/language.md)
DEFAULT_MIN_CONFIDENCE = 0.5
#: thresholds at which :func:`reliability` reports risk and coverage
RISK_THRESHOLDS = tuple(
    sorted({0.0, 0.3, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.99, DEFAULT_MIN_CONFIDENCE})
)


@dataclass(frozen=True)
class RiskPoint:
    """Acting only above ``threshold``: on what share of commands, and how many are wrong."""

    threshold: float
    coverage: float
    risk: float

    def to_json(self) -> dict[str, float]:
        return {"threshold": self.threshold, "coverage": self.coverage, "risk": self.risk}


@dataclass(frozen=True)
class Reliability:
    """Confidence against accuracy over a set of predictions, and the risk-coverage trade."""

    bins: tuple[ConfidenceBin, ...]
    count: int
    confidence: float
    accuracy: float
    risk_coverage: tuple[RiskPoint, ...] = ()

    def at(self, threshold: float) -> RiskPoint | None:
        return next((p for p in self.risk_coverage if p.threshold == threshold), None)

    @property
    def ece(self) -> float:
        """Expected calibration error: mean |confidence - accuracy| over bins, by count."""
        if not self.count:
            return 0.0
        return sum(b.count * abs(b.confidence - b.accuracy) for b in self.bins) / self.count

    def to_json(self) -> dict[str, Any]:
        return {
            "ece": self.ece, "count": self.count, "confidence": self.confidence,
            "accuracy": self.accuracy, "bins": [b.to_json() for b in self.bins if b.count],
            "risk_coverage": [p.to_json() for p in self.risk_coverage],
        }  # fmt: skip

    def summary(self) -> str:
        line = (
            f"calibration: ECE {100 * self.ece:.1f}% over {self.count} commands "
            f"(mean confidence {100 * self.confidence:.1f}%, accuracy {100 * self.accuracy:.1f}%)"
        )
        point = self.at(DEFAULT_MIN_CONFIDENCE)
        if point is not None:
            line += (
                f"; acting only at confidence >= {point.threshold:.2f} (the default): on "
                f"{100 * point.coverage:.1f}% of them, {100 * point.risk:.1f}% of those wrong"
            )
        return line


def reliability(
    confidences: Sequence[float], correct: Sequence[bool], bins: int = 10
) -> Reliability:
    """Bin ``confidences`` into ``bins`` equal-width bins and compare with ``correct``."""
    if len(confidences) != len(correct):
        raise ModelError(f"{len(confidences)} confidences but {len(correct)} correctness flags")
    if bins < 1:
        raise ModelError(f"reliability needs at least one bin, got {bins}")
    members: list[list[int]] = [[] for _ in range(bins)]
    for index, confidence in enumerate(confidences):
        if not 0.0 <= confidence <= 1.0:
            raise ModelError(f"confidence {confidence!r} is not a probability")
        members[max(0, math.ceil(confidence * bins) - 1)].append(index)
    table = []
    for number, indices in enumerate(members):
        confidence = _mean([confidences[i] for i in indices])
        accuracy = _mean([float(correct[i]) for i in indices])
        table.append(
            ConfidenceBin(number / bins, (number + 1) / bins, len(indices), confidence, accuracy)
        )
    return Reliability(
        tuple(table),
        len(confidences),
        _mean(list(confidences)),
        _mean([float(c) for c in correct]),
        risk_coverage(confidences, correct),
    )


def risk_coverage(
    confidences: Sequence[float],
    correct: Sequence[bool],
    thresholds: Sequence[float] = RISK_THRESHOLDS,
) -> tuple[RiskPoint, ...]:
    """For each threshold: the share of predictions at or above it (coverage) and the share
    of those that are wrong (risk). A robot that acts only above the threshold is wrong on
    ``risk * coverage`` of all commands and asks on the rest."""
    points = []
    total = len(confidences)
    for threshold in thresholds:
        acted = [right for c, right in zip(confidences, correct, strict=True) if c >= threshold]
        coverage = len(acted) / total if total else 0.0
        risk = 1.0 - sum(acted) / len(acted) if acted else 0.0
        points.append(RiskPoint(threshold, coverage, risk))
    return tuple(points)


#: log-odds scales :func:`fit_log_odds_scale` searches, and how finely
SCALE_RANGE = (0.05, 5.0)
SCALE_STEPS = 2000
#: confidences are clipped this far from 0 and 1 before taking log-odds
_EPSILON = 1e-6


def scaled_confidence(confidence: float, scale: float) -> float:
    """``confidence`` with its log-odds multiplied by ``scale`` (1: unchanged; 0.5 stays
    0.5 for any scale)."""
    if scale == 1.0:
        return confidence
    clipped = min(max(confidence, _EPSILON), 1.0 - _EPSILON)
    return 1.0 / (1.0 + math.exp(-scale * math.log(clipped / (1.0 - clipped))))


def fit_log_odds_scale(confidences: Sequence[float], correct: Sequence[bool]) -> float:
    """The factor on the log-odds of ``confidences`` that maximises the likelihood of
    ``correct`` (a convex problem in one variable: a log-spaced search of
    :data:`SCALE_STEPS` points over :data:`SCALE_RANGE`)."""
    if len(confidences) != len(correct) or not confidences:
        raise ModelError("fitting a log-odds scale needs as many outcomes as confidences (>0)")
    low, high = (math.log(bound) for bound in SCALE_RANGE)
    scales = [math.exp(low + (high - low) * i / (SCALE_STEPS - 1)) for i in range(SCALE_STEPS)]
    return min(scales, key=lambda scale: _negative_log_likelihood(confidences, correct, scale))


def _negative_log_likelihood(
    confidences: Sequence[float], correct: Sequence[bool], scale: float
) -> float:
    total = 0.0
    for confidence, right in zip(confidences, correct, strict=True):
        p = min(max(scaled_confidence(confidence, scale), _EPSILON), 1.0 - _EPSILON)
        total -= math.log(p if right else 1.0 - p)
    return total


def _mean(values: list[float]) -> float:
    return sum(values) / len(values) if values else 0.0


def plot_reliability(report: Reliability, path: Path, title: str = "") -> None:
    """A reliability diagram: accuracy per confidence bin against the diagonal (Agg backend)."""
    plt = pyplot_agg()
    figure, (axis, trade) = plt.subplots(1, 2, figsize=(10.5, 5.8))
    used = [b for b in report.bins if b.count]
    width = 1.0 / max(len(report.bins), 1)
    axis.bar(
        [b.lower for b in used], [b.accuracy for b in used], width=width, align="edge",
        edgecolor="black", alpha=0.8, label="accuracy",
    )  # fmt: skip
    axis.plot([0, 1], [0, 1], linestyle="--", color="grey", label="perfect calibration")
    axis.scatter(
        [b.lower + width / 2 for b in used], [b.confidence for b in used], color="crimson",
        marker="_", s=300, linewidths=2, label="mean confidence in the bin", zorder=3,
    )  # fmt: skip
    for b in used:  # how many predictions each bin holds
        axis.annotate(
            str(b.count), (b.lower + width / 2, b.accuracy + 0.01), ha="center", fontsize=7
        )
    axis.set_xlim(0, 1)
    axis.set_ylim(0, 1.05)
    axis.set_xlabel("confidence")
    axis.set_ylabel("accuracy")
    axis.set_title(title or f"ECE {100 * report.ece:.1f}% over {report.count} commands")
    axis.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncols=3, fontsize=7)
    _plot_risk_coverage(trade, report)
    figure.tight_layout()
    save_figure(figure, path)


def _plot_risk_coverage(axis: Any, report: Reliability) -> None:
    """Risk against coverage, one point per threshold, the default one marked."""
    points = report.risk_coverage
    axis.plot([p.coverage for p in points], [p.risk for p in points], marker="o")
    for point in points:
        marked = point.threshold == DEFAULT_MIN_CONFIDENCE
        axis.annotate(
            f"{point.threshold:.2f}" + (" (default)" if marked else ""),
            (point.coverage, point.risk), fontsize=7, xytext=(4, 4), textcoords="offset points",
            weight="bold" if marked else "normal",
        )  # fmt: skip
    axis.set_xlim(0, 1.05)
    axis.set_ylim(0, max([p.risk for p in points] + [0.05]) * 1.2)
    axis.set_xlabel("coverage (share of commands acted on)")
    axis.set_ylabel("risk (share of those that are wrong)")
    axis.set_title("acting only above a confidence threshold")


#: the seed of the dropout masks that Monte Carlo dropout draws: the same text always gets
#: the same confidence
