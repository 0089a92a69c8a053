"""The predictor: text + world to grounded, planned and executed behaviour."""

from draggn.pipeline.predictor import Predictor, PredictorSettings
from draggn.pipeline.report import describe_result
from draggn.pipeline.result import CommandResult, GroundedStep
from draggn.pipeline.success import ExecutionReport, carried_out_as_meant, execution_success

__all__ = [
    "CommandResult",
    "ExecutionReport",
    "GroundedStep",
    "Predictor",
    "PredictorSettings",
    "carried_out_as_meant",
    "describe_result",
    "execution_success",
]
