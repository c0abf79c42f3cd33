"""``decomplex-bt tree``: the compiled tree as text, dot and BehaviorTree.CPP XML, without running anything."""

from __future__ import annotations

import xml.etree.ElementTree as ET

from decomplex_bt.cli import main

TEXT = "Bring me a pen if you can find it on the desk; if you cannot, search the drawer."


def test_tree_prints_the_tree_and_writes_xml_and_dot(capsys, tmp_path):
    xml_path, dot_path = tmp_path / "t.xml", tmp_path / "t.dot"
    code = main(["tree", TEXT, "--world", "apartment", "--xml", str(xml_path), "--dot", str(dot_path)])
    out = capsys.readouterr().out
    assert code == 0
    assert "Find pen on desk?" in out and "then or else" in out and "Hand pen to user" in out
    document = ET.parse(xml_path).getroot()
    assert document.get("BTCPP_format") == "4"
    main_tree = document.find("BehaviorTree")
    assert main_tree.find(".//Fallback[@name='then or else']") is not None
    assert main_tree.find(".//Search[@object='pen'][@place='desk']") is not None
    assert dot_path.read_text().startswith("digraph") and "Find pen on desk?" in dot_path.read_text()


def test_tree_rejects_an_ungroundable_instruction_in_one_line(capsys):
    code = main(["tree", "Bring me the unicorn", "--world", "apartment"])
    err = capsys.readouterr().err
    assert code == 2 and "unicorn" in err and "Traceback" not in err
