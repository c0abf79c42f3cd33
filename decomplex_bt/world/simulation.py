"""WorldSimulation: the headless PyBullet world, running one skill at a time in simulated time.

The owner (the Zenoh :class:`~decomplex_bt.world.server.WorldServer`, a test,
a benchmark) starts a skill, then calls :meth:`WorldSimulation.step` until it
returns the skill's :class:`~decomplex_bt.contract.skills.SkillReply`. Each
step advances simulated time by ``time_step``; physics is stepped only while
something falls or settles (kinematic motions need none), so the simulation
runs many times faster than real time. Simulated time passes only while a
skill runs. Which function simulates which skill is the
:mod:`decomplex_bt.world.skills` registry's business.
"""

from __future__ import annotations

import time
import uuid
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from decomplex_bt.contract.errors import DecomplexError, WorldError
from decomplex_bt.contract.skills import SKILLS, SkillReply
from decomplex_bt.contract.world import WorldModel
from decomplex_bt.contract.world_state import WorldState
from decomplex_bt.world.scene import Scene
from decomplex_bt.world.skills import (
    SIMULATIONS,
    Activity,
    SkillFailure,
    SkillFunction,
    Workspace,
    begin,
    check_simulations,
)


@dataclass
class _Running:
    request_id: str
    skill: str
    args: list[Any]
    activity: Activity
    elapsed: float = 0.0


