"""The control flow graph rules of docs/interpretation.md and the two graph metrics."""

from __future__ import annotations

import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from decomplex_bt.contract.interpretation import Argument, ControlFlowGraph, GraphNode, Interpretation, Span, Task
from decomplex_bt.graph import (
    build_graph,
    graph_exact_match,
    has_condition_word,
    normalise_value,
    opposite_condition,
    ordering,
    ordering_error_rate,
    same_condition,
)

DOCS_EXAMPLE_TEXT = (
    "Bring me a pen if you can find it on the table, if you cannot find one then search in the drawer"
)


def span_of(text: str, word: str, occurrence: int = 1) -> Span:
    """The ``occurrence``-th whole-word ``word`` in ``text`` (a clitic like "'s" after its word)."""
    before = "" if word.startswith("'") else r"(?<!\w)"
    found = list(re.finditer(rf"{before}{re.escape(word)}(?!\w)", text))[occurrence - 1]
    return Span(word, found.start(), found.end())


def arg_of(text: str, role: str, words: str, resolved: str | None = None, occurrence: int = 1) -> Argument:
    s = span_of(text, words, occurrence)
    return Argument(role, s.text, s.start, s.end, resolved)


def contract_tasks() -> list[Task]:
    t = DOCS_EXAMPLE_TEXT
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


# -- rules that read the text: coordinated dependents, branch ends, order words ----------------

LABEL = {"s": "sequential", "c": "conditional", "dp": "dependent_positive", "dn": "dependent_negative"}


def labelled(text: str, *specs: str) -> list[Task]:
    """Hand-labelled tasks of ``text``: each spec is "WORD[@N] TYPE LABEL [THEME]" (N: the N-th WORD).

    A task's sentence is the number of sentence ends (". ", "? ", "! ") before its word.
    """
    tasks = []
    for i, spec in enumerate(specs):
        word, type_, label, *theme_words = spec.split()
        word, _, n = word.partition("@")
        lu = span_of(text, word, int(n or 1))
        sentence = len(re.findall(r"[.?!]\s", text[: lu.start]))
        args = [arg_of(text, "theme", " ".join(theme_words))] if theme_words else []
        tasks.append(Task(f"t{i}", type_, lu, args, LABEL[label], sentence))
    return tasks


def words_of(graph: ControlFlowGraph, tasks: list[Task]) -> list:
    """The graph with each task id replaced by its lexical unit's text (easier to read in asserts)."""
    text = {t.id: t.lexical_unit.text for t in tasks}

    def node(n: dict) -> object:
        if "then" not in n:
            return text[n["task"]]
        return {text[n["task"]]: ([node(c) for c in n["then"]], [node(c) for c in n["else"]])}

    return [node(n) for n in graph.to_list()]


def test_a_dependent_goes_with_the_dependent_it_follows() -> None:
    text = "If the tv is on, turn it off and close the fridge; if the lamp is on, open the wardrobe."
    tasks = labelled(text, "is check_state c the tv", "turn switching dp", "close closing dp",
                     "is@2 check_state c the lamp", "open opening dp")
    expected = [{"is": (["turn", "close"], [])}, {"is": (["open"], [])}]
    assert words_of(build_graph(tasks, text=text), tasks) == expected
    assert words_of(build_graph(tasks), tasks) == expected  # without the text: no condition word is seen


def test_the_sample_of_rule_2_parses_to_what_a_person_means(interpreter) -> None:
    text = "If the tv is on, turn it off and close the fridge; if the lamp is on, open the wardrobe."
    interp = interpreter.interpret(text)
    assert words_of(interp.graph, interp.tasks) == [{"is": (["turn", "close"], [])}, {"is": (["open"], [])}]


def test_a_condition_word_between_two_dependents_keeps_them_apart() -> None:
    text = ("Find out if the fridge is still open, close it if so, and then bring me a yogurt if there are any "
            "left, and open the door.")
    tasks = labelled(text, "Find check_state c the fridge", "close closing dp", "bring bringing dp",
                     "are check_state c any", "open@2 opening dp")
    assert words_of(build_graph(tasks, text=text), tasks) == [
        {"Find": (["close"], [])}, {"are": (["bring", "open"], [])}]
    # without the text the "if so" is not seen
    assert words_of(build_graph(tasks), tasks) == [{"Find": (["close", "bring"], [])}, {"are": (["open"], [])}]


