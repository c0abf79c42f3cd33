"""The instruction service's wire messages: instructions, cancels, questions and answers."""

from __future__ import annotations

import json

from decomplex_bt.contract.messages import (
    AnswerMessage,
    BadRequest,
    CancelRequest,
    InstructionRequest,
    Question,
    QuestionMessage,
    parse_answer_payload,
    parse_cancel_payload,
    parse_instruction_payload,
)


def test_what_a_client_sends_is_what_the_service_reads() -> None:
    request = InstructionRequest("q1", "turn on the tv")
    assert parse_instruction_payload(json.dumps(request.to_dict()).encode()) == request
    assert parse_instruction_payload(json.dumps(CancelRequest("q1").to_dict()).encode()) == CancelRequest("q1")
    assert parse_cancel_payload(b'{"id": "q1"}') == parse_cancel_payload(b"q1") == CancelRequest("q1")
    bare = parse_instruction_payload(b"go to the kitchen")
    assert isinstance(bare, InstructionRequest) and bare.text == "go to the kitchen"


def test_an_unusable_payload_is_a_bad_request_naming_the_problem() -> None:
    bad = parse_instruction_payload(b'{"id": "x1", "text": 5}')
    assert bad == BadRequest("x1", "'text' must be a string, not int")
    assert parse_cancel_payload(b"../etc") is None


def test_a_question_goes_out_numbered_and_its_answer_comes_back_to_it() -> None:
    question = Question("t0", "theme", "which", "Which drawer do you mean?", ["kitchen_drawer", "bedroom_drawer"])
    assert QuestionMessage("q1", 2, question).to_dict() == {
        "id": "q1", "question": 2, "task": "t0", "role": "theme", "kind": "which",
        "text": "Which drawer do you mean?", "candidates": ["kitchen_drawer", "bedroom_drawer"]}
    reply = json.dumps(AnswerMessage.client_payload(2, "the bedroom one")).encode()
    assert parse_answer_payload(reply, 2) == "the bedroom one"
    assert parse_answer_payload(reply, 3) is None  # an answer to another question
    assert parse_answer_payload(b"  yes ", 1) == "yes" and parse_answer_payload(b"\xff", 1) is None
    assert AnswerMessage("q1", 2, "", timeout_s=5.0).to_dict() == {"id": "q1", "question": 2, "answer": "",
                                                                    "timeout_s": 5.0}
