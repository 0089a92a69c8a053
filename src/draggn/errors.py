"""Exceptions a user can cause, each carrying a message meant to be read by that user.

The CLI and the HTTP API catch :class:`DraggnError` and print its message on one line; any
other exception is a bug in draggn.
"""

from __future__ import annotations


class DraggnError(Exception):
    """Base class: bad input that draggn recognised and can explain."""


class LayoutError(DraggnError):
    """A world layout (built in code or read from JSON) is malformed."""


class ActionError(DraggnError):
    """An unknown action name or an action that cannot be applied."""


class GoalError(DraggnError):
    """A goal names an unknown predicate or object, or is malformed."""


class DataError(DraggnError):
    """A data file cannot be read: the message names the file and line."""


class ModelError(DraggnError):
    """A model directory is missing, corrupted or of an unknown format."""


class GroundingError(DraggnError):
    """A command's binding arguments match no object, or several, in the current world."""


class DraggnWarning(UserWarning):
    """Something the user should know that does not stop the work; the CLI prints it as one
    ``warning:`` line."""


class ModelWarning(DraggnWarning):
    """A model loaded, but its training did not finish (interrupted, or fewer epochs than
    asked): its groundings may be guesses."""
