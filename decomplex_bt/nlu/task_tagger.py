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


CHECK_COMPLEMENT_MARKS = frozenset({"if", "whether"})
"""The words that open what a check verb checks ("check **if** the door is open")."""


def _checked_copula(df: DocFeatures, i: int, checks: Sequence[int]) -> bool:
    """Whether token ``i`` is the copula of what an earlier check_state verb checks.

    "check if there's milk", "see whether the lamp is on", "find out if the
    door is locked": the check verb is the one task (docs/annotation.md), its
    complement's copula none. The copula's own clause opens with "if" /
    "whether" right after the check verb (a particle aside), in the same
    clause of the same sentence; a restatement ("..., and if it is, ...") is
    a task of its own.
    """
    for c in checks:
        if c >= i or c not in df.ancestors[i] or df.sentence_of[c] != df.sentence_of[i]:
            continue
        if any(w in _CLAUSE_BREAKS for w in df.words[c + 1 : i]):
            continue
        chain = [i, *df.ancestors[i][: df.ancestors[i].index(c)]]
        if any(df.deps[t] == "conj" for t in chain):
            continue
        own = [i, *(df.ancestors[i][:1] if df.deps[i] in ("aux", "auxpass") else ())]
        marks = [k for t in own for k in df.children[t] if df.deps[k] == "mark" and df.words[k] in CHECK_COMPLEMENT_MARKS]
        if any(c < k and all(df.deps[j] == "prt" for j in range(c + 1, k)) for k in marks):
            return True
    return False


_CLAUSE_BREAKS = frozenset({".", ";", "!", "?", ","})


def one_task_per_check(df: DocFeatures, mentions: list[TaskMention]) -> list[TaskMention]:
    """``mentions`` without the copulas of what a check verb checks (:func:`_checked_copula`)."""
    checks = [m.token for m in mentions if m.type == "check_state"]
    if len(checks) < 2:
        return mentions
    return [m for m in mentions if m.type != "check_state" or not _checked_copula(df, m.token, checks)]


def mention_tasks(df: DocFeatures, mentions: list[TaskMention]) -> list[Task]:
    """Tasks (ids t0.., textual order, no arguments yet) for the tagged mentions.

    "check if X is Y" is one task, the check verb's (:func:`one_task_per_check`).
    """
    tasks = []
    for k, m in enumerate(one_task_per_check(df, mentions)):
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
