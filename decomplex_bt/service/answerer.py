"""Asking the person over Zenoh: questions out on ``question/<id>``, answers back on ``answer/<id>``.

The messages are :class:`~decomplex_bt.contract.messages.QuestionMessage` and
:class:`~decomplex_bt.contract.messages.AnswerMessage` (docs/zenoh.md). No
answer within the timeout means no answer: the planner then rejects the
instruction, saying what was missing.
"""

from __future__ import annotations

import json
import queue
import threading
import time

import zenoh

from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.messages import (
    DECLINED,
    MAX_ANSWER_BYTES,
    AnswerMessage,
    Question,
    QuestionMessage,
    parse_answer_payload,
)
from decomplex_bt.contract.sink import EventSink, NullSink
from decomplex_bt.transport.session import put_reliably

DEFAULT_QUESTION_TIMEOUT_S = 60.0


#: answers kept waiting for one open question (a flood of answers must not grow without bound)
ANSWERS_KEPT = 16


class AnswerRouter:
    """Delivers answers received on ``answer/*`` to the instruction that is waiting for them.

    The Zenoh callback only puts the payload on the waiting instruction's queue.
    """

    def __init__(self) -> None:
        self._waiting: dict[str, queue.Queue[bytes]] = {}
        self._lock = threading.Lock()

    def open(self, instruction_id: str) -> queue.Queue[bytes]:
        """The queue the answers about ``instruction_id`` arrive on (made on first use)."""
        with self._lock:
            return self._waiting.setdefault(instruction_id, queue.Queue(maxsize=ANSWERS_KEPT))

    def close(self, instruction_id: str) -> None:
        """Stop delivering answers about ``instruction_id``."""
        with self._lock:
            self._waiting.pop(instruction_id, None)

    def on_sample(self, sample: zenoh.Sample) -> None:
        """The Zenoh callback of ``answer/*``."""
        instruction_id = str(sample.key_expr).rsplit("/", 1)[-1]
        with self._lock:
            q = self._waiting.get(instruction_id)
        if q is not None:
            try:
                q.put_nowait(sample.payload.to_bytes()[:MAX_ANSWER_BYTES])
            except queue.Full:  # a flood of answers to one question: the first ones are read, the rest dropped
                pass


class ZenohAnswerer:
    """An Answerer (planning's protocol) that asks over Zenoh and waits a bounded time."""

    def __init__(self, session: zenoh.Session, keys: RobotKeys, instruction_id: str, router: AnswerRouter, *,
                 timeout_s: float = DEFAULT_QUESTION_TIMEOUT_S, sink: EventSink | None = None,
                 stop: threading.Event | None = None) -> None:
        self.session = session
        self.keys = keys
        self.instruction_id = instruction_id
        self.router = router
        self.timeout_s = timeout_s
        self.sink = sink or NullSink()
        self.stop = stop or threading.Event()  # set: stop waiting (the run is cancelled or the service stops)
        self._asked = 0

    def answer(self, question: Question) -> str | None:
        """Publish ``question`` and return the person's answer; None after the timeout, when the
        client declines, or at once when ``stop`` is set."""
        self._asked += 1
        inbox = self.router.open(self.instruction_id)
        while not inbox.empty():  # stale answers to nothing
            inbox.get_nowait()
        msg = QuestionMessage(self.instruction_id, self._asked, question).to_dict()
        topic = self.keys.question(self.instruction_id)
        self.sink.record(topic, msg)
        put_reliably(self.session, topic, json.dumps(msg))
        end = time.monotonic() + self.timeout_s
        while (left := end - time.monotonic()) > 0:
            if self.stop.is_set():
                self._record(AnswerMessage(self.instruction_id, self._asked, "", stopped=True))
                return None
            try:
                payload = inbox.get(timeout=min(left, 0.1))
            except queue.Empty:
                continue
            text = parse_answer_payload(payload, self._asked)
            if text == DECLINED:
                self._record(AnswerMessage(self.instruction_id, self._asked, "", declined=True))
                return None
            if text is not None:
                self._record(AnswerMessage(self.instruction_id, self._asked, text))
                return text
        self._record(AnswerMessage(self.instruction_id, self._asked, "", timeout_s=self.timeout_s))
        return None

    def _record(self, answer: AnswerMessage) -> None:
        self.sink.record(self.keys.answer(self.instruction_id), answer.to_dict())
