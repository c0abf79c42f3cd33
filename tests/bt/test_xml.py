"""BehaviorTree.CPP v4 XML export: well-formed, same structure as the tree, a complete TreeNodesModel,
and readable by py_trees' own (experimental) BehaviorTree.CPP XML parser."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import py_trees
from py_trees.parsers.behaviour_tree_xml import parse_behaviour_tree_xml
from py_trees.ports import PortInformation, PortsMixin

from decomplex_bt.bt.compiler import compile_plan
from decomplex_bt.bt.snapshot import node_kind
from decomplex_bt.bt.xml import tree_to_xml

_KIND_OF_TAG = {"Sequence": "sequence", "Fallback": "selector"}


def shape_of_tree(node: py_trees.behaviour.Behaviour) -> tuple:
    kind = node_kind(node)
    kind = "leaf" if kind in ("action", "condition") else kind
    return (kind, node.name, tuple(shape_of_tree(c) for c in node.children))


def shape_of_xml(element: ET.Element) -> tuple:
    return (_KIND_OF_TAG.get(element.tag, "leaf"), element.get("name"), tuple(shape_of_xml(c) for c in element))


def test_xml_has_the_btcpp4_frame_and_the_trees_structure(pen_plan, apartment):
    tree = compile_plan(pen_plan, world=apartment)
    document = ET.fromstring(tree_to_xml(tree.root))
    assert document.tag == "root"
    assert document.get("BTCPP_format") == "4" and document.get("main_tree_to_execute") == "MainTree"
    (main,) = document.findall("BehaviorTree")
    assert main.get("ID") == "MainTree" and len(main) == 1
    assert shape_of_xml(main[0]) == shape_of_tree(tree.root)
    pick = main.find(".//Pick")
    assert pick is not None and pick.attrib == {"name": "Pick pen", "object": "pen", "place": "desk"}
    search = main.find(".//Search")
    outcome_test = main.find(".//OutcomeIs")
    assert search.get("outcome") == outcome_test.get("outcome") == "{outcome_t1}"


def test_tree_nodes_model_declares_every_leaf_with_its_ports(pen_plan):
    document = ET.fromstring(tree_to_xml(compile_plan(pen_plan).root))
    models = {m.get("ID"): m for m in document.find("TreeNodesModel")}
    leaves = [e for e in document.find("BehaviorTree").iter()
              if e.tag not in ("BehaviorTree", "Sequence", "Fallback")]
    assert leaves
    for leaf in leaves:
        model = models[leaf.tag]
        ports = {p.get("name") for p in model}
        assert set(leaf.attrib) - {"name"} <= ports, leaf.tag
    assert models["OutcomeIs"].tag == "Condition" and models["Pick"].tag == "Action"


def _registry(xml_text: str) -> dict[str, type]:
    """A py_trees node class per TreeNodesModel entry, with the declared ports (the parser needs PortsMixin)."""
    registry = {}
    for model in ET.fromstring(xml_text).find("TreeNodesModel"):
        inputs = {p.get("name"): PortInformation(data_type=str, required=False) for p in model.iter("input_port")}
        outputs = {p.get("name"): PortInformation(data_type=bool, required=False) for p in model.iter("output_port")}
        leaf = type(model.get("ID"), (PortsMixin, py_trees.behaviour.Behaviour),
                    {"INPUT_PORTS": inputs, "OUTPUT_PORTS": outputs,
                     "update": lambda self: py_trees.common.Status.SUCCESS}, register=False)
        registry[model.get("ID")] = leaf
    return registry


def test_py_trees_btcpp_parser_reads_the_export_back(pen_plan, tmp_path):
    tree = compile_plan(pen_plan)
    text = tree_to_xml(tree.root)
    path = tmp_path / "tree.xml"
    path.write_text(text)
    parsed = parse_behaviour_tree_xml(str(path), node_registry=_registry(text))

    def strip(shape: tuple, prefix: str = "") -> tuple:
        kind, name, children = shape
        # the parser prefixes each name with its parents' ("<root>.then.found")
        own = name.removeprefix(prefix + ".") if prefix else name
        return (kind, own, tuple(strip(c, name) for c in children))

    assert strip(shape_of_tree(parsed)) == shape_of_tree(tree.root)
    assert isinstance(parsed.children[0].children[-1], py_trees.composites.Selector)