def test_a_condition_closing_the_sentence_takes_the_dependent_before_it() -> None:
    text = "The light is probably still on, can you switch it off and also close the fridge door if it is open"
    tasks = labelled(text, "is check_state c The light", "switch switching dp", "close closing dp",
                     "is@2 check_state c the fridge door")
    assert words_of(build_graph(tasks, text=text), tasks) == [{"is": (["switch"], [])}, {"is": (["close"], [])}]


BRANCH_ENDS = [
    "Either way, switch off the lamp.",
    "In any case, switch off the lamp.",
    "Whatever happens, switch off the lamp.",
    "No matter what, switch off the lamp.",
    "Afterwards, switch off the lamp.",
    "Then, regardless, switch off the lamp.",
    "After that, switch off the lamp.",
    "And in either case switch off the lamp.",
]


@pytest.mark.parametrize("end", BRANCH_ENDS)
def test_a_branch_end_puts_the_task_after_it_back_at_top_level(end: str) -> None:
    text = "Look for my keys in the drawer; if you find them, bring them to me, otherwise search the desk. " + end
    # the lamp task labelled as the model might get it wrong: in the else-branch
    tasks = labelled(text, "Look searching c", "find searching c", "bring bringing dp", "search searching dn",
                     "switch switching dn")
    graph = build_graph(tasks, text=text)
    assert words_of(graph, tasks) == [{"Look": (["bring"], ["search"])}, "switch"]
    assert graph.nodes[0].merged == ["t1"]
    assert tasks[4].dependency == "dependent_negative"  # the label stays the model's
    # without the cue the old rule stands: the lamp stays in the else-branch
    assert words_of(build_graph(tasks), tasks) == [{"Look": (["bring"], ["search", "switch"])}]


def test_the_branch_end_samples_parse_to_what_a_person_means(interpreter) -> None:
    for text in ("If the door is open, close it, otherwise open the window. In any case, turn on the heater.",
                 "Find the keys; if you find them, bring them to me, otherwise search the desk. "
                 "Either way, switch off the lamp."):
        interp = interpreter.interpret(text)
        assert [n.task for n in interp.graph.nodes][-1] == interp.tasks[-1].id, text
        assert not interp.graph.nodes[-1].is_conditional


def test_a_branch_end_leaves_a_later_condition_its_dependent() -> None:
    text = "If the tv is on, switch it off. Afterwards, bring me the mug if it is clean."
    tasks = labelled(text, "is check_state c the tv", "switch switching dp", "bring bringing dp",
                     "is@2 check_state c the mug")
    assert words_of(build_graph(tasks, text=text), tasks) == [{"is": (["switch"], [])}, {"is": (["bring"], [])}]
    # a new condition word after the cue starts a branch again
    text = "If the tv is on, switch it off. Either way close the door, otherwise open the window."
    tasks = labelled(text, "is check_state c", "switch switching dp", "close closing s", "open opening dn")
    assert words_of(build_graph(tasks, text=text), tasks) == [{"is": (["switch"], ["open"])}, "close"]


def test_a_branch_end_between_two_dependents_of_one_sentence_ends_the_branch() -> None:
    text = "If the door is open close it, in any case switch off the light."
    tasks = labelled(text, "is check_state c the door", "close closing dp", "switch switching dp")
    assert words_of(build_graph(tasks, text=text), tasks) == [{"is": (["close"], [])}, "switch"]


@pytest.mark.parametrize("end", ["anyway", "either way", "in any case", "regardless", "no matter what"])
def test_a_branch_end_word_closing_a_dependent_clause_frees_that_task(end: str) -> None:
    text = f"Please get me the scarf if there is an umbrella in the bag, and can you head to the lounge {end}?"
    tasks = labelled(text, "get bringing dp", "is check_state c", "head motion dp")
    assert words_of(build_graph(tasks, text=text), tasks) == [{"is": (["get"], [])}, "head"]
    # the same words before a task open its clause: "either way, close ..." is the other rule's
    text = f"If the tv is on, switch it off and {end} close the door."
    tasks = labelled(text, "is check_state c", "switch switching dp", "close closing dp")
    assert words_of(build_graph(tasks, text=text), tasks)[0] == {"is": (["switch"], [])}


