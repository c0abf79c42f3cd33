"""SkillServer: serve a robot's skills, its world state and its liveliness over Zenoh.

An integrator writes one handler per skill and the server does the protocol
(docs/skill-server.md): it answers each get on ``world/skill/<skill>`` with
exactly one :class:`~decomplex_bt.contract.skills.SkillReply`, refuses what
the skill table does not allow (an unknown skill, the wrong number of
arguments, a second request while one runs) with a clear ``failure`` reply,
stops the running skill on a put on ``world/cancel`` or when the request's
``timeout_s`` passes, publishes the world state on ``world/state`` at a steady
rate and after every skill, answers gets on ``world/state``, and holds the
liveliness token ``world/alive`` while it runs.

Threads: Zenoh callbacks only put what they receive on the server's inbox.
One dispatch thread answers state queries, refusals and cancels and sends
the replies; one worker thread runs the handlers, one at a time, so a
handler may block for as long as its skill takes. A handler registered as
``instant`` (answered from memory, at once: ``check``) runs on the dispatch
thread itself, so requests of it sent together are all answered instead of
finding the robot busy.
"""

from __future__ import annotations

import json
import logging
import queue
import threading
import time
import uuid
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import zenoh

from decomplex_bt.contract.errors import DecomplexError, TransportError
from decomplex_bt.contract.keys import DEFAULT_ROBOT, RobotKeys, valid_robot_name
from decomplex_bt.contract.skills import SKILLS, Skill, SkillCancel, SkillReply, SkillTable, UnknownSkill

log = logging.getLogger(__name__)

#: the reply of every skill the server ends because it is closing
SHUTDOWN_MESSAGE = "the world is shutting down"
#: the reply of a skill stopped by a put on ``world/cancel``
CANCELLED_MESSAGE = "cancelled"
#: wall seconds a closing server gives the running handler to return after it was cancelled
SHUTDOWN_GRACE_S = 10.0

#: a skill handler: ``handler(run, *args)``; returns the outcome of a condition skill (None otherwise)
SkillHandler = Callable[..., "bool | None"]
#: where the world state comes from: a JSON object (docs/zenoh.md, ``world/state``)
StateProvider = Callable[[], Mapping[str, Any]]


class SkillFailed(DecomplexError):
    """Raised by a handler: the skill cannot start or did not work; the message says why, for a person."""


class SkillRun:
    """One skill request being served: what it asks, its deadline, whether it was cancelled, its progress.

    A handler receives it first (``handler(run, *args)``). A long skill looks
    at :attr:`cancelled` (or waits with :meth:`wait`, which returns early on a
    cancel) and stops where it is; :meth:`check_cancelled` raises
    :class:`SkillFailed` with the reason, which becomes the reply's message.
    """

    def __init__(self, server: SkillServer, row: Skill, request_id: str, args: tuple[str, ...],
                 timeout_s: float | None) -> None:
        self.row = row
        self.request_id = request_id
        self.args = args
        self.timeout_s = timeout_s
        #: the wall time (``time.monotonic()``) the request's ``timeout_s`` ends at, if it has one
        self.deadline = time.monotonic() + timeout_s if timeout_s is not None else None
        self._server = server
        self._cancel = threading.Event()
        self._reason: str | None = None
        self.started = server.clock()

    @property
    def skill(self) -> str:
        """The skill's name."""
        return self.row.name

    @property
    def params(self) -> dict[str, str]:
        """The arguments by parameter name (``{"object": "mug", "place": "kitchen_table"}``)."""
        return self.row.bind(self.args)

    @property
    def cancelled(self) -> bool:
        """True once the skill was cancelled, timed out or the server is closing."""
        return self._cancel.is_set()

    @property
    def cancel_reason(self) -> str | None:
        """Why the skill was stopped (the reply's message): ``cancelled``, ``timed out after 2 s``, ..."""
        return self._reason

    def time_left(self) -> float | None:
        """Wall seconds until the request's timeout (None without one; never below 0)."""
        return None if self.deadline is None else max(0.0, self.deadline - time.monotonic())

    def wait(self, seconds: float) -> bool:
        """Sleep up to ``seconds``, waking at once on a cancel; True when the skill was cancelled."""
        return self._cancel.wait(max(0.0, seconds))

    def check_cancelled(self) -> None:
        """Raise :class:`SkillFailed` with the reason when the skill was cancelled; a handler calls it between steps."""
        if self._cancel.is_set():
            raise SkillFailed(self._reason or CANCELLED_MESSAGE)

    def progress(self, fraction: float | None = None, message: str = "") -> None:
        """Tell anyone listening on ``world/progress`` how far the skill is (0..1) and what it does now."""
        self._server._progress(self, fraction, message)

    def stop(self, reason: str) -> None:
        """Cancel the skill with ``reason`` (the first reason stays); the server calls it on a cancel or timeout."""
        if not self._cancel.is_set():
            self._reason = reason
            self._cancel.set()


