"""Grounding: words to entities, questions for the unknown, the ambiguous and the missing."""

from __future__ import annotations

import pytest

from decomplex_bt.contract.errors import GroundingError
from decomplex_bt.planning.grounding import Grounder
from decomplex_bt.planning.phrases import parse_phrase
from decomplex_bt.planning.planner import plan_interpretation
from decomplex_bt.planning.questions import FixedAnswerer, RefuseAnswerer
from decomplex_bt.planning.samples import make_interpretation


def ground(world, text: str, task: dict, answers=None):
    interp = make_interpretation(text, [task])
    answerer = FixedAnswerer(answers or {})
    return Grounder(world, answerer).ground(interp.tasks[0], world.initial_state()), answerer


def test_phrase_strips_determiners_possessives_and_prepositions() -> None:
    assert parse_phrase("the red mug").head == ("red", "mug")
    assert parse_phrase("my glasses").head == ("glasses",)
    assert parse_phrase("to the kitchen").head == ("kitchen",)
    assert parse_phrase("out of the fridge").head == ("fridge",)
    p = parse_phrase("the mug on the desk")
    assert p.head == ("mug",) and p.place == ("desk",)
    assert parse_phrase("a pen").indefinite and not parse_phrase("the pen").indefinite


@pytest.mark.parametrize(
    ("text", "task", "expected"),
    [
        ("Go to the living room", {"id": "t0", "type": "motion", "lu": "Go", "args": {"goal": "to the living room"}}, {"goal": "living_room"}),
        ("Bring me my glasses", {"id": "t0", "type": "bringing", "lu": "Bring", "args": {"beneficiary": "me", "theme": "my glasses"}}, {"theme": "glasses", "beneficiary": "user"}),
        ("Bring the red mug", {"id": "t0", "type": "bringing", "lu": "Bring", "args": {"theme": "the red mug"}}, {"theme": "red_mug", "beneficiary": "user"}),
        ("Give the pills to grandma", {"id": "t0", "type": "bringing", "lu": "Give", "args": {"theme": "the pills", "beneficiary": "to grandma"}}, {"theme": "medicine", "beneficiary": "grandma"}),
        ("Take the mug from the desk", {"id": "t0", "type": "taking", "lu": "Take", "args": {"theme": "the mug", "source": "from the desk"}}, {"theme": "red_mug", "source": "desk"}),
        ("Take the mug on the kitchen table", {"id": "t0", "type": "taking", "lu": "Take", "args": {"theme": "the mug on the kitchen table"}}, {"theme": "mug"}),
        ("Put the towel on the couch", {"id": "t0", "type": "placing", "lu": "Put", "args": {"theme": "the towel", "goal": "on the couch"}}, {"theme": "towel", "goal": "sofa"}),
        ("Turn the telly off", {"id": "t0", "type": "switching", "lu": "Turn", "args": {"theme": "the telly", "state": "off"}}, {"theme": "tv", "state": "off"}),
        ("Start the kettle", {"id": "t0", "type": "switching", "lu": "Start", "args": {"theme": "the kettle"}}, {"theme": "kettle", "state": "on"}),
        ("Open the refrigerator", {"id": "t0", "type": "opening", "lu": "Open", "args": {"theme": "the refrigerator"}}, {"theme": "fridge"}),
        ("Come here", {"id": "t0", "type": "motion", "lu": "Come", "args": {"goal": "here"}}, {"goal": "user"}),
        ("Find a mug", {"id": "t0", "type": "searching", "lu": "Find", "args": {"theme": "a mug"}}, {"theme": "mug"}),
    ],
)
def test_arguments_ground_by_name_type_synonym_and_context(apartment, text, task, expected) -> None:
    gt, answerer = ground(apartment, text, task)
    assert {k: gt.roles[k] for k in expected} == expected
    assert answerer.asked == []


