"""ExecutorService: the long-running robot side that takes instructions over Zenoh.

Instructions arrive on ``instruction`` and are answered on ``status/<id>``
(received → planned → running → success / failure / rejected). They run one
at a time in arrival order; none is dropped: each ends in exactly one terminal
status, also when the run itself breaks, and one that finds
:data:`MAX_QUEUED_INSTRUCTIONS` waiting is rejected at once (as is an
interpret query that finds :data:`MAX_PENDING_QUERIES` waiting), so memory
stays bounded under any traffic.
Each instruction runs through the one :class:`~decomplex_bt.app.pipeline.Pipeline`,
recorded as ``run`` records. The ``interpret`` queryable answers with the
Interpretation JSON, under the same input limits as every other entry point.
Questions go out on ``question/<id>`` and their answers come back on
``answer/<id>`` (:mod:`.answerer`). A liveliness token on ``alive`` tells
clients a robot is there, and ``service/state`` what it is doing (idle or
running, how many queued: docs/fleet.md). The messages are described in docs/zenoh.md.

Zenoh callbacks only put what they receive on a Python queue (a callback
that blocks holds up Zenoh's own threads); everything else happens on the
service's own threads. Two take instructions, cancels and status queries off
that queue, one at a time and in arrival order; the one that accepts an
instruction while nothing runs carries it out itself, at once (no hand-over
to another thread on its way to the first skill request), while the other
takes the queue meanwhile and queues what comes. One answers interpret
queries (so a long one holds up nothing else), and one puts the statuses, in
order (so no put holds up an instruction on its way to the robot). Messages go out with blocking
congestion control, so a burst is never thinned out by dropped samples.
The world's presence is followed through its liveliness token, not asked for
before each instruction.
"""

from __future__ import annotations

import collections
import json
import logging
import queue
import threading
import time
from collections.abc import Callable
from contextlib import AbstractContextManager
from dataclasses import dataclass, field
from typing import Any, Protocol

import zenoh

from decomplex_bt.contract.errors import DecomplexError, RecordingError, TransportError
from decomplex_bt.contract.fleet import ServiceState
from decomplex_bt.contract.interpretation import Interpretation
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.limits import check_payload_size
from decomplex_bt.contract.messages import (
    BadRequest,
    CancelRequest,
    InstructionRequest,
    parse_cancel_payload,
    parse_instruction_payload,
    rejection_id,
)
from decomplex_bt.contract.sink import EventSink, NullSink
from decomplex_bt.contract.status import FAILURE, REJECTED, SUCCESS, Status, is_terminal
from decomplex_bt.contract.world import WorldModel
from decomplex_bt.contract.world_state import WorldState
from decomplex_bt.service.answerer import DEFAULT_QUESTION_TIMEOUT_S, AnswerRouter, ZenohAnswerer
from decomplex_bt.transport.session import put_reliably
from decomplex_bt.transport.world_client import LatestWorldState, wait_for_world

log = logging.getLogger(__name__)

#: a cancel for an id not (yet) seen is kept this long, for an instruction it overtook on the way
EARLY_CANCEL_TTL_S = 30.0
EARLY_CANCELS_KEPT = 1024


#: how many instructions' latest statuses the ``status/<id>`` queryable remembers
LATEST_STATUSES_KEPT = 4096

#: instructions waiting in the queue at most; one more is rejected at once ("the queue is full")
MAX_QUEUED_INSTRUCTIONS = 2000

#: interpret queries waiting at most; one more is answered at once with an error ("busy")
MAX_PENDING_QUERIES = 64


#: a state the world published at most this long ago is planned from without asking the world again
#: (it publishes 5 times a second by default, and after each skill)
FRESH_STATE_S = 1.0

#: wall seconds one instruction may execute at the service before it fails (``serve --run-timeout``)
DEFAULT_RUN_TIMEOUT_S = 600.0


