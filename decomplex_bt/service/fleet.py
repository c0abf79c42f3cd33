"""The robots on one Zenoh network: who is there (liveliness) and what each is doing (``service/state``).

Every ``decomplex-bt serve --robot NAME`` holds the liveliness token
``decomplex/NAME/alive`` and answers gets on ``decomplex/NAME/service/state``
(:class:`~decomplex_bt.contract.fleet.ServiceState`). :func:`list_robots`
asks for both with one wildcard query each, so it costs two round trips
however many robots there are. ``decomplex-bt robots`` prints the result;
docs/fleet.md shows a fleet on one router.
"""

from __future__ import annotations

import json

import zenoh

from decomplex_bt.contract.errors import TransportError
from decomplex_bt.contract.fleet import UNKNOWN, ServiceState
from decomplex_bt.contract.keys import RobotKeys

#: every robot's keys at once
ANY_ROBOT = RobotKeys("*")


def _robot_of(key: str) -> str:
    """``decomplex/r2/alive`` -> ``r2``."""
    parts = key.split("/")
    return parts[1] if len(parts) > 1 else key


def list_robots(session: zenoh.Session, *, timeout_s: float = 2.0) -> list[ServiceState]:
    """Every robot whose service token is visible, with what it said it is doing, sorted by name.

    A robot whose token is there but whose state did not come within
    ``timeout_s`` (an older service, a busy link) is listed as ``unknown``.
    """
    try:
        names = {_robot_of(str(r.ok.key_expr)) for r in session.liveliness().get(ANY_ROBOT.alive, timeout=timeout_s)
                 if r.ok is not None}
        states: dict[str, ServiceState] = {}
        if names:
            for reply in session.get(ANY_ROBOT.service_state, timeout=timeout_s):
                if reply.ok is None:
                    continue
                try:
                    state = ServiceState.from_dict(json.loads(reply.ok.payload.to_bytes()))
                except (ValueError, TypeError, AttributeError):
                    continue  # not a service state: ignored, the robot is listed as unknown
                states[state.robot] = state
    except zenoh.ZError as exc:
        raise TransportError(f"could not ask the network for its robots: {exc}") from exc
    return [states.get(name, ServiceState(name, UNKNOWN)) for name in sorted(names)]
