"""Stage 1, task identification: a CRF labels each token with a task type or ``O``.

One task per task-evoking word (docs/interpretation.md), so the labels need no BIO
prefix: the token labelled with a type is the task's lexical unit.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from spacy.tokens import Doc

from decomplex_bt.contract.interpretation import Span, Task
from decomplex_bt.nlu.crf import CRFModel
from decomplex_bt.nlu.features import DocFeatures, token_span
from decomplex_bt.nlu.model_files import TASK_MODEL_FILE
from decomplex_bt.nlu.task_features import task_items

OUTSIDE = "O"


@dataclass(frozen=True)
class TaskMention:
    """A task-evoking token: its index, the task type and the marginal of that label."""

    token: int
    type: str
    confidence: float


def task_labels(doc: Doc, tasks: list[Task]) -> list[str]:
    """Gold token labels of ``tasks``: the type at each lexical unit, ``O`` elsewhere."""
    labels = [OUTSIDE] * len(doc)
    for task in tasks:
        span = token_span(doc, task.lexical_unit.start, task.lexical_unit.end)
        if span is not None:
            labels[span[0]] = task.type
    return labels


def mention_tasks(df: DocFeatures, mentions: list[TaskMention]) -> list[Task]:
    """Tasks (ids t0.., textual order, no arguments yet) for the tagged mentions."""
    tasks = []
    for k, m in enumerate(mentions):
        i = m.token
        tasks.append(
            Task(
                id=f"t{k}",
                type=m.type,
                lexical_unit=Span(df.span_text(i, i + 1), df.token_starts[i], df.token_ends[i]),
                sentence=df.sentence_of[m.token],
                confidence={"type": m.confidence, "dependency": 1.0},
            )
        )
    return tasks


class TaskTagger:
    """The trained task CRF."""

    def __init__(self, model: CRFModel):
        self.model = model

    @classmethod
    def load(cls, models_dir: Path) -> TaskTagger:
        return cls(CRFModel.load(models_dir / TASK_MODEL_FILE))

    def tag(self, df: DocFeatures) -> list[TaskMention]:
        """The task-evoking tokens of one instruction, in textual order."""
        return self.tag_batch([df])[0]

    def tag_batch(self, dfs: Sequence[DocFeatures]) -> list[list[TaskMention]]:
        """:meth:`tag` of many instructions, the CRF run over all of them at once (:meth:`CRFModel.tag_batch`)."""
        tagged = self.model.tag_batch([task_items(df) for df in dfs])
        return [
            [
                TaskMention(token=i, type=label, confidence=confidence[i])
                for i, label in enumerate(labels)
                if label != OUTSIDE and df.pos[i] != "PUNCT"
            ]
            for df, (labels, confidence) in zip(dfs, tagged)
        ]
