"""Coordinated arguments become one task each (nlu/coordination.py), with the real parse."""

from __future__ import annotations

from decomplex_bt.contract.interpretation import Argument, Span, Task
from decomplex_bt.graph import build_graph
from decomplex_bt.nlu.coordination import split_coordination


def _task(tid: str, kind: str, verb: tuple[str, int], *args: tuple[str, str, int], dependency: str = "sequential") -> Task:
    return Task(tid, kind, Span(verb[0], verb[1], verb[1] + len(verb[0])),
                [Argument(role, text, at, at + len(text)) for role, text, at in args], dependency=dependency)


def themes(tasks: list[Task]) -> list[str]:
    return [next(a.text for a in t.arguments if a.role == "theme") for t in tasks]


def test_two_tagged_themes_and_an_untagged_conjunct_become_three_tasks(nlp):
    text = "Bring me my keys, my phone and the remote."
    task = _task("t0", "bringing", ("Bring", 0), ("beneficiary", "me", 6), ("theme", "my keys", 9),
                 ("theme", "my phone", 18))
    out = split_coordination([task], nlp(text))
    assert themes(out) == ["my keys", "my phone", "the remote"]
    assert [t.id for t in out] == ["t0", "t1", "t2"] and [t.copy_of for t in out] == [None, "t0", "t0"]
    remote = out[2].argument("theme")
    assert remote is not None and text[remote.start:remote.end] == "the remote"
    assert all(t.lexical_unit == task.lexical_unit and t.argument("beneficiary") == task.argument("beneficiary")
               for t in out)


def test_one_coordinating_span_is_split_with_its_own_offsets(nlp):
    text = "Put the book and the pen on the desk"
    task = _task("t0", "placing", ("Put", 0), ("theme", "the book and the pen", 4), ("goal", "on the desk", 25))
    out = split_coordination([task], nlp(text))
    assert themes(out) == ["the book", "the pen"]
    assert [text[a.start:a.end] for t in out for a in t.arguments if a.role == "theme"] == ["the book", "the pen"]
    assert all(t.argument("goal") == task.argument("goal") for t in out)


def test_copies_keep_the_dependency_and_land_in_the_same_branch(nlp):
    text = "If the tv is on, turn off the lamp and the radio, then go to the kitchen"
    condition = _task("t0", "check_state", ("is", 10), ("theme", "the tv", 3), ("state", "on", 13),
                      dependency="conditional")
    switch = _task("t1", "switching", ("turn", 17), ("state", "off", 22), ("theme", "the lamp and the radio", 26),
                   dependency="dependent_positive")
    later = _task("t2", "motion", ("go", text.index("go")), ("goal", "to the kitchen", text.index("to the")))
    out = split_coordination([condition, switch, later], nlp(text))
    assert [(t.id, t.type, t.copy_of) for t in out] == [("t0", "check_state", None), ("t1", "switching", None),
                                                         ("t2", "switching", "t1"), ("t3", "motion", None)]
    assert [t.dependency for t in out[1:3]] == ["dependent_positive"] * 2
    graph = build_graph(out)
    assert graph.nodes[0].then is not None and [n.task for n in graph.nodes[0].then] == ["t1", "t2"]
    assert [n.task for n in graph.nodes] == ["t0", "t3"]


def test_a_condition_and_a_single_argument_are_left_alone(nlp):
    condition = _task("t0", "check_state", ("are", 20), ("theme", "the tv and the radio", 3), ("state", "on", 24),
                      dependency="conditional")
    bring = _task("t1", "bringing", ("bring", 28), ("theme", "the mug", 34))
    tasks = [condition, bring]
    assert split_coordination(tasks, nlp("If the tv and the radio are on bring the mug")) == tasks


def test_a_resolved_pronoun_that_coordinates_is_split():
    task = Task("t0", "placing", Span("put", 0, 3), [Argument("theme", "them", 4, 8, resolved="the book and the pen"),
                                                     Argument("goal", "on the desk", 9, 20)])
    out = split_coordination([task])
    assert [t.argument("theme").value for t in out] == ["the book", "the pen"]  # type: ignore[union-attr]
    assert [t.argument("theme").text for t in out] == ["them", "them"]  # type: ignore[union-attr]


def test_the_interpreter_splits_in_textual_order(nlp):
    from decomplex_bt import Interpreter

    interpretation = Interpreter.load().interpret("Turn on the tv and the radio, then bring me the mug")
    assert [(t.id, t.type, t.copy_of) for t in interpretation.tasks] == [
        ("t0", "switching", None), ("t1", "switching", "t0"), ("t2", "bringing", None)]
    assert interpretation.to_dict()["tasks"][1]["copy_of"] == "t0" and "copy_of" not in interpretation.to_dict()["tasks"][0]
    assert [n.task for n in interpretation.graph.nodes] == ["t0", "t1", "t2"]
