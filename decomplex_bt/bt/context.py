"""What every skill behaviour of one run shares: the skill client, the sink and the action log.

A compiled tree carries no client: the executor hands a :class:`SkillContext`
to every behaviour through py_trees' ``tree.setup(context=...)``, so the same
tree can be displayed, exported or run. The client is any
:class:`~decomplex_bt.contract.skills.SkillClient`; over Zenoh it is
``SkillContext(ZenohSkillClient(session, keys), sink)``
(:mod:`decomplex_bt.transport.skill_client`).
"""

from __future__ import annotations

import threading
from dataclasses import dataclass, field
from typing import Any

from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.sink import EventSink, NullSink
from decomplex_bt.contract.skills import SkillClient

DEFAULT_SKILL_TIMEOUT_S = 30.0
"""Wall seconds a skill behaviour waits for the world's reply before it fails."""


@dataclass
class ActionRecord:
    """One skill the tree asked the world for, and how it ended."""

    action: str
    args: list[str]
    result: str = "running"
    message: str = ""
    outcome: bool | None = None
    started: float = 0.0
    ended: float | None = None
    sim_time: float | None = None
    request_id: str = ""
    node: str = ""  # the behaviour's name, e.g. "Pick mug"

    def to_dict(self) -> dict[str, Any]:
        """The action-log entry of the run report (docs/run-report.md): ``action``, ``args``, ``result`` and more."""
        d: dict[str, Any] = {"action": self.action, "args": list(self.args), "result": self.result,
                             "message": self.message}
        if self.outcome is not None:
            d["outcome"] = self.outcome
        d.update({"started": self.started, "ended": self.ended, "sim_time": self.sim_time})
        return d


class ActionLog:
    """A thread-safe, ordered list of :class:`ActionRecord` (one per skill request)."""

    def __init__(self) -> None:
        self._records: list[ActionRecord] = []
        self._lock = threading.Lock()

    def append(self, record: ActionRecord) -> None:
        """Add the record of a request just sent."""
        with self._lock:
            self._records.append(record)

    def records(self) -> list[ActionRecord]:
        """A copy of the records so far, in the order the requests were sent."""
        with self._lock:
            return list(self._records)


@dataclass
class SkillContext:
    """The run-wide things a :class:`~decomplex_bt.bt.behaviours.SkillAction` needs."""

    client: SkillClient
    sink: EventSink = field(default_factory=NullSink)
    skill_timeout_s: float = DEFAULT_SKILL_TIMEOUT_S
    log: ActionLog = field(default_factory=ActionLog)

    @property
    def keys(self) -> RobotKeys:
        """The robot's keys (the client's), which name the recorded request, reply and cancel topics."""
        return self.client.keys
