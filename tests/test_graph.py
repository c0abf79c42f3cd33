"""The control flow graph rules of docs/interpretation.md and the two graph metrics."""

from __future__ import annotations

import re

from hypothesis import given, settings
from hypothesis import strategies as st

from decomplex_bt.contract.interpretation import Argument, ControlFlowGraph, Span, Task
from decomplex_bt.graph import (
    build_graph,
    graph_exact_match,
    normalise_value,
    ordering,
    ordering_error_rate,
    same_condition,
)

CONTRACT_TEXT = (
    "Bring me a pen if you can find it on the table, if you cannot find one then search in the drawer"
)


def span_of(text: str, word: str, occurrence: int = 1) -> Span:
    """The ``occurrence``-th whole-word ``word`` in ``text``."""
    found = list(re.finditer(rf"(?<!\w){re.escape(word)}(?!\w)", text))[occurrence - 1]
    return Span(word, found.start(), found.end())


def arg_of(text: str, role: str, words: str, resolved: str | None = None, occurrence: int = 1) -> Argument:
    s = span_of(text, words, occurrence)
    return Argument(role, s.text, s.start, s.end, resolved)


def contract_tasks() -> list[Task]:
    t = CONTRACT_TEXT
    return [
        Task("t0", "bringing", span_of(t, "Bring"),
             [arg_of(t, "beneficiary", "me"), arg_of(t, "theme", "a pen")], "dependent_positive"),
        Task("t1", "searching", span_of(t, "find"),
             [arg_of(t, "theme", "it", "a pen"), arg_of(t, "location", "on the table")], "conditional"),
        Task("t2", "searching", span_of(t, "find", 2), [arg_of(t, "theme", "one", "a pen")], "conditional"),
        Task("t3", "searching", span_of(t, "search"), [arg_of(t, "location", "in the drawer")],
             "dependent_negative"),
    ]


def tk(i: int, dependency: str, type_: str = "searching", sentence: int = 0,
       args: list[Argument] | None = None) -> Task:
    """A task at position ``i`` (offsets 10*i) with the given label."""
    return Task(f"t{i}", type_, Span("w", 10 * i, 10 * i + 1), args or [], dependency, sentence)


def theme(value: str, resolved: str | None = None) -> Argument:
    return Argument("theme", value, 0, len(value), resolved)


def test_contract_example_comes_out_exactly() -> None:
    graph = build_graph(contract_tasks())
    assert graph.to_list() == [
        {"task": "t1", "then": [{"task": "t0"}], "else": [{"task": "t3"}], "merged": ["t2"]}
    ]
    assert ordering(graph) == ["t1", "t0", "t3"]


def test_contract_example_without_merging_keeps_each_conditional() -> None:
    graph = build_graph(contract_tasks(), merge=False)
    assert graph.to_list() == [
        {"task": "t1", "then": [{"task": "t0"}], "else": []},
        {"task": "t2", "then": [], "else": [{"task": "t3"}]},
    ]


def test_empty_input_gives_empty_graph() -> None:
    assert build_graph([]).to_list() == []
    assert ordering(build_graph([])) == []


def test_sequential_tasks_keep_textual_order_even_if_given_shuffled() -> None:
    tasks = [tk(2, "sequential"), tk(0, "sequential"), tk(1, "sequential")]
    assert ordering(build_graph(tasks)) == ["t0", "t1", "t2"]


def test_conditional_node_always_has_both_branches() -> None:
    assert build_graph([tk(0, "conditional")]).to_list() == [{"task": "t0", "then": [], "else": []}]


def test_negative_branch_and_unless() -> None:
    # "Turn on the fan unless the window is open": switching is dependent_negative.
    tasks = [tk(0, "dependent_negative", "switching"), tk(1, "conditional", "check_state")]
    assert build_graph(tasks).to_list() == [{"task": "t1", "then": [], "else": [{"task": "t0"}]}]


def test_dependents_before_the_conditional_attach_to_it_in_textual_order() -> None:
    tasks = [tk(0, "dependent_positive"), tk(1, "dependent_positive"), tk(2, "conditional"),
             tk(3, "dependent_negative")]
    assert build_graph(tasks).to_list() == [
        {"task": "t2", "then": [{"task": "t0"}, {"task": "t1"}], "else": [{"task": "t3"}]}
    ]