def test_two_conditions_each_after_its_own_dependent_in_one_sentence() -> None:
    text = "Bring me the tea if it is hot and close the window if it is cold."
    tasks = labelled(text, "Bring bringing dp", "is check_state c the tea", "close closing dp",
                     "is@2 check_state c the window")
    assert words_of(build_graph(tasks, text=text), tasks) == [{"is": (["Bring"], [])}, {"is": (["close"], [])}]
    # said the other way round, the rule of the dependent before a closing condition gives the same
    text = "If it is hot bring me the tea and close the window if it is cold."
    tasks = labelled(text, "is check_state c the tea", "bring bringing dp", "close closing dp",
                     "is@2 check_state c the window")
    assert words_of(build_graph(tasks, text=text), tasks) == [{"is": (["bring"], [])}, {"is": (["close"], [])}]


def test_or_if_not_after_a_trailing_condition_is_its_else_branch() -> None:
    text = "Give the tablet to Anna if she is awake, or put it on the shelf if she is not."
    tasks = labelled(text, "Give bringing dp", "is check_state c Anna", "put placing dn", "is@2 check_state c")
    graph = build_graph(tasks, text=text)
    assert words_of(graph, tasks) == [{"is": (["Give"], ["put"])}] and graph.nodes[0].merged == ["t3"]
    # without merging the second check is a node of its own and the put goes with it
    assert words_of(build_graph(tasks, merge=False, text=text), tasks) == [
        {"is": (["Give"], [])}, {"is": ([], ["put"])}]


def test_a_step_joined_by_then_after_a_trailing_condition_is_not_in_its_branch() -> None:
    text = "Switch off the radio if it's on and then come back to the living room."
    tasks = labelled(text, "Switch switching dp", "'s check_state c", "come motion dp")
    assert words_of(build_graph(tasks, text=text), tasks) == [{"'s": (["Switch"], [])}, "come"]
    # labelled as dependents of a condition said first, both steps stay in its branch
    text = "If the radio is on, switch it off and then come back to the living room."
    tasks = labelled(text, "is check_state c", "switch switching dp", "come motion dp")
    assert words_of(build_graph(tasks, text=text), tasks) == [{"is": (["switch", "come"], [])}]
    # and a step joined by a bare "and" may still be the condition's ("take the pizza out if it's ready and cut it")
    text = "Take the pizza out of the oven if it's ready and cut it."
    tasks = labelled(text, "Take taking dp", "'s check_state c", "cut placing dp")
    assert words_of(build_graph(tasks, text=text), tasks) == [{"'s": (["Take", "cut"], [])}]


def test_and_also_starts_another_request_after_a_branch() -> None:
    text = "If there is milk in the fridge, bring it to me and also turn on the kettle."
    tasks = labelled(text, "is check_state c milk", "bring bringing dp", "turn switching dp")
    assert words_of(build_graph(tasks, text=text), tasks) == [{"is": (["bring"], [])}, "turn"]


def test_a_restatement_must_match_every_condition_merged_before_it() -> None:
    text = "Check if there's milk in the fridge and if there is bring it, then switch off the radio if it's on."
    tasks = labelled(text, "Check check_state c", "'s check_state c milk", "is check_state c", "bring bringing dp",
                     "switch switching dp", "'s@2 check_state c the radio")
    graph = build_graph(tasks, text=text)
    assert words_of(graph, tasks) == [{"Check": (["bring"], [])}, {"'s": (["switch"], [])}]
    assert graph.nodes[0].merged == ["t1", "t2"]


def state(value: str) -> Argument:
    return Argument("state", value, 0, len(value))


def test_a_restatement_with_the_opposite_state_merges_into_a_check_without_a_branch() -> None:
    text = "Check whether the shed is locked. If it is unlocked, lock it."
    tasks = labelled(text, "Check check_state c", "is check_state c", "lock closing dn")
    tasks[0] = Task("t0", "check_state", tasks[0].lexical_unit, [theme("the shed"), state("locked")], "conditional", 0)
    tasks[1] = Task("t1", "check_state", tasks[1].lexical_unit, [theme("it", "the shed"), state("unlocked")],
                    "conditional", 1)
    graph = build_graph(tasks, text=text)
    assert words_of(graph, tasks) == [{"Check": ([], ["lock"])}]
    assert graph.nodes[0].merged == ["t1"]


