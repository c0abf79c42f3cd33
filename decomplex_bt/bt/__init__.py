"""Behaviour trees: compile an ExecutionPlan into py_trees, run it against the world over Zenoh.

:func:`compile_plan` builds the tree, :func:`execute` ticks it, and the
display/xml/snapshot modules show it to people, Groot2 and viewers.
"""

from decomplex_bt.bt.behaviours import SkillAction
from decomplex_bt.bt.compiler import compile_plan
from decomplex_bt.bt.conditions import OutcomeIs
from decomplex_bt.bt.context import ActionLog, ActionRecord, SkillContext
from decomplex_bt.bt.display import dot_source, text_tree, write_dot, write_png
from decomplex_bt.bt.executor import ExecutionResult, execute
from decomplex_bt.bt.snapshot import SnapshotPublisher, tree_snapshot
from decomplex_bt.bt.xml import tree_to_xml

__all__ = [
    "ActionLog",
    "ActionRecord",
    "ExecutionResult",
    "OutcomeIs",
    "SkillAction",
    "SkillContext",
    "SnapshotPublisher",
    "compile_plan",
    "dot_source",
    "execute",
    "text_tree",
    "tree_snapshot",
    "tree_to_xml",
    "write_dot",
    "write_png",
]