def test_ambiguous_drawer_asks_with_both_candidates_and_uses_the_answer(apartment) -> None:
    task = {"id": "t0", "type": "opening", "lu": "Open", "args": {"theme": "the drawer"}}
    gt, answerer = ground(apartment, "Open the drawer", task, {("t0", "theme"): "the one in the bedroom"})
    (question,) = answerer.asked
    assert question.kind == "which" and sorted(question.candidates) == ["bedroom_drawer", "kitchen_drawer"]
    assert question.text == "Which drawer do you mean: the kitchen drawer or the bedroom drawer?"
    assert gt.roles["theme"] == "bedroom_drawer"


def test_a_word_that_is_one_entitys_own_name_picks_it_without_asking(apartment) -> None:
    # `mug` and `red_mug` are both mugs, but "the mug" is the name of one of them.
    task = {"id": "t0", "type": "bringing", "lu": "Bring", "args": {"beneficiary": "me", "theme": "the mug"}}
    gt, answerer = ground(apartment, "Bring me the mug", task)
    assert gt.roles["theme"] == "mug" and answerer.asked == []


def test_answer_is_used_in_the_plan(apartment) -> None:
    interp = make_interpretation("Open the drawer", [{"id": "t0", "type": "opening", "lu": "Open", "args": {"theme": "the drawer"}}])
    plan = plan_interpretation(interp, apartment, answerer=FixedAnswerer({"theme": "the kitchen drawer"}))
    assert [str(a) for a in plan.nodes[0].plan.actions] == ["navigate(kitchen_drawer)", "open(kitchen_drawer)"]


def test_ambiguity_unanswered_is_rejected_with_the_question(apartment) -> None:
    interp = make_interpretation("Open the drawer", [{"id": "t0", "type": "opening", "lu": "Open", "args": {"theme": "the drawer"}}])
    with pytest.raises(GroundingError, match=r"Which drawer do you mean: .* — no answer \(task t0, theme\)"):
        plan_interpretation(interp, apartment, answerer=RefuseAnswerer())


def test_unknown_object_asks_and_rejects_without_answer(apartment) -> None:
    task = {"id": "t0", "type": "bringing", "lu": "Bring", "args": {"beneficiary": "me", "theme": "the spaceship"}}
    with pytest.raises(GroundingError, match=r'I do not know "the spaceship" here\. What do you mean\? — no answer'):
        ground(apartment, "Bring me the spaceship", task)
    gt, answerer = ground(apartment, "Bring me the spaceship", task, {"theme": "the remote control"})
    assert answerer.asked[0].kind == "what" and gt.roles["theme"] == "remote"


def test_missing_goal_of_placing_is_asked(apartment) -> None:
    task = {"id": "t0", "type": "placing", "lu": "Put", "args": {"theme": "the book"}}
    with pytest.raises(GroundingError, match=r"Where should I put the book\?"):
        ground(apartment, "Put the book down", task)
    gt, answerer = ground(apartment, "Put the book down", task, {("t0", "goal"): "the desk"})
    assert gt.roles["goal"] == "desk" and answerer.asked[0].role == "goal"


def test_missing_theme_is_asked_and_bringing_defaults_to_me(apartment) -> None:
    task = {"id": "t0", "type": "bringing", "lu": "Bring", "args": {}}
    with pytest.raises(GroundingError, match=r"What should I bring\?"):
        ground(apartment, "Bring it", task)
    gt, _ = ground(apartment, "Bring it", task, {"theme": "the apple"})
    assert gt.roles == {"theme": "apple", "beneficiary": "user"}


def test_switching_without_a_state_asks_on_or_off(apartment) -> None:
    task = {"id": "t0", "type": "switching", "lu": "Turn", "args": {"theme": "the fan"}}
    gt, answerer = ground(apartment, "Turn the fan", task, {"state": "off"})
    assert answerer.asked[0].candidates == ["on", "off"] and gt.roles["state"] == "off"


def test_wrong_kind_is_not_grounded(apartment) -> None:
    # a sofa cannot be switched, so "the sofa" is unknown as a switching theme
    task = {"id": "t0", "type": "switching", "lu": "Switch", "args": {"state": "on", "theme": "the sofa"}}
    with pytest.raises(GroundingError, match=r'cannot use "the sofa" as the theme'):
        ground(apartment, "Switch on the sofa", task)


