"""Co-reference on hand-built tasks over real spaCy parses."""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import replace

import pytest

from decomplex_bt.contract.interpretation import Argument, Span, Task
from decomplex_bt.nlu.coreference import resolve_references
from decomplex_bt.nlu.features import DocFeatures, doc_features

Parse = Callable[[str], DocFeatures]


@pytest.fixture(scope="module")
def parse(nlp) -> Parse:
    """Text to the features of its spaCy parse, as the interpreter hands them to co-reference."""
    return lambda text: doc_features(nlp(text))


def find(text: str, words: str, occurrence: int = 1) -> tuple[int, int]:
    """Offsets of the ``occurrence``-th whole-word match of ``words``."""
    found = list(re.finditer(rf"(?<!\w){re.escape(words)}(?!\w)", text))[occurrence - 1]
    return found.start(), found.end()


def task(text: str, tid: str, type_: str, verb: str, *args: tuple[str, str], nth: int = 1) -> Task:
    """A task on the ``nth`` ``verb`` with arguments given as (role, words), found after the verb."""
    start, end = find(text, verb, nth)
    arguments = []
    for role, words in args:
        occurrence = 1
        while True:  # the first occurrence after the verb, else the first at all
            a, b = find(text, words, occurrence)
            if a > start or len(re.findall(rf"(?<!\w){re.escape(words)}(?!\w)", text)) == occurrence:
                break
            occurrence += 1
        arguments.append(Argument(role, words, a, b))
    return Task(tid, type_, Span(verb, start, end), arguments)


def resolved(tasks: list[Task]) -> dict[tuple[str, str], str | None]:
    return {(t.id, a.text): a.resolved for t in tasks for a in t.arguments}


def test_it_takes_the_nearest_earlier_theme(parse: Parse) -> None:
    text = "Find my phone and bring it to me"
    tasks = [task(text, "t0", "searching", "Find", ("theme", "my phone")),
             task(text, "t1", "bringing", "bring", ("theme", "it"), ("beneficiary", "me"))]
    out = resolve_references(parse(text), tasks)
    assert resolved(out) == {("t0", "my phone"): None, ("t1", "it"): "my phone", ("t1", "me"): None}
    assert out[1].argument("theme").value == "my phone"
    assert tasks[1].argument("theme").resolved is None  # the input is not modified


def test_them_prefers_a_plural_antecedent(parse: Parse) -> None:
    text = "Take the keys, find the remote and bring them to me"
    tasks = [task(text, "t0", "taking", "Take", ("theme", "the keys")),
             task(text, "t1", "searching", "find", ("theme", "the remote")),
             task(text, "t2", "bringing", "bring", ("theme", "them"))]
    assert resolve_references(parse(text), tasks)[2].argument("theme").resolved == "the keys"
    text = "Take the keys, find the remote and bring it to me"
    tasks = [task(text, "t0", "taking", "Take", ("theme", "the keys")),
             task(text, "t1", "searching", "find", ("theme", "the remote")),
             task(text, "t2", "bringing", "bring", ("theme", "it"))]
    assert resolve_references(parse(text), tasks)[2].argument("theme").resolved == "the remote"


def test_coordinated_theme_counts_as_plural(parse: Parse) -> None:
    text = "Pick up the cup and the plate, look for a sponge and put them in the sink"
    tasks = [task(text, "t0", "taking", "Pick", ("theme", "the cup and the plate")),
             task(text, "t1", "searching", "look", ("theme", "a sponge")),
             task(text, "t2", "placing", "put", ("theme", "them"), ("goal", "in the sink"))]
    assert resolve_references(parse(text), tasks)[2].argument("theme").resolved == "the cup and the plate"


def test_chain_takes_the_first_antecedent_and_one_resolves(parse: Parse) -> None:
    text = "If you can find a pen bring it to me, if you cannot find one search the drawer"
    tasks = [task(text, "t0", "searching", "find", ("theme", "a pen")),
             task(text, "t1", "bringing", "bring", ("theme", "it"), ("beneficiary", "me")),
             task(text, "t2", "searching", "find", ("theme", "one"), nth=2),
             task(text, "t3", "searching", "search", ("location", "the drawer"))]
    out = resolved(resolve_references(parse(text), tasks))
    assert out[("t1", "it")] == "a pen"
    assert out[("t2", "one")] == "a pen"
    assert out[("t3", "the drawer")] is None


