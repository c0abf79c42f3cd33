"""``decomplex-bt parse``: JSON, JSON Lines batches, the readable view, and errors as one line."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from decomplex_bt.cli import main

DOCS_EXAMPLE_TEXT = "Bring me some coffee if it is hot"


def _run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(["parse", *argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_json_is_the_interpretation(capsys) -> None:
    code, out, _ = _run(capsys, "--json", DOCS_EXAMPLE_TEXT)
    assert code == 0
    d = json.loads(out)
    assert d["instruction"] == DOCS_EXAMPLE_TEXT
    assert [(t["id"], t["type"], t["dependency"]) for t in d["tasks"]] == [
        ("t0", "bringing", "dependent_positive"),
        ("t1", "check_state", "conditional"),
    ]
    assert d["graph"] == [{"task": "t1", "then": [{"task": "t0"}], "else": []}]


def test_batch_gives_json_lines_in_order(capsys, tmp_path) -> None:
    batch = tmp_path / "in.txt"
    lines = ["Go to the kitchen", "", "Open the fridge and take the milk", "Switch off the lamp"]
    batch.write_text("\n".join(lines) + "\n", encoding="utf-8")
    code, out, _ = _run(capsys, "--json", "--batch", str(batch))
    assert code == 0
    rows = [json.loads(line) for line in out.splitlines()]
    assert [r["instruction"] for r in rows] == lines
    assert rows[1] == {"instruction": "", "tasks": [], "graph": []}
    assert [t["type"] for t in rows[2]["tasks"]] == ["opening", "taking"]


def test_readable_view_shows_tags_and_the_graph_tree(capsys) -> None:
    text = "Bring me a pen if you can find it on the table; if you cannot, search the drawer."
    code, out, _ = _run(capsys, text)
    assert code == 0
    assert "t0:bringing" in out and "t0:B-beneficiary" in out and "t1:B-location" in out
    tree = out[out.index("graph:"):]
    assert "if find(it=a pen, on the table):" in tree
    assert tree.index("then") < tree.index("bring(me, a pen)") < tree.index("else") < tree.index("search(the drawer)")


def test_options_reach_the_interpreter(capsys) -> None:
    text = "If you find a pen, bring it to me; if you cannot find one, search the drawer."
    _, merged, _ = _run(capsys, "--json", text)
    _, plain, _ = _run(capsys, "--json", "--no-merge", "--association", "naive", "--dependency-model", "tf", text)
    assert "merged" in json.dumps(json.loads(merged)["graph"])
    assert "merged" not in json.dumps(json.loads(plain)["graph"])


@pytest.mark.parametrize(
    "argv",
    [
        ["parse"],  # neither TEXT nor --batch
        ["parse", "--batch", "/nonexistent/batch.txt"],
        ["parse", "--models", "/nonexistent/models", "go home"],
        ["parse", "go\x01home"],
        ["parse", "x" * 10_001],
    ],
)
def test_bad_input_exits_2_with_one_line(argv, capsys) -> None:
    assert main(argv) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert len(err.strip().splitlines()) == 1 and err.startswith("decomplex-bt parse: ")


def test_bad_batch_line_is_named(capsys, tmp_path) -> None:
    batch = tmp_path / "in.txt"
    batch.write_text("Go to the kitchen\nopen the \x07door\n", encoding="utf-8")
    assert main(["parse", "--json", "--batch", str(batch)]) == 2
    out, err = capsys.readouterr()
    assert out == "" and "instruction 2:" in err and "U+0007" in err


def test_binary_batch_file_is_refused_without_traceback(tmp_path) -> None:
    junk = tmp_path / "junk.bin"
    junk.write_bytes(b"\xff\xfe\x00\x81binary")
    proc = subprocess.run(
        [sys.executable, "-m", "decomplex_bt", "parse", "--json", "--batch", str(junk)],
        capture_output=True, text=True, timeout=120,
    )
    assert proc.returncode == 2
    assert proc.stdout == ""
    assert "Traceback" not in proc.stderr and "not UTF-8" in proc.stderr