def test_same_words_ground_to_the_same_entity_across_tasks(apartment) -> None:
    text = "Take the mug from the kitchen table and put the mug on the counter."
    interp = make_interpretation(
        text,
        [
            {"id": "t0", "type": "taking", "lu": "Take", "args": {"theme": "the mug", "source": "from the kitchen table"}},
            {"id": "t1", "type": "placing", "lu": "put", "args": {"theme": "the mug on", "goal": "on the counter"}},
        ],
    )
    plan = plan_interpretation(interp, apartment)
    assert plan.nodes[1].plan.grounded["theme"] == "mug"


def test_unresolved_her_is_the_one_person_the_instruction_names(apartment) -> None:
    text = "Take grandma's pills out of the cabinet and bring them to her."
    interp = make_interpretation(
        text,
        [
            {"id": "t0", "type": "taking", "lu": "Take", "args": {"theme": "grandma's pills", "source": "out of the cabinet"}},
            {"id": "t1", "type": "bringing", "lu": "bring", "args": {"theme": ("them", "grandma's pills"), "beneficiary": "to her"}},
        ],
    )
    plan = plan_interpretation(interp, apartment)
    assert plan.nodes[1].plan.grounded == {"theme": "medicine", "beneficiary": "grandma"}


def test_a_motion_without_destination_among_other_tasks_does_nothing_itself(apartment) -> None:
    text = "Go and see whether the tv is on."
    interp = make_interpretation(
        text,
        [
            {"id": "t0", "type": "motion", "lu": "Go", "args": {}},
            {"id": "t1", "type": "check_state", "lu": "see", "args": {"theme": "the tv", "state": "on"}},
        ],
    )
    plan = plan_interpretation(interp, apartment)
    assert plan.nodes[0].plan.actions == [] and plan.nodes[1].plan.actions[0].name == "check"
    alone = make_interpretation("Go over there.", [{"id": "t0", "type": "motion", "lu": "Go", "args": {}}])
    with pytest.raises(GroundingError, match=r"Where should I go\?"):
        plan_interpretation(alone, apartment)


def test_a_thing_spoken_of_earlier_is_what_a_later_vague_mention_means(apartment) -> None:
    interp = make_interpretation("Open the bedroom drawer and then close the drawer", [
        {"id": "t0", "type": "opening", "lu": "Open", "args": {"theme": "the bedroom drawer"}},
        {"id": "t1", "type": "closing", "lu": "close", "args": {"theme": "the drawer"}}])
    plan = plan_interpretation(interp, apartment, answerer=RefuseAnswerer())
    assert plan.nodes[1].plan.grounded["theme"] == "bedroom_drawer"


def test_a_possessive_the_world_names_grounds_to_that_entity(office) -> None:
    # office.yaml: user_desk has the synonym "my desk", among four other desks
    gt, answerer = ground(office, "Take the stapler to my desk",
                          {"id": "t0", "type": "bringing", "lu": "Take", "args": {"theme": "the stapler", "goal": "to my desk"}})
    assert gt.roles["goal"] == "user_desk"
    assert answerer.asked == []


def test_after_being_sent_to_a_room_the_thing_there_is_meant(apartment) -> None:
    interp = make_interpretation("Go to the bedroom and open the drawer", [
        {"id": "t0", "type": "motion", "lu": "Go", "args": {"goal": "to the bedroom"}},
        {"id": "t1", "type": "opening", "lu": "open", "args": {"theme": "the drawer"}},
    ])
    answerer = RefuseAnswerer()
    plan = plan_interpretation(interp, apartment, answerer=answerer)
    opening = next(n.plan for n in plan.walk() if n.plan.task_id == "t1")
    assert opening.grounded["theme"] == "bedroom_drawer"
    assert [str(a) for a in opening.actions] == ["navigate(bedroom_drawer)", "open(bedroom_drawer)"]


def test_without_being_sent_anywhere_an_ambiguous_drawer_is_still_asked_about(apartment) -> None:
    interp = make_interpretation("Open the drawer", [{"id": "t0", "type": "opening", "lu": "Open", "args": {"theme": "the drawer"}}])
    with pytest.raises(GroundingError, match="Which drawer"):
        plan_interpretation(interp, apartment, answerer=RefuseAnswerer())
