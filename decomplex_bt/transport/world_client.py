"""Asking a world over Zenoh for its state, and waiting until a world answers.

The world serves its state on the ``world/state`` queryable (and publishes
it there at a steady rate). :func:`fetch_world_state` asks once;
:func:`wait_for_world` asks until a world answers: it is the one wait loop
for a world, used by the embedded robot, ``run`` on a network and the
instruction service.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable

import zenoh

from decomplex_bt.contract.errors import TransportError
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.world_state import WorldState

DEFAULT_STATE_TIMEOUT_S = 5.0
"""Wall seconds to wait for the world's answer to one state request."""

#: how often the wait loop asks again (seconds between attempts)
_RETRY_S = 0.05


def fetch_world_state(session: zenoh.Session, keys: RobotKeys, *,
                      timeout_s: float = DEFAULT_STATE_TIMEOUT_S) -> WorldState:
    """The world's current state (a get on ``world/state``); TransportError when no world answers in time."""
    try:
        for reply in session.get(keys.world_state, timeout=timeout_s):
            if reply.ok is not None:
                return WorldState.from_dict(json.loads(reply.ok.payload.to_bytes()))
    except ValueError as exc:
        raise TransportError(f"the world's state on {keys.world_state} is not a state message ({exc})") from exc
    except zenoh.ZError as exc:
        raise TransportError(f"could not ask the world for its state: {exc}") from exc
    raise TransportError(f"no world answered on {keys.world_state} within {timeout_s:.1f} s; "
                         "is `decomplex-bt world` running for this robot?")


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
