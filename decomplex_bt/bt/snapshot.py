"""Snapshots of a running tree: every node's status, parent, children and blackboard keys, as JSON.

A snapshot is built after every tick; :class:`SnapshotPublisher` publishes it
on ``bt/snapshot`` (through any :class:`Publisher`, e.g. a Zenoh session) and
records it to the run's sink only when it differs from the last one, so a
tree waiting on a long navigate costs nothing.
"""

from __future__ import annotations

import json
import time
from typing import Any, Protocol

import py_trees

from decomplex_bt.bt.behaviours import SkillAction
from decomplex_bt.bt.conditions import OutcomeIs
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.sink import EventSink, NullSink

Behaviour = py_trees.behaviour.Behaviour


class Publisher(Protocol):
    """Anything that puts a text payload on a key (a ``zenoh.Session`` is one)."""

    def put(self, key_expr: Any, payload: Any, /) -> Any:
        """Publish ``payload`` on ``key_expr``."""
        ...


def node_kind(node: Behaviour) -> str:
    """``sequence``, ``selector``, ``action`` or ``condition`` (a check or an outcome test)."""
    if isinstance(node, py_trees.composites.Selector):
        return "selector"
    if isinstance(node, py_trees.composites.Composite):
        return "sequence"
    if isinstance(node, OutcomeIs) or (isinstance(node, SkillAction) and node.action.name == "check"):
        return "condition"
    return "action"


def preorder(root: Behaviour) -> list[Behaviour]:
    """``root`` and every node under it, parents before children (py_trees' iterate() is post-order)."""
    out = [root]
    for child in root.children:
        out.extend(preorder(child))
    return out


def tree_snapshot(root: Behaviour, *, tick: int = 0) -> dict[str, Any]:
    """The JSON-able state of the tree under ``root`` (node ids are py_trees' UUIDs as text)."""
    nodes = []
    board: dict[str, Any] = {}
    for node in preorder(root):
        reads = sorted(k for c in node.blackboards for k in c.read)
        writes = sorted(k for c in node.blackboards for k in c.write)
        entry: dict[str, Any] = {
            "id": str(node.id),
            "name": node.name,
            "kind": node_kind(node),
            "status": node.status.value.lower(),
            "parent": str(node.parent.id) if node.parent is not None else None,
            "children": [str(c.id) for c in node.children],
            "reads": reads,
            "writes": writes,
            "message": node.feedback_message,
        }
        if isinstance(node, SkillAction):
            entry["action"] = node.action.to_dict()
        nodes.append(entry)
        for key in writes:
            if py_trees.blackboard.Blackboard.exists(key):
                board[key] = py_trees.blackboard.Blackboard.get(key)
    return {"tick": tick, "status": root.status.value.lower(), "nodes": nodes, "blackboard": board}


class SnapshotPublisher:
    """Publishes a tree's snapshot on ``keys.bt_snapshot`` and the sink whenever it changed."""

    def __init__(self, keys: RobotKeys, *, session: Publisher | None = None,
                 sink: EventSink | None = None, extra: dict[str, Any] | None = None) -> None:
        self.keys = keys
        self.extra = dict(extra or {})  # e.g. the instruction id, so viewers tell runs apart
        self.session = session
        self.sink = sink or NullSink()
        self._last: tuple[tuple[Any, str], ...] | None = None
        self.published = 0

    def __call__(self, root: Behaviour, tick: int) -> bool:
        """Snapshot ``root``; publish and record it if it changed. True when it was published."""
        # Statuses and messages decide whether anything changed; the full JSON is built only then.
        fingerprint = tuple((node.status, node.feedback_message) for node in preorder(root))
        if fingerprint == self._last:
            return False
        self._last = fingerprint
        snapshot = {**self.extra, **tree_snapshot(root, tick=tick), "time": time.time()}
        self.sink.record(self.keys.bt_snapshot, snapshot)
        if self.session is not None:
            try:
                self.session.put(self.keys.bt_snapshot, json.dumps(snapshot, default=str))
            except Exception:  # a closed session must not stop the tree; the sink still has it
                pass
        self.published += 1
        return True
