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


# -- rule 6: the polarity of a restated condition ------------------------------------------------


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


# -- rule 6 with the opposite state, and bare failure clauses before a branch end --------------


def test_a_restatement_with_the_opposite_state_is_the_other_branch_of_the_check(nlp) -> None:
    # the rules run before co-reference: "it" is still unresolved
    text = "See whether the washing line is empty. If it is full, take the sheets in and fold them."
    tasks = tagged(nlp, text, "check_state See c | theme=the washing line | state=empty",
                   "check_state is@2 c | theme=it | state=full", "taking take dp | theme=the sheets",
                   "placing fold dp | theme=them")
    fixed = repair_dependencies(tasks, text)
    assert [SHORT[t.dependency] for t in fixed] == ["c", "c", "dn", "dn"]
    assert graph_words(text, fixed) == [{"See": ([], ["take", "fold"])}]


def test_an_opposite_state_said_negated_is_the_same_outcome_again(nlp) -> None:
    text = "Check if the cellar light is off. If it's not on, lock the cellar door."
    assert repaired(nlp, text, "check_state Check c | theme=the cellar light | state=off",
                    "check_state 's c | theme=it | state=on", "closing lock dn | theme=the cellar door") == ["c", "c", "dp"]


def test_a_hedge_about_a_person_restated_with_the_opposite_state(nlp) -> None:
    text = "Uncle Tom could be awake. If he is asleep, switch off the hall radio."
    assert repaired(nlp, text, "check_state be c | theme=Uncle Tom | state=awake",
                    "check_state is c | theme=he | state=asleep",
                    "switching switch dp | state=off | theme=the hall radio") == ["c", "c", "dn"]


def test_opposite_states_of_conditions_with_their_own_branches_keep_the_taggers_labels(nlp) -> None:
    text = "If the heater is on, open the window; if it's off, close the curtains."
    assert repaired(nlp, text, "check_state is c | theme=the heater | state=on", "opening open dp | theme=the window",
                    "check_state 's c | theme=it | state=off", "closing close dp | theme=the curtains") == [
        "c", "dp", "c", "dp"]


def test_if_not_with_nothing_to_do_before_a_branch_end_leaves_the_next_task_alone(nlp) -> None:
    text = "If there's a parcel on the step bring it in, if not no problem, and after that feed the fish."
    assert repaired(nlp, text, "check_state 's c | theme=a parcel | location=on the step",
                    "bringing bring dp | theme=it", "placing feed s | theme=the fish") == ["c", "dp", "s"]


# -- rule 7: ", and then" / "; then" / ". Then" after a branch ---------------------------------


@pytest.mark.parametrize(
    ("text", "lines", "meant"),
    [
        ("If the towels are dry, fold them; then bring me my slippers.",
         ["check_state are c | theme=the towels | state=dry", "placing fold dp | theme=them",
          "bringing bring dp | beneficiary=me | theme=my slippers"], ["c", "dp", "s"]),
        ("If the heater is on, switch it off. Then open the porch door.",
         ["check_state is c | theme=the heater | state=on", "switching switch dp | theme=it | state=off",
          "opening open dp | theme=the porch door"], ["c", "dp", "s"]),
        ("Water the ferns if the soil is dry, otherwise mist them, and then fetch the watering can and put it away.",
         ["placing Water dp | theme=the ferns", "check_state is c | theme=the soil | state=dry",
          "placing mist dn | theme=them", "bringing fetch dn | theme=the watering can",
          "placing put dn | theme=it | goal=away"], ["dp", "c", "dn", "s", "s"]),
    ],
)
def test_a_marked_then_after_a_branch_ends_it(nlp, text: str, lines: list[str], meant: list[str]) -> None:
    assert repaired(nlp, text, *lines) == meant


def test_a_marked_then_before_a_condition_of_its_own_sentence_keeps_the_label(nlp) -> None:
    # the condition closing the sentence governs the task after "then"
    text = "If the hall light is on, turn it off, and then shut the back door if it is open."
    assert repaired(nlp, text, "check_state is c | theme=the hall light | state=on",
                    "switching turn dp | theme=it | state=off", "closing shut dp | theme=the back door",
                    "check_state is c | theme=it | state=open") == ["c", "dp", "dp", "c"]