def test_opposite_states_on_conditions_with_branches_of_their_own_stay_two_conditions() -> None:
    text = "If the tap is on, turn it off; if it is off, bring me a towel."
    tasks = labelled(text, "is check_state c", "turn switching dp", "is@2 check_state c", "bring bringing dp")
    tasks[0] = Task("t0", "check_state", tasks[0].lexical_unit, [theme("the tap"), state("on")], "conditional", 0)
    tasks[2] = Task("t2", "check_state", tasks[2].lexical_unit, [theme("it", "the tap"), state("off")], "conditional", 0)
    assert words_of(build_graph(tasks, text=text), tasks) == [{"is": (["turn"], [])}, {"is": (["bring"], [])}]


def test_opposite_condition_needs_opposite_states_and_no_other_difference() -> None:
    first = tk(0, "conditional", "check_state", args=[theme("the bin"), state("full")])
    assert opposite_condition(first, tk(1, "conditional", "check_state", args=[theme("it"), state("empty")]))
    assert not opposite_condition(first, tk(1, "conditional", "check_state", args=[theme("the bin"), state("full")]))
    assert not opposite_condition(first, tk(1, "conditional", "check_state", args=[theme("the sink"), state("empty")]))
    assert not opposite_condition(first, tk(1, "conditional", "check_state", args=[theme("it"), state("broken")]))
    assert not opposite_condition(first, tk(1, "conditional", "searching", args=[theme("it"), state("empty")]))


def test_an_unresolved_he_or_she_is_no_difference_between_two_conditions() -> None:
    first = tk(0, "conditional", "check_state", args=[theme("Grandpa")])
    assert same_condition(first, tk(1, "conditional", "check_state", args=[theme("he")]))
    assert same_condition(first, tk(1, "conditional", "check_state", args=[theme("she")]))


RUN_ON = (
    "Hey robot, so I was thinking, could you go to the kitchen and check if there's milk in the fridge and if "
    "there is bring it to me and also turn on the kettle because I want to make tea and after that switch off "
    "the radio if it's on and then come back to the living room"
)


def test_the_run_on_request_labelled_as_a_person_hears_it_gives_the_graph_they_mean() -> None:
    tasks = labelled(RUN_ON, "go motion s", "check check_state c milk", "is check_state c", "bring bringing dp",
                     "turn switching s", "switch switching dp", "'s@2 check_state c the radio", "come motion s")
    assert words_of(build_graph(tasks, text=RUN_ON), tasks) == [
        "go", {"check": (["bring"], [])}, "turn", {"'s": (["switch"], [])}, "come"]


def said(interp: Interpretation) -> list:
    """The graph of an Interpretation with each task as "type word" (what a person can check at a glance)."""
    by_id = {t.id: t for t in interp.tasks}

    def node(n: GraphNode) -> object:
        task = by_id[n.task]
        name = f"{task.type} {task.lexical_unit.text}"
        if not n.is_conditional:
            return name
        return {name: ([node(c) for c in n.then or []], [node(c) for c in n.else_ or []])}

    return [node(n) for n in interp.graph.nodes]


HARD_SAMPLES = [
    # issue 16's samples of each hard kind, and the graph a person means
    ("Start the washing machine. If it won't start, bring me the manual.",
     [{"switching Start": ([], ["bringing bring"])}]),
    ("Open the garage door. If that fails, switch on the porch light.",
     [{"opening Open": ([], ["switching switch"])}]),
    ("Try to close the blinds, otherwise switch off the lamp.", [{"closing close": ([], ["switching switch"])}]),
    ("Put the flowers on the table, but if the vase is broken, leave them in the sink instead.",
     [{"check_state is": (["placing leave"], ["placing Put"])}]),
    ("Carry the laundry basket upstairs. If it's too heavy, just bring me the socks.",
     [{"check_state 's": (["bringing bring"], ["bringing Carry"])}]),
    ("Bring me the newspaper. If you can't find it, bring me a magazine instead.",
     [{"searching find": (["bringing Bring"], ["bringing bring"])}]),
    ("Give the tablet to Anna if she is awake, or put it on the shelf if she is not.",
     [{"check_state is": (["bringing Give"], ["placing put"])}]),
    ("See whether the oven is on. If it is not, switch it on.", [{"check_state See": ([], ["switching switch"])}]),
    ("There may be milk in the fridge. If there is some, bring it.", [{"check_state be": (["bringing bring"], [])}]),
    ("Look for the scissors in the drawer. If you find them, bring them to me. If you don't find any, search the desk.",
     [{"searching Look": (["bringing bring"], ["searching search"])}]),
    ("Someone left the window open. Close it, please.", ["closing Close"]),
    # restatements with the opposite state merge into the check, as its other outcome
    ("Check whether the pantry door is locked. If it's unlocked, lock it.",
     [{"check_state Check": ([], ["closing lock"])}]),
    ("See if the laundry basket is full. If it's empty, bring it back to the bedroom.",
     [{"check_state See": ([], ["bringing bring"])}]),
    ("If the door is open close it, in any case switch off the light.",
     [{"check_state is": (["closing close"], [])}, "switching switch"]),
    ("Close the window if it is open, otherwise turn on the heater. Either way, bring me my book.",
     [{"check_state is": (["closing Close"], ["switching turn"])}, "bringing bring"]),
]


