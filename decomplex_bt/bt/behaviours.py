"""SkillAction: one robot skill asked of the world over Zenoh, as a non-blocking behaviour.

``initialise`` sends the request (a Zenoh ``get`` on ``world/skill/<name>``);
the reply arrives on a Zenoh thread and only lands in a locked slot; every
tick reads the slot, so ``tick()`` never waits. A preempted action (stopped
with INVALID while waiting) or one that outlasts its timeout puts a cancel
for its request on ``world/cancel``.
"""

from __future__ import annotations

import json
import threading
import time
import uuid
from typing import Any

import py_trees
import zenoh

from decomplex_bt.bt.blackboard import attach_outcome_client
from decomplex_bt.bt.context import ActionRecord, SkillContext
from decomplex_bt.bt.names import action_label
from decomplex_bt.contract.errors import ExecutionError
from decomplex_bt.contract.plan import Action

Status = py_trees.common.Status
_GRACE_S = 1.0


class _ReplySlot:
    """Filled from Zenoh's threads, read from the ticking thread."""

    def __init__(self, request_id: str) -> None:
        self.request_id = request_id
        self._lock = threading.Lock()
        self._reply: dict[str, Any] | None = None
        self._error: str | None = None
        self._closed = False

    def on_reply(self, reply: zenoh.Reply) -> None:
        """Zenoh's reply callback."""
        # Runs on a Zenoh thread: decode and store, nothing else.
        if reply.ok is not None:
            try:
                data = json.loads(reply.ok.payload.to_bytes())
            except ValueError as exc:
                self.store(error=f"the world sent a reply that is not JSON ({exc})")
                return
            if not isinstance(data, dict):
                self.store(error="the world sent a reply that is not a JSON object")
            elif data.get("request_id") not in (None, self.request_id):
                return  # an answer to someone else's request
            else:
                self.store(reply=data)
        else:
            self.store(error=f"the world answered with an error: {reply.err.payload.to_string()}")

    def on_close(self) -> None:
        """Zenoh's end-of-query callback (after the last reply, or on timeout)."""
        with self._lock:
            self._closed = True

    def store(self, *, reply: dict[str, Any] | None = None, error: str | None = None) -> None:
        """Keep the first reply or error; later ones are ignored."""
        with self._lock:
            if self._reply is None and self._error is None:
                self._reply, self._error = reply, error

    def read(self) -> tuple[dict[str, Any] | None, str | None, bool]:
        """(reply, error, query closed)."""
        with self._lock:
            return self._reply, self._error, self._closed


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
        self._slot: _ReplySlot | None = None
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
            raise ExecutionError(f"behaviour '{self.name}' was ticked before the tree was set up with a session")
        request_id = uuid.uuid4().hex
        self._slot = _ReplySlot(request_id)
        self._record = ActionRecord(action=self.action.name, args=list(self.action.args),
                                    started=time.time(), request_id=request_id, node=self.name)
        ctx.log.append(self._record)
        # The world's own guard (timeout_s) and Zenoh's query timeout come a second after ours, so
        # the message a person reads is ours, naming the skill; our cancel then stops the world.
        request = {"request_id": request_id, "args": list(self.action.args),
                   "timeout_s": ctx.skill_timeout_s + _GRACE_S}
        ctx.sink.record(ctx.keys.skill_request(self.action.name), {"skill": self.action.name, **request})
        self._deadline = time.monotonic() + ctx.skill_timeout_s
        self.feedback_message = f"waiting for {self.action}"
        try:
            ctx.session.get(ctx.keys.skill(self.action.name),
                            zenoh.handlers.Callback(self._slot.on_reply, self._slot.on_close),
                            payload=json.dumps(request), timeout=ctx.skill_timeout_s + _GRACE_S)
        except Exception as exc:  # zenoh raises ZError when the session is closed
            self._slot.store(error=f"could not send {self.action} to the world: {exc}")

    def update(self) -> Status:
        """RUNNING until the reply, an error, the end of the query or the timeout."""
        assert self._slot is not None and self._context is not None
        reply, error, closed = self._slot.read()
        if reply is not None:
            return self._finish_with_reply(reply)
        if error is not None:
            return self._fail(error)
        if closed:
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
        cancel = {"request_id": self._record.request_id}
        ctx.sink.record(ctx.keys.skill_cancel, {"skill": self.action.name, **cancel})
        try:
            ctx.session.put(ctx.keys.skill_cancel, json.dumps(cancel))
        except Exception:  # a closed session: the world is gone, nothing left to cancel
            pass

    def shutdown(self) -> None:
        """Drop this behaviour's blackboard registration (a tree is run once)."""
        if self._board is not None:
            self._board.unregister(clear=True)

    def _finish_with_reply(self, reply: dict[str, Any]) -> Status:
        assert self._record is not None and self._context is not None
        ctx, record = self._context, self._record
        ctx.sink.record(ctx.keys.skill_reply(self.action.name), reply)
        record.sim_time = reply.get("sim_time")
        outcome = reply.get("outcome")
        record.outcome = bool(outcome) if outcome is not None else None
        if reply.get("result") != "success":
            return self._fail(str(reply.get("message") or f"{self.action} failed"))
        record.result, record.message, record.ended = "success", str(reply.get("message") or ""), time.time()
        if self._board is not None and self.outcome_key is not None:
            self._board.set(self.outcome_key, bool(outcome))
            self.feedback_message = f"outcome: {bool(outcome)}"
        else:
            self.feedback_message = "done"
        return Status.SUCCESS

    def _fail(self, message: str) -> Status:
        assert self._record is not None
        self._record.result, self._record.message, self._record.ended = "failure", message, time.time()
        self.feedback_message = message
        return Status.FAILURE
