"""SkillAction: one robot skill asked of the world through the run's skill client, as a non-blocking behaviour.

``initialise`` sends the request (:meth:`SkillClient.call
<decomplex_bt.contract.skills.SkillClient.call>`, which returns at once);
every tick polls the call, so ``tick()`` never waits. A preempted action
(stopped with INVALID while waiting) or one that outlasts its timeout sends a
cancel for its request.
"""

from __future__ import annotations

import time
import uuid
from typing import Any

import py_trees

from decomplex_bt.bt.blackboard import attach_outcome_client
from decomplex_bt.bt.context import ActionRecord, SkillContext
from decomplex_bt.bt.names import action_label
from decomplex_bt.contract.errors import ExecutionError
from decomplex_bt.contract.plan import Action
from decomplex_bt.contract.skills import SkillCall, SkillCancel, SkillReply, SkillRequest

Status = py_trees.common.Status
_GRACE_S = 1.0


class SkillAction(py_trees.behaviour.Behaviour):
    """Ask the world to run ``action``; SUCCESS/FAILURE when it replies, FAILURE after a bounded wait.

    With ``outcome_key`` (the search/check of a conditional task) the reply's
    ``outcome`` is written to the blackboard and the behaviour succeeds
    whenever the skill itself ran: "not found" or "false" is an outcome, not a
    failure.
    """

    def __init__(self, action: Action, *, name: str | None = None, outcome_key: str | None = None) -> None:
        super().__init__(name=name or action_label(action))
        self.action = action
        self.outcome_key = outcome_key
        self._board = (attach_outcome_client(self, outcome_key, py_trees.common.Access.WRITE)
                       if outcome_key else None)
        self._context: SkillContext | None = None
        self._call: SkillCall | None = None
        self._send_error: str | None = None
        self._record: ActionRecord | None = None
        self._deadline = 0.0

    def setup(self, **kwargs: Any) -> None:
        """Take the run's :class:`SkillContext` from ``tree.setup(context=...)``."""
        context = kwargs.get("context")
        if context is not None:
            self._context = context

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
        else:
            self.feedback_message = "done"
        return Status.SUCCESS

    def _fail(self, message: str) -> Status:
        assert self._record is not None
        self._record.result, self._record.message, self._record.ended = "failure", message, time.time()
        self.feedback_message = message
        return Status.FAILURE