def test_any_and_some_name_what_was_looked_for(parse: Parse) -> None:
    text = "Look for the scissors in the drawer. If you find them, bring them to me. If you don't find any, search the desk."
    tasks = [task(text, "t0", "searching", "Look", ("theme", "the scissors"), ("location", "in the drawer")),
             task(text, "t1", "searching", "find", ("theme", "them")),
             task(text, "t2", "bringing", "bring", ("theme", "them")),
             task(text, "t3", "searching", "find", ("theme", "any"), nth=2),
             task(text, "t4", "searching", "search", ("location", "the desk"))]
    out = resolve_references(parse(text), tasks)
    assert out[3].argument("theme").resolved == "the scissors"
    text = "Bring me a yogurt if there are any left."
    tasks = [task(text, "t0", "bringing", "Bring", ("beneficiary", "me"), ("theme", "a yogurt")),
             task(text, "t1", "check_state", "are", ("theme", "any"))]
    assert resolve_references(parse(text), tasks)[1].argument("theme").resolved == "a yogurt"


def test_there_takes_the_nearest_place_with_its_preposition(parse: Parse) -> None:
    text = "Go to the kitchen, take the mug from the shelf and put it back there"
    tasks = [task(text, "t0", "motion", "Go", ("goal", "to the kitchen")),
             task(text, "t1", "taking", "take", ("theme", "the mug"), ("source", "from the shelf")),
             task(text, "t2", "placing", "put", ("theme", "it"), ("goal", "there"))]
    out = resolved(resolve_references(parse(text), tasks))
    assert out[("t2", "there")] == "from the shelf"
    assert out[("t2", "it")] == "the mug"


def test_pronoun_inside_a_larger_span_is_replaced_in_place(parse: Parse) -> None:
    text = "Open the drawer and put the pen in it"
    tasks = [task(text, "t0", "opening", "Open", ("theme", "the drawer")),
             task(text, "t1", "placing", "put", ("theme", "the pen"), ("goal", "in it"))]
    # The pen is the placing task's own theme: a task's argument never refers to its sibling.
    assert resolve_references(parse(text), tasks)[1].argument("goal").resolved == "the drawer"
    text = "Take the red cup and bring me the blue one"
    tasks = [task(text, "t0", "taking", "Take", ("theme", "the red cup")),
             task(text, "t1", "bringing", "bring", ("beneficiary", "me"), ("theme", "the blue one"))]
    assert resolve_references(parse(text), tasks)[1].argument("theme").resolved is None  # a description


def test_her_refers_to_an_earlier_person(parse: Parse) -> None:
    text = "Find Anna and give her the keys"
    tasks = [task(text, "t0", "searching", "Find", ("theme", "Anna")),
             task(text, "t1", "bringing", "give", ("beneficiary", "her"), ("theme", "the keys"))]
    assert resolve_references(parse(text), tasks)[1].argument("beneficiary").resolved == "Anna"
    text = "Bring the phone to Tom as long as he is awake"
    tasks = [task(text, "t0", "bringing", "Bring", ("theme", "the phone"), ("beneficiary", "to Tom")),
             task(text, "t1", "check_state", "is", ("theme", "he"), ("state", "awake"))]
    assert resolve_references(parse(text), tasks)[1].argument("theme").resolved == "Tom"  # not "to Tom"


def test_people_are_no_antecedent_of_it_and_she_chains(parse: Parse) -> None:
    text = "Check if grandma is asleep. If she is, turn off the lamp, else bring her the book and leave it"
    tasks = [task(text, "t0", "check_state", "Check", ("theme", "grandma"), ("state", "asleep")),
             task(text, "t1", "check_state", "is", ("theme", "she"), nth=2),
             task(text, "t2", "switching", "turn", ("state", "off"), ("theme", "the lamp")),
             task(text, "t3", "bringing", "bring", ("beneficiary", "her"), ("theme", "the book")),
             task(text, "t4", "placing", "leave", ("theme", "it"))]
    out = resolved(resolve_references(parse(text), tasks))
    assert out[("t1", "she")] == "grandma"
    assert out[("t3", "her")] == "grandma"
    assert out[("t4", "it")] == "the book"
    text = "Put the book back unless Anna is reading it"
    tasks = [task(text, "t0", "placing", "Put", ("theme", "the book")),
             task(text, "t1", "check_state", "is", ("theme", "Anna")),
             task(text, "t2", "check_state", "reading", ("theme", "it"))]
    assert resolve_references(parse(text), tasks)[2].argument("theme").resolved == "the book"


