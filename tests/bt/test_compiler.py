"""compile_plan: tree shape, readable names, conditional structure, empty plans."""

from __future__ import annotations

import py_trees
import pytest

from decomplex_bt.bt.behaviours import SkillAction
from decomplex_bt.bt.compiler import compile_plan
from decomplex_bt.bt.conditions import OutcomeIs
from decomplex_bt.contract.errors import ExecutionError
from decomplex_bt.contract.plan import Action, ExecutionPlan, PlanNode

Sequence, Selector = py_trees.composites.Sequence, py_trees.composites.Selector


def names(node: py_trees.behaviour.Behaviour) -> list[str]:
    return [c.name for c in node.children]


def test_plain_tasks_become_sequences_of_their_actions(task):
    bring = task("t0", "bringing", "bring mug to user", ("navigate", "kitchen_table"), ("pick", "mug", "kitchen_table"),
                 ("navigate", "user"), ("hand_over", "mug", "user"))
    lamp = task("t1", "switching", "switch off lamp", ("navigate", "bedroom"), ("switch_off", "lamp"))
    tree = compile_plan(ExecutionPlan("Bring me the mug, then switch off the lamp", "apartment",
                                      [PlanNode(bring), PlanNode(lamp)]))
    root = tree.root
    assert isinstance(root, Sequence) and root.memory
    assert names(root) == ["Bring mug to user", "Switch off lamp"]
    assert names(root.children[0]) == ["Navigate to kitchen_table", "Pick mug", "Navigate to user", "Hand mug to user"]
    actions = [c.action for c in root.children[0].children]
    assert actions[1] == Action("pick", ("mug", "kitchen_table"))
    assert all(isinstance(c, SkillAction) and c.outcome_key is None for c in root.children[0].children)


def test_conditional_is_actions_then_a_selector_over_outcome_guarded_branches(pen_plan, apartment):
    root = compile_plan(pen_plan, world=apartment).root
    (conditional,) = root.children
    assert conditional.name == "Find pen on desk?"
    assert names(conditional) == ["Navigate to desk", "Search desk for pen", "then or else"]
    search, selector = conditional.children[1], conditional.children[2]
    assert isinstance(selector, Selector)
    then, else_ = selector.children
    assert (then.name, else_.name) == ("then", "else")
    assert isinstance(then.children[0], OutcomeIs) and then.children[0].expected is True
    assert isinstance(else_.children[0], OutcomeIs) and else_.children[0].expected is False
    assert then.children[0].name == "found" and else_.children[0].name == "not found"
    # the search writes exactly the key the two branch tests read
    assert search.outcome_key is not None
    assert then.children[0].key == else_.children[0].key == search.outcome_key
    assert names(then) == ["found", "Bring pen to user"]
    assert names(else_) == ["not found", "Search pen in drawer"]
    # the else-branch's own search only stores an outcome if it were a conditional: here it is plain
    assert else_.children[1].children[-1].outcome_key is None


def test_check_conditions_read_as_questions_and_empty_branches_are_kept(task, apartment):
    check = task("t0", "check_state", "check mug on kitchen_table", ("check", "mug", "on", "kitchen_table"))
    hot = task("t1", "check_state", "check coffee hot", ("check", "coffee", "state", "hot"))
    bring = task("t2", "bringing", "bring coffee to user", ("navigate", "counter"), ("pick", "coffee", "counter"))
    plan = ExecutionPlan("x", "apartment", [PlanNode(check, then=[], else_=[]),
                                             PlanNode(hot, then=[PlanNode(bring)], else_=[])])
    root = compile_plan(plan, world=apartment).root
    assert names(root) == ["Is mug on kitchen_table?", "Is coffee hot?"]
    selector = root.children[0].children[-1]
    assert [names(b) for b in selector.children] == [["yes"], ["no"]]


def test_search_in_a_container_reads_in(task, apartment):
    find = task("t0", "searching", "find pen in drawer", ("navigate", "bedroom_drawer"),
                ("open", "bedroom_drawer"), ("search", "pen", "bedroom_drawer"))
    root = compile_plan(ExecutionPlan("x", "apartment", [PlanNode(find, then=[], else_=[])]), world=apartment).root
    assert root.children[0].name == "Find pen in bedroom_drawer?"


def test_merged_conditional_appears_once(pen_plan):
    pen_plan.nodes[0].merged = ["t3"]
    root = compile_plan(pen_plan).root
    questions = [n for n in root.iterate() if n.name.endswith("?")]
    assert len(questions) == 1


def test_each_tree_has_its_own_outcome_namespace(pen_plan):
    a = compile_plan(pen_plan).root.children[0].children[1]
    b = compile_plan(pen_plan).root.children[0].children[1]
    assert a.outcome_key != b.outcome_key


def test_empty_plan_succeeds_at_once():
    tree = compile_plan(ExecutionPlan("", "apartment", []))
    tree.setup()
    tree.tick()
    assert tree.root.status == py_trees.common.Status.SUCCESS


def test_conditional_without_a_search_or_check_is_refused(task):
    bring = task("t0", "bringing", "bring mug to user", ("navigate", "kitchen_table"))
    with pytest.raises(ExecutionError, match="t0"):
        compile_plan(ExecutionPlan("x", "apartment", [PlanNode(bring, then=[], else_=[])]))


def test_nested_conditionals_get_their_own_outcome_keys(task, apartment):
    outer = task("t0", "searching", "find pen on desk", ("navigate", "desk"), ("search", "pen", "desk"))
    inner = task("t1", "check_state", "check lamp on", ("check", "lamp", "powered", "on"))
    off = task("t2", "switching", "switch off lamp", ("navigate", "bedroom"), ("switch_off", "lamp"))
    plan = ExecutionPlan("x", "apartment", [PlanNode(outer, then=[PlanNode(inner, then=[PlanNode(off)], else_=[])],
                                                      else_=[])])
    root = compile_plan(plan, world=apartment).root
    then = root.children[0].children[-1].children[0]
    nested = then.children[1]
    assert nested.name == "Is lamp on?"
    outer_key = root.children[0].children[1].outcome_key
    inner_key = nested.children[0].outcome_key
    assert outer_key.endswith("/t0") and inner_key.endswith("/t1") and outer_key != inner_key
    assert nested.children[-1].children[0].children[0].key == inner_key