def test_tie_in_same_sentence_goes_to_preceding_conditional() -> None:
    tasks = [tk(0, "conditional", args=[theme("pen")]), tk(1, "dependent_positive"),
             tk(2, "conditional", args=[theme("cup")])]
    graph = build_graph(tasks)
    assert graph.to_list() == [
        {"task": "t0", "then": [{"task": "t1"}], "else": []},
        {"task": "t2", "then": [], "else": []},
    ]


def test_nearest_in_same_sentence_beats_nearer_in_other_sentence() -> None:
    # t1 is adjacent to t2 (sentence 1) but t0 shares its sentence.
    tasks = [tk(0, "conditional", sentence=0, args=[theme("pen")]),
             tk(1, "dependent_positive", sentence=0),
             tk(2, "conditional", sentence=1, args=[theme("cup")])]
    assert build_graph(tasks).nodes[0].then[0].task == "t1"
    tasks = [tk(0, "conditional", sentence=0, args=[theme("pen")]),
             tk(1, "dependent_positive", sentence=1),
             tk(2, "dependent_positive", sentence=1),
             tk(3, "conditional", sentence=1, args=[theme("cup")])]
    graph = build_graph(tasks)
    assert [n.task for n in graph.nodes[1].then] == ["t1", "t2"]
    assert graph.nodes[0].then == []


def test_cross_sentence_dependent_prefers_preceding_then_following() -> None:
    # Sentence 2 has no conditional: the nearest preceding one (t1, not t0) wins
    # even though a following one (t3) is closer.
    tasks = [tk(0, "conditional", sentence=0, args=[theme("pen")]),
             tk(1, "conditional", sentence=1, args=[theme("cup")]),
             tk(2, "dependent_negative", sentence=2),
             tk(3, "conditional", sentence=3, args=[theme("key")])]
    graph = build_graph(tasks)
    assert [n.task for n in graph.nodes[1].else_] == ["t2"]
    assert graph.nodes[0].else_ == [] and graph.nodes[2].else_ == []
    # Nothing precedes: the nearest following conditional takes it.
    tasks = [tk(0, "dependent_positive", sentence=0), tk(1, "sequential", sentence=1),
             tk(2, "conditional", sentence=2, args=[theme("pen")]),
             tk(3, "conditional", sentence=3, args=[theme("cup")])]
    assert build_graph(tasks).to_list() == [
        {"task": "t1"},
        {"task": "t2", "then": [{"task": "t0"}], "else": []},
        {"task": "t3", "then": [], "else": []},
    ]


def test_dependent_with_no_conditional_is_sequential() -> None:
    tasks = [tk(0, "sequential"), tk(1, "dependent_positive"), tk(2, "dependent_negative")]
    assert build_graph(tasks).to_list() == [{"task": "t0"}, {"task": "t1"}, {"task": "t2"}]


def test_merge_requires_same_type() -> None:
    tasks = [tk(0, "conditional", "searching", args=[theme("pen")]),
             tk(1, "conditional", "check_state", args=[theme("pen")])]
    assert [n.task for n in build_graph(tasks).nodes] == ["t0", "t1"]


def test_merge_blocked_by_a_differing_value_but_not_by_a_missing_role() -> None:
    location = Argument("location", "on the table", 0, 12)
    tasks = [tk(0, "conditional", args=[theme("the pen"), location]), tk(1, "conditional", args=[theme("a pen")])]
    assert build_graph(tasks).to_list() == [{"task": "t0", "then": [], "else": [], "merged": ["t1"]}]
    tasks = [tk(0, "conditional", args=[theme("the pen")]), tk(1, "conditional", args=[theme("the mug")])]
    assert len(build_graph(tasks).nodes) == 2


def test_merge_uses_resolved_values_and_ignores_unresolved_pronouns() -> None:
    pen_then_it = [tk(0, "conditional", args=[theme("my pen")]), tk(1, "conditional", args=[theme("it", "my pen")])]
    assert build_graph(pen_then_it).nodes[0].merged == ["t1"]
    resolved_elsewhere = [tk(0, "conditional", args=[theme("my pen")]),
                          tk(1, "conditional", args=[theme("it", "the mug")])]
    assert len(build_graph(resolved_elsewhere).nodes) == 2
    unresolved = [tk(0, "conditional", args=[theme("my pen")]), tk(1, "conditional", args=[theme("one")])]
    assert build_graph(unresolved).nodes[0].merged == ["t1"]


