"""Asking the person over Zenoh: questions out on ``question/<id>``, answers back on ``answer/<id>``.

A question is published as ``{"id", "question": n, "kind", "task", "role",
"text", "candidates"}``; the client answers with ``{"question": n, "answer":
TEXT}`` (or a bare string) on ``answer/<id>``. No answer within the timeout
means no answer: the planner then rejects the instruction, saying what was
missing.
"""

from __future__ import annotations

import dataclasses
import json
import queue
import threading
import time
from typing import Any

import zenoh

from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.sink import EventSink, NullSink
from decomplex_bt.service.messages import put_reliably

DEFAULT_QUESTION_TIMEOUT_S = 60.0


class AnswerRouter:
    """Delivers answers received on ``answer/*`` to the instruction that is waiting for them.

    The Zenoh callback only puts the payload on the waiting instruction's queue.
    """

    def __init__(self) -> None:
        self._waiting: dict[str, queue.Queue[bytes]] = {}
        self._lock = threading.Lock()

    def open(self, instruction_id: str) -> queue.Queue[bytes]:
        with self._lock:
            return self._waiting.setdefault(instruction_id, queue.Queue())

    def close(self, instruction_id: str) -> None:
        with self._lock:
            self._waiting.pop(instruction_id, None)

    def on_sample(self, sample: zenoh.Sample) -> None:
        instruction_id = str(sample.key_expr).rsplit("/", 1)[-1]
        with self._lock:
            q = self._waiting.get(instruction_id)
        if q is not None:
            q.put(sample.payload.to_bytes()[:4096])


def _answer_text(payload: bytes, number: int) -> str | None:
    try:
        text = payload.decode("utf-8").strip()
    except UnicodeDecodeError:
        return None
    if not text.startswith("{"):
        return text or None
    try:
        value: Any = json.loads(text)
    except ValueError:
        return None
    if not isinstance(value, dict) or value.get("question", number) != number:
        return None  # an answer to another (earlier) question
    answer = value.get("answer")
    return str(answer) if answer not in (None, "") else None


class ZenohAnswerer:
    """An Answerer (planning's protocol) that asks over Zenoh and waits a bounded time."""

    def __init__(self, session: zenoh.Session, keys: RobotKeys, instruction_id: str, router: AnswerRouter, *,
                 timeout_s: float = DEFAULT_QUESTION_TIMEOUT_S, sink: EventSink | None = None) -> None:
        self.session = session
        self.keys = keys
        self.instruction_id = instruction_id
        self.router = router
        self.timeout_s = timeout_s
        self.sink = sink or NullSink()
        self._asked = 0

    def answer(self, question: Any) -> str | None:
        """Publish ``question`` and return the person's answer, or None after the timeout."""
        self._asked += 1
        inbox = self.router.open(self.instruction_id)
        while not inbox.empty():  # stale answers to nothing
            inbox.get_nowait()
        fields = question.to_dict() if hasattr(question, "to_dict") else dataclasses.asdict(question)
        msg = {"id": self.instruction_id, "question": self._asked, **fields}
        topic = self.keys.question(self.instruction_id)
        self.sink.record(topic, msg)
        put_reliably(self.session, topic, json.dumps(msg))
        end = time.monotonic() + self.timeout_s
        while (left := end - time.monotonic()) > 0:
            try:
                payload = inbox.get(timeout=min(left, 0.25))
            except queue.Empty:
                continue
            text = _answer_text(payload, self._asked)
            if text is not None:
                self.sink.record(self.keys.answer(self.instruction_id),
                                 {"id": self.instruction_id, "question": self._asked, "answer": text})
                return text
        self.sink.record(self.keys.answer(self.instruction_id),
                         {"id": self.instruction_id, "question": self._asked, "answer": "",
                          "timeout_s": self.timeout_s})
        return None
