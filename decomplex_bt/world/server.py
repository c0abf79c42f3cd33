"""WorldServer: a WorldSimulation served over Zenoh with the skill protocol.

One thread of the server's own runs the simulation; every Zenoh callback
only puts what it received on that thread's inbox (Zenoh and PyBullet are
never called from a Zenoh callback). The thread answers skill
requests when the skill ends (the ``zenoh.Query`` is kept until then),
answers a second request while one runs with a ``failure`` "busy" reply,
stops the running skill on a cancel, publishes the world state at a steady
wall-clock rate and after each skill, and serves the state on a queryable.
A liveliness token on ``world/alive`` says the world is up.

Keys (:class:`~decomplex_bt.contract.keys.RobotKeys`): ``world/skill/<skill>``
(get, payload :class:`~decomplex_bt.contract.skills.SkillRequest`, one
:class:`~decomplex_bt.contract.skills.SkillReply`), ``world/cancel`` (put
:class:`~decomplex_bt.contract.skills.SkillCancel`), ``world/state`` (put by the
world, and queryable), ``world/alive`` (liveliness); docs/skills.md and
docs/zenoh.md describe the payloads.
"""

from __future__ import annotations

import json
import queue
import threading
import time
import uuid
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import zenoh

from decomplex_bt.contract.errors import DecomplexError, WorldError
from decomplex_bt.contract.keys import DEFAULT_ROBOT, RobotKeys
from decomplex_bt.contract.limits import WORLD_START_TIMEOUT_S
from decomplex_bt.contract.skills import SkillCancel, SkillReply
from decomplex_bt.contract.world import WorldModel
from decomplex_bt.world.simulation import WorldSimulation
from decomplex_bt.world.skills import SIMULATIONS, SkillFunction

START_TIMEOUT_S = WORLD_START_TIMEOUT_S
SHUTDOWN_MESSAGE = "the world is shutting down"


@dataclass
class _Pending:
    """A skill request being served: its query, where to reply, and an optional wall-clock deadline."""

    query: zenoh.Query
    reply_key: str
    request_id: str
    skill: str
    args: Any  # as sent: the skill rejects anything but a list of names
    deadline: float | None = None
    timeout_s: float | None = None

    @classmethod
    def of(cls, query: zenoh.Query, body: dict[str, Any], keys: RobotKeys) -> _Pending:
        key = str(query.key_expr)
        skill = key.rsplit("/", 1)[-1]
        concrete = not any(c in key for c in "*$")
        request_id = body.get("request_id")
        args = body.get("args", [])
        return cls(query, key if concrete else keys.skill("unknown"),
                   request_id if isinstance(request_id, str) else uuid.uuid4().hex, skill, args)

    def failure(self, message: str, sim_time: float) -> SkillReply:
        """A failure reply to this request that took no simulated time."""
        args = self.args if isinstance(self.args, list) else [self.args]
        return SkillReply(self.request_id, self.skill, args, "failure", None, message, sim_time, 0.0)


