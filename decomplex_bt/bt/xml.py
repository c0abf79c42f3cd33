"""Export a compiled tree as BehaviorTree.CPP v4 XML (opens in Groot2).

Composites become ``<Sequence>`` / ``<Fallback>``; each skill becomes a node
of its own tag (``<Pick name="Pick mug" object="mug" place="kitchen_table"/>``);
a conditional task's search/check writes its outcome to a blackboard entry
``{outcome_<task>}`` that its ``<OutcomeIs>`` tests read. A
``<TreeNodesModel>`` declares every node ID used, with its ports, as Groot2
expects.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

import py_trees

from decomplex_bt.bt.behaviours import GoalCheck, SkillAction, StartState
from decomplex_bt.bt.conditions import OutcomeIs
from decomplex_bt.bt.snapshot import node_kind
from decomplex_bt.contract.errors import ExecutionError
from decomplex_bt.contract.skills import SKILLS

Behaviour = py_trees.behaviour.Behaviour
MAIN_TREE = "MainTree"


@dataclass(frozen=True)
class NodeModel:
    """One entry of ``<TreeNodesModel>``: a node ID, whether it is an Action or a Condition, its ports."""

    id: str
    category: str
    inputs: tuple[str, ...]
    outputs: tuple[str, ...] = ()


#: skill name → its node model (input ports in the skill's argument order)
SKILL_MODELS: dict[str, NodeModel] = {
    "navigate": NodeModel("Navigate", "Action", ("place",)),
    "pick": NodeModel("Pick", "Action", ("object", "place")),
    "place_on": NodeModel("PlaceOn", "Action", ("object", "surface")),
    "place_in": NodeModel("PlaceIn", "Action", ("object", "container")),
    "open": NodeModel("Open", "Action", ("container",)),
    "close": NodeModel("Close", "Action", ("container",)),
    "switch_on": NodeModel("SwitchOn", "Action", ("appliance",)),
    "switch_off": NodeModel("SwitchOff", "Action", ("appliance",)),
    "hand_over": NodeModel("HandOver", "Action", ("object", "person")),
    "search": NodeModel("Search", "Action", ("object", "place"), ("outcome",)),
    "check": NodeModel("Check", "Condition", ("object", "relation", "value"), ("outcome",)),
}
OUTCOME_IS = NodeModel("OutcomeIs", "Condition", ("outcome", "expected"))
GOAL_REACHED = NodeModel("GoalReached", "Condition", ("task",))
START_STATE = NodeModel("NoteStartState", "Action", ("task",))


def skill_model(skill: str, arity: int) -> NodeModel:
    """The node model of ``skill``: its ports are the table row's parameters (a generic one, ports arg0..argN,
    for a skill not in the table)."""
    known = SKILL_MODELS.get(skill)
    if known is not None and len(known.inputs) == arity:
        return known
    tag = "".join(part.capitalize() for part in skill.split("_")) or "Skill"
    row = SKILLS.get(skill)
    if row is not None and len(row.params) == arity:  # a row added later (drive, turn, an extension's)
        return NodeModel(tag, "Action", row.param_names, ("outcome",) if row.condition else ())
    return NodeModel(tag, "Action", tuple(f"arg{i}" for i in range(arity)), ("outcome",))


def tree_to_xml(root: Behaviour) -> str:
    """The BehaviorTree.CPP v4 XML document of the tree under ``root``."""
    models: dict[str, NodeModel] = {}
    document = ET.Element("root", {"BTCPP_format": "4", "main_tree_to_execute": MAIN_TREE})
    main = ET.SubElement(document, "BehaviorTree", {"ID": MAIN_TREE})
    main.append(_element(root, models))
    model_element = ET.SubElement(document, "TreeNodesModel")
    for model in models.values():
        entry = ET.SubElement(model_element, model.category, {"ID": model.id})
        for port in model.inputs:
            ET.SubElement(entry, "input_port", {"name": port})
        for port in model.outputs:
            ET.SubElement(entry, "output_port", {"name": port})
    ET.indent(document)
    return ET.tostring(document, encoding="unicode", xml_declaration=False) + "\n"


def _element(node: Behaviour, models: dict[str, NodeModel]) -> ET.Element:
    if isinstance(node, SkillAction):
        model = skill_model(node.action.name, len(node.action.args))
        models[model.id] = model
        attrs = {"name": node.name, **dict(zip(model.inputs, node.action.args))}
        if node.outcome_key is not None:
            attrs["outcome"] = "{" + _board_name(node.outcome_key) + "}"
        return ET.Element(model.id, attrs)
    if isinstance(node, OutcomeIs):
        models[OUTCOME_IS.id] = OUTCOME_IS
        return ET.Element(OUTCOME_IS.id, {"name": node.name, "outcome": "{" + _board_name(node.key) + "}",
                                          "expected": "true" if node.expected else "false"})
    if isinstance(node, GoalCheck):
        models[GOAL_REACHED.id] = GOAL_REACHED
        return ET.Element(GOAL_REACHED.id, {"name": node.name, "task": node.plan.task_id})
    if isinstance(node, StartState):
        models[START_STATE.id] = START_STATE
        return ET.Element(START_STATE.id, {"name": node.name, "task": node.plan.task_id})
    kind = node_kind(node)
    if kind not in ("sequence", "selector"):
        raise ExecutionError(f"cannot export node '{node.name}' ({type(node).__name__}) to BehaviorTree.CPP XML")
    element = ET.Element("Sequence" if kind == "sequence" else "Fallback", {"name": node.name})
    for child in node.children:
        element.append(_element(child, models))
    return element


def _board_name(key: str) -> str:
    # "/decomplex/tree_ab12/outcome/t0" -> "outcome_t0": the tree's namespace means nothing outside py_trees.
    parts = key.strip("/").split("/")
    return "_".join(parts[-2:])
