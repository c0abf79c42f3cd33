"""The dependency rules: what a connective settles whatever label the tagger gave (real spaCy parses).

Each test writes the tasks as the tagger got them wrong (the hand markup
"TYPE WORD DEP | role=TEXT") and checks the repaired labels and the graph a
person means.
"""

from __future__ import annotations

import pytest
from spacy.language import Language

from decomplex_bt.contract.interpretation import Task
from decomplex_bt.corpus.markup import tasks_from_lines
from decomplex_bt.corpus.parsing import parse
from decomplex_bt.graph import build_graph
from decomplex_bt.nlu.dependency_rules import repair_dependencies

SHORT = {"conditional": "c", "dependent_positive": "dp", "dependent_negative": "dn", "sequential": "s"}


def tagged(nlp: Language, text: str, *lines: str) -> list[Task]:
    """The tasks of ``text`` as the markup lines label them (sentence indices from the real parse)."""
    return tasks_from_lines(text, list(lines), parse(nlp, text))


def repaired(nlp: Language, text: str, *lines: str) -> list[str]:
    """The short labels after the rules."""
    return [SHORT[t.dependency] for t in repair_dependencies(tagged(nlp, text, *lines), text)]


def graph_words(text: str, tasks: list[Task]) -> list:
    """The graph of ``tasks`` with each task as its word."""
    word = {t.id: t.lexical_unit.text for t in tasks}

    def node(n: dict) -> object:
        if "then" not in n:
            return word[n["task"]]
        return {word[n["task"]]: ([node(c) for c in n["then"]], [node(c) for c in n["else"]])}

    return [node(n) for n in build_graph(tasks, text=text).to_list()]


# -- rule 1: the other branch and bare failure clauses ---------------------------------------


@pytest.mark.parametrize(
    ("text", "lines"),
    [
        ("Unplug the toaster. If that fails, switch off the kitchen socket.",
         ["switching Unplug s | theme=the toaster", "switching switch s | state=off | theme=the kitchen socket"]),
        ("Start the car. If it won't start, call a taxi to the door.",
         ["switching Start s | theme=the car", "motion call dn | goal=to the door"]),
        ("Please try to open the attic hatch; otherwise fetch the long ladder.",
         ["opening open s | theme=the attic hatch", "bringing fetch s | theme=the long ladder"]),
        ("Wake up the laptop in the study. Should that fail, bring me the tablet.",
         ["switching Wake s | theme=the laptop", "bringing bring s | beneficiary=me | theme=the tablet"]),
        ("start the dehumidifier in the cellar. no joy? then open the little window down there",
         ["switching start s | theme=the dehumidifier | location=in the cellar",
          "opening open s | theme=the little window | location=down there"]),
        ("unscrew the lid of the jam jar, if that's no good bring the jar to me",
         ["opening unscrew s | theme=the lid of the jam jar", "bringing bring s | theme=the jar | beneficiary=to me"]),
    ],
)
def test_a_failure_clause_after_a_plain_command_makes_it_the_condition(nlp, text: str, lines: list[str]) -> None:
    assert repaired(nlp, text, *lines) == ["c", "dn"]


def test_a_failure_clause_with_its_own_verb_is_left_alone(nlp) -> None:
    # "if you can't find it": the restated search is a task of its own, the tagger's labels stand
    text = "Look for the stapler on the desk. If you can't find it, bring me some tape."
    assert repaired(nlp, text, "searching Look c | theme=the stapler", "searching find c | theme=it->the stapler",
                    "bringing bring dn | beneficiary=me | theme=some tape") == ["c", "c", "dn"]


def test_a_failure_clause_with_nothing_to_do_changes_nothing(nlp) -> None:
    text = "Water the plants if the soil is dry. Otherwise, no need. In any case, close the balcony door."
    assert repaired(nlp, text, "placing Water dp | theme=the plants", "check_state is c | theme=the soil | state=dry",
                    "closing close s | theme=the balcony door") == ["dp", "c", "s"]


def test_otherwise_after_a_branch_takes_the_other_polarity(nlp) -> None:
    text = "If the printer isn't on, switch it on, otherwise print the letter."
    lines = ["check_state is c | theme=the printer | state=on", "switching switch dn | theme=it->the printer | state=on",
             "switching print dn | theme=the letter"]
    assert repaired(nlp, text, *lines) == ["c", "dn", "dp"]


def test_failing_that_after_a_branch_stays_in_it(nlp) -> None:
    # a failure of the branch's own task: the same branch, one more fallback
    text = "If the charger isn't in the bag, try the car. Failing that, bring me the spare cable."
    lines = ["check_state is c | theme=the charger | location=in the bag", "searching try dn | location=the car",
             "bringing bring dn | beneficiary=me | theme=the spare cable"]
    assert repaired(nlp, text, *lines) == ["c", "dn", "dn"]


