"""One instruction from text to a finished robot run: interpret → plan → compile → execute.

:class:`Pipeline` is the whole run path, top to bottom, in this module. Each
stage is a method, and each command stops at its own depth with the same
configuration (:class:`PipelineConfig`) and the same input limits
(:mod:`decomplex_bt.contract.limits`):

====================  ==========================================================
``parse``             :meth:`Pipeline.interpret` (text → Interpretation)
``plan``              … then :meth:`Pipeline.plan` (→ ExecutionPlan)
``tree``              … then :meth:`Pipeline.compile` (→ behaviour tree)
``run`` / ``serve``   :meth:`Pipeline.run`: all of it, then :meth:`Pipeline.execute`
                      on a robot over Zenoh, reporting a :class:`RunReport`
====================  ==========================================================

:meth:`Pipeline.run` reports progress as :class:`~decomplex_bt.contract.status.Status`
messages (received, planned, running, then success / failure / rejected),
records every stage to the run's event sink on the topics of
:class:`~decomplex_bt.contract.keys.RobotKeys` (each world state followed by
the 3D scene it shows, :mod:`decomplex_bt.recording.scene3d`), and returns a
:class:`RunReport` whose ``to_dict()`` is the run JSON (docs/run-report.md).
An instruction that cannot be carried out (unusable text, an argument that
cannot be grounded, a task with no plan) is a ``rejected`` report, never an
exception. :meth:`Pipeline.recording` opens a run's MCAP recording: ``run``
and the instruction service both record through it.
"""

from __future__ import annotations

import sys
import threading
import time
from collections import deque
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import zenoh

from decomplex_bt.bt.context import DEFAULT_SKILL_TIMEOUT_S, ActionRecord, SkillContext
from decomplex_bt.bt.executor import ExecutionResult, TickHook
from decomplex_bt.contract.errors import DecomplexError, GroundingError, InputError, PlanningError, TransportError
from decomplex_bt.contract.extensions import TASK_TYPE_SPECS
from decomplex_bt.contract.goals import TaskOutcome
from decomplex_bt.contract.keys import DEFAULT_ROBOT, RobotKeys
from decomplex_bt.contract.limits import check_instruction_text, load_json
from decomplex_bt.contract.messages import new_id
from decomplex_bt.contract.plan import Action
from decomplex_bt.contract.sink import EventSink, NullSink, fan_out
from decomplex_bt.contract.status import EXIT_CODES, FAILURE, RECEIVED, REJECTED, SUCCESS, Status
from decomplex_bt.contract.world_state import WorldState
from decomplex_bt.planning.confirmation import SPELLING_CONFIRM_THRESHOLD
from decomplex_bt.planning.wording import human
from decomplex_bt.recording.recorder import default_recordings_dir
from decomplex_bt.transport.skill_client import ZenohSkillClient
from decomplex_bt.transport.world_client import DEFAULT_STATE_TIMEOUT_S, fetch_world_state, request_world_state

if TYPE_CHECKING:
    import py_trees

    from decomplex_bt.contract.interpretation import Interpretation
    from decomplex_bt.contract.plan import ExecutionPlan
    from decomplex_bt.contract.world import WorldModel
    from decomplex_bt.planning.questions import Answerer

StatusHook = Callable[[Status], None]
"""Called with every status of a run, in order (the terminal one after the recording is closed)."""

#: what makes an instruction ``rejected`` rather than ``failure``: it could not be carried out at all
REJECTIONS = (InputError, GroundingError, PlanningError)