REACH_SAMPLES = [
    # how far an "if" reaches: "and" keeps the next request in the branch; "and also", "after that",
    # ", and then" and a new sentence go back to the top level
    ("If the iron is hot, unplug it and open the window.",
     [{"check_state is": (["switching unplug", "opening open"], [])}]),
    ("If the iron is hot, unplug it and also open the window.",
     [{"check_state is": (["switching unplug"], [])}, "opening open"]),
    ("If the iron is hot, unplug it. After that, open the window.",
     [{"check_state is": (["switching unplug"], [])}, "opening open"]),
    ("If the iron is hot, unplug it, and then bring me my book.",
     [{"check_state is": (["switching unplug"], [])}, "bringing bring"]),
    ("If the iron is hot, unplug it. Open the window.",
     [{"check_state is": (["switching unplug"], [])}, "opening Open"]),
    ("Check whether the shed door is locked. If it's unlocked, lock it and bring me the key.",
     [{"check_state Check": ([], ["closing lock", "bringing bring"])}]),
]


@pytest.mark.parametrize(("text", "meant"), REACH_SAMPLES, ids=[s[0][:40] for s in REACH_SAMPLES])
def test_how_far_a_condition_reaches(interpreter, text: str, meant: list) -> None:
    assert said(interpreter.interpret(text)) == meant


@pytest.mark.parametrize(("text", "meant"), HARD_SAMPLES, ids=[s[0][:40] for s in HARD_SAMPLES])
def test_the_hard_samples_parse_to_what_a_person_means(interpreter, text: str, meant: list) -> None:
    assert said(interpreter.interpret(text)) == meant


def test_the_run_on_request_parses_to_what_a_person_means(interpreter) -> None:
    interp = interpreter.interpret(RUN_ON)
    by_id = {t.id: t for t in interp.tasks}
    assert said(interp) == [
        "motion go",
        {"check_state check": (["bringing bring"], [])},
        "switching turn",
        {"check_state 's": (["switching switch"], [])},
        "motion come",
    ]
    milk = interp.graph.nodes[1]
    checked = [by_id[node] for node in (milk.task, *milk.merged)]
    assert {a.value for t in checked for a in t.arguments if a.role == "theme"} == {"milk"}


ORDERS = [
    # (instruction, tasks, execution order of the lexical units)
    ("Close the fridge after you take the juice out.", ["Close closing s", "take taking s"], ["take", "Close"]),
    ("Close the fridge after taking the juice out.", ["Close closing s", "taking taking s"], ["taking", "Close"]),
    ("Close the fridge once you have taken the juice out.", ["Close closing s", "taken taking s"],
     ["taken", "Close"]),
    ("Close the fridge once you've taken the juice out.", ["Close closing s", "taken taking s"],
     ["taken", "Close"]),
    ("Switch off the tv when you are done with putting the plates away.", ["Switch switching s", "putting placing s"],
     ["putting", "Switch"]),
    ("Before you go to the kitchen, switch off the lamp.", ["go motion s", "switch switching s"], ["switch", "go"]),
    ("Take the mug, and before you go to the kitchen, close the door and switch off the tv.",
     ["Take taking s", "go motion s", "close closing s", "switch switching s"],
     ["Take", "close", "switch", "go"]),
    ("Bring me a coffee, but first switch on the kettle.", ["Bring bringing s", "switch switching s"],
     ["switch", "Bring"]),
    ("Bring me the mug; first, open the cupboard and take it out.",
     ["Bring bringing s", "open opening s", "take taking s"], ["open", "take", "Bring"]),
    ("Take the mug to the kitchen. Before that, open the cupboard.", ["Take bringing s", "open opening s"],
     ["open", "Take"]),
    ("Bring the bottle to the nursery, and if the door is closed, open it first.",
     ["Bring bringing s", "is check_state c", "open opening dp"], ["is", "open", "Bring"]),
]