@dataclass
class ServiceOptions:
    """How long the service waits: for the person's answer, and for a missing world.

    Everything else (models, planning, timeouts, recordings, the robot's name)
    is the configuration of the pipeline the service is given. Every default
    works on one machine; the service reads its options per instruction, so a
    change takes effect with the next one.
    """

    question_timeout_s: float = DEFAULT_QUESTION_TIMEOUT_S  # wall seconds to wait for the person's answer
    world_wait_s: float = 10.0  # wall seconds to wait for a missing world before rejecting an instruction


class _Recording(Protocol):
    """Where one run is recorded (what the pipeline's ``recording()`` yields)."""

    @property
    def sink(self) -> EventSink: ...

    @property
    def name(self) -> str | None: ...


class InstructionPipeline(Protocol):
    """What the service needs of the pipeline that carries out its instructions.

    :class:`decomplex_bt.app.pipeline.Pipeline` is the one ``serve`` gives it;
    the service itself sits beside the application layer and does not build one.
    """

    @property
    def keys(self) -> RobotKeys: ...

    @property
    def interpreter(self) -> Any: ...

    def interpret(self, text: object, world: WorldModel | None = None) -> Interpretation: ...

    def recording(self, world: str, instruction_id: str) -> AbstractContextManager[_Recording]: ...

    def scene_sink(self, sink: EventSink, world: WorldModel) -> EventSink: ...

    def run(self, text: object, *, world: WorldModel, session: zenoh.Session, answerer: Any,
            sink: EventSink | None, recording: str | None, on_status: Callable[[Status], None] | None,
            cancel: threading.Event | None, instruction_id: str | None, received: Status | None,
            scene: bool, world_state: WorldState | None, on_tick: Callable[[Any, int], None] | None) -> Any: ...


@dataclass
class _Job:
    request: InstructionRequest
    received: Status | None = None  # the status it was received with (queue position and all)
    cancel: threading.Event = field(default_factory=threading.Event)
    finished: bool = False  # its terminal status has been published
    held: tuple[str, str, Status] | None = None  # its received status, not yet put (see _publish's ``hold``)


