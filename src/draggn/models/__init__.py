"""Grounding models: Single-RNN, J-, I- and H-DRAGGN, their training and model directories.

Typical use::

    from draggn.models import train_model, load_model
    model = train_model("i-draggn", split.train, seed=0)
    model.save("models/i-draggn")
    model = load_model("models/i-draggn")
    [prediction] = model.predict(["go up three steps"])
    prediction.task, prediction.confidence

The names are imported when first used: grounding with a loaded model needs neither PyTorch
nor the training code, and ``import draggn.models.storage`` should not pay for them.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from draggn.language.segmentation import segment_command as segment
    from draggn.models.config import (
        Architecture,
        GroundingConfig,
        HDraggnConfig,
        IDraggnConfig,
        JDraggnConfig,
        SingleRNNConfig,
        default_config,
    )
    from draggn.models.evaluation import (
        SPLIT_COLUMNS,
        ColumnScore,
        EvaluationError,
        EvaluationReport,
        evaluate,
        evaluate_split,
        same_execution,
    )
    from draggn.models.grounding_model import GroundingModel
    from draggn.models.outputs import Allowed, Prediction
    from draggn.models.storage import load_model, save_model
    from draggn.models.training import TrainingConfig, train_model
    from draggn.models.understanding import Understanding, understand

#: each public name: the module it lives in, and its name there
_HOMES: dict[str, tuple[str, str]] = {
    "Allowed": ("draggn.models.outputs", "Allowed"),
    "Architecture": ("draggn.models.config", "Architecture"),
    "ColumnScore": ("draggn.models.evaluation", "ColumnScore"),
    "EvaluationError": ("draggn.models.evaluation", "EvaluationError"),
    "EvaluationReport": ("draggn.models.evaluation", "EvaluationReport"),
    "GroundingConfig": ("draggn.models.config", "GroundingConfig"),
    "GroundingModel": ("draggn.models.grounding_model", "GroundingModel"),
    "HDraggnConfig": ("draggn.models.config", "HDraggnConfig"),
    "IDraggnConfig": ("draggn.models.config", "IDraggnConfig"),
    "JDraggnConfig": ("draggn.models.config", "JDraggnConfig"),
    "Prediction": ("draggn.models.outputs", "Prediction"),
    "SPLIT_COLUMNS": ("draggn.models.evaluation", "SPLIT_COLUMNS"),
    "SingleRNNConfig": ("draggn.models.config", "SingleRNNConfig"),
    "TrainingConfig": ("draggn.models.training", "TrainingConfig"),
    "Understanding": ("draggn.models.understanding", "Understanding"),
    "default_config": ("draggn.models.config", "default_config"),
    "evaluate": ("draggn.models.evaluation", "evaluate"),
    "evaluate_split": ("draggn.models.evaluation", "evaluate_split"),
    "load_model": ("draggn.models.storage", "load_model"),
    "same_execution": ("draggn.models.evaluation", "same_execution"),
    "save_model": ("draggn.models.storage", "save_model"),
    "segment": ("draggn.language.segmentation", "segment_command"),
    "train_model": ("draggn.models.training", "train_model"),
    "understand": ("draggn.models.understanding", "understand"),
}

__all__ = [
    "SPLIT_COLUMNS",
    "Allowed",
    "Architecture",
    "ColumnScore",
    "EvaluationError",
    "EvaluationReport",
    "GroundingConfig",
    "GroundingModel",
    "HDraggnConfig",
    "IDraggnConfig",
    "JDraggnConfig",
    "Prediction",
    "SingleRNNConfig",
    "TrainingConfig",
    "Understanding",
    "default_config",
    "evaluate",
    "evaluate_split",
    "load_model",
    "same_execution",
    "save_model",
    "segment",
    "train_model",
    "understand",
]


def __getattr__(name: str) -> Any:
    """Import a public name on first use (PEP 562)."""
    try:
        module, attribute = _HOMES[name]
    except KeyError:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
    value = getattr(importlib.import_module(module), attribute)
    globals()[name] = value
    return value
