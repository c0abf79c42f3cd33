"""The hand-off between the stages: tasks in, what a tagger reads out, its output back onto the tasks.

The argument stage and the dependency stage read each task only through its
lexical-unit token and its type (:class:`TaggingInput`); what they find goes
back onto copies of the tasks (:func:`with_tagged`). The interpreter, the
evaluation and the trainer all go through these two, so a task is placed on
the tokens, and a label with its confidence put on a task, the same way
everywhere.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import Any, NamedTuple

from decomplex_bt.contract.errors import InputError
from decomplex_bt.contract.interpretation import Argument, Task
from decomplex_bt.nlu.features import DocFeatures, token_span


def lexical_unit_tokens(df: DocFeatures, tasks: Sequence[Task]) -> list[int]:
    """Token index of each task's lexical unit (InputError if one is not on a token)."""
    out = []
    for task in tasks:
        i = df.char_to_token.get(task.lexical_unit.start)
        if i is None:
            span = token_span(df.doc, task.lexical_unit.start, task.lexical_unit.end)
            if span is None:
                raise InputError(f"task {task.id}: lexical unit {task.lexical_unit.text!r} is not a token of the text")
            i = span[0]
        out.append(i)
    return out


def tasks_on_tokens(df: DocFeatures, tasks: Sequence[Task]) -> list[Task]:
    """The ``tasks`` whose lexical unit covers a token of ``df``, in textual order (annotated tasks as the taggers take them)."""
    return sorted(
        (t for t in tasks if token_span(df.doc, t.lexical_unit.start, t.lexical_unit.end)),
        key=lambda t: t.lexical_unit.start,
    )


class TaggingInput(NamedTuple):
    """One instruction as the argument and dependency taggers read it."""

    features: DocFeatures
    lexical_units: Sequence[int]
    """The token of each task's lexical unit, in the order of the tasks."""
    types: Sequence[str]
    """The type of each task."""

    @classmethod
    def of(cls, df: DocFeatures, tasks: Sequence[Task]) -> TaggingInput:
        """What the taggers read of ``tasks`` (InputError if a lexical unit is not on a token of ``df``)."""
        return cls(df, lexical_unit_tokens(df, tasks), [t.type for t in tasks])


def with_tagged(
    tasks: Sequence[Task],
    arguments: Sequence[list[Argument]] | None = None,
    dependencies: Sequence[tuple[str, float]] | None = None,
) -> list[Task]:
    """Copies of ``tasks`` (one each) with what the taggers found for them, in the same order.

    ``arguments[k]`` becomes task k's arguments; ``dependencies[k]`` is its
    dependency label and that label's confidence (``confidence["dependency"]``).
    """
    out = []
    for k, task in enumerate(tasks):
        changes: dict[str, Any] = {}
        if arguments is not None:
            changes["arguments"] = arguments[k]
        if dependencies is not None:
            label, confidence = dependencies[k]
            changes["dependency"] = label
            changes["confidence"] = {**task.confidence, "dependency": confidence}
        out.append(replace(task, **changes))
    return out
