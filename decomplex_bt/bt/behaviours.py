"""SkillAction: one robot skill asked of the world through the run's skill client, as a non-blocking behaviour.

``initialise`` sends the request (:meth:`SkillClient.call
<decomplex_bt.contract.skills.SkillClient.call>`, which returns at once);
every tick polls the call, so ``tick()`` never waits. A preempted action
(stopped with INVALID while waiting) or one that outlasts its timeout sends a
cancel for its request.

GoalCheck ends every task's sequence: it reads the world's reported state
(not the planner's belief) and records whether the task reached its goal
(:func:`~decomplex_bt.contract.goals.check_goal`); a goal not reached fails
the task. The search or check that decides a conditional notes its answer
the same way: a negative outcome is an answer, not a failure. A task whose
goal is relative to where the robot stood (a relative motion) begins with a
StartState that notes the state its GoalCheck compares with.
"""

from __future__ import annotations

import threading
import time
import uuid
from typing import Any

import py_trees

from decomplex_bt.bt.blackboard import attach_outcome_client
from decomplex_bt.bt.context import ActionRecord, SkillContext
from decomplex_bt.bt.names import action_label, outcome_labels
from decomplex_bt.contract.errors import ExecutionError
from decomplex_bt.contract.goals import Search, TaskOutcome, check_goal
from decomplex_bt.contract.plan import Action, TaskPlan
from decomplex_bt.contract.skills import SkillCall, SkillCancel, SkillReply, SkillRequest
from decomplex_bt.contract.world_state import WorldState

Status = py_trees.common.Status
_GRACE_S = 1.0


class _RunBehaviour(py_trees.behaviour.Behaviour):
    """A behaviour that acts through the run's :class:`SkillContext`, handed to it by ``tree.setup(context=...)``."""

    _context: SkillContext | None = None

    def setup(self, **kwargs: Any) -> None:
        """Take the run's :class:`SkillContext` from ``tree.setup(context=...)``."""
        context = kwargs.get("context")
        if context is not None:
            self._context = context


class SkillAction(_RunBehaviour):
    """Ask the world to run ``action``; SUCCESS/FAILURE when it replies, FAILURE after a bounded wait.

    With ``outcome_key`` (the search/check of a conditional task) the reply's
    ``outcome`` is written to the blackboard and the behaviour succeeds
    whenever the skill itself ran: "not found" or "false" is an outcome, not a
    failure. ``decides`` is the conditional task it answers: its answer is
    noted among the run's task outcomes (when goals are being checked).
    """

    def __init__(self, action: Action, *, name: str | None = None, outcome_key: str | None = None,
                 decides: TaskPlan | None = None) -> None:
        super().__init__(name=name or action_label(action))
        self.action = action
        self.outcome_key = outcome_key
        self.decides = decides
        self._board = (attach_outcome_client(self, outcome_key, py_trees.common.Access.WRITE)
                       if outcome_key else None)
        self._call: SkillCall | None = None
        self._send_error: str | None = None
        self._record: ActionRecord | None = None
        self._deadline = 0.0

    def initialise(self) -> None:
        """Send the skill request (never waits)."""
        ctx = self._context
        if ctx is None:
            raise ExecutionError(f"behaviour '{self.name}' was ticked before the tree was set up with a skill client")
        request_id = uuid.uuid4().hex
        self._call, self._send_error = None, None
        self._record = ActionRecord(action=self.action.name, args=list(self.action.args),
                                    started=time.time(), request_id=request_id, node=self.name)
        ctx.log.append(self._record)
        # The world's own guard (timeout_s) and Zenoh's query timeout come a second after ours, so
        # the message a person reads is ours, naming the skill; our cancel then stops the world.
        request = SkillRequest(request_id, self.action.args, timeout_s=ctx.skill_timeout_s + _GRACE_S)
        ctx.sink.record(ctx.keys.skill_request(self.action.name), {"skill": self.action.name, **request.to_dict()})
        self._deadline = time.monotonic() + ctx.skill_timeout_s
        self.feedback_message = f"waiting for {self.action}"
        try:
            self._call = ctx.client.call(self.action.name, request)
        except Exception as exc:  # e.g. a closed transport
            self._send_error = f"could not send {self.action} to the world: {exc}"

    def update(self) -> Status:
        """RUNNING until the reply, an error, the end of the query or the timeout."""
        assert self._context is not None
        if self._call is None:
            return self._fail(self._send_error or f"could not send {self.action} to the world")
        progress = self._call.poll()
        if progress.reply is not None:
            return self._finish_with_reply(progress.reply)
        if progress.error is not None:
            return self._fail(progress.error)
        if progress.ended:
            return self._fail(f"no reply from the world to {self.action}: the request ended unanswered "
                              "(is the world running?)")
        if time.monotonic() > self._deadline:
            self._send_cancel()  # a world that is only slow must not keep driving after we gave up
            return self._fail(f"no reply from the world to {self.action} within "
                              f"{self._context.skill_timeout_s:.1f} s")
        return Status.RUNNING

    def terminate(self, new_status: Status) -> None:
        """When preempted (INVALID) while waiting, tell the world to stop the skill."""
        record, ctx = self._record, self._context
        if new_status != Status.INVALID or record is None or ctx is None or record.result != "running":
            return
        record.result, record.message, record.ended = "failure", "cancelled", time.time()
        self.feedback_message = "cancelled"
        self._send_cancel()

    def _send_cancel(self) -> None:
        assert self._record is not None and self._context is not None
        ctx = self._context
        cancel = SkillCancel(self._record.request_id)
        ctx.sink.record(ctx.keys.skill_cancel, {"skill": self.action.name, **cancel.to_dict()})
        ctx.client.cancel(cancel)

    def shutdown(self) -> None:
        """Drop this behaviour's blackboard registration (a tree is run once)."""
        if self._board is not None:
            self._board.unregister(clear=True)

    def _finish_with_reply(self, reply: SkillReply) -> Status:
        assert self._record is not None and self._context is not None
        ctx, record = self._context, self._record
        ctx.sink.record(ctx.keys.skill_reply(self.action.name), reply.to_dict())
        record.sim_time = reply.sim_time
        record.outcome = reply.outcome
        if not reply.ok:
            return self._fail(reply.message or f"{self.action} failed")
        record.result, record.message, record.ended = "success", reply.message, time.time()
        if self._board is not None and self.outcome_key is not None:
            self._board.set(self.outcome_key, bool(reply.outcome))
            self.feedback_message = f"outcome: {bool(reply.outcome)}"
            if self.decides is not None and ctx.read_state is not None:
                answer = outcome_labels(self.action)[0 if reply.outcome else 1]
                ctx.outcomes.append(TaskOutcome(self.decides.task_id, True, f"answered: {answer}, so the "
                                                f"{'then' if reply.outcome else 'else'} branch runs",
                                                self.decides.description))
        else:
            self.feedback_message = "done"
        return Status.SUCCESS

    def _fail(self, message: str) -> Status:
        assert self._record is not None
        self._record.result, self._record.message, self._record.ended = "failure", message, time.time()
        self.feedback_message = message
        return Status.FAILURE


