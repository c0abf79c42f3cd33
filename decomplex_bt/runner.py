"""One instruction from text to a finished robot run: interpret → plan → compile → execute → final state.

:func:`run_instruction` is what ``decomplex-bt run`` and the instruction
service call. It reports its progress through ``on_status`` (CONTRACT §5
states: received, planned, running, then success / failure / rejected),
records every stage to the run's :class:`EventSink` on the topics of
:class:`RobotKeys`, and returns a :class:`RunReport` whose ``to_dict()`` is
CONTRACT §4's JSON. A rejected instruction (unusable text, an argument that
cannot be grounded, a task with no plan) is a report, never an exception.

:class:`EmbeddedRobot` is the default robot of ``run``: a Zenoh peer session
on a free loopback port with the simulated world served on a second session
(in this process, or as a ``decomplex-bt world`` child process).
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import uuid
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import zenoh

from decomplex_bt.bt.compiler import compile_plan
from decomplex_bt.bt.context import DEFAULT_SKILL_TIMEOUT_S, ActionLog, SkillContext
from decomplex_bt.bt.executor import ExecutionResult, TickHook, execute
from decomplex_bt.bt.snapshot import SnapshotPublisher, tree_snapshot
from decomplex_bt.bt.xml import tree_to_xml
from decomplex_bt.contract.errors import (
    DecomplexError,
    GroundingError,
    InputError,
    PlanningError,
    TransportError,
    WorldError,
)
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.sink import EventSink, NullSink
from decomplex_bt.transport.session import SessionOptions, open_session
from decomplex_bt.transport.skill_client import ZenohSkillClient

if TYPE_CHECKING:
    from decomplex_bt.contract.interpretation import Interpretation
    from decomplex_bt.contract.plan import ExecutionPlan
    from decomplex_bt.contract.world import WorldModel

StatusHook = Callable[[str, dict[str, Any]], None]

MAX_INSTRUCTION_CHARS = 2000
EXIT_CODES = {"success": 0, "failure": 1, "rejected": 2}
_REJECTIONS = (InputError, GroundingError, PlanningError)


@dataclass
class RunReport:
    """How one instruction ended; ``to_dict()`` is CONTRACT §4's JSON plus a few extra keys."""

    status: str
    instruction: str
    id: str
    actions: list[dict[str, Any]] = field(default_factory=list)
    final_state: dict[str, Any] | None = None
    recording: str | None = None
    error: str | None = None
    failed_node: str | None = None
    interpretation: dict[str, Any] | None = None
    plan: dict[str, Any] | None = None
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def exit_code(self) -> int:
        """0 for success, 1 for failure, 2 for rejected (CONTRACT §4)."""
        return EXIT_CODES[self.status]

    def to_dict(self) -> dict[str, Any]:
        """CONTRACT §4's run JSON; ``error`` and ``failed_node`` only when not a success."""
        d: dict[str, Any] = {
            "status": self.status,
            "actions": self.actions,
            "final_state": self.final_state,
            "recording": self.recording,
        }
        if self.status != "success":
            d["error"] = self.error or "the run did not succeed"
            d["failed_node"] = self.failed_node
        d.update({"id": self.id, "instruction": self.instruction,
                  "timings": {k: round(v, 3) for k, v in self.timings.items()}})
        return d


def run_instruction(
    text: str,
    *,
    world: WorldModel,
    session: zenoh.Session,
    robot: str = "robot",
    interpreter: Any = None,
    answerer: Any = None,
    sink: EventSink | None = None,
    on_status: StatusHook | None = None,
    cancel: threading.Event | None = None,
    instruction_id: str | None = None,
    recording: str | None = None,
    skill_timeout_s: float = DEFAULT_SKILL_TIMEOUT_S,
    deadline_s: float | None = None,
    state_timeout_s: float = 5.0,
    on_tick: TickHook | None = None,
) -> RunReport:
    """Carry out ``text`` in ``world`` through the robot reachable on ``session`` and report how it went.

    ``interpreter`` defaults to ``decomplex_bt.Interpreter.load()``;
    ``answerer`` answers grounding questions (None: questions reject);
    ``recording`` is only copied into the report (the caller owns the sink);
    ``deadline_s`` bounds the whole execution (None: no bound beyond each
    skill's ``skill_timeout_s``).
    """
    limits = _Limits(skill_timeout_s, deadline_s, state_timeout_s)
    run = _Run(text, world, session, RobotKeys(robot), sink or NullSink(), on_status,
               instruction_id or uuid.uuid4().hex[:12], recording, limits)
    try:
        return run.carry_out(interpreter, answerer, cancel or threading.Event(), on_tick)
    except _REJECTIONS as exc:
        return run.end("rejected", error=str(exc))
    except DecomplexError as exc:
        return run.end("failure", error=str(exc))