@dataclass
class PipelineConfig:
    """Everything that shapes a run, from the models to the recordings folder; every default works on one machine."""

    models_dir: Path | None = None  # trained models (None: the shipped ones)
    spacy_model: str | None = None  # spaCy pipeline (None: the shipped default)
    association: str = "max_joint"  # how tokens between two tasks are assigned to them
    dependency_model: str = "full"  # the dependency CRF variant
    merge: bool = True  # merge restated conditionals in the control flow graph
    repair_spelling: bool = True  # correct unknown words before the parse
    deadline_s: float = 5.0  # planning deadline per task, seconds
    confirm_threshold: float = 0.5  # confirm tasks whose type or dependency confidence is below this
    spelling_threshold: float = SPELLING_CONFIRM_THRESHOLD  # ask before using a less certain spelling correction
    skill_timeout_s: float = DEFAULT_SKILL_TIMEOUT_S  # wall seconds one skill may go unanswered
    state_timeout_s: float = DEFAULT_STATE_TIMEOUT_S  # wall seconds to wait for the world's state
    run_timeout_s: float | None = None  # wall seconds the tree may run (None: no bound beyond each skill's)
    worlds_dir: Path | None = None  # looked in first for a world given by name
    # the only folder recordings are written to: ./recordings in a checkout, else the user's data folder
    recordings_dir: Path = field(default_factory=default_recordings_dir)
    record: bool = True  # record every run to an MCAP file
    robot: str = DEFAULT_ROBOT  # the robot's name in the key space

    @property
    def keys(self) -> RobotKeys:
        """The Zenoh keys of the configured robot."""
        return RobotKeys(self.robot)


@dataclass
class RunReport:
    """How one instruction ended; ``to_dict()`` is the run JSON (docs/run-report.md)."""

    status: str
    instruction: str
    id: str
    actions: list[dict[str, Any]] = field(default_factory=list)
    final_state: dict[str, Any] | None = None
    recording: str | None = None
    error: str | None = None
    failed_node: str | None = None
    interpretation: Interpretation | None = None
    plan: ExecutionPlan | None = None
    timings: dict[str, float] = field(default_factory=dict)
    cancelled: bool = False
    tasks: list[TaskOutcome] = field(default_factory=list)

    @property
    def exit_code(self) -> int:
        """0 for success, 1 for failure, 2 for rejected."""
        return EXIT_CODES[self.status]

    @property
    def not_achieved(self) -> list[TaskOutcome]:
        """The tasks that ran and did not reach their goal."""
        return [t for t in self.tasks if not t.achieved]

    def to_dict(self) -> dict[str, Any]:
        """The run JSON; ``error`` and ``failed_node`` only when it did not succeed."""
        d: dict[str, Any] = {
            "status": self.status,
            "actions": self.actions,
            "tasks": [t.to_dict() for t in self.tasks],
            "final_state": self.final_state,
            "recording": self.recording,
        }
        if self.status != SUCCESS:
            d["error"] = self.error or "the run did not succeed"
            d["failed_node"] = self.failed_node
        d.update({"id": self.id, "instruction": self.instruction,
                  "timings": {k: round(v, 3) for k, v in self.timings.items()}})
        return d

    def terminal_status(self) -> Status:
        """The run's terminal status message (the same one is recorded and published)."""
        return Status.ended(self.id, self.status, error=self.error, final_state=self.final_state,
                            actions=self.actions, recording=self.recording, cancelled=self.cancelled,
                            tasks=[t.to_dict() for t in self.tasks] if self.tasks else None)


@dataclass(frozen=True)
class RunRecording:
    """Where one run is recorded: the sink to record to, and the file (None when not recording)."""

    sink: EventSink
    path: Path | None

    @property
    def name(self) -> str | None:
        """The file as the run report shows it."""
        return str(self.path) if self.path is not None else None


