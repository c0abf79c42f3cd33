"""OutcomeIs: the branch test of a conditional, reading the outcome its search/check stored."""

from __future__ import annotations

import py_trees

from decomplex_bt.bt.blackboard import DEFAULT_NAMESPACE, attach_outcome_client, outcome_key

Status = py_trees.common.Status


class OutcomeIs(py_trees.behaviour.Behaviour):
    """SUCCESS when conditional task ``task_id``'s outcome equals ``expected``, else FAILURE (never RUNNING).

    ``key`` is the blackboard key the task's search/check wrote (the compiler
    passes its tree's own); by default the key in the shared namespace.
    """

    def __init__(self, task_id: str, expected: bool, *, key: str | None = None, name: str | None = None) -> None:
        super().__init__(name=name or f"{task_id} is {'positive' if expected else 'negative'}")
        self.task_id = task_id
        self.expected = expected
        self.key = key or outcome_key(DEFAULT_NAMESPACE, task_id)
        self._board = attach_outcome_client(self, self.key, py_trees.common.Access.READ)

    def shutdown(self) -> None:
        """Drop this behaviour's blackboard registration (a tree is run once)."""
        self._board.unregister(clear=True)

    def update(self) -> Status:
        """Compare the stored outcome with the expected one (a missing outcome is FAILURE)."""
        if not self._board.exists(self.key):
            self.feedback_message = f"no outcome for {self.task_id} yet"
            return Status.FAILURE
        value = bool(self._board.get(self.key))
        self.feedback_message = f"outcome {value}"
        return Status.SUCCESS if value == self.expected else Status.FAILURE