@pytest.mark.parametrize(("text", "specs", "order"), ORDERS, ids=[o[0][:40] for o in ORDERS])
def test_order_words_reorder_the_graph_not_the_tasks(text: str, specs: list[str], order: list[str]) -> None:
    tasks = labelled(text, *specs)
    graph = build_graph(tasks, text=text)
    words = {t.id: t.lexical_unit.text for t in tasks}
    assert [words[i] for i in ordering(graph)] == order
    assert ordering(build_graph(tasks)) == [t.id for t in tasks]  # without the text: textual order


@pytest.mark.parametrize("text", [
    "After you take the juice out, close the fridge.",
    "Go to the kitchen, and after you take the juice out, close the fridge.",
    "Drop the keys on the shoe rack before you go to the kitchen.",
    "First take the mug, then close the fridge.",
    "Take the first mug and close the fridge.",
    "Take the mug. First, close the fridge.",
    "Go to the kitchen, first take the mug, then close the fridge.",
    "Go to the kitchen and take the mug first, then close the fridge.",
])
def test_order_words_already_in_order_or_elsewhere_change_nothing(text: str) -> None:
    verbs = [w for w in ("Go", "take", "Take", "Drop", "go", "close") if re.search(rf"\b{w}\b", text)]
    types = {"Go": "motion", "go": "motion", "take": "taking", "Take": "taking", "Drop": "placing", "close": "closing"}
    tasks = labelled(text, *(f"{w} {types[w]} s" for w in sorted(verbs, key=lambda w: span_of(text, w).start)))
    assert ordering(build_graph(tasks, text=text)) == [t.id for t in tasks]


def test_a_reordered_conditional_moves_with_its_branches() -> None:
    text = "Switch off the lamp after you look for my keys; if you find them, bring them to me."
    tasks = labelled(text, "Switch switching s", "look searching c", "find searching c", "bring bringing dp")
    tasks[2] = Task("t2", "searching", tasks[2].lexical_unit, [], "conditional", 0)
    graph = build_graph(tasks, text=text)
    assert words_of(graph, tasks) == [{"look": (["bring"], [])}, "Switch"]
    assert graph.nodes[0].merged == ["t2"]


def test_order_words_inside_a_branch_reorder_the_branch() -> None:
    text = "If the tv is on, turn it off, but first open the door."
    tasks = labelled(text, "is check_state c", "turn switching dp", "open opening dp")
    assert words_of(build_graph(tasks, text=text), tasks) == [{"is": (["open", "turn"], [])}]


def test_a_condition_clause_is_not_an_order_word() -> None:
    # "once you find them": the find is the condition of the bring, which already runs after it
    text = "Bring them to me once you find them."
    tasks = labelled(text, "Bring bringing dp", "find searching c")
    assert words_of(build_graph(tasks, text=text), tasks) == [{"find": (["Bring"], [])}]


def test_the_order_word_samples_parse_to_what_a_person_means(interpreter) -> None:
    for text, order in (("Close the fridge after you take the juice out.", ["take", "Close"]),
                        ("Bring me a coffee, but first switch on the kettle.", ["switch", "Bring"]),
                        ("Close the fridge once you have taken the juice out.", ["taken", "Close"])):
        interp = interpreter.interpret(text)
        words = {t.id: t.lexical_unit.text for t in interp.tasks}
        assert [words[i] for i in ordering(interp.graph)] == order, text
        assert [t.id for t in interp.tasks] == sorted(words, key=lambda i: int(i[1:]))  # tasks stay textual


def test_condition_words() -> None:
    for text in ("if so", "when it is on", "unless", "in case", "as long as", "otherwise", "else", "failing that",
                 ", should you find it", "provided"):
        assert has_condition_word(text), text
    for text in ("and then", ", and", "the case of the lamp", "you should go", "then, regardless"):
        assert not has_condition_word(text), text