@dataclass(frozen=True)
class _Limits:
    skill_timeout_s: float
    deadline_s: float | None
    state_timeout_s: float


class _Run:
    """The bookkeeping of one run: status messages, sink records, timings."""

    def __init__(self, text: str, world: WorldModel, session: zenoh.Session, keys: RobotKeys, sink: EventSink,
                 on_status: StatusHook | None, instruction_id: str, recording: str | None, limits: _Limits) -> None:
        self.report = RunReport(status="received", instruction=text if isinstance(text, str) else repr(text),
                                id=instruction_id, recording=recording)
        self.text, self.world, self.session, self.keys, self.sink = text, world, session, keys, sink
        self.on_status = on_status
        self.limits = limits

    def carry_out(self, interpreter: Any, answerer: Any, cancel: threading.Event,
                  on_tick: TickHook | None) -> RunReport:
        keys, sink, report, limits = self.keys, self.sink, self.report, self.limits
        sink.record(keys.instruction, {"id": report.id, "text": report.instruction})
        self.status("received", {"text": report.instruction})
        text = check_text(self.text)

        if interpreter is None:
            t0 = time.perf_counter()
            interpreter = load_interpreter()
            report.timings["load_ms"] = (time.perf_counter() - t0) * 1000
        t0 = time.perf_counter()
        interpretation = interpret(text, interpreter)
        report.timings["interpret_ms"] = (time.perf_counter() - t0) * 1000
        report.interpretation = interpretation.to_dict()
        sink.record(keys.interpretation, report.interpretation)
        sink.record(keys.graph, {"instruction": text, "graph": interpretation.graph.to_list()})
        self.log(f"interpreted {len(interpretation.tasks)} task(s)")
        if not interpretation.tasks:
            raise InputError(f"I found nothing to do in {_quote(text)}: say what the robot should do "
                             "(go, bring, take, put, find, check, switch, open or close something)")

        state = fetch_world_state(self.session, keys, timeout_s=limits.state_timeout_s)
        sink.record(keys.world_state, state)
        t0 = time.perf_counter()
        plan = plan_for(interpretation, self.world, answerer=answerer, state=without_poses(state))
        report.timings["plan_ms"] = (time.perf_counter() - t0) * 1000
        report.plan = plan.to_dict()
        sink.record(keys.plan, report.plan)
        self.status("planned", {"plan": report.plan})
        self.log(f"planned {sum(len(n.plan.actions) for n in plan.walk())} action(s)")

        t0 = time.perf_counter()
        tree = compile_plan(plan, world=self.world)
        report.timings["compile_ms"] = (time.perf_counter() - t0) * 1000
        sink.record(keys.bt_tree, {"nodes": tree_snapshot(tree.root)["nodes"], "xml": tree_to_xml(tree.root)})

        if cancel.is_set():
            return self.end("failure", error="cancelled before it started")
        context = SkillContext(ZenohSkillClient(self.session, keys), sink, skill_timeout_s=limits.skill_timeout_s)
        tracker = _NodeTracker(self, context.log, on_tick)
        self.status("running", {"node": None, "plan": report.plan})
        with _StateSamples(self.session, keys, sink) as samples:
            def tick(tree_: Any, ticks: int) -> None:
                samples.drain()
                tracker(tree_, ticks)

            publisher = SnapshotPublisher(keys, session=self.session, sink=sink, extra={"id": report.id})
            result = execute(tree, context, publisher=publisher,
                             deadline_s=limits.deadline_s, cancel=cancel, on_tick=tick)
        report.timings["execute_s"] = result.wall_s
        report.actions = result.actions
        return self.finish(result)

    def finish(self, result: ExecutionResult) -> RunReport:
        try:
            state = fetch_world_state(self.session, self.keys, timeout_s=self.limits.state_timeout_s)
            self.sink.record(self.keys.world_state, state)
            self.report.final_state = without_poses(state)
        except TransportError as exc:
            # The world may be what failed; the tree's outcome is still the answer.
            self.log(f"no final world state: {exc}", level=3)
            if result.ok:
                return self.end("failure", error=str(exc))
        if result.ok:
            return self.end("success")
        self.report.failed_node = result.failed_node
        where = f"{result.failed_node}: " if result.failed_node else ""
        return self.end("failure", error=where + result.message)

    def end(self, status: str, *, error: str | None = None) -> RunReport:
        report = self.report
        report.status, report.error = status, error
        payload: dict[str, Any] = {"final_state": report.final_state, "actions": report.actions}
        if error is not None:
            payload["error"] = error
            self.log(f"{status}: {error}", level=3 if status == "rejected" else 4)
        else:
            self.log(status)
        self.status(status, payload)
        return report

    def status(self, state: str, payload: dict[str, Any]) -> None:
        message = {"id": self.report.id, "state": state, **payload}
        self.sink.record(self.keys.status(self.report.id), message)
        if self.on_status is not None:
            self.on_status(state, message)

    def log(self, message: str, *, level: int = 2) -> None:
        """A foxglove.Log-shaped line on ``keys.log`` (level 2 info, 3 warning, 4 error)."""
        now = time.time_ns()
        caller = sys._getframe(1)
        self.sink.record(self.keys.log, {
            "timestamp": {"sec": now // 1_000_000_000, "nsec": now % 1_000_000_000},
            "level": level, "message": message, "name": "decomplex_bt.runner",
            "file": Path(caller.f_code.co_filename).name, "line": caller.f_lineno,
        })


class _NodeTracker:
    """Reports ``running`` for every action the tree starts, in order (even one that ended within its tick)."""

    def __init__(self, run: _Run, log: ActionLog, on_tick: TickHook | None) -> None:
        self.run, self.log, self.on_tick = run, log, on_tick
        self.reported = 0

    def __call__(self, tree: Any, ticks: int) -> None:
        records = self.log.records()
        for record in records[self.reported:]:
            self.run.status("running", {"node": record.node, "action": {"action": record.action,
                                                                       "args": list(record.args)}})
        self.reported = len(records)
        if self.on_tick is not None:
            self.on_tick(tree, ticks)


class _StateSamples:
    """Records the world's published state samples to the sink (queued on Zenoh's thread, drained per tick)."""

    def __init__(self, session: zenoh.Session, keys: RobotKeys, sink: EventSink) -> None:
        self.session, self.keys, self.sink = session, keys, sink
        self.queue: deque[bytes] = deque(maxlen=1000)
        self.subscriber: Any = None

    def __enter__(self) -> _StateSamples:
        if not isinstance(self.sink, NullSink):
            self.subscriber = self.session.declare_subscriber(
                self.keys.world_state, lambda sample: self.queue.append(sample.payload.to_bytes()))
        return self

    def drain(self) -> None:
        """Record the samples received since the last call (on the caller's thread)."""
        while self.queue:
            try:
                self.sink.record(self.keys.world_state, json.loads(self.queue.popleft()))
            except ValueError:
                continue

    def __exit__(self, *exc: object) -> None:
        if self.subscriber is not None:
            self.subscriber.undeclare()
        self.drain()


def _quote(text: str, limit: int = 80) -> str:
    """The instruction in quotes, shortened for a one-line message."""
    text = " ".join(text.split())
    return f'"{text if len(text) <= limit else text[:limit - 3] + "..."}"'


def check_text(text: Any) -> str:
    """``text`` if it is a usable instruction; InputError saying what is wrong otherwise."""
    if not isinstance(text, str):
        raise InputError(f"the instruction must be text, not {type(text).__name__}")
    if not text.strip():
        raise InputError("the instruction is empty: say what the robot should do")
    if len(text) > MAX_INSTRUCTION_CHARS:
        raise InputError(f"the instruction is {len(text)} characters long; the limit is {MAX_INSTRUCTION_CHARS}")
    return text


def load_interpreter() -> Any:
    """The shipped Interpreter (spaCy and the trained CRFs; about a second)."""
    from decomplex_bt import Interpreter

    return Interpreter.load()


def interpret(text: str, interpreter: Any = None) -> Interpretation:
    """The Interpretation of ``text`` (``interpreter`` defaults to the shipped models)."""
    return (interpreter or load_interpreter()).interpret(check_text(text))


def plan_for(interpretation: Interpretation, world: WorldModel, *, answerer: Any = None,
             state: dict[str, Any] | None = None) -> ExecutionPlan:
    """The ExecutionPlan of an interpretation in ``world`` (from ``state``, else the world file's)."""
    from decomplex_bt.planning.planner import plan_interpretation

    return plan_interpretation(interpretation, world, answerer=answerer, state=state)


def fetch_world_state(session: zenoh.Session, keys: RobotKeys, *, timeout_s: float = 5.0) -> dict[str, Any]:
    """The world's current state (a get on ``world/state``); TransportError when no world answers in time."""
    try:
        replies = session.get(keys.world_state, timeout=timeout_s)
        for reply in replies:
            if reply.ok is not None:
                state = json.loads(reply.ok.payload.to_bytes())
                if isinstance(state, dict):
                    return state
    except ValueError as exc:
        raise TransportError(f"the world's state on {keys.world_state} is not JSON ({exc})") from exc
    except zenoh.ZError as exc:
        raise TransportError(f"could not ask the world for its state: {exc}") from exc
    raise TransportError(f"no world answered on {keys.world_state} within {timeout_s:.1f} s; "
                         "is `decomplex-bt world` running for this robot?")


def wait_for_world(session: zenoh.Session, keys: RobotKeys, *, timeout_s: float = 15.0,
                   alive: Callable[[], bool] | None = None) -> dict[str, Any]:
    """Ask for the world's state until it answers; TransportError after ``timeout_s``.

    ``alive`` (e.g. "the world process has not exited") ends the wait early when it turns False.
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
            time.sleep(0.05)


def without_poses(state: dict[str, Any]) -> dict[str, Any]:
    """The world state in CONTRACT §4 ``final_state`` form (robot, objects, places; no poses, no times)."""
    robot = state.get("robot", {})
    return {
        "robot": {"at": robot.get("at"), "holding": robot.get("holding")},
        "objects": {name: {k: v for k, v in entry.items() if k != "pose"}
                    for name, entry in state.get("objects", {}).items()},
        "places": {name: dict(entry) for name, entry in state.get("places", {}).items()},
    }


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nothing listens on right now."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


#: WorldServer keyword → the ``decomplex-bt world`` flag that sets it in a child process
_WORLD_FLAGS = {"pace": "--pace", "speed": "--speed", "state_rate_hz": "--state-rate"}


class EmbeddedRobot:
    """The robot of a stand-alone run: an executor session and the simulated world, on loopback.

    The executor's peer session listens on a free 127.0.0.1 port; the world
    (a :class:`~decomplex_bt.world.server.WorldServer` on its own session in
    this process, or with ``world_process=True`` a ``decomplex-bt world``
    child process) connects to it. Entering waits (bounded) until the world
    answers; leaving stops the world and closes both sessions.
    """

    def __init__(self, world: WorldModel, *, robot: str = "robot", world_process: bool = False,
                 ready_timeout_s: float = 20.0, server_options: dict[str, Any] | None = None) -> None:
        self.world = world
        self.keys = RobotKeys(robot)
        self.world_process = world_process
        self.ready_timeout_s = ready_timeout_s
        self.server_options = server_options or {}
        self.port = free_port()
        self.endpoint = f"tcp/127.0.0.1:{self.port}"
        self.session: zenoh.Session = None  # type: ignore[assignment]
        self.process: subprocess.Popen[bytes] | None = None
        self._stderr: Any = None
        self._contexts: list[Any] = []

    def __enter__(self) -> EmbeddedRobot:
        try:
            self.session = self._enter(open_session(SessionOptions(listen=[self.endpoint])))
            if self.world_process:
                self.process = self._spawn_world()
            else:
                from decomplex_bt.world.server import WorldServer

                world_session = self._enter(open_session(SessionOptions(connect=[self.endpoint])))
                self._enter(WorldServer(world_session, self.world, robot=self.keys.robot, **self.server_options))
            process = self.process
            wait_for_world(self.session, self.keys, timeout_s=self.ready_timeout_s,
                           alive=(lambda: process.poll() is None) if process is not None else None)
        except TransportError as exc:
            detail = self._world_stderr()
            self.__exit__(None, None, None)
            raise TransportError(f"{exc}{': ' + detail if detail else ''}") from exc
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self

    def _enter(self, context: Any) -> Any:
        value = context.__enter__()
        self._contexts.append(context)
        return value

    def _spawn_world(self) -> subprocess.Popen[bytes]:
        if self.world.source is None:
            raise WorldError("a world child process needs a world loaded from a file")
        command = [sys.executable, "-m", "decomplex_bt", "world", "--world", str(self.world.source),
                   "--robot", self.keys.robot, "--connect", self.endpoint]
        for option, value in self.server_options.items():
            if option not in _WORLD_FLAGS:
                raise WorldError(f"the world process has no option {option!r} (known: {', '.join(_WORLD_FLAGS)})")
            if value is not None:
                command += [_WORLD_FLAGS[option], str(value)]
        self._stderr = tempfile.TemporaryFile()
        try:
            return subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                    stderr=self._stderr, env={**os.environ, "PYTHONUNBUFFERED": "1"})
        except OSError as exc:
            raise WorldError(f"could not start the world process: {exc}") from exc

    def _world_stderr(self) -> str:
        """The last line the world child process wrote to stderr (why it did not come up)."""
        if self._stderr is None:
            return ""
        self._stderr.seek(0)
        lines = self._stderr.read().decode("utf-8", "replace").strip().splitlines()
        return f"the world process said: {lines[-1]}" if lines else ""

    def kill_world(self) -> None:
        """SIGKILL the world child process (fault injection for tests and drills)."""
        if self.process is not None and self.process.poll() is None:
            self.process.send_signal(signal.SIGKILL)
            self.process.wait(timeout=10)

    def __exit__(self, *exc: object) -> None:
        if self.process is not None:
            if self.process.poll() is None:
                self.process.terminate()
                try:
                    self.process.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    self.process.kill()
                    self.process.wait(timeout=10)
        if self._stderr is not None:
            self._stderr.close()
            self._stderr = None
        while self._contexts:
            self._contexts.pop().__exit__(None, None, None)
