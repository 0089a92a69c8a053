"""Grounding models: Single-RNN, J-, I- and H-DRAGGN, their training and model directories.

Typical use::

    from draggn.models import train_model, load_model
    model = train_model("i-draggn", split.train, seed=0)
    model.save("models/i-draggn")
    model = load_model("models/i-draggn")
    [prediction] = model.predict(["go up three steps"])
    prediction.task, prediction.confidence
"""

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
