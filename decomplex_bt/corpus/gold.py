"""The gold control flow graph of an annotation, computed by the project's graph rules.

The graph is never written by hand: :func:`decomplex_bt.graph.build_graph`
derives it from the labels (docs/interpretation.md). This module is the single place
the corpus tools call it from.
"""

from __future__ import annotations

from decomplex_bt.contract.interpretation import ControlFlowGraph, Task
from decomplex_bt.graph import build_graph


def gold_graph(tasks: list[Task], text: str | None = None) -> ControlFlowGraph:
    """The control flow graph of ``tasks`` (in ``text``) by the docs/interpretation.md rules (with merging)."""
    return build_graph(tasks, merge=True, text=text)
