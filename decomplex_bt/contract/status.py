"""How an instruction is getting on: its states, how a run ends, and the status message.

An instruction goes ``received`` → ``planned`` → ``running`` (once per
action the tree starts) and ends in exactly one terminal state: ``success``,
``failure`` (the robot tried and it did not work, or it was cancelled) or
``rejected`` (the instruction could not be carried out at all: unusable text,
an argument that cannot be grounded, a task with no plan). A command that
runs an instruction exits with the terminal state's code.

:class:`Status` is the one message that says so: the service publishes it on
``decomplex/<robot>/status/<id>`` and every run records it on the same topic,
so a recording and the Zenoh traffic hold the same messages
(docs/run-report.md, docs/zenoh.md).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import UTC, datetime
from typing import Any

RECEIVED, PLANNED, RUNNING = "received", "planned", "running"
SUCCESS, FAILURE, REJECTED = "success", "failure", "rejected"

TERMINAL_STATES: tuple[str, ...] = (SUCCESS, FAILURE, REJECTED)
"""The states an instruction ends in; each instruction reaches exactly one of them."""

STATES: tuple[str, ...] = (RECEIVED, PLANNED, RUNNING, *TERMINAL_STATES)
"""Every state of an instruction, in the order it passes through them."""

EXIT_CODES: dict[str, int] = {SUCCESS: 0, FAILURE: 1, REJECTED: 2}
"""The exit code of a command whose instruction ended in this state."""


def exit_code(state: str) -> int:
    """The exit code for a terminal ``state`` (1, a failure, for anything else)."""
    return EXIT_CODES.get(state, EXIT_CODES[FAILURE])


def is_terminal(state: object) -> bool:
    """True when ``state`` is one an instruction ends in."""
    return state in TERMINAL_STATES


def now_iso() -> str:
    """The current UTC time as ISO 8601 with milliseconds (the ``time`` of a status)."""
    return datetime.now(UTC).isoformat(timespec="milliseconds")


@dataclass(frozen=True)
class Status:
    """One status message of one instruction: its id, its state, when, and the state's details.

    ``details`` holds the keys a state adds (``text`` and ``queue_position``
    when received; ``plan`` when planned; ``node`` and ``action`` while
    running; ``final_state``, ``actions``, ``tasks`` (each task that ran:
    whether it reached its goal and why, see :class:`~decomplex_bt.contract.goals.TaskOutcome`),
    ``error``, ``recording`` and ``cancelled`` at the end). Details that are None are left out of the JSON.
    """

    id: str
    state: str
    details: dict[str, Any] = field(default_factory=dict)
    time: str = field(default_factory=now_iso)

    @classmethod
    def received(cls, instruction_id: str, text: str, *, queue_position: int | None = None) -> Status:
        """The first status: the instruction's text (and, at the service, its place in the queue)."""
        return cls(instruction_id, RECEIVED, {"text": text, "queue_position": queue_position})

    @classmethod
    def planned(cls, instruction_id: str, plan: dict[str, Any]) -> Status:
        """Every task has a plan (the ExecutionPlan JSON)."""
        return cls(instruction_id, PLANNED, {"plan": plan})

    @classmethod
    def running(cls, instruction_id: str, *, node: str | None = None, action: dict[str, Any] | None = None,
                plan: dict[str, Any] | None = None) -> Status:
        """The tree runs: first with the plan and no node, then once per action it starts."""
        return cls(instruction_id, RUNNING, {"node": node, "action": action, "plan": plan})

    @classmethod
    def ended(cls, instruction_id: str, state: str, *, error: str | None = None,
              final_state: dict[str, Any] | None = None, actions: list[dict[str, Any]] | None = None,
              recording: str | None = None, cancelled: bool = False,
              tasks: list[dict[str, Any]] | None = None) -> Status:
        """The one terminal status: how it ended, why not (``error``), the world after it, the actions,
        and per task that ran whether it reached its goal (``tasks``)."""
        if state not in TERMINAL_STATES:
            raise ValueError(f"{state!r} is not a terminal state (one of {', '.join(TERMINAL_STATES)})")
        return cls(instruction_id, state, {"final_state": final_state, "actions": actions, "tasks": tasks,
                                           "error": error, "recording": recording,
                                           "cancelled": True if cancelled else None})

    @property
    def terminal(self) -> bool:
        """True for the last status of an instruction."""
        return is_terminal(self.state)

    @property
    def exit_code(self) -> int:
        """The exit code this status ends a command with (see :data:`EXIT_CODES`)."""
        return exit_code(self.state)

    def get(self, key: str, default: Any = None) -> Any:
        """One detail (``error``, ``node``, ...), or ``default``."""
        return self.details.get(key, default)

    def with_details(self, **details: Any) -> Status:
        """The same status (same time) with ``details`` added or replaced."""
        return Status(self.id, self.state, {**self.details, **details}, self.time)

    def to_dict(self) -> dict[str, Any]:
        """The JSON payload: ``{"id", "state", "time", ...details}``, None details left out."""
        message: dict[str, Any] = {"id": self.id, "state": self.state, "time": self.time}
        message.update({k: v for k, v in self.details.items() if v is not None and k not in message})
        return message

    @classmethod
    def from_dict(cls, message: dict[str, Any]) -> Status:
        """A Status from its JSON payload (ValueError when ``id`` or ``state`` is missing)."""
        try:
            instruction_id, state = str(message["id"]), str(message["state"])
        except (KeyError, TypeError) as exc:
            raise ValueError(f"a status needs an 'id' and a 'state': {message!r:.80}") from exc
        details = {k: v for k, v in message.items() if k not in ("id", "state", "time")}
        return cls(instruction_id, state, details, str(message.get("time") or now_iso()))