class _StateReading:
    """One read of the world's reported state on a helper thread (a get through ``read_state``), so no tick waits."""

    def __init__(self, name: str) -> None:
        self.name = name
        self.state: WorldState | None = None
        self.error: str | None = None
        self._thread: threading.Thread | None = None

    def start(self, reader: Any) -> None:
        """Begin reading (a previous result is dropped)."""
        self.state, self.error = None, None

        def read() -> None:
            try:
                self.state = reader()
            except Exception as exc:  # a world that went away: the verdict says so
                self.error = str(exc) or type(exc).__name__

        self._thread = threading.Thread(target=read, name=self.name, daemon=True)
        self._thread.start()

    @property
    def reading(self) -> bool:
        """True while the read has not ended."""
        return self._thread is not None and self._thread.is_alive()


class StartState(_RunBehaviour):
    """Before a task that moves the robot relative to where it stands ("back up a little"), note the world's
    state, so that its :class:`GoalCheck` can tell how far the robot moved. Never fails: a state that cannot
    be read leaves the goal check to say so."""

    def __init__(self, plan: TaskPlan, *, name: str | None = None) -> None:
        super().__init__(name=name or "Note where the robot stands")
        self.plan = plan
        self._reading = _StateReading(f"start-{plan.task_id}")

    @property
    def state(self) -> WorldState | None:
        """The state when the task began (None before it was read, or when it could not be)."""
        return self._reading.state

    def initialise(self) -> None:
        """Start reading the world's state (when goals are checked at all)."""
        ctx = self._context
        if ctx is not None and ctx.read_state is not None:
            self._reading.start(ctx.read_state)
            self.feedback_message = "reading the world's state"

    def update(self) -> Status:
        """RUNNING while the state is being read, then SUCCESS."""
        if self._reading.reading:
            return Status.RUNNING
        self.feedback_message = "noted" if self._reading.state is not None else f"not noted: {self._reading.error}"
        return Status.SUCCESS


class GoalCheck(_RunBehaviour):
    """After a task's actions, check its goal against the world's reported state and record the verdict.

    The state is read on a helper thread (a get on ``world/state`` through the
    context's ``read_state``), so ``tick()`` never waits. SUCCESS when the goal
    holds, FAILURE (with the reason as feedback) when it does not or the state
    cannot be read; with no ``read_state`` in the context nothing is checked.
    ``start`` is the task's :class:`StartState`, for a goal that compares with
    where the robot stood when the task began.
    """

    def __init__(self, plan: TaskPlan, *, name: str | None = None, start: StartState | None = None) -> None:
        super().__init__(name=name or f"Goal of {plan.task_id} reached?")
        self.plan = plan
        self.start = start
        self._reading = _StateReading(f"goal-{plan.task_id}")
        self._started = False

    def initialise(self) -> None:
        """Start reading the world's state (only when there is a goal to check)."""
        self._started = False
        ctx = self._context
        if ctx is None or ctx.read_state is None or not self.plan.goal:
            return
        self._reading.start(ctx.read_state)
        self._started = True
        self.feedback_message = "reading the world's state"

    def update(self) -> Status:
        """RUNNING while the state is being read; then the verdict."""
        ctx = self._context
        if ctx is None or ctx.read_state is None:
            return Status.SUCCESS
        if not self.plan.goal:
            return self._verdict(ctx, True, "done (nothing in the world to check)")
        if self._reading.reading:
            return Status.RUNNING
        state = self._reading.state if self._started else None
        if state is None:
            return self._verdict(ctx, False, f"could not read the world's state to check it: {self._reading.error}")
        searches = [Search(r.args[0], r.args[-1], bool(r.outcome)) for r in ctx.log.records()
                    if r.action == "search" and r.result == "success" and r.args]
        achieved, reason = check_goal(self.plan.goal, state, searches, self.start.state if self.start else None)
        return self._verdict(ctx, achieved, reason)

    def _verdict(self, ctx: SkillContext, achieved: bool, reason: str) -> Status:
        ctx.outcomes.append(TaskOutcome(self.plan.task_id, achieved, reason, self.plan.description))
        self.feedback_message = reason
        return Status.SUCCESS if achieved else Status.FAILURE