def test_a_bare_then_or_and_then_goes_on_with_the_branch(nlp) -> None:
    text = "If the post has come, bring it in and then sort it on the hall table."
    assert repaired(nlp, text, "check_state come c | theme=the post", "bringing bring dp | theme=it",
                    "placing sort dp | theme=it | goal=on the hall table") == ["c", "dp", "dp"]


# -- rule 5: a negated condition ----------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "lines"),
    [
        ("If the garden gate isn't shut, shut it and lock it.",
         ["check_state is c | theme=the garden gate | state=shut", "closing shut dp | theme=it",
          "closing lock dp | theme=it"]),
        ("When there's no bread left in the bin, fetch a loaf from the freezer and thaw it.",
         ["check_state 's c | theme=bread | location=in the bin", "bringing fetch dp | theme=a loaf | source=from the freezer",
          "placing thaw dp | theme=it"]),
        ("Go to the study, and if you can't see the charger there, look in the car and bring it in.",
         ["motion Go s | goal=to the study", "searching see c | theme=the charger | location=there",
          "searching look dp | location=in the car", "bringing bring dp | theme=it"]),
    ],
)
def test_the_requests_after_a_negated_condition_are_its_negative_branch(nlp, text: str, lines: list[str]) -> None:
    assert repaired(nlp, text, *lines)[-2:] == ["dn", "dn"]


def test_unless_in_which_case_and_plain_conditions_keep_the_taggers_labels(nlp) -> None:
    text = "Hang the coats up, unless they're wet, in which case put them by the radiator."
    assert repaired(nlp, text, "placing Hang dn | theme=the coats", "check_state 're c | theme=they | state=wet",
                    "placing put dp | theme=them | goal=by the radiator") == ["dn", "c", "dp"]
    text = "If the post is on the mat, pick it up and put it on the desk."
    assert repaired(nlp, text, "check_state is c | theme=the post | location=on the mat", "taking pick dp | theme=it",
                    "placing put dp | theme=it | goal=on the desk") == ["c", "dp", "dp"]


def test_otherwise_after_dependents_without_a_condition_finds_the_search_before_them(nlp) -> None:
    text = "Look for the torch in the shed and then take it. Otherwise, look for it in the garage."
    tasks = tagged(nlp, text, "searching Look s | theme=the torch | location=in the shed", "taking take dp | theme=it",
                   "searching look dn | theme=it | location=in the garage")
    fixed = repair_dependencies(tasks, text)
    assert [SHORT[t.dependency] for t in fixed] == ["c", "dp", "dn"]
    assert graph_words(text, fixed) == [{"Look": (["take"], ["look"])}]


def test_if_not_after_dependents_without_a_condition_makes_the_request_before_it_the_condition(nlp) -> None:
    text = "Empty the dishwasher. Then fetch me the blue jug; if not, bring the glass one instead."
    assert repaired(nlp, text, "taking Empty dp | theme=the dishwasher", "bringing fetch dp | beneficiary=me | theme=the blue jug",
                    "bringing bring dn | theme=the glass one") == ["s", "c", "dn"]


def test_a_plain_check_restated_by_a_bare_condition_becomes_the_condition(nlp) -> None:
    text = "Walk to the pantry. See if there are pears in the bowl. If there are, bring two to Omar."
    tasks = tagged(nlp, text, "motion Walk s | goal=to the pantry", "check_state See s | theme=pears | location=in the bowl",
                   "check_state are c", "bringing bring dp | theme=two | beneficiary=to Omar")
    fixed = repair_dependencies(tasks, text)
    assert [SHORT[t.dependency] for t in fixed] == ["s", "c", "c", "dp"]
    assert graph_words(text, fixed) == ["Walk", {"See": (["bring"], [])}]


def test_a_condition_after_its_own_request_does_not_restate_an_earlier_plain_search(nlp) -> None:
    text = "Search for the red scarf; then take the gloves off the rack if you can find them."
    assert repaired(nlp, text, "searching Search s | theme=the red scarf", "taking take dp | theme=the gloves | source=off the rack",
                    "searching find c | theme=them") == ["s", "dp", "c"]


