"""WorldServer: the PyBullet world served with the skill server SDK, the SDK's reference implementation.

The :class:`~decomplex_bt.world.simulation.WorldSimulation` is built on a
thread of its own (bounded by ``start_timeout_s``: a huge world may take
long to lay out); then one :class:`~decomplex_bt.skillserver.server.SkillServer`
serves every skill the simulation has, with one handler: it starts the skill
in the simulation and steps it until it ends, as fast as it can or at
``pace`` simulated seconds per wall second, and stops it where it is on a
cancel or a timeout. The world state is the simulation's. A lock keeps
PyBullet to one thread at a time (the handler steps it, the server's state
publication reads it).

Keys (:class:`~decomplex_bt.contract.keys.RobotKeys`): ``world/skill/<skill>``,
``world/cancel``, ``world/state``, ``world/alive``, ``world/progress``;
docs/skill-server.md, docs/skills.md and docs/zenoh.md describe the payloads.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Mapping
from typing import Any

import zenoh

from decomplex_bt.contract.errors import DecomplexError, WorldError
from decomplex_bt.contract.keys import DEFAULT_ROBOT, RobotKeys
from decomplex_bt.contract.limits import WORLD_START_TIMEOUT_S
from decomplex_bt.contract.world import WorldModel
from decomplex_bt.skillserver.server import SkillFailed, SkillRun, SkillServer
from decomplex_bt.world.simulation import WorldSimulation
from decomplex_bt.world.skills import SIMULATIONS, SkillFunction

START_TIMEOUT_S = WORLD_START_TIMEOUT_S

#: skills the simulation answers at once, in no simulated time: served on the server's own thread, never busy
INSTANT_SKILLS = frozenset({"check"})


class WorldServer:
    """Serve a world's skills, state and liveliness on a Zenoh session; a context manager.

    ``speed``, ``time_step`` and ``simulations`` (the skill functions, by
    default every registered one) are passed to the :class:`WorldSimulation`.
    ``pace`` caps simulated seconds per wall second while a skill runs (10
    means ten times real time); None runs the simulation as fast as it can.
    ``local_only`` is the :class:`SkillServer`'s: an embedded world, on the
    robot's own session, takes skill requests from its executor alone.
    """

    def __init__(self, session: zenoh.Session, world: WorldModel, *, robot: str = DEFAULT_ROBOT,
                 state_rate_hz: float = 5.0, speed: float = 1.0, time_step: float = 1 / 60,
                 pace: float | None = None, simulations: Mapping[str, SkillFunction] = SIMULATIONS,
                 start_timeout_s: float = START_TIMEOUT_S, local_only: bool = False) -> None:
        if state_rate_hz <= 0:
            raise WorldError(f"the state rate must be positive, got {state_rate_hz}")
        if pace is not None and pace <= 0:
            raise WorldError(f"the pace must be positive (or None for as fast as possible), got {pace}")
        self.pace = pace
        self.start_timeout_s = start_timeout_s  # wall seconds the scene may take to build
        self.local_only = local_only
        self.session = session
        self.world = world
        self.keys = RobotKeys(robot)
        self.state_rate_hz = state_rate_hz
        self._sim_options = {"speed": speed, "time_step": time_step}
        self._simulations = simulations
        self._lock = threading.Lock()  # PyBullet, one thread at a time
        self.sim: WorldSimulation | None = None
        self.server: SkillServer | None = None

    # ------------------------------------------------------------------ lifecycle

    def __enter__(self) -> WorldServer:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def start(self) -> None:
        """Build the simulation (bounded by ``start_timeout_s``), then serve it."""
        sim = self.sim = self._build()
        server = SkillServer(self.session, robot=self.keys.robot, state=self._state, state_rate_hz=self.state_rate_hz,
                             clock=lambda: sim.sim_time, on_request=self._on_request, local_only=self.local_only)
        for name in sim.simulations:
            server.add_skill(name, self._serve, instant=name in INSTANT_SKILLS)
        try:
            server.start()
        except DecomplexError as exc:
            self.close()
            raise WorldError(f"could not declare the world's Zenoh keys under {self.keys.prefix}: {exc}") from exc
        self.server = server

    def close(self) -> None:
        """Stop serving (the running skill is answered), then close PyBullet."""
        if self.server is not None:
            self.server.close()
            self.server = None
        if self.sim is not None:
            with self._lock:
                self.sim.close()
            self.sim = None

    def _build(self) -> WorldSimulation:
        """The simulation, built on a thread of its own; WorldError when it fails or takes too long."""
        built: list[WorldSimulation] = []
        errors: list[BaseException] = []
        done = threading.Event()
        abandoned = threading.Event()

        def build() -> None:
            try:
                sim = WorldSimulation(self.world, **self._sim_options, simulations=self._simulations)
            except BaseException as exc:
                errors.append(exc)
            else:
                built.append(sim)
                if abandoned.is_set():  # the caller gave up waiting: nobody will close it
                    sim.close()
            finally:
                done.set()

        threading.Thread(target=build, name=f"world-{self.keys.robot}-build", daemon=True).start()
        finished = done.wait(self.start_timeout_s)
        abandoned.set()
        if errors:
            raise WorldError(f"the simulation of world {self.world.name!r} did not start: {errors[0]}")
        if not finished or not built:
            size = len(self.world.objects) + len(self.world.places)
            raise WorldError(f"the simulation of world {self.world.name!r} did not start: the world has {size:,} "
                             f"objects and places, and the scene took longer than {self.start_timeout_s:g} s to "
                             "build; raise --world-timeout or use a smaller world")
        return built[0]

    # ------------------------------------------------------------------ the handler

    def _on_request(self, skill: str) -> None:
        """Called as each skill request arrives (a hook for benchmarks)."""

    def _state(self) -> dict[str, Any]:
        sim = self.sim
        if sim is None:
            raise WorldError("the world is closed")
        with self._lock:
            return sim.state()

    def _serve(self, run: SkillRun, *args: str) -> bool | None:
        """Every skill: start it in the simulation and step it to its end (paced, stopped on a cancel)."""
        sim = self.sim
        assert sim is not None
        try:
            with self._lock:
                sim.start_skill(run.request_id, run.skill, list(args))
        except DecomplexError as exc:  # e.g. a world too odd to lay out a route in
            raise SkillFailed(f"{run.skill} could not start: {exc}") from exc
        wall, simulated = time.monotonic(), sim.sim_time
        while True:
            if run.cancelled:
                with self._lock:
                    sim.cancel(run.request_id, reason=run.cancel_reason or "cancelled")
            with self._lock:
                reply = sim.step()
            if reply is not None:
                break
            if self.pace is not None:
                run.wait(wall + (sim.sim_time - simulated) / self.pace - time.monotonic())
        if not reply.ok:
            raise SkillFailed(reply.message)
        return reply.outcome
