"""Calling a world's skills and state over Zenoh: the client side of the skill protocol.

The behaviour-tree executor speaks it through
:class:`~decomplex_bt.transport.skill_client.ZenohSkillClient`; these blocking
helpers serve scripts, benchmarks and tests.
Every call has a wall-clock timeout, so a dead world raises
:class:`~decomplex_bt.contract.errors.TransportError` instead of hanging.
"""

from __future__ import annotations

import json
import time
import uuid
from typing import Any

import zenoh

from decomplex_bt.contract.errors import TransportError
from decomplex_bt.contract.keys import DEFAULT_ROBOT, RobotKeys
from decomplex_bt.contract.skills import SkillCancel, SkillRequest

DEFAULT_TIMEOUT_S = 30.0
REPLY_GRACE_S = 2.0  # the world stops a skill at its timeout_s; its "timed out" reply needs a moment to arrive


def _single_reply(session: zenoh.Session, key: str, payload: str | None, timeout_s: float) -> dict[str, Any]:
    replies = session.get(key, payload=payload, timeout=timeout_s)
    for reply in replies:  # the first reply is the answer; the channel ends when the query is finalized
        if reply.ok is None:
            why = reply.err.payload.to_string() if reply.err is not None else "an error"
            raise TransportError(f"no reply on {key} ({why}); is the world running?")
        data: dict[str, Any] = json.loads(reply.ok.payload.to_bytes())
        return data
    raise TransportError(f"no reply on {key} within {timeout_s:g} s; is the world running?")


def call_skill(session: zenoh.Session, skill: str, args: list[Any], *, robot: str = DEFAULT_ROBOT,
               request_id: str | None = None, timeout_s: float = DEFAULT_TIMEOUT_S) -> dict[str, Any]:
    """Ask the world to run one skill and wait (at most ``timeout_s``) for its reply JSON."""
    body = SkillRequest(request_id or uuid.uuid4().hex, tuple(args), timeout_s).to_dict()
    return _single_reply(session, RobotKeys(robot).skill(skill), json.dumps(body), timeout_s + REPLY_GRACE_S)


def cancel_skill(session: zenoh.Session, request_id: str, *, robot: str = DEFAULT_ROBOT) -> None:
    """Ask the world to stop the skill of ``request_id`` where it is."""
    session.put(RobotKeys(robot).skill_cancel, json.dumps(SkillCancel(request_id).to_dict()))


def world_state(session: zenoh.Session, *, robot: str = DEFAULT_ROBOT, timeout_s: float = 5.0) -> dict[str, Any]:
    """The world's current state JSON, from its state queryable."""
    return _single_reply(session, RobotKeys(robot).world_state, None, timeout_s)


def world_alive(session: zenoh.Session, *, robot: str = DEFAULT_ROBOT, timeout_s: float = 1.0) -> bool:
    """True when the world's liveliness token is visible from this session."""
    key = RobotKeys(robot).world_alive
    return any(r.ok is not None for r in session.liveliness().get(key, timeout=timeout_s))


def wait_for_world(session: zenoh.Session, *, robot: str = DEFAULT_ROBOT, timeout_s: float = 10.0) -> None:
    """Block until the world's liveliness token is visible (its keys are declared); TransportError after ``timeout_s``."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if world_alive(session, robot=robot, timeout_s=min(0.5, max(0.05, deadline - time.monotonic()))):
            return
        time.sleep(0.02)
    raise TransportError(f"no world is alive on {RobotKeys(robot).world_alive} after {timeout_s:g} s; start one with 'decomplex-bt world'")
