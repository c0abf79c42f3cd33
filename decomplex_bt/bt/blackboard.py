"""Where a conditional task's outcome lives between its search/check and the branch choice.

py_trees' blackboard is one store per process, so every compiled tree gets
its own namespace (``/decomplex/<tree id>``): two instructions running in one
service never read each other's outcomes.
"""

from __future__ import annotations

import uuid

import py_trees

DEFAULT_NAMESPACE = "/decomplex/shared"
"""The namespace of behaviours built outside a compiled tree (one tree at a time)."""


def new_namespace() -> str:
    """A fresh blackboard namespace for one compiled tree."""
    return f"/decomplex/tree_{uuid.uuid4().hex[:12]}"


def outcome_key(namespace: str, task_id: str) -> str:
    """The blackboard key holding the outcome (True = found / true) of conditional task ``task_id``."""
    return f"{namespace}/outcome/{task_id}"


def attach_outcome_client(
    behaviour: py_trees.behaviour.Behaviour, key: str, access: py_trees.common.Access
) -> py_trees.blackboard.Client:
    """A blackboard client on ``behaviour`` registered for ``key`` (so displays show who reads/writes it)."""
    client = behaviour.attach_blackboard_client(name=behaviour.name)
    client.register_key(key=key, access=access)
    return client
