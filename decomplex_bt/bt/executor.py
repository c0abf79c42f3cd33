"""Executor: ticks a compiled tree against the world until it ends, is cancelled, or runs out of time.

Ticking is cheap (py_trees visits each node in microseconds) and never
blocks: the skill behaviours poll their replies, so the loop ticks every
``period_s`` (the first tick at once) and reacts to a cancel within one
period. After the first tick it steps aside for a moment
(:data:`FIRST_TICK_YIELD_S`) before the tick's bookkeeping, so a world in the
same process takes the first request without waiting for it. A cancelled or
overdue tree is stopped with INVALID, which makes the running skill put a
cancel to the world.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import py_trees

from decomplex_bt.bt.behaviours import SkillAction
from decomplex_bt.bt.conditions import OutcomeIs
from decomplex_bt.bt.context import SkillContext
from decomplex_bt.bt.snapshot import SnapshotPublisher

Status = py_trees.common.Status
TickHook = Callable[[py_trees.trees.BehaviourTree, int], None]

DEFAULT_PERIOD_S = 0.01

#: after the first tick has sent the run's first request, the executor lets go of the interpreter this
#: long before it snapshots and reports the tick: a world in the same process (``serve``'s and ``run``'s
#: embedded one) needs the GIL to take the request, and would otherwise wait for that bookkeeping
FIRST_TICK_YIELD_S = 0.001


@dataclass
class ExecutionResult:
    """How a tree run ended: ``status`` is ``success`` or ``failure``; ``actions`` is the action log."""

    status: str
    actions: list[dict[str, Any]] = field(default_factory=list)
    failed_node: str | None = None
    message: str = ""
    ticks: int = 0
    wall_s: float = 0.0
    cancelled: bool = False
    timed_out: bool = False

    @property
    def ok(self) -> bool:
        """True when the tree succeeded."""
        return self.status == "success"


class _FailureWatcher(py_trees.visitors.VisitorBase):
    """Remembers the last leaf that failed (a skill before an outcome test) and why."""

    def __init__(self) -> None:
        super().__init__(full=False)
        self.node: py_trees.behaviour.Behaviour | None = None

    def run(self, behaviour: py_trees.behaviour.Behaviour) -> None:
        """Called by py_trees for every node visited in a tick."""
        if behaviour.status != Status.FAILURE or behaviour.children:
            return
        # An outcome test failing is how the other branch is chosen; it only
        # explains the run when no skill failed.
        if isinstance(behaviour, SkillAction) or self.node is None or isinstance(self.node, OutcomeIs):
            self.node = behaviour


def execute(
    tree: py_trees.trees.BehaviourTree,
    context: SkillContext,
    *,
    publisher: SnapshotPublisher | None = None,
    period_s: float = DEFAULT_PERIOD_S,
    deadline_s: float | None = None,
    cancel: threading.Event | None = None,
    on_tick: TickHook | None = None,
) -> ExecutionResult:
    """Run ``tree`` to its end and return what happened (never raises for a failing robot)."""
    cancel = cancel or threading.Event()
    watcher = _FailureWatcher()
    tree.visitors.append(watcher)
    started = time.monotonic()
    end = started + deadline_s if deadline_s is not None else None
    ticks = 0
    cancelled = timed_out = False
    interrupted: str | None = None
    tree.setup(context=context)
    try:
        while True:
            tree.tick()
            ticks += 1
            if ticks == 1 and tree.root.status == Status.RUNNING:
                cancel.wait(FIRST_TICK_YIELD_S)
            _observe(tree, ticks, publisher, on_tick)
            if tree.root.status in (Status.SUCCESS, Status.FAILURE):
                break
            if cancel.is_set():
                cancelled = True
            elif end is not None and time.monotonic() > end:
                timed_out = True
            if cancelled or timed_out:
                tip = tree.root.tip()
                interrupted = tip.name if tip is not None else None
                tree.root.stop(Status.INVALID)
                _observe(tree, ticks, publisher, on_tick)
                break
            cancel.wait(period_s)
    finally:
        if tree.root.status == Status.RUNNING:  # left by an exception: still cancel what the world is doing
            tree.root.stop(Status.INVALID)
        tree.shutdown()
    wall = time.monotonic() - started
    actions = [r.to_dict() for r in context.log.records()]
    if tree.root.status == Status.SUCCESS:
        return ExecutionResult("success", actions, ticks=ticks, wall_s=wall)
    if cancelled or timed_out:
        what = "cancelled" if cancelled else f"did not finish within {deadline_s:g} s"
        return ExecutionResult("failure", actions, failed_node=interrupted, message=what, ticks=ticks,
                               wall_s=wall, cancelled=cancelled, timed_out=timed_out)
    node = watcher.node
    return ExecutionResult("failure", actions, failed_node=node.name if node else tree.root.name,
                           message=(node.feedback_message if node else "") or "the behaviour tree failed",
                           ticks=ticks, wall_s=wall)


def _observe(tree: py_trees.trees.BehaviourTree, ticks: int, publisher: SnapshotPublisher | None,
             on_tick: TickHook | None) -> None:
    if publisher is not None:
        publisher(tree.root, ticks)
    if on_tick is not None:
        on_tick(tree, ticks)

