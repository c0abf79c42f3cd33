"""A spelling correction the interpreter is unsure of is asked about before planning."""

from __future__ import annotations

import pytest

from decomplex_bt.contract.errors import GroundingError
from decomplex_bt.nlu.spelling import world_words
from decomplex_bt.planning.confirmation import SPELLING_CONFIRM_THRESHOLD, SPELLING_ROLE, spelling_text
from decomplex_bt.planning.planner import plan_interpretation
from decomplex_bt.planning.questions import FixedAnswerer

UNSURE = "bring me the stapler from the seeting room"
"""'seeting' is one edit from 'meeting' and from 'setting': the robot's list alone is unsure, the office's names are not."""


def test_an_unsure_correction_is_asked_and_no_rejects_naming_the_word(interpreter, office) -> None:
    interp = interpreter.interpret(UNSURE)
    (c,) = interp.corrections
    assert (c.original, c.corrected) == ("seeting", "meeting") and c.confidence < SPELLING_CONFIRM_THRESHOLD
    answerer = FixedAnswerer({SPELLING_ROLE: "no"})
    with pytest.raises(GroundingError, match="'seeting'") as err:
        plan_interpretation(interp, office, answerer=answerer)
    assert "rejected" in str(err.value)
    (question,) = answerer.asked
    assert question.kind == "confirm" and question.role == SPELLING_ROLE
    assert question.text == "Did you mean 'meeting' (you wrote 'seeting')?" == spelling_text(c)
    assert question.task_id == interp.tasks[0].id  # the word stands in the bringing's source


def test_silence_does_not_confirm_a_guess(interpreter, office) -> None:
    with pytest.raises(GroundingError, match=r"not confirmed.*'seeting'"):
        plan_interpretation(interpreter.interpret(UNSURE), office)


def test_the_worlds_words_make_the_correction_sure(interpreter, office) -> None:
    interp = interpreter.interpret(UNSURE, names=world_words(office))
    assert interp.instruction == "bring me the stapler from the meeting room"
    assert all(c.confidence >= SPELLING_CONFIRM_THRESHOLD for c in interp.corrections)
    answerer = FixedAnswerer()
    plan = plan_interpretation(interp, office, answerer=answerer)
    assert not [q for q in answerer.asked if q.role == SPELLING_ROLE]
    assert plan.instruction == interp.instruction
    assert any(a.name == "hand_over" for node in plan.nodes for a in node.plan.actions)


def test_yes_keeps_the_correction_and_the_threshold_is_a_parameter(interpreter, apartment) -> None:
    interp = interpreter.interpret("brng me the remot")
    assert [c.corrected for c in interp.corrections] == ["bring", "remote"]
    # the default threshold lets these confident corrections through without a question
    quiet = FixedAnswerer()
    plan_interpretation(interp, apartment, answerer=quiet)
    assert not [q for q in quiet.asked if q.role == SPELLING_ROLE]
    # a stricter threshold asks about each; yes keeps them and the plan is made
    strict = FixedAnswerer({SPELLING_ROLE: "yes"})
    plan = plan_interpretation(interp, apartment, answerer=strict, spelling_threshold=0.99)
    assert [q.text for q in strict.asked if q.role == SPELLING_ROLE] == [
        "Did you mean 'bring' (you wrote 'brng')?", "Did you mean 'remote' (you wrote 'remot')?"]
    assert plan.nodes[0].plan.grounded.get("theme") == "remote"


def test_plese_brng_plans_a_bringing_end_to_end(interpreter, apartment) -> None:
    interp = interpreter.interpret("plese brng me the watter bottle from the kitchn", names=world_words(apartment))
    plan = plan_interpretation(interp, apartment)
    (node,) = plan.nodes
    assert node.plan.task_type == "bringing"
    assert [a.name for a in node.plan.actions][-1] == "hand_over"