# -- rule 2a: a conditional with nothing to govern ------------------------------------------------


def test_a_search_before_a_check_that_names_a_place_of_its_own_is_a_plain_request(nlp) -> None:
    text = "Find the tape measure. If it is not in the toolbox, check the van."
    tasks = tagged(nlp, text, "searching Find c | theme=the tape measure",
                   "check_state is c | theme=it | location=in the toolbox", "searching check dn | location=the van")
    fixed = repair_dependencies(tasks, text)
    assert [SHORT[t.dependency] for t in fixed] == ["s", "c", "dn"]
    assert graph_words(text, fixed) == ["Find", {"is": ([], ["check"])}]


def test_a_request_labelled_a_condition_before_a_condition_with_instead_is_its_other_branch(nlp) -> None:
    text = "Hand me the big torch. If you can't spot it anywhere, just hand me the candle instead."
    assert repaired(nlp, text, "bringing Hand c | beneficiary=me | theme=the big torch",
                    "searching spot c | theme=it | location=anywhere",
                    "bringing hand dn | beneficiary=me | theme=the candle") == ["dp", "c", "dn"]


def test_a_search_before_a_hedge_on_another_thing_is_a_plain_request(nlp) -> None:
    text = "Please find my purse, I think it's on the hall table. If it's not there look in my coat."
    assert repaired(nlp, text, "searching find c | theme=my purse", "check_state 's c | theme=it | location=on the hall table",
                    "check_state 's c | theme=it | location=there", "searching look dn | location=in my coat"
                    ) == ["s", "c", "c", "dn"]


def test_a_search_whose_place_a_later_check_points_back_to_keeps_its_label(nlp) -> None:
    # the corpus writes the search as a condition of its own here (its node stays empty)
    text = "Look for the dog lead on the hook, and if it isn't there, check the car boot."
    assert repaired(nlp, text, "searching Look c | theme=the dog lead | location=on the hook",
                    "check_state is c | theme=it | location=there", "searching check dn | location=the car boot"
                    ) == ["c", "c", "dn"]


def test_a_plain_restatement_after_a_negated_first_saying_is_the_positive_branch(nlp) -> None:
    text = "If the loft hatch isn't shut, shut it; if it is, bring me the step ladder."
    assert repaired(nlp, text, "check_state is c | theme=the loft hatch | state=shut", "closing shut dn | theme=it",
                    "check_state is c | theme=it", "bringing bring dn | beneficiary=me | theme=the step ladder"
                    ) == ["c", "dn", "c", "dp"]


def test_a_request_before_a_negated_condition_of_its_sentence_is_asked_anyway(nlp) -> None:
    text = "Could you fetch my wool scarf from the hook, and if it's not there look in the car"
    assert repaired(nlp, text, "bringing fetch dp | theme=my wool scarf | source=from the hook",
                    "check_state 's c | theme=it | location=there", "searching look dn | location=in the car"
                    ) == ["s", "c", "dn"]


def test_a_request_before_a_negated_condition_with_just_keeps_its_label(nlp) -> None:
    text = "Stack the logs by the fire, and if there's no room just pile them in the porch."
    assert repaired(nlp, text, "placing Stack dp | theme=the logs | goal=by the fire",
                    "check_state 's c | theme=room", "placing pile dn | theme=them | goal=in the porch") == ["dp", "c", "dn"]


def test_a_request_joined_to_a_branch_and_followed_by_otherwise_is_no_condition(nlp) -> None:
    text = "If the parcel is in the porch, carry it to the study and shut the porch door, otherwise ring the courier."
    assert repaired(nlp, text, "check_state is c | theme=the parcel | location=in the porch",
                    "bringing carry dp | theme=it | goal=to the study", "closing shut c | theme=the porch door",
                    "motion ring dn | theme=the courier") == ["c", "dp", "dp", "dn"]
    text = "If the parcel isn't in the porch, walk to the gate and open it, otherwise bring it in."
    assert repaired(nlp, text, "check_state is c | theme=the parcel | location=in the porch",
                    "motion walk dn | goal=to the gate", "opening open c | theme=it",
                    "bringing bring dn | theme=it") == ["c", "dn", "dn", "dp"]


