"""Showing a behaviour tree: text with node statuses, Graphviz dot text, and PNG through ``dot``."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import py_trees

from decomplex_bt.contract.errors import ExecutionError

Behaviour = py_trees.behaviour.Behaviour


def text_tree(root: Behaviour, *, show_status: bool = False, unicode: bool = True) -> str:
    """The tree as indented text (py_trees.display), with each node's status when ``show_status``."""
    render = py_trees.display.unicode_tree if unicode else py_trees.display.ascii_tree
    return render(root, show_status=show_status)


def stdout_is_utf8() -> bool:
    """Whether unicode status marks (✓ ✕) can be printed on stdout without an encoding error."""
    return (getattr(sys.stdout, "encoding", None) or "").lower().replace("-", "") == "utf8"


def dot_source(root: Behaviour) -> str:
    """Graphviz dot text of the tree (py_trees' node shapes: boxes for sequences, octagons for selectors...)."""
    graph = py_trees.display.dot_tree(root)
    memory = py_trees.display.unicode_symbols["memory"]
    for node in graph.get_nodes():
        # Every composite here has memory; the circled M has no glyph in Graphviz's default fonts.
        label = node.get_label()  # type: ignore[attr-defined]  # pydot makes its get_/set_ methods at run time
        if label and memory in label:
            node.set_label(  # type: ignore[attr-defined]
                label.replace(memory + " ", "").replace(memory, ""))
    return str(graph.to_string())


def write_dot(root: Behaviour, path: str | Path) -> Path:
    """Write the dot text to ``path``."""
    path = Path(path)
    try:
        path.write_text(dot_source(root), encoding="utf-8")
    except OSError as exc:
        raise ExecutionError(f"cannot write the dot file {path}: {exc.strerror}") from exc
    return path


def write_png(root: Behaviour, path: str | Path) -> Path:
    """Render the tree to a PNG with Graphviz's ``dot`` (ExecutionError when it is not installed)."""
    dot = shutil.which("dot")
    if dot is None:
        raise ExecutionError("PNG output needs Graphviz's 'dot' program: install graphviz "
                             "(e.g. apt-get install graphviz) or use --dot FILE instead")
    path = Path(path)
    try:
        done = subprocess.run([dot, "-Tpng", "-o", str(path)], input=dot_source(root).encode("utf-8"),
                              capture_output=True, timeout=60, check=False)
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise ExecutionError(f"Graphviz's dot could not render {path}: {exc}") from exc
    if done.returncode != 0:
        raise ExecutionError(f"Graphviz's dot could not render {path}: "
                             f"{done.stderr.decode('utf-8', 'replace').strip()}")
    return path
