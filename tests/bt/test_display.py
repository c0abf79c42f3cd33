"""Text, dot and PNG renderings of a compiled tree."""

from __future__ import annotations

import shutil

import pytest

from decomplex_bt.bt.compiler import compile_plan
from decomplex_bt.bt.display import dot_source, text_tree, write_dot, write_png
from decomplex_bt.contract.errors import ExecutionError


def test_text_tree_lists_every_node_with_statuses(pen_plan):
    root = compile_plan(pen_plan).root
    text = text_tree(root, show_status=True)
    for name in ("Find pen at desk?", "Search desk for pen", "then or else", "not found", "Hand pen to user"):
        assert name in text
    assert text.count("[-]") >= 10  # INVALID before the first tick
    assert "-->" in text_tree(root, unicode=False)


def test_dot_names_every_node(pen_plan, tmp_path):
    root = compile_plan(pen_plan).root
    dot = dot_source(root)
    assert dot.startswith("digraph")
    assert '"Search desk for pen"' in dot and "then or else" in dot
    assert "\u24c2" not in dot  # no glyph for py_trees' memory mark in Graphviz fonts
    assert write_dot(root, tmp_path / "t.dot").read_text() == dot


def test_png_is_rendered_with_graphviz_or_refused_clearly(pen_plan, tmp_path):
    root = compile_plan(pen_plan).root
    if shutil.which("dot") is None:  # a machine without graphviz: the user gets the install hint
        with pytest.raises(ExecutionError, match="install graphviz"):
            write_png(root, tmp_path / "t.png")
        return
    path = write_png(root, tmp_path / "t.png")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_png_without_graphviz_is_a_clear_error(pen_plan, tmp_path, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path))  # a PATH with no dot on it: the situation a user without graphviz has
    with pytest.raises(ExecutionError, match="install graphviz"):
        write_png(compile_plan(pen_plan).root, tmp_path / "t.png")