def test_a_condition_after_otherwise_is_a_condition_of_its_own(nlp) -> None:
    text = "Bring me the umbrella from the hall, otherwise it might be in the car."
    lines = ["bringing Bring s | beneficiary=me | theme=the umbrella | source=from the hall",
             "check_state be c | theme=it->the umbrella | location=in the car"]
    assert repaired(nlp, text, *lines) == ["s", "c"]


# -- rule 2: a later condition and the request before it --------------------------------------


def test_instead_turns_the_earlier_request_into_the_other_branch(nlp) -> None:
    text = "Hang the wet towels on the line, but if it starts raining, put them in the dryer instead."
    tasks = tagged(nlp, text, "placing Hang dp | theme=the wet towels | goal=on the line",
                   "check_state starts c | theme=it | state=raining",
                   "placing put dp | theme=them->the wet towels | goal=in the dryer")
    fixed = repair_dependencies(tasks, text)
    assert [SHORT[t.dependency] for t in fixed] == ["dn", "c", "dp"]
    assert graph_words(text, fixed) == [{"starts": (["put"], ["Hang"])}]


def test_instead_after_a_negated_condition_swaps_the_polarities(nlp) -> None:
    text = "Make the tea with the kettle. If the kettle isn't working, use the pan instead."
    assert repaired(nlp, text, "placing Make s | theme=the tea", "check_state is c | theme=the kettle | state=working",
                    "placing use dn | theme=the pan") == ["dp", "c", "dn"]


def test_just_after_and_if_means_simply(nlp) -> None:
    text = "Carry the tray to the patio and if the table is wet just leave it on the bench."
    assert repaired(nlp, text, "bringing Carry s | theme=the tray | goal=to the patio",
                    "check_state is c | theme=the table | state=wet",
                    "placing leave dp | theme=it->the tray | goal=on the bench") == ["s", "c", "dp"]


def test_a_plain_command_before_a_new_condition_is_no_dependent(nlp) -> None:
    text = "Stack the plates in the cupboard. If the sink is full, empty it."
    tasks = tagged(nlp, text, "placing Stack dp | theme=the plates | goal=in the cupboard",
                   "check_state is c | theme=the sink | state=full", "placing empty dp | theme=it->the sink")
    fixed = repair_dependencies(tasks, text)
    assert [SHORT[t.dependency] for t in fixed] == ["s", "c", "dp"]
    assert graph_words(text, fixed) == ["Stack", {"is": (["empty"], [])}]


def test_a_trailing_condition_keeps_its_own_request(nlp) -> None:
    # "A if C": the condition is A's own; only a condition that opens a clause of its own is new
    text = "Open the vent if the bathroom is steamy."
    assert repaired(nlp, text, "opening Open dp | theme=the vent", "check_state is c | theme=the bathroom | state=steamy"
                    ) == ["dp", "c"]


# -- rule 3: coordinated dependents ------------------------------------------------------------


def test_a_task_joined_by_and_runs_in_the_branch_of_the_one_before(nlp) -> None:
    text = "If the baby is asleep, dim the lights and close the nursery door."
    tasks = tagged(nlp, text, "check_state is c | theme=the baby | state=asleep", "switching dim dp | theme=the lights",
                   "closing close s | theme=the nursery door")
    fixed = repair_dependencies(tasks, text)
    assert [SHORT[t.dependency] for t in fixed] == ["c", "dp", "dp"]
    assert graph_words(text, fixed) == [{"is": (["dim", "close"], [])}]


def test_and_then_or_a_branch_end_keeps_the_taggers_label(nlp) -> None:
    text = "If the oven is hot, take the bread out and then set the timer, and sweep the floor anyway."
    assert repaired(nlp, text, "check_state is c | theme=the oven | state=hot", "taking take dp | theme=the bread",
                    "switching set s | theme=the timer", "placing sweep s | theme=the floor") == ["c", "dp", "s", "s"]


def test_and_without_a_condition_in_the_sentence_changes_nothing(nlp) -> None:
    text = "The soup might be cold. Heat it up. Serve it and wash the pot."
    assert repaired(nlp, text, "check_state be c | theme=The soup | state=cold", "switching Heat dp | theme=it->The soup",
                    "placing Serve dp | theme=it->The soup", "placing wash s | theme=the pot") == ["c", "dp", "dp", "s"]


# -- rule 4: dependents said too early for the first condition ----------------------------------