def test_dependent_of_merged_conditional_goes_to_the_node_it_merged_into() -> None:
    tasks = [tk(0, "conditional", sentence=0, args=[theme("pen")]), tk(1, "dependent_positive", sentence=0),
             tk(2, "sequential", sentence=1),
             tk(3, "conditional", sentence=2, args=[theme("it", "pen")]), tk(4, "dependent_negative", sentence=2)]
    assert build_graph(tasks).to_list() == [
        {"task": "t0", "then": [{"task": "t1"}], "else": [{"task": "t4"}], "merged": ["t3"]},
        {"task": "t2"},
    ]
    assert ordering(build_graph(tasks)) == ["t0", "t1", "t4", "t2"]


def test_normalise_value_drops_determiners_and_possessives() -> None:
    assert normalise_value("The Pen") == normalise_value("a pen") == normalise_value("my pen") == "pen"
    assert normalise_value("Anna's keys") == "keys"
    assert normalise_value("on the table") == "on table"
    assert same_condition(tk(0, "conditional", args=[theme("the red cup")]),
                          tk(1, "conditional", args=[theme("a red cup")]))


def test_graph_exact_match_by_ids_and_by_offsets() -> None:
    tasks = contract_tasks()
    gold = build_graph(tasks)
    assert graph_exact_match(gold, ControlFlowGraph.from_list(gold.to_list()))
    assert not graph_exact_match(gold, build_graph(tasks, merge=False))
    renamed = [Task("p" + t.id, t.type, t.lexical_unit, t.arguments, t.dependency) for t in tasks]
    pred = build_graph(renamed)
    assert not graph_exact_match(gold, pred)
    assert graph_exact_match(gold, pred, tasks, renamed)


def test_oer_zero_for_identical_and_counts_branch_and_position_errors() -> None:
    tasks = contract_tasks()
    gold = build_graph(tasks)
    assert ordering_error_rate(tasks, tasks, gold, gold) == 0.0
    # Without merging: t2 is top level (not merged) and t3 is under t2: 2 of 4.
    assert ordering_error_rate(tasks, tasks, gold, build_graph(tasks, merge=False)) == 0.5
    # Swapping the branches of the bring and the search: both wrong.
    swapped = ControlFlowGraph.from_list(
        [{"task": "t1", "then": [{"task": "t3"}], "else": [{"task": "t0"}], "merged": ["t2"]}])
    assert ordering_error_rate(tasks, tasks, gold, swapped) == 0.5


def test_oer_position_error_and_missed_and_spurious_tasks() -> None:
    seq = [tk(0, "sequential"), tk(1, "sequential"), tk(2, "sequential")]
    gold = build_graph(seq)
    reversed_order = ControlFlowGraph.from_list([{"task": "t2"}, {"task": "t1"}, {"task": "t0"}])
    assert ordering_error_rate(seq, seq, gold, reversed_order) == 2 / 3  # t1 keeps the middle
    # A missed first task costs one error; the others keep their relative order.
    pred = seq[1:]
    assert ordering_error_rate(seq, pred, gold, build_graph(pred)) == 1 / 3
    # A spurious task costs one error on a larger denominator.
    extra = seq + [tk(3, "sequential")]
    assert ordering_error_rate(seq, extra, gold, build_graph(extra)) == 1 / 4
    assert ordering_error_rate([], [], ControlFlowGraph(), ControlFlowGraph()) == 0.0
    assert ordering_error_rate(seq, [], gold, ControlFlowGraph()) == 1.0


LABELS = ["sequential", "conditional", "dependent_positive", "dependent_negative"]


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(LABELS), st.sampled_from(["searching", "check_state"]),
                          st.integers(0, 2), st.sampled_from(["pen", "cup", "it"])), max_size=8),
       st.booleans())
def test_every_task_appears_exactly_once(specs: list[tuple[str, str, int, str]], merge: bool) -> None:
    tasks = [tk(i, label, type_, sentence, [theme(value)])
             for i, (label, type_, sentence, value) in enumerate(sorted(specs, key=lambda s: s[2]))]
    graph = build_graph(tasks, merge=merge)
    placed = ordering(graph) + [m for n in graph.walk() for m in n.merged]
    assert sorted(placed) == sorted(t.id for t in tasks)
    has_conditional = any(t.dependency == "conditional" for t in tasks)
    for node in graph.nodes:
        assert node.is_conditional == (node.task in {t.id for t in tasks if t.dependency == "conditional"})
        for child in (node.then or []) + (node.else_ or []):
            assert not child.is_conditional and not child.merged
    if not merge:
        assert all(not n.merged for n in graph.walk())
    if not has_conditional:
        assert ordering(graph) == [t.id for t in tasks]
    assert ordering_error_rate(tasks, tasks, graph, graph) == 0.0
