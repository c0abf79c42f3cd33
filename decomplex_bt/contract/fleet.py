"""What a robot's instruction service says about itself on ``service/state``: the fleet's view of one robot.

Every ``decomplex-bt serve`` answers a get on ``decomplex/<robot>/service/state``
with ``{"robot", "state", "running", "queued", "world"}``: ``state`` is
``idle`` or ``running``, ``running`` the id of the instruction it carries out
(None when idle), ``queued`` how many wait behind it, ``world`` the world
file's name. Together with the service's liveliness token
(``decomplex/<robot>/alive``) it is how ``decomplex-bt robots`` lists a fleet
on one Zenoh network (docs/fleet.md).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

IDLE = "idle"
RUNNING = "running"
#: what ``robots`` shows for a robot whose token is there but whose service did not say what it does
UNKNOWN = "unknown"


@dataclass(frozen=True)
class ServiceState:
    """One robot's service: idle or running (which instruction), how many instructions are queued, its world."""

    robot: str
    state: str = IDLE
    running: str | None = None
    queued: int = 0
    world: str | None = None

    @classmethod
    def of(cls, robot: str, *, running: str | None, queued: int, world: str | None) -> ServiceState:
        """The state of a service running ``running`` (None: nothing) with ``queued`` instructions waiting."""
        return cls(robot, RUNNING if running is not None else IDLE, running, queued, world)

    def to_dict(self) -> dict[str, Any]:
        """The ``service/state`` JSON."""
        return {"robot": self.robot, "state": self.state, "running": self.running, "queued": self.queued,
                "world": self.world}

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> ServiceState:
        """A state from its JSON; missing keys take neutral values (ValueError without a robot name)."""
        robot = d.get("robot")
        if not isinstance(robot, str) or not robot:
            raise ValueError("a service state needs the robot's name")
        queued = d.get("queued")
        running = d.get("running")
        world = d.get("world")
        return cls(robot, str(d.get("state") or UNKNOWN), running if isinstance(running, str) else None,
                   queued if isinstance(queued, int) and not isinstance(queued, bool) else 0,
                   world if isinstance(world, str) else None)

    def describe(self) -> str:
        """One phrase for a person: ``idle``, ``running 3f2a``, ``running 3f2a, 2 queued``."""
        text = self.state if self.running is None else f"{self.state} {self.running}"
        return f"{text}, {self.queued} queued" if self.queued else text
