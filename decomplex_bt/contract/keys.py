"""The Zenoh key space of one robot (docs/zenoh.md).

Everything a robot named NAME uses lives under ``decomplex/NAME``. The keys
``instruction``, ``status/<id>`` and ``interpret`` are the fixed interface for
clients; the others are this project's design and are documented here and
in docs/zenoh.md.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

DEFAULT_ROBOT = "robot"
_NAME = re.compile(r"^[A-Za-z0-9_\-]{1,64}$")


def valid_robot_name(name: str) -> bool:
    """True when ``name`` can be one chunk of a Zenoh key (no ``/``, ``*``, ``$``, ...)."""
    return bool(_NAME.match(name))


@dataclass(frozen=True)
class RobotKeys:
    """All keys of one robot.

    ====================  =========================================================
    key                   meaning
    ====================  =========================================================
    instruction           client → service: ``{"id", "text"}`` or a bare string
    status/<id>           service → client: progress of one instruction
    interpret             queryable: text in, Interpretation JSON out
    cancel                client → service: ``{"id"}`` (or ``{"cancel": id}`` on instruction)
    question/<id>         service → client: a question about instruction <id>
    answer/<id>           client → service: the answer to that question
    alive                 liveliness token of the service
    service/state         queryable of the service: idle or running, how many queued
    bt/snapshot           executor → viewers: the behaviour tree with node statuses
    world/skill/<skill>   queryable of the world: one skill request, one reply
    world/cancel          executor → world: stop the running skill ``{"request_id"}``
    world/progress        world → anyone: how far the running skill is (optional)
    world/state           world → anyone: the simulated world's state, at a steady rate
    world/alive           liveliness token of the world
    ====================  =========================================================

    Recordings (and the in-process event sink) add topics that are not Zenoh
    traffic: ``interpretation``, ``graph``, ``plan``, ``bt/tree``,
    ``world/skill/<skill>/request`` and ``.../reply``, ``log``
    (``foxglove.Log``-shaped), and the 3D scene drawn from the world's state:
    ``scene/world`` and ``scene/objects`` (``foxglove.SceneUpdate``) and
    ``tf`` (``foxglove.FrameTransform``), docs/foxglove.md.
    """

    robot: str = DEFAULT_ROBOT

    @property
    def prefix(self) -> str:
        return f"decomplex/{self.robot}"

    @property
    def instruction(self) -> str:
        return f"{self.prefix}/instruction"

    def status(self, instruction_id: str = "*") -> str:
        return f"{self.prefix}/status/{instruction_id}"

    @property
    def interpret(self) -> str:
        return f"{self.prefix}/interpret"

    @property
    def cancel(self) -> str:
        return f"{self.prefix}/cancel"

    def question(self, instruction_id: str = "*") -> str:
        return f"{self.prefix}/question/{instruction_id}"

    def answer(self, instruction_id: str = "*") -> str:
        return f"{self.prefix}/answer/{instruction_id}"

    @property
    def alive(self) -> str:
        return f"{self.prefix}/alive"

    @property
    def service_state(self) -> str:
        return f"{self.prefix}/service/state"

    @property
    def bt_snapshot(self) -> str:
        return f"{self.prefix}/bt/snapshot"

    def skill(self, name: str = "*") -> str:
        return f"{self.prefix}/world/skill/{name}"

    @property
    def skill_cancel(self) -> str:
        return f"{self.prefix}/world/cancel"

    @property
    def skill_progress(self) -> str:
        return f"{self.prefix}/world/progress"

    @property
    def world_state(self) -> str:
        return f"{self.prefix}/world/state"

    @property
    def world_alive(self) -> str:
        return f"{self.prefix}/world/alive"

    # Recording topics: named like the keys above; these extra ones exist only
    # in recordings (and on the event sink), never as Zenoh traffic.

    @property
    def interpretation(self) -> str:
        return f"{self.prefix}/interpretation"

    @property
    def graph(self) -> str:
        return f"{self.prefix}/graph"

    @property
    def plan(self) -> str:
        return f"{self.prefix}/plan"

    @property
    def bt_tree(self) -> str:
        return f"{self.prefix}/bt/tree"

    def skill_request(self, name: str) -> str:
        return f"{self.skill(name)}/request"

    def skill_reply(self, name: str) -> str:
        return f"{self.skill(name)}/reply"

    @property
    def log(self) -> str:
        return f"{self.prefix}/log"

    @property
    def scene_world(self) -> str:
        """Rooms, walls, furniture, fixtures and people (``foxglove.SceneUpdate``), sent when they change."""
        return f"{self.prefix}/scene/world"

    @property
    def scene_objects(self) -> str:
        """The robot and the things it can move (``foxglove.SceneUpdate``), sent when they change."""
        return f"{self.prefix}/scene/objects"

    @property
    def tf(self) -> str:
        """Where the robot is: the ``world`` → ``robot`` frame transform (``foxglove.FrameTransform``)."""
        return f"{self.prefix}/tf"
