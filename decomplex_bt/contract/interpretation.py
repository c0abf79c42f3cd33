"""What the language stages produce: tasks, their arguments, and the control flow graph.

These dataclasses are the hand-off between the language pipeline
(:mod:`decomplex_bt.nlu`), the graph builder (:mod:`decomplex_bt.graph`) and
planning (:mod:`decomplex_bt.planning`). Their ``to_dict`` forms are the
Interpretation JSON fixed in docs/interpretation.md; ``from_dict`` reads it back, so a
hand-written or stored Interpretation can be planned like a parsed one.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

TASK_TYPES: tuple[str, ...] = (
    "motion",
    "bringing",
    "taking",
    "placing",
    "searching",
    "check_state",
    "switching",
    "opening",
    "closing",
)
"""The nine task types of docs/interpretation.md (every other token is ``O``)."""

CORE_ROLES: tuple[str, ...] = ("theme", "goal", "source", "beneficiary", "location", "state")
"""The six core argument roles of docs/interpretation.md."""

MOTION_ROLES: tuple[str, ...] = ("direction", "distance", "angle")
"""The roles of a relative motion ("turn **left**", "back up **a little**", "turn **90 degrees**")."""

DEPENDENCY_LABELS: tuple[str, ...] = (
    "conditional",
    "dependent_positive",
    "dependent_negative",
    "sequential",
)
"""The seed paper's Table I dependency labels."""

CONDITIONAL_TYPES: tuple[str, ...] = ("searching", "check_state")
"""Task types whose outcome (found / true) can choose a branch at run time."""


@dataclass(frozen=True)
class Span:
    """A piece of the instruction: its text and character offsets (end exclusive)."""

    text: str
    start: int
    end: int

    def to_dict(self) -> dict[str, Any]:
        return {"text": self.text, "start": self.start, "end": self.end}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Span:
        return cls(text=d["text"], start=int(d["start"]), end=int(d["end"]))


@dataclass(frozen=True)
class Argument:
    """A role-labelled span attached to one task (``resolved`` is filled by co-reference)."""

    role: str
    text: str
    start: int
    end: int
    resolved: str | None = None

    @property
    def value(self) -> str:
        """The argument's meaning after co-reference: the antecedent's text, else its own."""
        return self.resolved if self.resolved is not None else self.text

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"role": self.role, "text": self.text, "start": self.start, "end": self.end}
        if self.resolved is not None:
            d["resolved"] = self.resolved
        return d

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Argument:
        return cls(
            role=d["role"],
            text=d["text"],
            start=int(d["start"]),
            end=int(d["end"]),
            resolved=d.get("resolved"),
        )


@dataclass
class Task:
    """One task evoked by one word of the instruction.

    ``sentence`` is the index of the sentence the lexical unit stands in (the
    graph rules of docs/interpretation.md look for the nearest conditional in the same
    sentence first). ``confidence`` holds the models' marginal probabilities of
    the chosen ``type`` and ``dependency`` labels (1.0 for gold annotations).
    ``copy_of`` is set on a task the language stage made for one of several
    coordinated arguments ("bring me the keys and the phone"): the id of the
    task it copies, whose verb it shares (docs/interpretation.md).
    """

    id: str
    type: str
    lexical_unit: Span
    arguments: list[Argument] = field(default_factory=list)
    dependency: str = "sequential"
    sentence: int = 0
    confidence: dict[str, float] = field(default_factory=lambda: {"type": 1.0, "dependency": 1.0})
    copy_of: str | None = None

    def argument(self, role: str) -> Argument | None:
        """The first argument with ``role``, or None."""
        for arg in self.arguments:
            if arg.role == role:
                return arg
        return None

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {
            "id": self.id,
            "type": self.type,
            "lexical_unit": self.lexical_unit.to_dict(),
            "arguments": [a.to_dict() for a in self.arguments],
            "dependency": self.dependency,
            "sentence": self.sentence,
            "confidence": {k: round(float(v), 4) for k, v in self.confidence.items()},
        }
        if self.copy_of is not None:
            d["copy_of"] = self.copy_of
        return d

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Task:
        return cls(
            id=d["id"],
            type=d["type"],
            lexical_unit=Span.from_dict(d["lexical_unit"]),
            arguments=[Argument.from_dict(a) for a in d.get("arguments", [])],
            dependency=d.get("dependency", "sequential"),
            sentence=int(d.get("sentence", 0)),
            confidence=dict(d.get("confidence", {"type": 1.0, "dependency": 1.0})),
            copy_of=d.get("copy_of"),
        )