class WorldSimulation:
    """A WorldModel built in PyBullet DIRECT mode, with the robot's skills; a context manager.

    ``speed`` scales how fast the simulated robot works (its driving speed and
    the duration of manipulation skills), not the pace of the loop: the
    simulation always runs as fast as it can. ``simulations`` are the skill
    functions by name (every skill of the table must have one, or the world
    does not start: WorldError).
    """

    def __init__(self, world: WorldModel, *, time_step: float = 1 / 60, speed: float = 1.0,
                 simulations: Mapping[str, SkillFunction] = SIMULATIONS) -> None:
        if time_step <= 0 or speed <= 0:
            raise WorldError(f"time_step and speed must be positive (got {time_step}, {speed})")
        check_simulations(simulations)
        self.simulations = dict(simulations)
        self.world = world
        self.time_step = time_step
        self.speed = speed
        self.scene = Scene(world, time_step=time_step)
        powered = {o.name: bool(o.powered) for o in world.objects.values() if o.switchable}
        states = {o.name: set(o.states) for o in world.objects.values() if o.states}
        self.workspace = Workspace(world, self.scene, world.robot_at, powered, speed, states)
        self.sim_time = 0.0
        self._stepped_sim = 0.0
        self._stepped_wall = 0.0
        self._running: _Running | None = None
        self._finished: SkillReply | None = None

    # ------------------------------------------------------------------ lifecycle

    def __enter__(self) -> WorldSimulation:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        """Release the PyBullet client."""
        self.scene.close()

    # ------------------------------------------------------------------ the robot

    @property
    def robot_at(self) -> str:
        """Where the robot is (a place, or the room it stopped in)."""
        return self.workspace.robot_at

    @property
    def powered(self) -> dict[str, bool]:
        """Whether each switchable object is powered."""
        return self.workspace.powered

    @property
    def holding(self) -> str | None:
        """The object in the robot's gripper, if any."""
        return self.workspace.holding

    @property
    def busy(self) -> bool:
        """True while a skill runs or its reply has not been collected by :meth:`step`."""
        return self._running is not None or self._finished is not None

    @property
    def running_request(self) -> str | None:
        """The request id of the running skill, if any."""
        return self._running.request_id if self._running else None

    @property
    def real_time_factor(self) -> float:
        """Simulated seconds per wall second spent stepping (0.0 before anything ran)."""
        return self._stepped_sim / self._stepped_wall if self._stepped_wall > 0 else 0.0

    # ------------------------------------------------------------------ skills

    def start_skill(self, request_id: str, skill: str, args: list[Any]) -> None:
        """Begin a skill; its reply comes from a later :meth:`step` (at once for failures and ``check``)."""
        if self.busy:
            raise WorldError(f"the robot is busy with request {self.running_request or self._finished.request_id}")  # type: ignore[union-attr]
        row, simulate = SKILLS.get(skill), self.simulations.get(skill)
        if row is None or simulate is None:
            known = ", ".join(sorted(name for name in SKILLS if name in self.simulations))
            self._finished = self._reply(request_id, skill, args, False, None, f"unknown skill {skill!r} (known: {known})", 0.0)
            return
        try:
            activity = begin(self.workspace, row, simulate, args)
        except (SkillFailure, DecomplexError) as exc:
            self._finished = self._reply(request_id, skill, args, False, None, str(exc), 0.0)
            return
        self._running = _Running(request_id, skill, list(args), activity)
        if activity.duration <= 0:
            self._end()

    def step(self) -> SkillReply | None:
        """Advance the running skill by one time step; the skill's reply when it ends, else None."""
        if self._finished is None and self._running is not None:
            run = self._running
            t0 = time.perf_counter()
            dt = min(self.time_step, run.activity.duration - run.elapsed)
            run.elapsed += dt
            try:
                run.activity.advance(run.elapsed / run.activity.duration)
                if run.activity.physics:
                    self.scene.step()
            except Exception as exc:  # a PyBullet error mid-skill: report it, do not kill the loop
                self._running = None
                self._finished = self._reply(run.request_id, run.skill, run.args, False, None, f"{run.skill} failed in the simulator: {exc}", run.elapsed)
            self.sim_time += dt
            self._stepped_sim += dt
            self._stepped_wall += time.perf_counter() - t0
            if self._running is not None and run.elapsed >= run.activity.duration:
                self._end()
        reply, self._finished = self._finished, None
        return reply

    def cancel(self, request_id: str | None = None, reason: str = "cancelled") -> bool:
        """Stop the running skill where it is (only the one with ``request_id`` when given)."""
        run = self._running
        if run is None or (request_id is not None and run.request_id != request_id):
            return False
        run.activity.on_cancel()
        self._running = None
        self._finished = self._reply(run.request_id, run.skill, run.args, False, None, reason, run.elapsed)
        return True

    def execute(self, skill: str, args: list[Any], request_id: str | None = None) -> SkillReply:
        """Run a skill to its end and return its reply (for tests, benchmarks and scripts)."""
        self.start_skill(request_id or uuid.uuid4().hex, skill, args)
        while True:
            reply = self.step()
            if reply is not None:
                return reply

    def _end(self) -> None:
        run = self._running
        assert run is not None
        self._running = None
        try:
            outcome = run.activity.finish()
        except SkillFailure as exc:
            self._finished = self._reply(run.request_id, run.skill, run.args, False, None, str(exc), run.elapsed)
            return
        self._finished = self._reply(run.request_id, run.skill, run.args, True, outcome, "", run.elapsed)

    def _reply(self, request_id: str, skill: str, args: Any, ok: bool, outcome: bool | None, message: str, duration: float) -> SkillReply:
        return SkillReply(request_id, skill, args if isinstance(args, list) else [args], "success" if ok else "failure",
                          outcome, message, self.sim_time, duration)

    # ------------------------------------------------------------------ state

    def state(self) -> dict[str, Any]:
        """The world state JSON: sim time, real-time factor, robot, objects (from physics) and openable places."""
        pose = self.scene.robot_pose()
        objects: dict[str, dict[str, Any]] = {}
        for name in self.world.objects:
            if not self.scene.present(name):
                continue  # listed in the world file, but not in the world
            entry: dict[str, Any] = self.scene.locate(name).as_state()
            if name in self.powered:
                entry["powered"] = self.powered[name]
            if self.workspace.states.get(name):
                entry["states"] = sorted(self.workspace.states[name])
            entry["pose"] = [round(v, 4) for v in self.scene.object_position(name)]
            objects[name] = entry
        return {
            "sim_time": round(self.sim_time, 6),
            "real_time_factor": round(self.real_time_factor, 2),
            "robot": {"at": self.robot_at, "holding": self.holding, "pose": [round(pose.x, 4), round(pose.y, 4), round(pose.yaw, 4)]},
            "objects": objects,
            "places": {name: {"open": self.scene.is_open(name)} for name in self.scene.openings},
        }

    def final_state(self) -> dict[str, Any]:
        """The state in the run report's ``final_state`` form (no poses, no times; docs/run-report.md)."""
        return WorldState.from_dict(self.state()).final_state()
