"""OutcomeIs reads the outcome a search/check stored and never runs long."""

from __future__ import annotations

import py_trees

from decomplex_bt.bt.blackboard import new_namespace, outcome_key
from decomplex_bt.bt.conditions import OutcomeIs

Status = py_trees.common.Status


def test_outcome_is_compares_the_stored_outcome():
    key = outcome_key(new_namespace(), "t0")
    positive, negative = OutcomeIs("t0", True, key=key), OutcomeIs("t0", False, key=key)
    positive.tick_once()
    assert positive.status == Status.FAILURE and "no outcome for t0" in positive.feedback_message
    py_trees.blackboard.Blackboard.set(key, False)
    positive.tick_once()
    negative.tick_once()
    assert (positive.status, negative.status) == (Status.FAILURE, Status.SUCCESS)
    py_trees.blackboard.Blackboard.set(key, True)
    positive.tick_once()
    negative.tick_once()
    assert (positive.status, negative.status) == (Status.SUCCESS, Status.FAILURE)
    positive.shutdown()
    negative.shutdown()
    assert not py_trees.blackboard.Blackboard.exists(key)  # a finished tree leaves nothing behind


def test_default_key_is_the_tasks_key_in_the_shared_namespace():
    assert OutcomeIs("t7", True).key.endswith("/outcome/t7")
