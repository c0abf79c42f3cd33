"""The project's own exception types.

Every error a user can cause (bad text, a wrong world file, an argument that
cannot be grounded, a planner deadline, a lost robot) is raised as a subclass
of :class:`DecomplexError` with a message that says what to do about it. The
CLI turns these into one line on stderr and an exit code; anything else is a
bug.
"""

from __future__ import annotations


class DecomplexError(Exception):
    """Base class of every error decomplex_bt raises on purpose."""

    #: exit code the CLI uses for this kind of error
    exit_code: int = 2


class InputError(DecomplexError):
    """The instruction text or a command-line value is unusable (too long, not text, ...)."""


class ModelError(DecomplexError):
    """A trained model or the spaCy pipeline is missing or cannot be loaded."""


class CorpusError(DecomplexError):
    """An annotated example or a corpus file is inconsistent."""


class WorldError(DecomplexError):
    """A world file is missing or invalid; the message names the file and the entry."""


class GroundingError(DecomplexError):
    """An argument could not be tied to a world entity and no answer resolved it."""


class PlanningError(DecomplexError):
    """A task has no plan, or its search ran past the deadline."""


class TransportError(DecomplexError):
    """A Zenoh session could not be opened or a peer did not answer in time."""


class ExecutionError(DecomplexError):
    """The behaviour tree could not be built or run."""

    exit_code = 1


class RecordingError(DecomplexError):
    """A recording cannot be written or read."""