def test_a_request_joined_to_a_branch_and_followed_by_a_failure_clause_stays_a_condition(nlp) -> None:
    text = "If it's cold outside, fetch my coat and start the car; if that fails, call a taxi."
    assert repaired(nlp, text, "check_state 's c | theme=it | state=cold", "bringing fetch dp | theme=my coat",
                    "switching start c | theme=the car", "motion call dn | theme=a taxi") == ["c", "dp", "c", "dn"]


# -- rule 2b: order clauses -----------------------------------------------------------------------


def test_a_request_in_an_order_clause_is_no_condition(nlp) -> None:
    text = "Once you've fed the cat, fill its water bowl and then come and sit with me."
    tasks = tagged(nlp, text, "placing fed c | theme=the cat", "placing fill dp | theme=its water bowl", "motion come dp",
                   "motion sit dp | beneficiary=with me")
    fixed = repair_dependencies(tasks, text)
    assert [SHORT[t.dependency] for t in fixed] == ["s", "s", "s", "s"]


def test_a_search_in_an_order_clause_stays_a_condition(nlp) -> None:
    # (and restates the plain search before it, which becomes the condition: rule 6)
    text = "Look for the spare key, and once you find it, open the shed."
    assert repaired(nlp, text, "searching Look s | theme=the spare key", "searching find c | theme=it",
                    "opening open dp | theme=the shed") == ["c", "c", "dp"]


# -- rule 3b: "A and B, if C" -------------------------------------------------------------------------


def test_a_condition_set_off_by_a_comma_covers_both_requests_before_it(nlp) -> None:
    text = "Hang up the coats and put the boots by the radiator, if they're wet."
    tasks = tagged(nlp, text, "placing Hang s | theme=the coats", "placing put dp | theme=the boots | goal=by the radiator",
                   "check_state 're c | theme=they | state=wet")
    fixed = repair_dependencies(tasks, text)
    assert [SHORT[t.dependency] for t in fixed] == ["dp", "dp", "c"]
    assert graph_words(text, fixed) == [{"'re": (["Hang", "put"], [])}]


def test_a_condition_right_after_the_second_request_keeps_the_taggers_label(nlp) -> None:
    text = "Feed the goldfish and water the basil if the soil is dry."
    assert repaired(nlp, text, "placing Feed s | theme=the goldfish", "placing water dp | theme=the basil",
                    "check_state is c | theme=the soil | state=dry") == ["s", "dp", "c"]


@pytest.mark.parametrize("joint", ["and also", ". After that,", "; either way,", ", and whatever happens,"])
def test_a_branch_end_or_and_also_after_a_branch_makes_the_next_task_sequential(nlp, joint: str) -> None:
    text = f"If the gutter is blocked, clear it {joint} sweep the front path."
    assert repaired(nlp, text, "check_state is c | theme=the gutter | state=blocked", "taking clear dp | theme=it",
                    "placing sweep dp | theme=the front path") == ["c", "dp", "s"]


# -- rule 2c: "X if you can find Y" ------------------------------------------------------------------


def test_a_search_after_if_you_can_closing_a_request_is_its_condition(nlp) -> None:
    text = "Pour me a glass of juice if you can find a clean glass in the cupboard."
    tasks = tagged(nlp, text, "placing Pour s | beneficiary=me | theme=a glass of juice",
                   "searching find s | theme=a clean glass | location=in the cupboard")
    fixed = repair_dependencies(tasks, text)
    assert [SHORT[t.dependency] for t in fixed] == ["dp", "c"]
    assert graph_words(text, fixed) == [{"find": (["Pour"], [])}]


def test_see_if_you_can_find_is_an_attempt_not_a_condition(nlp) -> None:
    text = "Tidy the desk, then see if you can find the glue stick."
    assert repaired(nlp, text, "placing Tidy s | theme=the desk", "searching find s | theme=the glue stick") == ["s", "s"]