def test_here_is_the_speakers_place(parse: Parse) -> None:
    text = "Get my keys off the shoe rack, then come back here"
    tasks = [task(text, "t0", "taking", "Get", ("theme", "my keys"), ("source", "off the shoe rack")),
             task(text, "t1", "motion", "come", ("goal", "here"))]
    assert resolve_references(parse(text), tasks)[1].argument("goal").resolved is None


def test_it_of_the_weather_or_the_time_is_no_thing(parse: Parse) -> None:
    text = "turn the porch light on if it is dark outside"
    tasks = [task(text, "t0", "switching", "turn", ("theme", "the porch light"), ("state", "on")),
             task(text, "t1", "check_state", "is", ("theme", "it"), ("state", "dark"))]
    assert resolve_references(parse(text), tasks)[1].argument("theme").resolved is None
    text = "bring me the soup if it is cold"  # a thing can be cold: this "it" is the soup
    tasks = [task(text, "t0", "bringing", "bring", ("beneficiary", "me"), ("theme", "the soup")),
             task(text, "t1", "check_state", "is", ("theme", "it"), ("state", "cold"))]
    assert resolve_references(parse(text), tasks)[1].argument("theme").resolved == "the soup"


def test_context_sentence_noun_chunk_serves_when_no_argument_precedes(parse: Parse) -> None:
    text = "My phone is on the sofa. Bring it to me."
    tasks = [task(text, "t0", "bringing", "Bring", ("theme", "it"), ("beneficiary", "me"))]
    assert resolve_references(parse(text), tasks)[0].argument("theme").resolved == "My phone"
    text = "I left the remote on the couch. Go there."
    tasks = [task(text, "t0", "motion", "Go", ("goal", "there"))]
    assert resolve_references(parse(text), tasks)[0].argument("goal").resolved == "on the couch"
    assert resolve_references(parse(text), tasks, context=False)[0].argument("goal").resolved is None
    text = "I am looking for my scarf. Go there."  # "for" names no place
    tasks = [task(text, "t0", "motion", "Go", ("goal", "there"))]
    assert resolve_references(parse(text), tasks)[0].argument("goal").resolved is None


def test_nothing_earlier_stays_unresolved(parse: Parse) -> None:
    text = "Bring it to me"
    tasks = [task(text, "t0", "bringing", "Bring", ("theme", "it"), ("beneficiary", "me"))]
    assert resolved(resolve_references(parse(text), tasks)) == {("t0", "it"): None, ("t0", "me"): None}
    text = "Go to the kitchen and take it"
    tasks = [task(text, "t0", "motion", "Go", ("goal", "to the kitchen")),
             task(text, "t1", "taking", "take", ("theme", "it"))]
    # A place is no antecedent for "it", and "the kitchen" is only an object of "to".
    assert resolve_references(parse(text), tasks)[1].argument("theme").resolved is None


def test_existing_resolution_and_non_pronouns_are_kept(parse: Parse) -> None:
    text = "Find the cup and bring it"
    tasks = [task(text, "t0", "searching", "Find", ("theme", "the cup")),
             task(text, "t1", "bringing", "bring", ("theme", "it"))]
    tasks[1].arguments[0] = Argument("theme", "it", *find(text, "it", 1), resolved="the tea")
    out = resolve_references(parse(text), tasks)
    assert out[1].argument("theme").resolved == "the tea"
    assert out[0].argument("theme").resolved is None
    assert resolve_references(parse(text), []) == []


