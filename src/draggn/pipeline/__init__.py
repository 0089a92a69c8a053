"""The predictor: text + world to grounded, planned and executed behaviour."""

from draggn.pipeline.predictor import Predictor, PredictorSettings
from draggn.pipeline.report import describe_result
from draggn.pipeline.result import CommandResult, GroundedStep

__all__ = ["CommandResult", "GroundedStep", "Predictor", "PredictorSettings", "describe_result"]