class Branching:
    """What every node with branches shares: a ``then`` list, an ``else_`` list and ``merged`` ids.

    Used by :class:`GraphNode` and by planning's ``PlanNode``, which add what
    the node is about (a task id, a task's plan). A node is conditional when it
    has branches (either may be empty); its JSON then has ``then`` and ``else``.
    """

    then: list[Any] | None
    else_: list[Any] | None
    merged: list[str]

    @property
    def is_conditional(self) -> bool:
        return self.then is not None or self.else_ is not None

    def walk(self) -> list[Any]:
        """This node and every node under it, depth first, then before else."""
        out = [self]
        for child in (self.then or []) + (self.else_ or []):
            out.extend(child.walk())
        return out

    def branches_to_dict(self, d: dict[str, Any]) -> dict[str, Any]:
        """``d`` with this node's ``then``/``else`` (when conditional) and ``merged`` (when any) added."""
        if self.is_conditional:
            d["then"] = [n.to_dict() for n in (self.then or [])]
            d["else"] = [n.to_dict() for n in (self.else_ or [])]
        if self.merged:
            d["merged"] = list(self.merged)
        return d

    @classmethod
    def branches_from_dict(cls, d: dict[str, Any]) -> dict[str, Any]:
        """The ``then``/``else_``/``merged`` constructor arguments read from ``d``."""
        conditional = "then" in d or "else" in d
        return {
            "then": [cls.from_dict(n) for n in d.get("then", [])] if conditional else None,  # type: ignore[attr-defined]
            "else_": [cls.from_dict(n) for n in d.get("else", [])] if conditional else None,  # type: ignore[attr-defined]
            "merged": list(d.get("merged", [])),
        }


@dataclass
class GraphNode(Branching):
    """One node of the control flow graph.

    A plain node only names its task. A conditional node also has ``then``
    (run when the task's outcome is positive) and ``else_`` (run when it is
    negative), and ``merged``: ids of later restatements of the same condition
    that were folded into it.
    """

    task: str
    then: list[GraphNode] | None = None
    else_: list[GraphNode] | None = None
    merged: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return self.branches_to_dict({"task": self.task})

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> GraphNode:
        return cls(task=d["task"], **cls.branches_from_dict(d))


@dataclass
class ControlFlowGraph:
    """The ordered top-level nodes the robot executes (docs/interpretation.md, ``graph``)."""

    nodes: list[GraphNode] = field(default_factory=list)

    def to_list(self) -> list[dict[str, Any]]:
        return [n.to_dict() for n in self.nodes]

    @classmethod
    def from_list(cls, items: list[dict[str, Any]]) -> ControlFlowGraph:
        return cls(nodes=[GraphNode.from_dict(n) for n in items])

    def walk(self) -> list[GraphNode]:
        """Every node, in execution-tree order."""
        out: list[GraphNode] = []
        for n in self.nodes:
            out.extend(n.walk())
        return out


@dataclass(frozen=True)
class Correction:
    """One word the spelling repair changed before the parse ("brng" → "bring").

    ``start``/``end`` are its offsets in the text as written,
    ``corrected_start``/``corrected_end`` those of its correction in the
    corrected text; ``confidence`` is in [0, 1] (below the planner's threshold
    the user is asked, docs/interpretation.md).
    """

    original: str
    corrected: str
    start: int
    end: int
    corrected_start: int
    corrected_end: int
    confidence: float

    def to_dict(self) -> dict[str, Any]:
        return {
            "original": self.original,
            "corrected": self.corrected,
            "start": self.start,
            "end": self.end,
            "corrected_start": self.corrected_start,
            "corrected_end": self.corrected_end,
            "confidence": round(float(self.confidence), 4),
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Correction:
        start = int(d["start"])
        return cls(
            original=d["original"],
            corrected=d["corrected"],
            start=start,
            end=int(d["end"]),
            corrected_start=int(d.get("corrected_start", start)),
            corrected_end=int(d.get("corrected_end", start + len(d["corrected"]))),
            confidence=float(d.get("confidence", 1.0)),
        )


@dataclass
class Interpretation:
    """An instruction with its tasks (textual order) and its control flow graph.

    When spelling repair changed words, ``instruction`` is the corrected text
    (every span's offsets point into it), ``original_instruction`` the text as
    written and ``corrections`` each change; otherwise those two stay empty and
    out of the JSON.
    """

    instruction: str
    tasks: list[Task] = field(default_factory=list)
    graph: ControlFlowGraph = field(default_factory=ControlFlowGraph)
    original_instruction: str | None = None
    corrections: list[Correction] = field(default_factory=list)

    def task(self, task_id: str) -> Task:
        """The task with ``task_id`` (KeyError if there is none)."""
        for t in self.tasks:
            if t.id == task_id:
                return t
        raise KeyError(task_id)

    def to_dict(self) -> dict[str, Any]:
        """The Interpretation JSON of docs/interpretation.md (the spelling keys only when words were corrected)."""
        d: dict[str, Any] = {"instruction": self.instruction}
        if self.original_instruction is not None:
            d["original_instruction"] = self.original_instruction
        if self.corrections:
            d["corrections"] = [c.to_dict() for c in self.corrections]
        d["tasks"] = [t.to_dict() for t in self.tasks]
        d["graph"] = self.graph.to_list()
        return d

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Interpretation:
        return cls(
            instruction=d["instruction"],
            tasks=[Task.from_dict(t) for t in d.get("tasks", [])],
            graph=ControlFlowGraph.from_list(d.get("graph", [])),
            original_instruction=d.get("original_instruction"),
            corrections=[Correction.from_dict(c) for c in d.get("corrections", [])],
        )