class ExecutorService:
    """Serve instructions for one robot on an open Zenoh session (a context manager).

    Each instruction is carried out by ``pipeline.run`` and recorded through
    ``pipeline.recording`` (a :class:`~decomplex_bt.app.pipeline.Pipeline`),
    as ``decomplex-bt run`` does; the statuses it publishes are the ones the
    recording holds. The robot is the pipeline's (``pipeline.keys``).
    ``on_status`` is called with every status the service publishes, after it went out.
    """

    def __init__(self, session: zenoh.Session, world: WorldModel, pipeline: InstructionPipeline, *,
                 options: ServiceOptions | None = None, on_status: Callable[[Status], None] | None = None) -> None:
        self.session = session
        self.on_status = on_status  # called with every status the service publishes (serve logs each one)
        self.world = world
        self.pipeline = pipeline
        self.options = options or ServiceOptions()
        self.keys = pipeline.keys
        self._inbox: queue.Queue[tuple[str, Any]] = queue.Queue()
        # Interpret queries wait apart: a long one must not hold up instructions and cancels.
        self._queries: queue.Queue[zenoh.Query] = queue.Queue(maxsize=MAX_PENDING_QUERIES)
        self._jobs: collections.deque[_Job] = collections.deque()
        self._jobs_ready = threading.Condition()  # guards _jobs, _active and _running
        self._dispatching = threading.Lock()  # held by the one thread that takes the inbox now (see _serve_loop)
        self._active: dict[str, _Job] = {}  # queued or running, by id
        self._early_cancels: collections.OrderedDict[str, float] = collections.OrderedDict()  # dispatch thread only
        self._running: _Job | None = None
        # The latest status of recent instructions, for clients that ask rather than listen
        # (a subscription declared just before an instruction may miss its first statuses).
        self._latest: collections.OrderedDict[str, str] = collections.OrderedDict()
        self._latest_lock = threading.Lock()
        self._stop = threading.Event()
        self._world_alive = threading.Event()  # the world's liveliness token is there
        self._world_state: LatestWorldState | None = None  # what the world last published
        self._router = AnswerRouter()
        self._declared: list[Any] = []
        self._threads: list[threading.Thread] = []
        # Statuses go out on a thread of their own, in order: a put can wait for the GIL for
        # milliseconds, which the instruction's way to its first skill request must not.
        self._outbox: queue.SimpleQueue[tuple[str, str] | None] = queue.SimpleQueue()
        self._sender: threading.Thread | None = None
        self.completed = 0

    # -- lifecycle -----------------------------------------------------------------

    def __enter__(self) -> ExecutorService:
        _ = self.pipeline.interpreter  # loaded before the first instruction arrives, not while it waits
        s = self.session
        # parsed on the dispatch thread as it comes while idle, so the next instruction finds it ready
        self._world_state = LatestWorldState(s, self.keys, on_sample=lambda: self._inbox.put(("world_state", None)))
        self._declared = [
            s.declare_subscriber(self.keys.instruction, lambda smp: self._inbox.put(("instruction", smp.payload.to_bytes()))),
            s.declare_subscriber(self.keys.cancel, lambda smp: self._inbox.put(("cancel", smp.payload.to_bytes()))),
            s.declare_subscriber(self.keys.answer("*"), self._router.on_sample),
            s.declare_queryable(self.keys.interpret, self._on_interpret_query),
            s.declare_queryable(self.keys.status("*"), lambda q: self._inbox.put(("status", q))),
            s.declare_queryable(self.keys.service_state, lambda q: self._inbox.put(("service_state", q))),
            s.liveliness().declare_token(self.keys.alive),
            # the world's presence, followed rather than asked for before every instruction
            s.liveliness().declare_subscriber(self.keys.world_alive, self._on_world_liveliness, history=True),
        ]
        self._sender = threading.Thread(target=self._send_loop, name="decomplex-service-send", daemon=True)
        self._sender.start()
        for name, target in (("serve-1", self._serve_loop), ("serve-2", self._serve_loop),
                             ("interpret", self._interpret_loop)):
            thread = threading.Thread(target=target, name=f"decomplex-service-{name}", daemon=True)
            thread.start()
            self._threads.append(thread)
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        """Stop: every queued and running instruction ends with ``failure: service stopped``, then undeclare.

        The running one is cancelled (its tree stops, an open question stops
        waiting) and ends once its recording is closed; the queued ones, and
        instructions that arrived but were not yet taken in, end at once. All
        of this goes out before the liveliness token is withdrawn.
        """
        self._stop.set()
        with self._jobs_ready:
            if self._running is not None:
                self._running.cancel.set()
        for thread in self._threads:
            thread.join(timeout=30)
        while not self._queries.empty():  # unanswered interpret queries end now, not at garbage collection
            self._queries.get_nowait().drop()
        # Whatever is still queued, or still in the inbox, ends here, with a status, not in silence.
        while True:
            try:
                kind, item = self._inbox.get_nowait()
            except queue.Empty:
                break
            if kind == "instruction":
                self._on_instruction(parse_instruction_payload(item))
            elif kind == "status":
                self._on_status_query(item)
            elif kind in ("service_state", "busy"):
                item.drop()
        while self._jobs:
            job = self._jobs.popleft()
            self._publish(_stopped(job.request.id), job=job)
        if self._sender is not None:  # every status is out before the token goes
            self._outbox.put(None)
            self._sender.join(timeout=30)
            self._sender = None
        for declared in reversed(self._declared):
            try:
                declared.undeclare()
            except Exception:  # already gone with the session
                pass
        self._declared = []
        if self._world_state is not None:
            self._world_state.close()

    def wait_idle(self, timeout: float = 30.0) -> bool:
        """Block until nothing is queued or running (for tests and orderly shutdown)."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            with self._jobs_ready:
                if not self._jobs and self._running is None and self._inbox.empty():
                    return True
            time.sleep(0.02)
        return False

    def state(self) -> ServiceState:
        """What the service does now (``service/state``, docs/fleet.md): idle or running, how many are queued."""
        with self._jobs_ready:
            running = self._running.request.id if self._running is not None else None
            return ServiceState.of(self.keys.robot, running=running, queued=len(self._jobs), world=self.world.name)

    # -- status ----------------------------------------------------------------------

    def _publish(self, status: Status, *, job: _Job | None = None, hold: bool = False) -> None:
        """Publish one status on ``status/<id>`` (and remember it for ``get``); one terminal status per job.

        ``hold``: remember it now (``get status/<id>`` answers it), put it on
        Zenoh only with the job's next status or :meth:`_send_held`, whichever
        comes first: the received status of an instruction that starts at once
        goes out with its planned and running ones, after its first skill request.
        """
        instruction_id = status.id
        if job is not None:
            if job.finished:
                return  # exactly one terminal status per instruction
            self._send_held(job)
            if status.terminal:
                job.finished = True
                with self._jobs_ready:  # statuses are published from both serving threads
                    self._active.pop(instruction_id, None)
                    self.completed += 1
        topic = self.keys.status(instruction_id)
        payload = json.dumps(status.to_dict(), default=str)
        with self._latest_lock:
            self._latest[instruction_id] = payload
            self._latest.move_to_end(instruction_id)
            while len(self._latest) > LATEST_STATUSES_KEPT:
                self._latest.popitem(last=False)
        if hold and job is not None:
            job.held = (topic, payload, status)
            return
        self._send(topic, payload, status)

    def _send_held(self, job: _Job) -> None:
        """Put the job's held status (its received one) on Zenoh now, if it still waits."""
        if job.held is not None:
            held, job.held = job.held, None
            self._send(*held)

    def _send(self, topic: str, payload: str, status: Status) -> None:
        self._outbox.put((topic, payload))
        if self.on_status is not None:
            self.on_status(status)

    def _send_loop(self) -> None:
        """Put every status on its key, in the order they were published, until close() says stop."""
        while (item := self._outbox.get()) is not None:
            topic, payload = item
            try:
                put_reliably(self.session, topic, payload)
            except Exception as exc:  # the session is closing; the recording still has it
                log.warning("could not publish on %s: %s", topic, exc)

    # -- threads ---------------------------------------------------------------------

    def _serve_loop(self) -> None:
        """Take the inbox in turn with the other serving thread; carry out an instruction this thread accepted.

        One thread at a time takes messages (``_dispatching``), so they are
        handled in arrival order. An instruction accepted while nothing runs is
        carried out by the thread that accepted it, right away, once it has let
        go of the inbox: the other thread takes cancels, queries and the next
        instructions (queued) meanwhile, so a run never holds them up.
        """
        while not self._stop.is_set():
            if not self._dispatching.acquire(timeout=0.1):
                continue
            try:
                try:
                    kind, item = self._inbox.get(timeout=0.1)
                except queue.Empty:
                    continue
                job = self._handle(kind, item)
            finally:
                self._dispatching.release()
            if job is not None:
                self._run_jobs(job)

    def _handle(self, kind: str, item: Any) -> _Job | None:
        """Handle one message of the inbox; the job this thread is to carry out now, if it accepted one."""
        try:
            if kind == "instruction":
                return self._on_instruction(parse_instruction_payload(item))
            if kind == "cancel":
                request = parse_cancel_payload(item)
                if request is not None:
                    self._cancel(request.id)
            elif kind == "status":
                self._on_status_query(item)
            elif kind == "world_state":
                if self._running is None:  # during a run, the next one parses what came last
                    self._fresh_state()
            elif kind == "service_state":
                with item as query:  # finalizes the query once answered
                    query.reply(self.keys.service_state, json.dumps(self.state().to_dict()))
            elif kind == "busy":
                self._answer_busy(item)
        except Exception:  # a bug must not stop the service
            log.exception("error while handling a %s message", kind)
        return None

    def _on_interpret_query(self, query: zenoh.Query) -> None:
        """The Zenoh callback of ``interpret``: queue the query, or have the dispatcher say "busy" when too many wait."""
        try:
            self._queries.put_nowait(query)
        except queue.Full:
            self._inbox.put(("busy", query))

    def _answer_busy(self, query: zenoh.Query) -> None:
        """Answer an interpret query that found the queue of queries full."""
        try:
            query.reply(self.keys.interpret, json.dumps({"error": f"busy: {MAX_PENDING_QUERIES} interpret queries "
                                                                  "are waiting; ask again later"}))
        finally:
            query.drop()

    def _on_status_query(self, query: zenoh.Query) -> None:
        """Answer ``get status/<id>`` with the instruction's latest status (nothing if unknown)."""
        instruction_id = str(query.key_expr).rsplit("/", 1)[-1]
        with self._latest_lock:
            payload = self._latest.get(instruction_id)
        if payload is not None:
            query.reply(self.keys.status(instruction_id), payload)
        query.drop()

    def _taken(self, instruction_id: str) -> bool:
        """True when ``instruction_id`` belongs to an instruction: queued, running or (recently) finished."""
        if instruction_id in self._active:
            return True
        with self._latest_lock:
            return instruction_id in self._latest

    def _on_instruction(self, request: InstructionRequest | CancelRequest | BadRequest) -> _Job | None:
        """Accept, queue or reject one instruction payload; the job to carry out now when nothing runs."""
        if isinstance(request, CancelRequest):
            self._cancel(request.id)
            return None
        if isinstance(request, BadRequest):
            self._reject(request)
            return None
        if self._taken(request.id):
            # Not a new instruction: the one with this id keeps its own status stream; the
            # sender hears of it under a fresh id (status/<id>.rejected-*).
            self._reject(BadRequest(request.id, f"instruction id {request.id!r} is taken by another instruction "
                                    "(queued, running or finished); send it again with a new id", request.id))
            return None
        job = _Job(request)
        if self._stop.is_set():  # arrived as the service stopped
            self._publish(Status.received(request.id, request.text, queue_position=0), job=job)
            self._publish(_stopped(request.id), job=job)
            return None
        if self._early_cancels.pop(request.id, None) is not None:
            self._publish(Status.received(request.id, request.text, queue_position=0), job=job)
            self._publish(_cancelled_before_start(request.id), job=job)
            return None
        if len(self._jobs) >= MAX_QUEUED_INSTRUCTIONS:
            self._publish(Status.received(request.id, request.text, queue_position=len(self._jobs) + 1), job=job)
            self._publish(Status.ended(request.id, REJECTED, error=f"the robot's queue is full ({len(self._jobs)} "
                                       "instructions are waiting); send it again later"), job=job)
            return None
        with self._jobs_ready:
            # The received status is made before a runner can see the job: the run records this one.
            position = len(self._jobs) + 1 + (1 if self._running else 0)
            job.received = Status.received(request.id, request.text, queue_position=position)
            self._active[request.id] = job
            self._jobs.append(job)
            now = self._next_job()
            # published (under the lock) before a runner can publish the job's next status; one that
            # starts now on this thread is put with its next statuses, after its first skill request
            self._publish(job.received, job=job, hold=now is not None)
            return now

    def _next_job(self) -> _Job | None:
        """The first queued job, now running, when nothing runs (None otherwise); call with ``_jobs_ready`` held."""
        if self._running is not None or not self._jobs or self._stop.is_set():
            return None  # a stopping service leaves the queue to close(), which ends each job
        self._running = self._jobs.popleft()
        return self._running

    def _reject(self, request: BadRequest) -> None:
        """One ``rejected`` status for a payload that is not run, owned by a job of its own.

        A status for an id is only ever published by the job that owns it: when
        the id the payload names is taken, the rejection goes out under a fresh
        id (``<id>.rejected-<hex>``) with ``claimed_id`` and ``duplicate_of``.
        """
        instruction_id, details = request.id, {}
        if request.claimed_id is not None:
            details["claimed_id"] = request.claimed_id
            if self._taken(request.id):
                instruction_id = rejection_id(request.claimed_id)
                details["duplicate_of"] = request.claimed_id
        error = request.error
        if "duplicate_of" in details and "is taken" not in error:
            error += f"; and the id {request.claimed_id!r} it names is taken by another instruction"
        if self._taken(instruction_id):  # a fresh id that someone already used: make another
            instruction_id = rejection_id(request.claimed_id or instruction_id)
        rejected = Status.ended(instruction_id, REJECTED, error=error).with_details(**details)
        self._publish(rejected, job=_Job(InstructionRequest(instruction_id, "")))

    def _remember_cancel(self, instruction_id: str) -> None:
        # Zenoh keeps the order of samples on one key, not across keys: a cancel put on
        # ``cancel`` right after its instruction on ``instruction`` may arrive first.
        now = time.monotonic()
        self._early_cancels[instruction_id] = now
        self._early_cancels.move_to_end(instruction_id)
        while self._early_cancels and (len(self._early_cancels) > EARLY_CANCELS_KEPT
                                       or next(iter(self._early_cancels.values())) < now - EARLY_CANCEL_TTL_S):
            self._early_cancels.popitem(last=False)

    def _cancel(self, instruction_id: str) -> None:
        with self._jobs_ready:
            job = self._active.get(instruction_id)
            if job is None:
                self._remember_cancel(instruction_id)
                return
            job.cancel.set()
            queued = job in self._jobs
            if queued:
                self._jobs.remove(job)
        if queued:
            self._publish(_cancelled_before_start(instruction_id), job=job)

    def _interpret_loop(self) -> None:
        while not self._stop.is_set():
            try:
                query = self._queries.get(timeout=0.1)
            except queue.Empty:
                continue
            try:
                self._on_interpret(query)
            except Exception:  # a bug must not stop the service
                log.exception("error while answering an interpret query")
            finally:
                del query  # a Query sends its final reply when dropped

    def _on_interpret(self, query: zenoh.Query) -> None:
        """Reply to one interpret query: the Interpretation JSON, or ``{"error": ...}``; always exactly one reply."""
        payload = query.payload.to_bytes() if query.payload is not None else b""
        try:
            text = check_payload_size(payload, "query payload").decode("utf-8")
            reply = self.pipeline.interpret(text, self.world).to_dict()
        except UnicodeDecodeError:
            reply = {"error": "query payload is not UTF-8 text"}
        except DecomplexError as exc:
            reply = {"error": str(exc)}
        except Exception as exc:  # a bug in the pipeline: the asker still gets an answer
            log.exception("interpret failed")
            reply = {"error": f"internal error: {exc}"}
        query.reply(self.keys.interpret, json.dumps(reply))

    def _run_jobs(self, job: _Job | None) -> None:
        """Carry out ``job``, then every job queued meanwhile, in order, until none is left (or the service stops)."""
        while job is not None:
            try:
                self._execute(job)
            except Exception as exc:  # the pipeline broke: still one terminal status
                log.exception("instruction %s failed inside the service", job.request.id)
                self._publish(Status.ended(job.request.id, FAILURE, error=f"internal error: {exc}"), job=job)
            with self._jobs_ready:
                self._running = None
                job = self._next_job()
        try:
            self._fresh_state()  # the world's state after the run, parsed before the next instruction needs it
        except Exception:  # a bug must not stop the service
            log.exception("the world's state could not be read")

    def _on_world_liveliness(self, sample: zenoh.Sample) -> None:
        """The world's liveliness token came or went (on Zenoh's thread: only a flag is set)."""
        if sample.kind == zenoh.SampleKind.PUT:
            self._world_alive.set()
        else:
            self._world_alive.clear()
            if self._world_state is not None:
                self._world_state.forget()  # a world that comes back is asked for its state

    def _world_present(self) -> bool:
        """True when a world serves this robot: its liveliness token is known, or it answers within the wait."""
        if self._world_alive.is_set():
            return True
        try:
            wait_for_world(self.session, self.keys, timeout_s=self.options.world_wait_s,
                           alive=lambda: not self._stop.is_set())
        except TransportError:
            return False
        return True

    def _execute(self, job: _Job) -> None:
        """Carry out one instruction through the pipeline, recorded; its terminal status goes out last."""
        rid = job.request.id
        if not self._world_present():
            self._publish(Status.ended(rid, REJECTED, error=f"no world is serving {self.keys.prefix}/world "
                                       f"(waited {self.options.world_wait_s:.0f} s); start one with "
                                       "`decomplex-bt world`"), job=job)
            return
        # The terminal status goes out only once the recording is closed, so a
        # client told "done" can open a complete file. The statuses before the
        # first skill request (received, planned, running) wait, as the recording does
        # (_HeldSink), until the tree's second tick: putting them costs the sender
        # and its listeners time that a world in this process would take from
        # the request. They go out in order, before any later status, a question
        # to the person or the terminal status.
        ending: list[Status] = []
        early: list[Status] | None = []

        def send_early() -> None:
            nonlocal early
            self._send_held(job)
            waiting, early = early, None
            for status in waiting or ():
                self._publish(status, job=job)

        def on_status(status: Status) -> None:
            if status is job.received:
                return  # published on arrival
            if status.terminal:
                ending.append(self._if_stopped(status))
            elif early is not None:
                early.append(status)
            else:
                self._publish(status, job=job)

        try:
            with self.pipeline.recording(self.world.name, rid) as recording:
                sink: EventSink = recording.sink
                held: _HeldSink | None = None
                if not isinstance(sink, NullSink):
                    # held in front of the 3D scene: the scene (and its floor plan) is drawn later too
                    recorded = sink
                    held = _HeldSink(lambda: self.pipeline.scene_sink(recorded, self.world),
                                     release_on=(self.keys.question(rid),),
                                     status_topic=self.keys.status(rid), on_release=send_early)
                    sink = _StoppingSink(held, self.keys.status(rid), self._if_stopped)

                def on_tick(tree: Any, ticks: int) -> None:
                    if ticks > 1:  # the first request has been with the world for a tick period
                        if held is not None:
                            held.release()
                        send_early()

                answerer = ZenohAnswerer(self.session, self.keys, rid, self._router,
                                         timeout_s=self.options.question_timeout_s, sink=sink, stop=job.cancel)
                try:
                    self.pipeline.run(job.request.text, world=self.world, session=self.session, answerer=answerer,
                                      sink=sink, recording=recording.name, on_status=on_status,
                                      cancel=job.cancel, instruction_id=rid, received=job.received,
                                      scene=False, world_state=self._fresh_state(),
                                      on_tick=on_tick)
                finally:
                    if held is not None:
                        held.release()
                    send_early()
        except RecordingError as exc:  # nothing runs unrecorded: the operator fixes the folder
            log.warning("%s", exc)
            ending.append(Status.ended(rid, FAILURE, error=str(exc)))
        except Exception as exc:
            log.exception("instruction %s failed inside the service", rid)
            ending.append(Status.ended(rid, FAILURE, error=f"internal error: {exc}"))
        finally:
            self._router.close(rid)
        send_early()
        self._publish(ending[0], job=job)

    def _fresh_state(self) -> WorldState | None:
        """The state the world published last, if it is recent (None: the run asks the world)."""
        return self._world_state.fresh(FRESH_STATE_S) if self._world_state is not None else None

    def _if_stopped(self, status: Status) -> Status:
        """A run's terminal status as it goes out: ``failure: service stopped`` when the service stopped it."""
        if not self._stop.is_set() or not status.terminal or status.state == SUCCESS:
            return status
        return Status(status.id, FAILURE, {**status.details, "error": STOPPED, "cancelled": True}, status.time)


