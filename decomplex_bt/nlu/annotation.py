"""What the trainer and the evaluation read of an annotated instruction.

A corpus example (:class:`decomplex_bt.corpus.Example`, also what the HuRIC
reader returns) is one. Naming only what is read keeps the language package
free of the corpus package: the corpus tools parse with this package's spaCy
loader, never the other way round.
"""

from __future__ import annotations

from typing import Any, Protocol

from decomplex_bt.contract.interpretation import ControlFlowGraph, Task


class AnnotatedInstruction(Protocol):
    """One instruction with its gold tasks and graph."""

    @property
    def id(self) -> str:
        """A name unique in its corpus."""
        ...

    @property
    def text(self) -> str:
        """The instruction; the tasks' offsets point into it."""
        ...

    @property
    def tasks(self) -> list[Task]:
        """The gold tasks with their arguments and dependency labels."""
        ...

    @property
    def graph(self) -> ControlFlowGraph:
        """The gold control flow graph."""
        ...

    def to_dict(self) -> dict[str, Any]:
        """The whole annotation as JSON (what a model's corpus hash is computed from)."""
        ...