class Pipeline:
    """The stages from text to a finished run, configured once; the interpreter is loaded on first use."""

    def __init__(self, config: PipelineConfig | None = None, *, interpreter: Any = None,
                 observers: Sequence[EventSink] = ()) -> None:
        self.config = config or PipelineConfig()
        self._interpreter = interpreter
        self._lock = threading.Lock()
        #: live viewers (a terminal view, a Foxglove server): every run's :meth:`recording` sink feeds them too
        self.observers: list[EventSink] = list(observers)
        self._world_names: tuple[WorldModel, tuple[str, ...]] | None = None  # see _names

    @property
    def keys(self) -> RobotKeys:
        """The Zenoh keys of the configured robot."""
        return self.config.keys

    # -- the stages, in order ------------------------------------------------------------

    @property
    def interpreter(self) -> Any:
        """The Interpreter of the configured models (loaded once: about a second)."""
        with self._lock:
            if self._interpreter is None:
                from decomplex_bt.nlu.interpreter import Interpreter

                c = self.config
                self._interpreter = Interpreter.load(models_dir=c.models_dir, spacy_model=c.spacy_model,
                                                     association=c.association, dependency_model=c.dependency_model,
                                                     merge=c.merge, repair_spelling=c.repair_spelling)
            return self._interpreter

    @property
    def interpreter_loaded(self) -> bool:
        """True once the models are in memory."""
        return self._interpreter is not None

    def load_world(self, name_or_path: str | Path) -> WorldModel:
        """The world of a file, or of a name in the worlds folder (then the shipped worlds)."""
        from decomplex_bt.contract.world import load_world

        if self.config.worlds_dir is not None and len(Path(name_or_path).parts) == 1:
            for suffix in (".yaml", ".yml"):
                candidate = Path(self.config.worlds_dir) / f"{name_or_path}{suffix}"
                if candidate.is_file():
                    return load_world(candidate)
        return load_world(name_or_path)

    def interpret(self, text: object, world: WorldModel | None = None) -> Interpretation:
        """Stage 1: the Interpretation of one instruction (InputError for text no stage accepts).

        With a ``world``, its names are words the spelling repair knows: never
        "corrected", and offered as corrections ("the kitchn table" -> "kitchen").
        """
        interpretation: Interpretation = self.interpreter.interpret(check_instruction_text(text), self._names(world))
        return interpretation

    def interpret_batch(self, texts: Sequence[str], world: WorldModel | None = None) -> list[Interpretation]:
        """Stage 1 for many instructions at once (parsed together; same result as one by one).

        InputError names the first unusable instruction by its place (``instruction 2: ...``).
        """
        for place, text in enumerate(texts, 1):
            try:
                check_instruction_text(text)
            except InputError as exc:
                raise InputError(f"instruction {place}: {exc}") from None
        return list(self.interpreter.interpret_batch(texts, self._names(world)))

    def _names(self, world: WorldModel | None) -> tuple[str, ...]:
        """:func:`_names` of ``world``, worked out once for the last world asked about (a quarter millisecond)."""
        if world is None:
            return ()
        known = self._world_names
        if known is None or known[0] is not world:
            known = self._world_names = (world, tuple(_names(world)))
        return known[1]

    def plan(self, interpretation: Interpretation, world: WorldModel, *, answerer: Answerer | None = None,
             state: WorldState | None = None) -> ExecutionPlan:
        """Stage 2: ground and plan every task, from ``state`` (None: the world file's own)."""
        from decomplex_bt.planning.planner import plan_interpretation

        return plan_interpretation(interpretation, world, answerer=answerer, state=state,
                                   deadline_s=self.config.deadline_s, confirm_threshold=self.config.confirm_threshold,
                                   spelling_threshold=self.config.spelling_threshold)

    def compile(self, plan: ExecutionPlan, world: WorldModel | None = None) -> py_trees.trees.BehaviourTree:
        """Stage 3: the behaviour tree that carries out ``plan``."""
        from decomplex_bt.bt.compiler import compile_plan

        return compile_plan(plan, world=world)

    def skill_context(self, session: zenoh.Session, sink: EventSink | None = None) -> SkillContext:
        """What every skill behaviour of one run shares (the one place a run's SkillContext is made).

        Its ``read_state`` asks the world for its state, so every task's goal
        is checked against what the world reports (not the planner's belief).
        """
        keys, timeout_s = self.config.keys, self.config.state_timeout_s
        return SkillContext(ZenohSkillClient(session, keys), sink or NullSink(),
                            skill_timeout_s=self.config.skill_timeout_s,
                            read_state=lambda: fetch_world_state(session, keys, timeout_s=timeout_s))

    def execute(self, tree: py_trees.trees.BehaviourTree, session: zenoh.Session, *, sink: EventSink | None = None,
                cancel: threading.Event | None = None, on_action: Callable[[ActionRecord], None] | None = None,
                on_tick: TickHook | None = None, snapshot_extra: dict[str, Any] | None = None,
                outcomes: list[TaskOutcome] | None = None) -> ExecutionResult:
        """Stage 4: run ``tree`` on the robot reachable on ``session`` until it ends (never raises for a failing robot).

        ``on_action`` is called for every action the tree starts, in order
        (even one that ended within its tick); the world's published state
        samples are recorded to ``sink`` as they come; ``outcomes`` receives
        the goal verdict of every task that ran, in order.
        """
        from decomplex_bt.bt.executor import execute
        from decomplex_bt.bt.snapshot import SnapshotPublisher

        sink = sink or NullSink()
        keys = self.config.keys
        context = self.skill_context(session, sink)
        started = _StartedActions(context, on_action)
        with _StateSamples(session, keys, sink) as samples:
            def tick(tree_: Any, ticks: int) -> None:
                samples.drain()
                started.report()
                if on_tick is not None:
                    on_tick(tree_, ticks)

            publisher = SnapshotPublisher(keys, session=session, sink=sink, extra=snapshot_extra)
            try:
                return execute(tree, context, publisher=publisher, deadline_s=self.config.run_timeout_s,
                               cancel=cancel, on_tick=tick)
            finally:
                if outcomes is not None:
                    outcomes.extend(context.outcomes)

    # -- the whole run -------------------------------------------------------------------

    @contextmanager
    def recording(self, world: str, instruction_id: str, *, path: str | Path | None = None) -> Iterator[RunRecording]:
        """Open one run's recording (``<recordings>/<time>_<world>_<id>.mcap``, or ``path`` inside the folder).

        The sink also feeds the pipeline's :attr:`observers`; it is a NullSink
        when recording is off and nobody watches. RecordingError (before
        anything runs) when the file cannot be written or ``path`` leaves the folder.
        """
        if not self.config.record:
            yield RunRecording(fan_out(*self.observers), None)
            return
        from decomplex_bt.recording.recorder import McapRecorder, default_recording_path, safe_recording_path

        root = Path(self.config.recordings_dir)
        file = (safe_recording_path(path, root=root) if path is not None
                else default_recording_path(f"{world}_{instruction_id}", directory=root))
        # a question may wait long for its answer: everything up to it is on disk before it goes out
        with McapRecorder(file, metadata={"instruction_id": instruction_id, "world": world, "robot": self.config.robot},
                          wait_on=(self.config.keys.question(instruction_id),)) as recorder:
            yield RunRecording(fan_out(recorder, *self.observers), file)

    def scene_sink(self, sink: EventSink, world: WorldModel) -> EventSink:
        """``sink`` with every world state recorded to it drawn as a 3D scene too (a NullSink stays one)."""
        if isinstance(sink, NullSink):
            return sink
        from decomplex_bt.recording.scene3d import SceneChannels

        return SceneChannels(sink, world, self.config.keys)

    def run(self, text: object, *, world: WorldModel, session: zenoh.Session, answerer: Answerer | None = None,
            sink: EventSink | None = None, recording: str | None = None, on_status: StatusHook | None = None,
            cancel: threading.Event | None = None, instruction_id: str | None = None,
            received: Status | None = None, on_tick: TickHook | None = None, scene: bool = True,
            world_state: WorldState | None = None) -> RunReport:
        """Carry out ``text`` in ``world`` through the robot reachable on ``session`` and report how it went.

        ``answerer`` answers grounding questions (None: questions reject);
        ``sink`` is where the run is recorded and ``recording`` the file's
        name for the report (see :meth:`recording`); ``received`` is the
        received status already sent for this instruction (the service's,
        with its queue position), recorded instead of a new one. ``scene=False``:
        ``sink`` draws the 3D scene itself (the caller put :meth:`scene_sink` in it).
        ``world_state``: the world's current state when the caller already has
        it (the service follows the world's samples); None: the world is asked.
        """
        instruction_id = instruction_id or (received.id if received is not None else new_id())
        sink = sink or NullSink()
        if scene:
            sink = self.scene_sink(sink, world)
        run = _Run(self, world, session, sink, on_status, cancel or threading.Event(),
                   RunReport(RECEIVED, text if isinstance(text, str) else repr(text), instruction_id,
                             recording=recording))
        run.say(received or Status.received(instruction_id, run.report.instruction))
        try:
            text = check_instruction_text(text)
            if not text.strip():
                raise InputError("the instruction is empty: say what the robot should do")

            # the world's state is asked for now and read after interpreting: the question travels meanwhile
            read_state = ((lambda: world_state) if world_state is not None else
                          request_world_state(session, self.config.keys, timeout_s=self.config.state_timeout_s))
            interpretation = run.timed("interpret_ms", self.interpret, text, world)
            run.interpreted(interpretation)

            state = read_state()
            run.sink.record(self.config.keys.world_state, state.to_dict())
            plan = run.timed("plan_ms", self.plan, interpretation, world, answerer=answerer, state=state)
            run.planned(plan)

            tree = run.timed("compile_ms", self.compile, plan, world)
            run.compiled(tree)
            if run.cancel.is_set():
                return run.end(FAILURE, error="cancelled before it started")

            run.say(Status.running(instruction_id, plan=run.plan_dict))
            result = self.execute(tree, session, sink=run.sink, cancel=run.cancel, on_action=run.action_started,
                                  on_tick=on_tick, snapshot_extra={"id": instruction_id},
                                  outcomes=run.report.tasks)
            return run.finish(result)
        except REJECTIONS as exc:
            return run.end(REJECTED, error=str(exc))
        except DecomplexError as exc:
            return run.end(FAILURE, error=str(exc))