class _HeldSink:
    """The run's recording, written from the tree's second tick on: what comes before waits in memory.

    What a run records before its first skill request (instruction, statuses,
    interpretation, the world's state and its 3D scene, plan, tree, first
    snapshot) costs milliseconds to write and draw, which the person would
    wait for, and which a world in the same process would wait for too (the
    GIL) before it takes the request; it is kept, with its own log times,
    until a message on ``release_on`` (a question to the person, which may
    wait long), the run's end, or :meth:`release` (the service calls it at
    the tree's second tick, a tick period after the first request went out),
    and written then in order.
    From there on every message goes to the recorder as it comes (unchunked;
    the recorder's writer flushes a batch every few milliseconds, so a SIGKILL
    loses at most the last batch, and nothing recorded before a question).
    """

    def __init__(self, make_sink: Callable[[], EventSink], *, release_on: tuple[str, ...], status_topic: str,
                 on_release: Callable[[], None] | None = None) -> None:
        self.make_sink, self.release_on, self.status_topic = make_sink, release_on, status_topic
        self.on_release = on_release  # called (after the held messages are written) when they are released
        self.sink: EventSink = NullSink()  # made (``make_sink()``) when the held messages are written
        self._held: list[tuple[str, dict[str, Any], int]] | None = []
        self._lock = threading.Lock()

    def record(self, topic: str, message: dict[str, Any], *, log_time_ns: int | None = None) -> None:
        """Hold ``message`` until the tree runs (or the run ends); write it as it comes from then on."""
        with self._lock:
            if self._held is not None:
                self._held.append((topic, message, log_time_ns or time.time_ns()))
                if topic in self.release_on or (topic == self.status_topic and is_terminal(message.get("state"))):
                    self._write_held()
                return
        self.sink.record(topic, message, log_time_ns=log_time_ns)

    def release(self) -> None:
        """Write everything held, in order, and write through from now on (idempotent)."""
        with self._lock:
            self._write_held()

    def _write_held(self) -> None:
        if self._held is None:
            return
        self.sink = self.make_sink()
        held, self._held = self._held, None
        for topic, message, at in held or ():
            self.sink.record(topic, message, log_time_ns=at)
        if self.on_release is not None:
            self.on_release()


class _StoppingSink:
    """The run's recording, with its terminal status as the service publishes it (see ``_if_stopped``)."""

    def __init__(self, sink: EventSink, status_topic: str, rewrite: Callable[[Status], Status]) -> None:
        self.sink, self.status_topic, self.rewrite = sink, status_topic, rewrite

    def record(self, topic: str, message: dict[str, Any], **kwargs: Any) -> None:
        """Record ``message``; a terminal status on the run's own topic as it will be published."""
        if topic == self.status_topic and message.get("state") in (FAILURE, REJECTED):
            message = self.rewrite(Status.from_dict(message)).to_dict()
        self.sink.record(topic, message, **kwargs)


#: the error of every instruction the service ended because it was stopping
STOPPED = "service stopped"


def _stopped(instruction_id: str) -> Status:
    """The terminal status of an instruction still queued when the service stopped."""
    return Status.ended(instruction_id, FAILURE, error=STOPPED, cancelled=True)


def _cancelled_before_start(instruction_id: str) -> Status:
    """The terminal status of an instruction cancelled while it waited in the queue."""
    return Status.ended(instruction_id, FAILURE, error="cancelled before it started", cancelled=True)
