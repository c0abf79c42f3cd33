"""The client side of a world over Zenoh: its state, waiting for it, and calling its skills directly.

The world serves its state on the ``world/state`` queryable (and publishes
it there at a steady rate). :func:`fetch_world_state` asks once;
:func:`wait_for_world` asks until a world answers: it is the one wait loop
for a world, used by the embedded robot, ``run`` on a network, the
instruction service, the benchmarks and the tests. The behaviour-tree
executor calls skills through
:class:`~decomplex_bt.transport.skill_client.ZenohSkillClient`;
:func:`call_skill` and :func:`cancel_skill` are the blocking one-shot calls
that scripts, benchmarks and tests use. Every call has a wall-clock timeout,
so a dead world raises :class:`~decomplex_bt.contract.errors.TransportError`
instead of hanging.
"""

from __future__ import annotations

import json
import threading
import time
import uuid
from collections.abc import Callable
from typing import Any

import zenoh

from decomplex_bt.contract.errors import InputError, TransportError
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.limits import load_json
from decomplex_bt.contract.skills import SkillCancel, SkillRequest
from decomplex_bt.contract.world_state import WorldState

DEFAULT_STATE_TIMEOUT_S = 5.0
"""Wall seconds to wait for the world's answer to one state request."""

#: how often the wait loop asks again (seconds between attempts)
_RETRY_S = 0.05

DEFAULT_SKILL_CALL_TIMEOUT_S = 30.0
"""Wall seconds :func:`call_skill` gives a skill by default."""

#: the world stops a skill at its timeout; its "timed out" reply needs a moment to arrive
_REPLY_GRACE_S = 2.0


def request_world_state(session: zenoh.Session, keys: RobotKeys, *,
                        timeout_s: float = DEFAULT_STATE_TIMEOUT_S) -> Callable[[], WorldState]:
    """Ask the world for its state now, read the answer later: call the returned function for it.

    The question travels while the caller does other work (the pipeline
    interprets the instruction meanwhile); the function raises TransportError
    as :func:`fetch_world_state` does.
    """
    try:
        replies = session.get(keys.world_state, timeout=timeout_s)
    except zenoh.ZError as exc:
        raise TransportError(f"could not ask the world for its state: {exc}") from exc

    def answer() -> WorldState:
        try:
            for reply in replies:
                if reply.ok is not None:
                    return WorldState.from_dict(json.loads(reply.ok.payload.to_bytes()))
        except ValueError as exc:
            raise TransportError(f"the world's state on {keys.world_state} is not a state message ({exc})") from exc
        except zenoh.ZError as exc:
            raise TransportError(f"could not ask the world for its state: {exc}") from exc
        raise TransportError(f"no world answered on {keys.world_state} within {timeout_s:.1f} s; "
                             "is `decomplex-bt world` running for this robot?")
    return answer


class LatestWorldState:
    """The world's state as it last published it on ``world/state``: planning can start without asking.

    A world puts its state there at a steady rate and after each skill
    (docs/zenoh.md), so while no skill runs the latest sample is the state a
    ``get`` would return. :meth:`fresh` gives it only when it came within
    ``max_age_s`` (a world that stopped publishing is asked again);
    :meth:`forget` drops it (the world went away). The Zenoh callback only
    keeps the bytes (and calls ``on_sample``, which must not block); they are
    parsed once, by the first call that needs them.
    Thread-safe; ``close()`` undeclares the subscription.
    """

    def __init__(self, session: zenoh.Session, keys: RobotKeys, *,
                 on_sample: Callable[[], None] | None = None) -> None:
        self._on_sample_hook = on_sample
        self._lock = threading.Lock()
        self._payload: bytes | None = None
        self._received = 0.0
        self._state: WorldState | None = None
        self._subscriber = session.declare_subscriber(keys.world_state, self._on_sample)

    def _on_sample(self, sample: zenoh.Sample) -> None:
        payload = sample.payload.to_bytes()
        with self._lock:
            self._payload, self._received, self._state = payload, time.monotonic(), None
        if self._on_sample_hook is not None:
            self._on_sample_hook()

    def fresh(self, max_age_s: float) -> WorldState | None:
        """The latest published state if it came within ``max_age_s`` (None otherwise, or when it is no state)."""
        with self._lock:
            payload, received, state = self._payload, self._received, self._state
        if payload is None or time.monotonic() - received > max_age_s:
            return None
        if state is None:
            try:
                state = WorldState.from_dict(load_json(payload, what="the world's state"))
            except (InputError, ValueError, TypeError):  # not a state message: the world is asked instead
                return None
            with self._lock:
                if self._payload is payload:  # not replaced meanwhile: keep the parse
                    self._state = state
        return state

    def forget(self) -> None:
        """Drop the state kept (its world is gone: a new one must be asked)."""
        with self._lock:
            self._payload, self._state = None, None

    def close(self) -> None:
        """Stop following the world's samples."""
        try:
            self._subscriber.undeclare()
        except Exception:  # already gone with the session
            pass