class WorldServer:
    """Serve a world's skills, state and liveliness on a Zenoh session; a context manager.

    ``speed``, ``time_step`` and ``simulations`` (the skill functions, by
    default every registered one) are passed to the :class:`WorldSimulation`.
    ``pace`` caps simulated seconds per wall second while a skill runs (10
    means ten times real time); None runs the simulation as fast as it can.
    ``local_only``: the skill queryable and the skill cancel subscriber take
    only queries and samples from this very session (Zenoh locality
    SESSION_LOCAL): an embedded world, on the robot's own session, is then
    driven by its executor and by nobody else on the network.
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
        self.skill_origin = zenoh.Locality.SESSION_LOCAL if local_only else zenoh.Locality.ANY
        self._anchor = (0.0, 0.0)  # (wall, sim) time when the running skill started, for pacing
        self.session = session
        self.world = world
        self.keys = RobotKeys(robot)
        self.state_period = 1.0 / state_rate_hz
        self._sim_options = {"speed": speed, "time_step": time_step}
        self._simulations = simulations
        self._inbox: queue.SimpleQueue[tuple[str, Any]] = queue.SimpleQueue()
        self._ready = threading.Event()
        self._startup_error: BaseException | None = None
        self._thread: threading.Thread | None = None
        self._declared: list[Any] = []
        self._publisher: zenoh.Publisher | None = None
        self._pending: dict[str, _Pending] = {}
        self.sim: WorldSimulation | None = None

    # ------------------------------------------------------------------ lifecycle

    def __enter__(self) -> WorldServer:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def start(self) -> None:
        """Build the simulation on the server thread, then declare the Zenoh side."""
        self._thread = threading.Thread(target=self._run, name=f"world-{self.keys.robot}", daemon=True)
        self._thread.start()
        if not self._ready.wait(self.start_timeout_s) or self._startup_error is not None:
            self._stop_thread()
            if self._startup_error is not None:
                raise WorldError(f"the simulation of world {self.world.name!r} did not start: {self._startup_error}")
            size = len(self.world.objects) + len(self.world.places)
            raise WorldError(f"the simulation of world {self.world.name!r} did not start: the world has {size:,} "
                             f"objects and places, and the scene took longer than {self.start_timeout_s:g} s to "
                             "build; raise --world-timeout or use a smaller world")
        try:
            self._publisher = self.session.declare_publisher(self.keys.world_state)
            enqueue = self._inbox.put
            self._declared.append(self.session.declare_queryable(self.keys.skill("*"), lambda q: enqueue(("skill", q)),
                                                                 allowed_origin=self.skill_origin))
            self._declared.append(self.session.declare_queryable(self.keys.world_state, lambda q: enqueue(("state", q))))
            self._declared.append(self.session.declare_subscriber(self.keys.skill_cancel, lambda s: enqueue(("cancel", s)),
                                                                  allowed_origin=self.skill_origin))
            self._declared.append(self.session.liveliness().declare_token(self.keys.world_alive))
        except Exception as exc:
            self.close()
            raise WorldError(f"could not declare the world's Zenoh keys under {self.keys.prefix}: {exc}") from exc
        self._inbox.put(("publish", None))

    def close(self) -> None:
        """Undeclare everything (token first, publisher last), stop the thread and close PyBullet."""
        for entity in reversed(self._declared):
            try:
                entity.undeclare()
            except Exception:  # the session may already be closed; nothing is left to undeclare then
                pass
        self._declared.clear()
        self._stop_thread()
        if self._publisher is not None:
            try:
                self._publisher.undeclare()
            except Exception:
                pass
            self._publisher = None

    def _stop_thread(self) -> None:
        if self._thread is not None:
            self._inbox.put(("stop", None))
            self._thread.join(timeout=10)
            self._thread = None

    # ------------------------------------------------------------------ the simulation thread

    def _run(self) -> None:
        try:
            self.sim = WorldSimulation(self.world, **self._sim_options, simulations=self._simulations)
        except BaseException as exc:
            self._startup_error = exc
            self._ready.set()
            return
        self._ready.set()
        try:
            self._loop(self.sim)
        finally:
            self._shutdown(self.sim)
            self.sim.close()

    def _loop(self, sim: WorldSimulation) -> None:
        next_publish = time.monotonic() + self.state_period
        while True:
            now = time.monotonic()
            wait = max(0.0, next_publish - now)
            if sim.busy:
                wait = min(wait, self._step_due(sim) - now)
            try:
                item = self._inbox.get(timeout=wait) if wait > 0 else self._inbox.get_nowait()
                while True:
                    kind, payload = item
                    if kind == "stop":
                        return
                    self._handle(sim, kind, payload)
                    item = self._inbox.get_nowait()
            except queue.Empty:
                pass
            if sim.busy and time.monotonic() >= self._step_due(sim):
                self._expire(sim)
                reply = sim.step()
                if reply is not None:
                    self._answer(reply)
                    if reply.duration_sim > 0:  # a check or a refused request changes nothing
                        self._publish(sim)
            if time.monotonic() >= next_publish:
                self._publish(sim)
                next_publish = time.monotonic() + self.state_period

    def _step_due(self, sim: WorldSimulation) -> float:
        """Wall time (monotonic) when the next step may run: at once, or later when paced."""
        if self.pace is None:
            return 0.0
        wall, simulated = self._anchor
        return wall + (sim.sim_time - simulated) / self.pace

    def _handle(self, sim: WorldSimulation, kind: str, payload: Any) -> None:
        if kind == "skill":
            self._request(sim, payload)
        elif kind == "cancel":
            body = _json(payload.payload)
            if isinstance(body.get("request_id"), str):
                sim.cancel(SkillCancel.from_dict(body).request_id)
        elif kind == "state":
            with payload:  # finalizes the query once answered
                payload.reply(self.keys.world_state, json.dumps(sim.state()))
        elif kind == "publish":
            self._publish(sim)

    def _request(self, sim: WorldSimulation, query: zenoh.Query) -> None:
        body = _json(query.payload)
        request = _Pending.of(query, body, self.keys)
        timeout_s = body.get("timeout_s")
        if "error" in body:
            message = body["error"]
        elif sim.busy:
            running = sim.running_request
            message = f"busy: the robot is still running request {running}" if running else "busy"
        elif timeout_s is not None and (isinstance(timeout_s, bool) or not isinstance(timeout_s, (int, float)) or timeout_s <= 0):
            message = f"timeout_s must be a positive number of seconds, got {timeout_s!r}"
        else:
            if timeout_s:
                request.timeout_s, request.deadline = float(timeout_s), time.monotonic() + float(timeout_s)
            self._pending[request.request_id] = request
            self._anchor = (time.monotonic(), sim.sim_time)
            try:
                sim.start_skill(request.request_id, request.skill, request.args)
                if sim.running_request is None:  # refused or answered at once (check): reply before the next request
                    self._answer(sim.step())  # type: ignore[arg-type]
                return
            except DecomplexError as exc:  # e.g. a world too odd to lay out a route in
                self._pending.pop(request.request_id, None)
                message = f"{request.skill} could not start: {exc}"
        self._send(request, request.failure(message, sim.sim_time))

    def _expire(self, sim: WorldSimulation) -> None:
        running = sim.running_request
        pending = self._pending.get(running) if running else None
        if pending is not None and pending.deadline is not None and time.monotonic() > pending.deadline:
            sim.cancel(running, reason=f"timed out after {pending.timeout_s:g} s")

    def _answer(self, reply: SkillReply) -> None:
        pending = self._pending.pop(reply.request_id, None)
        if pending is not None:
            self._send(pending, reply)

    @staticmethod
    def _send(pending: _Pending, reply: SkillReply) -> None:
        try:
            with pending.query as query:  # finalizes the query once answered
                query.reply(pending.reply_key, json.dumps(reply.to_dict()))
        except zenoh.ZError:  # the caller or the session is gone: nobody is left to tell
            pass

    def _publish(self, sim: WorldSimulation) -> None:
        if self._publisher is not None:
            try:
                self._publisher.put(json.dumps(sim.state()))
            except zenoh.ZError:  # the session was closed under us; the loop ends with the next "stop"
                pass

    def _shutdown(self, sim: WorldSimulation) -> None:
        """Answer everything still waiting, so no caller waits for its timeout."""
        sim.cancel(reason=SHUTDOWN_MESSAGE)
        reply = sim.step()
        if reply is not None:
            self._answer(reply)
        while True:
            try:
                kind, payload = self._inbox.get_nowait()
            except queue.Empty:
                break
            if kind == "skill":
                request = _Pending.of(payload, _json(payload.payload), self.keys)
                self._send(request, request.failure(SHUTDOWN_MESSAGE, sim.sim_time))
            elif kind == "state":
                payload.drop()
        for pending in self._pending.values():
            pending.query.drop()
        self._pending.clear()


def _json(payload: zenoh.ZBytes | None) -> dict[str, Any]:
    """A request payload as a dict; ``{"error": ...}`` when it is not a JSON object."""
    if payload is None:
        return {}
    try:
        data = json.loads(payload.to_bytes())
    except (ValueError, UnicodeDecodeError) as exc:
        return {"error": f"the request is not JSON: {exc}"}
    if not isinstance(data, dict):
        return {"error": f"the request must be a JSON object, got {type(data).__name__}"}
    return data
