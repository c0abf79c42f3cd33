"""InstructionClient: submit an instruction to a robot over Zenoh and follow it to its end.

This is what ``decomplex-bt send`` uses; any Zenoh client can do the same
with a ``put`` on ``decomplex/<robot>/instruction`` and a subscriber on
``decomplex/<robot>/status/<id>`` (docs/zenoh.md).
"""

from __future__ import annotations

import json
import queue
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from typing import Any, Literal

import zenoh

from decomplex_bt.contract.errors import InputError, TransportError
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.limits import MAX_MESSAGE_DEPTH, load_json
from decomplex_bt.contract.messages import REJECTION_SUFFIX, AnswerMessage, CancelRequest, InstructionRequest, new_id
from decomplex_bt.contract.status import is_terminal
from decomplex_bt.transport.credentials import Credential
from decomplex_bt.transport.session import AUTO, DEFAULT_ENDPOINT, SessionOptions, open_session, put_reliably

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
                value = load_json(reply.ok.payload.to_bytes(), what="status", max_bytes=None, max_depth=MAX_MESSAGE_DEPTH)
            except InputError:
                return None
            return value if isinstance(value, dict) else None
    return None


#: seconds the client still listens for statuses after the robot's liveliness token went away
GONE_GRACE_S = 1.0


class InstructionClient:
    """Talks to one robot's instruction service on an open session."""

    def __init__(self, session: zenoh.Session, robot: str = "robot") -> None:
        self.session = session
        self.keys = RobotKeys(robot)

    @classmethod
    @contextmanager
    def open(cls, robot: str = "robot", *, connect: Sequence[str] = (DEFAULT_ENDPOINT,),
             credential: Credential | Literal["auto"] | None = AUTO) -> Iterator[InstructionClient]:
        """A client on its own session to the robot at ``connect``, closed on exit.

        The user's credential is picked up as ``send`` picks it up (``"auto"``:
        the default credential file, when there is one); None opens a plain
        session, for a robot served with ``--insecure``.
        """
        with open_session(SessionOptions(connect=list(connect), credential=credential)) as session:
            yield cls(session, robot)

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
        """Submit ``text`` and follow it; returns its terminal status message.

        A question ``on_question`` answers None to is declined at once (the
        service does not wait out its timeout). A rejection of this id under a
        fresh one (``status/<id>.rejected-*``: the id was taken) is the terminal
        status too. TransportError when the id is already known to the service,
        when the robot's liveliness token goes away before the end, or after
        ``timeout_s``.
        """
        instruction_id = instruction_id or new_id()
        inbox: queue.Queue[tuple[str, bytes]] = queue.Queue()
        robot = self.keys.robot
        subscribers = [
            self.session.declare_subscriber(self.keys.status(instruction_id),
                                            lambda s: inbox.put(("status", s.payload.to_bytes()))),
            self.session.declare_subscriber(self.keys.status(f"{instruction_id}{REJECTION_SUFFIX}$*"),
                                            lambda s: inbox.put(("status", s.payload.to_bytes()))),
            self.session.declare_subscriber(self.keys.question(instruction_id),
                                            lambda s: inbox.put(("question", s.payload.to_bytes()))),
            self.session.liveliness().declare_subscriber(
                self.keys.alive, lambda s: inbox.put(("gone" if s.kind == zenoh.SampleKind.DELETE else "alive", b""))),
        ]
        try:
            known = latest_status(self.session, self.keys, instruction_id, timeout_s=1.0)
            if known is not None:
                raise TransportError(f"instruction id {instruction_id!r} is taken by another instruction "
                                     f"(its last status: {known.get('state', '?')}); send it with a new id")
            self.submit(text, instruction_id)
            end = time.monotonic() + timeout_s
            quiet_since = time.monotonic()
            gone_at: float | None = None
            while (left := end - time.monotonic()) > 0:
                if gone_at is not None and time.monotonic() - gone_at > GONE_GRACE_S:
                    raise TransportError(
                        f"robot {robot!r} went away (its liveliness token on {self.keys.alive} disappeared) "
                        f"before instruction {instruction_id} ended; is `decomplex-bt serve` still running?")
                try:
                    kind, payload = inbox.get(timeout=min(left, 0.25))
                    msg = load_json(payload, what="status", max_bytes=None, max_depth=MAX_MESSAGE_DEPTH) if payload else {}
                except queue.Empty:
                    if time.monotonic() - quiet_since < QUIET_BEFORE_ASKING_S:
                        continue
                    quiet_since = time.monotonic()
                    asked = latest_status(self.session, self.keys, instruction_id)
                    if asked is None or not is_terminal(asked.get("state")):
                        continue  # still running (or not yet received): keep listening
                    kind, msg = "status", asked
                except InputError:
                    continue
                if kind in ("gone", "alive"):
                    gone_at = time.monotonic() if kind == "gone" and gone_at is None else (
                        None if kind == "alive" else gone_at)
                    continue
                if not isinstance(msg, dict):
                    continue
                quiet_since = time.monotonic()
                if kind == "question":
                    answer = on_question(msg) if on_question else None
                    reply = (AnswerMessage.client_payload(msg.get("question"), answer) if answer is not None
                             else AnswerMessage.decline_payload(msg.get("question")))
                    put_reliably(self.session, self.keys.answer(instruction_id), json.dumps(reply))
                    continue
                if on_status:
                    on_status(msg)
                if is_terminal(msg.get("state")):
                    return msg
            raise TransportError(f"no final status for instruction {instruction_id} within {timeout_s:.0f} s")
        finally:
            for sub in subscribers:
                sub.undeclare()