@dataclass(frozen=True)
class _Handler:
    function: SkillHandler
    instant: bool


@dataclass
class _Pending:
    """A query waiting for its one reply."""

    query: zenoh.Query
    reply_key: str
    skill: str
    request_id: str
    body: dict[str, Any]

    @classmethod
    def of(cls, query: zenoh.Query, keys: RobotKeys) -> _Pending:
        key = str(query.key_expr)
        body = _json(query.payload)
        request_id = body.get("request_id")
        concrete = not any(c in key for c in "*$")
        return cls(query, key if concrete else keys.skill("unknown"), key.rsplit("/", 1)[-1],
                   request_id if isinstance(request_id, str) else uuid.uuid4().hex, body)

    @property
    def args(self) -> list[Any]:
        args = self.body.get("args", [])
        return list(args) if isinstance(args, (list, tuple)) else [args]


class SkillServer:
    """Serve skills, world state and liveliness for one robot on an open Zenoh session; a context manager.

    ``state`` returns the world state as a JSON object (what the planner and
    ``success`` are checked against; docs/skill-server.md says what it must
    hold). ``clock`` gives the reply's ``sim_time`` (default: wall seconds
    since the server was made); a reply's ``duration_sim`` is the clock's
    advance over the skill. ``skills`` is the table requests are checked
    against (the one :data:`~decomplex_bt.contract.skills.SKILLS` by default).
    ``on_request(skill)`` is called (on the dispatch thread) as each request
    arrives, for benchmarks. ``local_only``: skill requests and skill
    cancels are taken only from this very session (Zenoh locality
    SESSION_LOCAL), so a robot served on its executor's own session is
    driven by that executor and by nobody else on the network.
    """

    def __init__(self, session: zenoh.Session, *, state: StateProvider, robot: str = DEFAULT_ROBOT,
                 state_rate_hz: float = 5.0, clock: Callable[[], float] | None = None,
                 skills: SkillTable = SKILLS, on_request: Callable[[str], None] | None = None,
                 local_only: bool = False) -> None:
        if not valid_robot_name(robot):
            raise DecomplexError(f"robot name {robot!r} cannot be part of a Zenoh key (use letters, digits, _ and -)")
        if state_rate_hz <= 0:
            raise DecomplexError(f"the state rate must be positive, got {state_rate_hz}")
        self.session = session
        self.keys = RobotKeys(robot)
        self.skills = skills
        self.state_period = 1.0 / state_rate_hz
        self._state = state
        started = time.monotonic()
        self.clock: Callable[[], float] = clock or (lambda: time.monotonic() - started)
        self._on_request = on_request
        self.skill_origin = zenoh.Locality.SESSION_LOCAL if local_only else zenoh.Locality.ANY
        self._handlers: dict[str, _Handler] = {}
        self._inbox: queue.SimpleQueue[tuple[str, Any]] = queue.SimpleQueue()
        self._jobs: queue.SimpleQueue[tuple[SkillRun, _Pending, _Handler] | None] = queue.SimpleQueue()
        self._running: tuple[SkillRun, _Pending] | None = None
        self._declared: list[Any] = []
        self._publishers: dict[str, zenoh.Publisher] = {}
        self._threads: list[threading.Thread] = []

    # ------------------------------------------------------------------ declaring skills

    def skill(self, name: str, *, instant: bool = False) -> Callable[[SkillHandler], SkillHandler]:
        """Decorator: serve skill ``name`` with the decorated ``handler(run, *args)``; see :meth:`add_skill`."""
        def register(handler: SkillHandler) -> SkillHandler:
            self.add_skill(name, handler, instant=instant)
            return handler

        return register

    def add_skill(self, name: str, handler: SkillHandler, *, instant: bool = False) -> None:
        """Serve skill ``name`` (a row of the skill table) with ``handler(run, *args)``.

        The handler returns the outcome of a condition skill (``search``,
        ``check``: True or False) and None for the others; it raises
        :class:`SkillFailed` when the skill cannot be done. ``instant``
        handlers answer from memory without waiting; they run on the server's
        own thread and never make the robot busy.
        """
        if name not in self.skills:
            raise UnknownSkill(f"the skill table has no skill {name!r} (it has: {', '.join(self.skills)}); "
                               "add its row to decomplex_bt.contract.skills before serving it")
        if name in self._handlers:
            raise DecomplexError(f"the skill {name!r} already has a handler")
        if not callable(handler):
            raise DecomplexError(f"the handler of {name!r} must be callable, got {handler!r}")
        self._handlers[name] = _Handler(handler, instant)

    @property
    def served(self) -> tuple[str, ...]:
        """The skills this server has handlers for, in registration order."""
        return tuple(self._handlers)

    @property
    def running(self) -> str | None:
        """The request id of the skill running now, if any."""
        current = self._running
        return current[0].request_id if current else None

    # ------------------------------------------------------------------ lifecycle

    def __enter__(self) -> SkillServer:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def start(self) -> None:
        """Declare the keys and start the threads (TransportError when Zenoh refuses a key)."""
        enqueue = self._inbox.put
        for name, target in (("dispatch", self._dispatch_loop), ("worker", self._worker_loop)):
            thread = threading.Thread(target=target, name=f"skills-{self.keys.robot}-{name}", daemon=True)
            thread.start()
            self._threads.append(thread)
        try:
            self._publishers = {key: self.session.declare_publisher(key)
                                for key in (self.keys.world_state, self.keys.skill_progress)}
            self._declared += [
                self.session.declare_queryable(self.keys.skill("*"), lambda q: enqueue(("skill", q)),
                                               allowed_origin=self.skill_origin),
                self.session.declare_queryable(self.keys.world_state, lambda q: enqueue(("state", q))),
                self.session.declare_subscriber(self.keys.skill_cancel, lambda s: enqueue(("cancel", s)),
                                                allowed_origin=self.skill_origin),
                self.session.liveliness().declare_token(self.keys.world_alive),
            ]
        except Exception as exc:
            self.close()
            raise TransportError(f"could not declare the robot's skill keys under {self.keys.prefix}/world: {exc}") from exc
        enqueue(("publish", None))

    def close(self) -> None:
        """Withdraw the token and the keys, end the running skill (``the world is shutting down``), stop the threads.

        Every request still waiting is answered, so no caller waits for its timeout.
        """
        for entity in reversed(self._declared):
            try:
                entity.undeclare()
            except Exception:  # the session may already be closed; nothing is left to undeclare then
                pass
        self._declared.clear()
        if self._threads:
            self._inbox.put(("stop", None))
            for thread in self._threads:
                thread.join(timeout=SHUTDOWN_GRACE_S + 5)
            self._threads.clear()
        for publisher in self._publishers.values():
            try:
                publisher.undeclare()
            except Exception:
                pass
        self._publishers.clear()

    def publish_state(self) -> None:
        """Publish the world state now (from any thread), e.g. after the robot was moved by hand."""
        self._inbox.put(("publish", None))

    # ------------------------------------------------------------------ the dispatch thread

    def _dispatch_loop(self) -> None:
        next_publish = time.monotonic() + self.state_period
        stopping_until: float | None = None
        while True:
            now = time.monotonic()
            wake = next_publish
            current = self._running
            if current is not None and current[0].deadline is not None and not current[0].cancelled:
                wake = min(wake, current[0].deadline)
            if stopping_until is not None:
                if current is None or now >= stopping_until:
                    break
                wake = min(wake, stopping_until)
            try:
                kind, payload = self._inbox.get(timeout=max(0.0, wake - now))
            except queue.Empty:
                kind, payload = "tick", None
            try:
                if kind == "stop":
                    stopping_until = time.monotonic() + SHUTDOWN_GRACE_S
                    if self._running is not None:
                        self._running[0].stop(SHUTDOWN_MESSAGE)
                elif stopping_until is not None and kind == "skill":
                    self._refuse(_Pending.of(payload, self.keys), SHUTDOWN_MESSAGE)
                else:
                    self._handle(kind, payload)
                current = self._running
                if current is not None and current[0].deadline is not None and time.monotonic() >= current[0].deadline:
                    current[0].stop(f"timed out after {current[0].timeout_s:g} s")
                if time.monotonic() >= next_publish:
                    next_publish = time.monotonic() + self.state_period
                    self._publish()
            except Exception:  # a bug must not stop the server
                log.exception("error while handling a %s message", kind)
        self._shutdown()

    def _handle(self, kind: str, payload: Any) -> None:
        if kind == "skill":
            self._request(_Pending.of(payload, self.keys))
        elif kind == "done":
            _, pending, reply = payload
            self._running = None
            # the state after the skill goes out before its reply: whoever hears the reply
            # has been sent the new state (a planner reading published states sees it)
            self._publish()
            self._send(pending, reply)
        elif kind == "cancel":
            body = _json(payload.payload)
            current = self._running
            if isinstance(body.get("request_id"), str) and current is not None \
                    and SkillCancel.from_dict(body).request_id == current[0].request_id:
                current[0].stop(CANCELLED_MESSAGE)
        elif kind == "state":
            with payload as query:  # finalizes the query once answered
                query.reply(self.keys.world_state, json.dumps(dict(self._state())))
        elif kind == "publish":
            self._publish()

    def _request(self, pending: _Pending) -> None:
        if self._on_request is not None:
            self._on_request(pending.skill)
        problem = self._problem(pending)
        if problem is not None:
            self._refuse(pending, problem)
            return
        handler = self._handlers[pending.skill]
        timeout = pending.body.get("timeout_s")
        run = SkillRun(self, self.skills[pending.skill], pending.request_id, tuple(pending.args),
                       float(timeout) if timeout is not None else None)
        if handler.instant:
            self._send(pending, self._execute(run, handler))
            return
        self._running = (run, pending)
        self._jobs.put((run, pending, handler))

    def _problem(self, pending: _Pending) -> str | None:
        """Why the request is refused without running anything; None when it may run."""
        body = pending.body
        if "error" in body:
            return str(body["error"])
        row = self.skills.get(pending.skill)
        if row is None:
            return f"unknown skill {pending.skill!r} (known: {', '.join(sorted(self._handlers))})"
        if pending.skill not in self._handlers:
            return (f"robot {self.keys.robot!r} does not serve the skill {pending.skill!r} "
                    f"(it serves: {', '.join(self._handlers) or 'nothing'})")
        problem = row.argument_problem(body.get("args", []))
        if problem is not None:
            return problem
        if self._running is not None:
            return f"busy: the robot is still running request {self._running[0].request_id}"
        timeout = body.get("timeout_s")
        if timeout is not None and (isinstance(timeout, bool) or not isinstance(timeout, (int, float)) or timeout <= 0):
            return f"timeout_s must be a positive number of seconds, got {timeout!r}"
        return None

    def _refuse(self, pending: _Pending, message: str) -> None:
        now = self.clock()
        self._send(pending, SkillReply(pending.request_id, pending.skill, pending.args, "failure", None, message, now, 0.0))

    @staticmethod
    def _send(pending: _Pending, reply: SkillReply) -> None:
        try:
            with pending.query as query:  # finalizes the query once answered
                query.reply(pending.reply_key, json.dumps(reply.to_dict()))
        except zenoh.ZError:  # the caller or the session is gone: nobody is left to tell
            pass

    def _publish(self) -> None:
        publisher = self._publishers.get(self.keys.world_state)
        if publisher is None:
            return
        try:
            publisher.put(json.dumps(dict(self._state())))
        except zenoh.ZError:  # the session was closed under us; the loop ends with the next "stop"
            pass
        except Exception as exc:  # the integrator's state function broke: say so, keep serving
            log.warning("the world state could not be published: %s: %s", type(exc).__name__, exc)

    def _progress(self, run: SkillRun, fraction: float | None, message: str) -> None:
        publisher = self._publishers.get(self.keys.skill_progress)
        if publisher is None:
            return
        body = {"request_id": run.request_id, "skill": run.skill, "args": list(run.args),
                "fraction": None if fraction is None else round(min(1.0, max(0.0, float(fraction))), 4),
                "message": message, "sim_time": round(self.clock(), 6)}
        try:
            publisher.put(json.dumps(body))
        except zenoh.ZError:
            pass

    def _shutdown(self) -> None:
        """Answer everything still waiting: the running skill and the requests in the inbox."""
        current, self._running = self._running, None
        if current is not None:  # its handler did not return within the grace
            run, pending = current
            self._send(pending, self._reply(run, False, None, SHUTDOWN_MESSAGE))
        self._jobs.put(None)
        while True:
            try:
                kind, payload = self._inbox.get_nowait()
            except queue.Empty:
                break
            if kind == "skill":
                self._refuse(_Pending.of(payload, self.keys), SHUTDOWN_MESSAGE)
            elif kind == "state":
                payload.drop()
            elif kind == "done" and payload[1] is not (current[1] if current else None):
                self._send(payload[1], payload[2])

    # ------------------------------------------------------------------ the worker thread

    def _worker_loop(self) -> None:
        while True:
            job = self._jobs.get()
            if job is None:
                return
            run, pending, handler = job
            reply = self._execute(run, handler)
            self._inbox.put(("done", (run, pending, reply)))

    def _execute(self, run: SkillRun, handler: _Handler) -> SkillReply:
        """Run one handler and make its reply (a cancel's reason wins over what the handler returned)."""
        try:
            outcome = handler.function(run, *run.args)
        except SkillFailed as exc:
            return self._reply(run, False, None, run.cancel_reason or str(exc))
        except Exception as exc:  # a bug in the handler: the caller still gets one reply
            log.exception("the handler of %s raised", run.skill)
            return self._reply(run, False, None, run.cancel_reason or f"{run.skill} failed: {exc}")
        if run.cancelled:
            return self._reply(run, False, None, run.cancel_reason or CANCELLED_MESSAGE)
        if run.row.condition and not isinstance(outcome, bool):
            return self._reply(run, False, None, f"{run.skill} is a condition skill: its handler must return "
                                                 f"True or False, it returned {outcome!r}")
        return self._reply(run, True, outcome if run.row.condition else None, "")

    def _reply(self, run: SkillRun, ok: bool, outcome: bool | None, message: str) -> SkillReply:
        now = self.clock()
        return SkillReply(run.request_id, run.skill, list(run.args), "success" if ok else "failure", outcome,
                          message, now, max(0.0, now - run.started))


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