def test_condition_host_branch_and_restated_condition_come_first(parse: Parse) -> None:
    # Without the host rule the restated-condition rule would pick "the light".
    text = "If the light is on, switch it off. Close the fridge door if it is open"
    tasks = [task(text, "t0", "check_state", "is", ("theme", "the light"), ("state", "on")),
             task(text, "t1", "switching", "switch", ("theme", "it"), ("state", "off")),
             task(text, "t2", "closing", "Close", ("theme", "the fridge door")),
             task(text, "t3", "check_state", "is", ("theme", "it"), ("state", "open"), nth=2)]
    out = resolve_references(parse(text), tasks)
    assert out[1].argument("theme").resolved == "the light"
    assert out[3].argument("theme").resolved == "the fridge door"
    text = "If you find the tea, heat the milk; otherwise bring it to me"
    tasks = [task(text, "t0", "searching", "find", ("theme", "the tea")),
             task(text, "t1", "switching", "heat", ("theme", "the milk")),
             task(text, "t2", "bringing", "bring", ("theme", "it"), ("beneficiary", "me"))]
    assert resolve_references(parse(text), tasks)[2].argument("theme").resolved == "the tea"
    text = "If the coffee is hot, take a cup. If it is cold, turn on the kettle."
    tasks = [task(text, "t0", "check_state", "is", ("theme", "the coffee"), ("state", "hot")),
             task(text, "t1", "taking", "take", ("theme", "a cup")),
             task(text, "t2", "check_state", "is", ("theme", "it"), ("state", "cold"), nth=2),
             task(text, "t3", "switching", "turn", ("state", "on"), ("theme", "the kettle"))]
    assert resolve_references(parse(text), tasks)[2].argument("theme").resolved == "the coffee"


def restated_tasks(text: str) -> list[Task]:
    """A dependent before its condition, then another dependent with an elliptical restatement."""
    tasks = [task(text, "t0", "bringing", "Take", ("theme", "the deckchairs")),
             task(text, "t1", "check_state", "is", ("theme", "the sun")),
             task(text, "t2", "placing", "stack", ("theme", "the cushions")),
             task(text, "t3", "check_state", "is", ("theme", "it"), nth=2)]
    labels = ["dependent_positive", "conditional", "dependent_negative", "conditional"]
    return [replace(t, dependency=label) for t, label in zip(tasks, labels)]


def test_an_elliptical_restated_condition_is_about_the_condition_it_restates(parse: Parse) -> None:
    # "if it isn't" says the sun condition again: "it" is the sun, not the cushions its clause follows
    text = "Take the deckchairs out if the sun is out, or stack the cushions inside if it is not."
    out = resolve_references(parse(text), restated_tasks(text))
    assert out[3].argument("theme").resolved == "the sun"


def test_a_restated_there_is_the_place_of_the_first_condition_unless_either_says_otherwise(parse: Parse) -> None:
    text = "The torch may be in the shed, so bring it to the porch; if it is not there, look in the garage."
    tasks = [task(text, "t0", "check_state", "be", ("theme", "The torch"), ("location", "in the shed")),
             task(text, "t1", "bringing", "bring", ("theme", "it"), ("goal", "to the porch")),
             task(text, "t2", "check_state", "is", ("theme", "it"), ("location", "there")),
             task(text, "t3", "searching", "look", ("location", "in the garage"))]
    labels = ["conditional", "dependent_positive", "conditional", "dependent_negative"]
    tasks = [replace(t, dependency=label) for t, label in zip(tasks, labels)]
    assert resolve_references(parse(text), tasks)[2].argument("location").resolved == "in the shed"
    text = "The torch may be in the shed, so look on the porch; if it is not there either, look in the garage."
    tasks = [task(text, "t0", "check_state", "be", ("theme", "The torch"), ("location", "in the shed")),
             task(text, "t1", "searching", "look", ("location", "on the porch")),
             task(text, "t2", "check_state", "is", ("theme", "it"), ("location", "there")),
             task(text, "t3", "searching", "look", ("location", "in the garage"), nth=2)]
    tasks = [replace(t, dependency=label) for t, label in zip(tasks, labels)]
    assert resolve_references(parse(text), tasks)[2].argument("location").resolved == "on the porch"


def test_a_quantity_in_a_trailing_condition_is_about_its_own_clause(parse: Parse) -> None:
    # "if there are any left" is no restatement of the first check: "any" is the biscuits
    text = "See if the oven is hot, switch it off if so, and then bring me a biscuit if there are any left."
    tasks = [task(text, "t0", "check_state", "See", ("theme", "the oven")),
             task(text, "t1", "switching", "switch", ("theme", "it")),
             task(text, "t2", "bringing", "bring", ("theme", "a biscuit")),
             task(text, "t3", "check_state", "are", ("theme", "any"))]
    labels = ["conditional", "dependent_positive", "dependent_positive", "conditional"]
    tasks = [replace(t, dependency=label) for t, label in zip(tasks, labels)]
    assert resolve_references(parse(text), tasks)[3].argument("theme").resolved == "a biscuit"