def test_a_dependent_two_sentences_before_the_condition_is_sequential(nlp) -> None:
    text = "Feed the cat. Refill her water bowl. If the litter tray is full, empty it instead."
    assert repaired(nlp, text, "bringing Feed dp | theme=the cat", "placing Refill dn | theme=her water bowl",
                    "check_state is c | theme=the litter tray | state=full", "placing empty dp | theme=it->the litter tray"
                    ) == ["s", "dn", "c", "dp"]


def test_the_requests_closing_the_sentence_before_a_condition_stay_its_dependents(nlp) -> None:
    text = "Fetch the atlas from the study and give it to Sam. If it is not on the shelf, look on the desk."
    assert repaired(nlp, text, "bringing Fetch dp | theme=the atlas | source=from the study",
                    "bringing give dp | theme=it->the atlas | beneficiary=to Sam",
                    "check_state is c | theme=it->the atlas | location=on the shelf",
                    "searching look dn | location=on the desk") == ["dp", "dp", "c", "dn"]


def test_a_request_before_a_sentence_with_a_trailing_condition_is_sequential(nlp) -> None:
    text = "Wipe the table. After that, set out the plates if the guests have arrived."
    assert repaired(nlp, text, "placing Wipe dp | theme=the table", "placing set dp | theme=the plates",
                    "check_state arrived c | theme=the guests") == ["s", "dp", "c"]


# -- rule 5: the polarity of a restated condition ------------------------------------------------


def test_or_if_it_isnt_makes_the_second_request_the_negative_branch(nlp) -> None:
    text = "Hang the washing outside if the sky is clear, or put it on the rack if it isn't."
    tasks = tagged(nlp, text, "placing Hang dp | theme=the washing | goal=outside",
                   "check_state is c | theme=the sky | state=clear", "placing put dp | theme=it->the washing | goal=on the rack",
                   "check_state is c | theme=it->the sky")
    fixed = repair_dependencies(tasks, text)
    assert [SHORT[t.dependency] for t in fixed] == ["dp", "c", "dn", "c"]
    assert graph_words(text, fixed) == [{"is": (["Hang"], ["put"])}]


def test_a_restatement_said_plainly_after_a_negated_one_is_the_positive_branch(nlp) -> None:
    text = "Check whether the porch light is off. If it isn't, switch it off. If it is, lock the front door."
    assert repaired(nlp, text, "check_state Check c | theme=the porch light | state=off",
                    "check_state is@2 c | theme=it->the porch light", "switching switch dp | theme=it->the porch light | state=off",
                    "check_state is c | theme=it->the porch light", "closing lock dn | theme=the front door"
                    ) == ["c", "c", "dn", "c", "dp"]


def test_a_restatement_that_names_a_new_state_keeps_the_taggers_polarity(nlp) -> None:
    # "if she has left" is no negation word: the rule cannot tell, and leaves the label alone
    text = "If Mia is still in her room, give her the parcel. If she has left, put it by the door."
    assert repaired(nlp, text, "check_state is c | theme=Mia | location=in her room",
                    "bringing give dp | beneficiary=her->Mia | theme=the parcel",
                    "check_state left c | theme=she->Mia | state=left",
                    "placing put dn | theme=it->the parcel | goal=by the door") == ["c", "dp", "c", "dn"]


def test_and_after_a_dependent_whose_clause_ended_the_branch_changes_nothing(nlp) -> None:
    # ", then" ended the branch before "fetch": what is joined to it is no dependent either
    text = "Unless the hall light is on, switch it on, then fetch the boots from the porch and put them by the stove."
    assert repaired(nlp, text, "check_state is c | theme=the hall light | state=on",
                    "switching switch dn | theme=it->the hall light | state=on",
                    "bringing fetch dn | theme=the boots | source=from the porch",
                    "placing put s | theme=them->the boots | goal=by the stove") == ["c", "dn", "dn", "s"]


def test_come_and_find_is_one_request(nlp) -> None:
    text = "If the soup is ready, switch off the hob, and come and find me in the garden."
    assert repaired(nlp, text, "check_state is c | theme=the soup | state=ready",
                    "switching switch dp | state=off | theme=the hob", "motion come dp",
                    "searching find s | theme=me | location=in the garden") == ["c", "dp", "dp", "s"]


def test_not_there_either_is_a_new_condition_not_a_restatement(nlp) -> None:
    # the second check is about the place just named: both branches run when the tea is missing twice
    text = "If the tea isn't in the caddy look in the pantry and if it's not there either just bring me coffee"
    assert repaired(nlp, text, "check_state is c | theme=the tea | location=in the caddy",
                    "searching look dn | location=in the pantry", "check_state 's c | theme=it->the tea | location=there",
                    "bringing bring dn | beneficiary=me | theme=coffee") == ["c", "dn", "c", "dn"]
