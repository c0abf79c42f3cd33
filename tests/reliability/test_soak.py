"""Soak: the service's memory stays bounded under adversarial traffic.

5,000 messages to a ``serve`` process: instructions and interpret queries made of
unique random words (every one new to spaCy's string store), payloads as large as
the cap allows, deeply nested JSON, and some real instructions the robot carries
out. The service's resident memory, sampled every 500 messages after a warm-up,
stays within :data:`RSS_GROWTH_BOUND_MB` of what it was after the warm-up.
"""

from __future__ import annotations

import json
import random
import string
import threading
from pathlib import Path

import psutil
import pytest

from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.status import TERMINAL_STATES
from decomplex_bt.transport.ports import free_endpoint
from decomplex_bt.transport.session import SessionOptions, open_session, put_reliably

pytestmark = [pytest.mark.slow, pytest.mark.timeout(3600)]

KEYS = RobotKeys()
MESSAGES = 5000
WARM_UP = 500
#: MB the service's RSS may grow past its size after the warm-up. Measured (2026-12-22, a loaded 2-core
#: machine): 345 MB after the warm-up, 376 MB at the end, growth 32 MB, most of it the remembered latest
#: statuses, which stop at LATEST_STATUSES_KEPT; the bound leaves ~4x margin. Without memory zones spaCy's
#: string store alone grew ~40 MB per 1,000 interpretations of new words, linearly.
RSS_GROWTH_BOUND_MB = 120


def random_words(rng: random.Random, count: int) -> str:
    return " ".join("".join(rng.choices(string.ascii_lowercase, k=rng.randint(3, 12))) for _ in range(count))


def test_5000_adversarial_messages_keep_the_service_s_memory_bounded(tmp_path: Path, spawn, wait_until) -> None:
    endpoint = free_endpoint()
    serve = spawn(["serve", "--world", "apartment", "-l", endpoint, "--question-timeout", "1",
                   "--recordings", str(tmp_path / "recordings")], "serving")
    service = psutil.Process(serve.pid)
    rng = random.Random(15)
    ended = [0]  # terminal statuses seen: exactly one per instruction put
    lock = threading.Lock()

    def on_status(sample) -> None:
        try:
            msg = json.loads(sample.payload.to_bytes())
        except ValueError:
            return
        if isinstance(msg, dict) and msg.get("state") in TERMINAL_STATES:
            with lock:
                ended[0] += 1

    samples: list[float] = []
    sent = 0
    replies: list[object] = []
    with open_session(SessionOptions(connect=[endpoint])) as session:
        subscriber = session.declare_subscriber(KEYS.status("**"), on_status)
        try:
            for n in range(MESSAGES):
                kind = n % 10
                if kind in (0, 1):  # an interpret query of new words, up to the instruction limit
                    text = random_words(rng, rng.randint(5, 250))[:2000]
                    replies.append(session.get(KEYS.interpret, payload=text, timeout=120))
                    if len(replies) >= 32:  # a few in flight at a time: the queue's bound is tested elsewhere
                        list(replies.pop(0))  # wait for the oldest one's answer
                    continue
                instruction_id = f"soak-{n}"
                if kind == 2:  # something the robot does
                    payload = json.dumps({"id": instruction_id, "text": rng.choice(
                        ["go to the kitchen", "go to the bedroom", "turn on the tv", "turn off the tv"])
                        + " " + random_words(rng, 3)})
                elif kind == 3:  # as large as a payload may be: refused before it is read
                    payload = json.dumps({"id": instruction_id, "text": random_words(rng, 9000)[:60_000]})
                elif kind == 4:  # deeply nested
                    payload = '{"id":"' + instruction_id + '","text":' + '{"a":' * 9000 + "1" + "}" * 9000 + "}"
                else:  # new words, up to the instruction limit
                    payload = json.dumps({"id": instruction_id, "text": random_words(rng, rng.randint(3, 300))[:2000]})
                put_reliably(session, KEYS.instruction, payload)
                sent += 1
                if (n + 1) % 500 == 0:
                    wait_until(lambda sent=sent: ended[0] >= sent, timeout_s=900,
                               what=f"the service to catch up after {n + 1} messages")
                    samples.append(service.memory_info().rss / 1e6)
            for pending in replies:
                list(pending)
            wait_until(lambda: ended[0] >= sent, timeout_s=900, what="a terminal status for every instruction")
            samples.append(service.memory_info().rss / 1e6)
        finally:
            subscriber.undeclare()
    warm = samples[WARM_UP // 500 - 1]
    growth = max(samples) - warm
    print(f"service RSS after the warm-up {warm:.0f} MB, samples {[round(s) for s in samples]}, growth {growth:.0f} MB")
    assert growth <= RSS_GROWTH_BOUND_MB, samples
