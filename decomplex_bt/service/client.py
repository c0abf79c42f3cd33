"""InstructionClient: submit an instruction to a robot over Zenoh and follow it to its end.

This is what ``decomplex-bt send`` uses; any Zenoh client can do the same
with a ``put`` on ``decomplex/<robot>/instruction`` and a subscriber on
``decomplex/<robot>/status/<id>`` (docs/zenoh.md).
"""

from __future__ import annotations

import json
import queue
import time
from collections.abc import Callable
from typing import Any

import zenoh

from decomplex_bt.contract.errors import TransportError
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.messages import AnswerMessage, CancelRequest, InstructionRequest, new_id
from decomplex_bt.contract.status import is_terminal
from decomplex_bt.transport.session import put_reliably

#: seconds without a status message after which the client asks for the latest one
QUIET_BEFORE_ASKING_S = 2.0

#: what ``follow`` calls for each question: the question's JSON in, an answer (or None) out
QuestionHandler = Callable[[dict[str, Any]], "str | None"]


def latest_status(session: zenoh.Session, keys: RobotKeys, instruction_id: str,
                  timeout_s: float = 2.0) -> dict[str, Any] | None:
    """Ask the service for an instruction's latest status (None if it does not know the id).

    A subscription declared just before an instruction is sent can miss the
    first statuses while it travels to the service; asking closes that gap.
    """
    for reply in session.get(keys.status(instruction_id), timeout=timeout_s):
        if reply.ok is not None:
            try:
                return json.loads(reply.ok.payload.to_bytes())
            except ValueError:
                return None
    return None


class InstructionClient:
    """Talks to one robot's instruction service on an open session."""

    def __init__(self, session: zenoh.Session, robot: str = "robot") -> None:
        self.session = session
        self.keys = RobotKeys(robot)

    def robot_present(self, timeout_s: float = 3.0) -> bool:
        """True when the robot's service liveliness token is visible within ``timeout_s``."""
        end = time.monotonic() + timeout_s
        while True:
            replies = self.session.liveliness().get(self.keys.alive, timeout=min(1.0, max(timeout_s, 0.1)))
            if any(r.ok is not None for r in replies):
                return True
            if time.monotonic() >= end:
                return False
            time.sleep(0.1)

    def submit(self, text: str, instruction_id: str | None = None) -> str:
        """Publish one instruction and return its id (without waiting)."""
        instruction_id = instruction_id or new_id()
        put_reliably(self.session, self.keys.instruction, json.dumps(InstructionRequest(instruction_id, text).to_dict()))
        return instruction_id

    def cancel(self, instruction_id: str) -> None:
        """Ask the service to stop a queued or running instruction.

        Sent on the instruction key (``{"cancel": ID}``): Zenoh keeps the order
        of one key's samples, so the cancel cannot overtake its instruction.
        """
        put_reliably(self.session, self.keys.instruction, json.dumps(CancelRequest(instruction_id).to_dict()))

    def run(self, text: str, *, instruction_id: str | None = None, timeout_s: float = 600.0,
            on_status: Callable[[dict[str, Any]], None] | None = None,
            on_question: QuestionHandler | None = None) -> dict[str, Any]:
        """Submit ``text`` and follow it; returns its terminal status message."""
        instruction_id = instruction_id or new_id()
        inbox: queue.Queue[tuple[str, bytes]] = queue.Queue()
        subscribers = [
            self.session.declare_subscriber(self.keys.status(instruction_id),
                                            lambda s: inbox.put(("status", s.payload.to_bytes()))),
            self.session.declare_subscriber(self.keys.question(instruction_id),
                                            lambda s: inbox.put(("question", s.payload.to_bytes()))),
        ]
        try:
            self.submit(text, instruction_id)
            end = time.monotonic() + timeout_s
            quiet_since = time.monotonic()
            while (left := end - time.monotonic()) > 0:
                try:
                    kind, payload = inbox.get(timeout=min(left, 0.25))
                    msg = json.loads(payload)
                except queue.Empty:
                    if time.monotonic() - quiet_since < QUIET_BEFORE_ASKING_S:
                        continue
                    quiet_since = time.monotonic()
                    asked = latest_status(self.session, self.keys, instruction_id)
                    if asked is None or not is_terminal(asked.get("state")):
                        continue  # still running (or not yet received): keep listening
                    kind, msg = "status", asked
                except ValueError:
                    continue
                quiet_since = time.monotonic()
                if kind == "question":
                    answer = on_question(msg) if on_question else None
                    if answer is not None:
                        put_reliably(self.session, self.keys.answer(instruction_id),
                                     json.dumps(AnswerMessage.client_payload(msg.get("question"), answer)))
                    continue
                if on_status:
                    on_status(msg)
                if is_terminal(msg.get("state")):
                    return msg
            raise TransportError(f"no final status for instruction {instruction_id} within {timeout_s:.0f} s")
        finally:
            for sub in subscribers:
                sub.undeclare()