def _stopped_task(report: RunReport) -> TaskOutcome | None:
    """The verdict on the task whose skill failed and stopped the tree, when its goal was never checked.

    A task whose step fails ends before its goal check, so without this the
    report's ``tasks`` would say nothing of the very task that went wrong.
    """
    failed = next((a for a in reversed(report.actions) if a.get("result") not in ("success", "running")), None)
    if failed is None or report.plan is None:
        return None
    action = Action(str(failed["action"]), tuple(str(a) for a in failed.get("args", ())))
    checked = {t.task for t in report.tasks}
    for node in report.plan.walk():
        task = node.plan
        if task.task_id not in checked and (action in task.actions or action == task.condition):
            why = failed.get("message") or failed.get("result")
            return TaskOutcome(task.task_id, False, f"{action.name} failed: {why}", task.description)
    return None


def room_search_verdicts(report: RunReport) -> list[TaskOutcome]:
    """The task outcomes with each plain room search judged as one task: found at any spot, or not at all.

    The planner writes a search of a room out as one conditional per place in
    it (``searches_in``), and each answers for itself; but a search the
    person asked for outright is one request, achieved only when the thing
    was seen somewhere in the room. A search that is itself the condition of
    a branch keeps its answers (a negative answer is not a failure there).
    """
    plan, interpretation = report.plan, report.interpretation
    if plan is None or interpretation is None:
        return list(report.tasks)
    deciding = {n.task for n in interpretation.graph.walk() if n.is_conditional}
    deciding |= {m for n in interpretation.graph.walk() for m in n.merged}
    ran = {t.task for t in report.tasks}  # a search on a branch not taken has no verdict
    spots: dict[str, list[Any]] = {}
    for node in plan.walk():
        if (node.plan.searches_in and node.plan.task_id in ran and node.plan.task_id not in deciding
                and node.plan.condition is not None):
            spots.setdefault(node.plan.task_id, []).append(node.plan)
    if not spots:
        return list(report.tasks)
    searched = {(a["action"], *a["args"]): bool(a.get("outcome")) for a in report.actions
                if a.get("result") == "success" and a.get("outcome") is not None}
    verdicts: dict[str, TaskOutcome] = {}
    for task_id, plans in spots.items():
        first = plans[0]
        theme, room = first.grounded.get("theme", "thing"), first.searches_in or "room"
        found = [p for p in plans if searched.get((p.condition.name, *p.condition.args))]
        if found:
            spot = found[0].condition.args[-1]
            verdicts[task_id] = TaskOutcome(task_id, True, f"found the {human(theme)} at the {human(spot)}",
                                            first.description)
        else:
            verdicts[task_id] = TaskOutcome(task_id, False, f"the {human(theme)} was not found in the {human(room)}",
                                            first.description)
    out: list[TaskOutcome] = []
    for outcome in report.tasks:  # each room search's verdict where its first answer stood
        if outcome.task not in verdicts:
            out.append(outcome)
        elif verdicts[outcome.task] not in out:
            out.append(verdicts[outcome.task])
    return out + [v for v in verdicts.values() if v not in out]