def fetch_world_state(session: zenoh.Session, keys: RobotKeys, *,
                      timeout_s: float = DEFAULT_STATE_TIMEOUT_S) -> WorldState:
    """The world's current state (a get on ``world/state``); TransportError when no world answers in time."""
    return request_world_state(session, keys, timeout_s=timeout_s)()


def wait_for_world(session: zenoh.Session, keys: RobotKeys, *, timeout_s: float = 15.0,
                   alive: Callable[[], bool] | None = None) -> WorldState:
    """Ask for the world's state until it answers, and return it; TransportError after ``timeout_s``.

    ``alive`` (e.g. "the world process has not exited", "the service is not
    stopping") ends the wait early when it turns False.
    """
    end = time.monotonic() + timeout_s
    while True:
        try:
            return fetch_world_state(session, keys, timeout_s=min(1.0, max(0.1, end - time.monotonic())))
        except TransportError:
            if alive is not None and not alive():
                raise TransportError("the world stopped before it answered") from None
            if time.monotonic() >= end:
                raise TransportError(f"no world answered on {keys.world_state} within {timeout_s:.1f} s; "
                                     "start one with `decomplex-bt world --world WORLD.yaml`") from None
            time.sleep(_RETRY_S)


def call_skill(session: zenoh.Session, keys: RobotKeys, skill: str, args: list[Any], *,
               request_id: str | None = None, timeout_s: float = DEFAULT_SKILL_CALL_TIMEOUT_S) -> dict[str, Any]:
    """Ask the world to run one skill and wait (at most ``timeout_s`` and a grace) for its reply JSON."""
    key = keys.skill(skill)
    body = json.dumps(SkillRequest(request_id or uuid.uuid4().hex, tuple(args), timeout_s).to_dict())
    wait_s = timeout_s + _REPLY_GRACE_S
    for reply in session.get(key, payload=body, timeout=wait_s):  # the first reply is the answer
        if reply.ok is None:
            why = reply.err.payload.to_string() if reply.err is not None else "an error"
            raise TransportError(f"no reply on {key} ({why}); is the world running?")
        data: dict[str, Any] = json.loads(reply.ok.payload.to_bytes())
        return data
    raise TransportError(f"no reply on {key} within {wait_s:g} s; is the world running?")


def cancel_skill(session: zenoh.Session, keys: RobotKeys, request_id: str) -> None:
    """Ask the world to stop the skill of ``request_id`` where it is."""
    session.put(keys.skill_cancel, json.dumps(SkillCancel(request_id).to_dict()))


def world_alive(session: zenoh.Session, keys: RobotKeys, *, timeout_s: float = 1.0) -> bool:
    """True when the world's liveliness token is visible from this session (a world is up, or going)."""
    return any(r.ok is not None for r in session.liveliness().get(keys.world_alive, timeout=timeout_s))