class _Run:
    """The bookkeeping of one run: its report, status messages, sink records and timings."""

    def __init__(self, pipeline: Pipeline, world: WorldModel, session: zenoh.Session, sink: EventSink,
                 on_status: StatusHook | None, cancel: threading.Event, report: RunReport) -> None:
        self.pipeline, self.world, self.session, self.sink = pipeline, world, session, sink
        self.keys = pipeline.config.keys
        self.on_status, self.cancel, self.report = on_status, cancel, report
        self.plan_dict: dict[str, Any] = {}
        self.sink.record(self.keys.instruction, {"id": report.id, "text": report.instruction})

    def timed(self, name: str, stage: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
        """Run one stage and note its wall milliseconds in the report (loading the models apart)."""
        if name == "interpret_ms" and not self.pipeline.interpreter_loaded:
            t0 = time.perf_counter()
            _ = self.pipeline.interpreter
            self.report.timings["load_ms"] = (time.perf_counter() - t0) * 1000
        t0 = time.perf_counter()
        try:
            return stage(*args, **kwargs)
        finally:
            self.report.timings[name] = (time.perf_counter() - t0) * 1000

    def interpreted(self, interpretation: Interpretation) -> None:
        self.report.interpretation = interpretation
        self.sink.record(self.keys.interpretation, interpretation.to_dict())
        self.sink.record(self.keys.graph, {"instruction": interpretation.instruction,
                                           "graph": interpretation.graph.to_list()})
        self.log(f"interpreted {len(interpretation.tasks)} task(s)")
        if not interpretation.tasks:
            added = [s.verbs[0] for s in TASK_TYPE_SPECS.values() if s.verbs]  # the installed packs' verbs
            also = f"; with the installed extension packs also {', '.join(added)}" if added else ""
            raise InputError(f"I found nothing to do in {_quote(interpretation.instruction)}: say what the robot "
                             f"should do (go, bring, take, put, find, check, switch, open or close something{also})")

    def planned(self, plan: ExecutionPlan) -> None:
        self.report.plan = plan
        self.plan_dict = plan.to_dict()  # made once: recorded, and in the planned and running statuses
        self.sink.record(self.keys.plan, self.plan_dict)
        self.say(Status.planned(self.report.id, self.plan_dict))
        self.log(f"planned {sum(len(n.plan.actions) for n in plan.walk())} action(s)")

    def compiled(self, tree: py_trees.trees.BehaviourTree) -> None:
        from decomplex_bt.bt.snapshot import tree_snapshot
        from decomplex_bt.bt.xml import tree_to_xml

        self.sink.record(self.keys.bt_tree, {"nodes": tree_snapshot(tree.root)["nodes"], "xml": tree_to_xml(tree.root)})

    def action_started(self, record: ActionRecord) -> None:
        self.say(Status.running(self.report.id, node=record.node,
                                action={"action": record.action, "args": list(record.args)}))

    def finish(self, result: ExecutionResult) -> RunReport:
        """End the run from the tree's result and the world's state afterwards."""
        report = self.report
        report.timings["execute_s"] = result.wall_s
        report.actions = result.actions
        try:
            state = fetch_world_state(self.session, self.keys, timeout_s=self.pipeline.config.state_timeout_s)
            self.sink.record(self.keys.world_state, state.to_dict())
            report.final_state = state.final_state()
        except TransportError as exc:
            # The world may be what failed; the tree's outcome is still the answer.
            self.log(f"no final world state: {exc}", level=3)
            if result.ok:
                return self.end(FAILURE, error=str(exc))
        report.tasks[:] = room_search_verdicts(report)
        missed = report.not_achieved  # goals checked and not reached (a failed step is reported as itself below)
        stopped = None if result.ok else _stopped_task(report)
        if stopped is not None:
            report.tasks.append(stopped)
        for outcome in report.tasks:
            self.log(f"task {outcome.task} {'achieved' if outcome.achieved else 'NOT achieved'}: {outcome.reason}",
                     level=2 if outcome.achieved else 4)
        if result.ok and not missed:
            return self.end(SUCCESS)
        report.failed_node = result.failed_node
        if missed:  # the tree stopped at (or, defensively, went past) a goal the world says was not reached
            return self.end(FAILURE, error="; ".join(f"task {t.task} ({t.description}) was not achieved: {t.reason}"
                                                     for t in missed))
        where = f"{result.failed_node}: " if result.failed_node else ""
        return self.end(FAILURE, error=where + result.message)

    def end(self, state: str, *, error: str | None = None) -> RunReport:
        """Set the outcome, record and report the terminal status, and return the report."""
        report = self.report
        report.status, report.error = state, error
        report.cancelled = state == FAILURE and self.cancel.is_set()
        if error is not None:
            self.log(f"{state}: {error}", level=3 if state == REJECTED else 4)
        else:
            self.log(state)
        self.say(report.terminal_status())
        return report

    def say(self, status: Status) -> None:
        """Record one status on ``status/<id>`` and hand it to the caller."""
        self.sink.record(self.keys.status(status.id), status.to_dict())
        if self.on_status is not None:
            self.on_status(status)

    def log(self, message: str, *, level: int = 2) -> None:
        """A foxglove.Log line on ``keys.log`` (level 2 info, 3 warning, 4 error)."""
        from decomplex_bt.recording.schemas import log_message

        caller = sys._getframe(1)
        self.sink.record(self.keys.log, log_message(message, level=level, name=__name__, time_ns=time.time_ns(),
                                                    file=Path(caller.f_code.co_filename).name,
                                                    line=caller.f_lineno))


class _StartedActions:
    """Reports every action the tree has started since the last call, in order."""

    def __init__(self, context: SkillContext, on_action: Callable[[ActionRecord], None] | None) -> None:
        self.context, self.on_action = context, on_action
        self.reported = 0

    def report(self) -> None:
        records = self.context.log.records()
        if self.on_action is not None:
            for record in records[self.reported:]:
                self.on_action(record)
        self.reported = len(records)


class _StateSamples:
    """Records the world's published state samples to the sink (queued on Zenoh's thread, drained per tick)."""

    def __init__(self, session: zenoh.Session, keys: RobotKeys, sink: EventSink) -> None:
        self.session, self.keys, self.sink = session, keys, sink
        self.queue: deque[bytes] = deque(maxlen=1000)
        self.subscriber: Any = None

    def __enter__(self) -> _StateSamples:
        return self

    def drain(self) -> None:
        """Record the samples received since the last call (on the caller's thread).

        The subscription is declared on the first call, after the tree's first
        tick has sent its first skill request (declaring costs ~0.3 ms that the
        person would wait for); the state before is recorded by the run itself.
        """
        import orjson

        if self.subscriber is None and not isinstance(self.sink, NullSink):
            self.subscriber = self.session.declare_subscriber(
                self.keys.world_state, lambda sample: self.queue.append(sample.payload.to_bytes()))

        while self.queue:
            payload = self.queue.popleft()
            try:
                state = orjson.loads(payload)
            except orjson.JSONDecodeError:  # NaN or Infinity, or nesting too deep for orjson
                try:
                    state = load_json(payload, what="world state sample", max_bytes=None)
                except InputError:  # not a state: nothing to record
                    continue
            self.sink.record(self.keys.world_state, state)

    def __exit__(self, *exc: object) -> None:
        if self.subscriber is not None:
            self.subscriber.undeclare()
            self.drain()


def _quote(text: str, limit: int = 80) -> str:
    """The instruction in quotes, shortened for a one-line message."""
    text = " ".join(text.split())
    return f'"{text if len(text) <= limit else text[:limit - 3] + "..."}"'


def _names(world: WorldModel | None) -> list[str]:
    """The words of ``world``'s names that spelling repair must know (none without a world)."""
    if world is None:
        return []
    from decomplex_bt.nlu.spelling import world_words

    return world_words(world)
