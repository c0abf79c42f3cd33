"""World benchmarks: a skill round trip over Zenoh against a bare get/reply, and the simulation's speed.

* ``check`` over Zenoh (it takes no simulated time, so it measures the
  protocol and the server thread) vs. a bare zenoh-python queryable that
  replies from its callback, on the same pair of loopback sessions;
* a skill the skill server SDK runs on its worker thread (a handler that
  does nothing), against the same bare get/reply: what the SDK's threads cost;
* the real-time factor of a navigate across the apartment (simulated seconds
  per wall second), against real time (1.0);
* the real-time factor of a place_on, which steps physics until the object
  settles.
"""

from __future__ import annotations

import json
import statistics
import time
import uuid
from collections.abc import Callable

from decomplex_bt.bench import BenchRow
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.world import load_world
from decomplex_bt.skillserver.server import SkillServer
from decomplex_bt.skillserver.world import WorldServer
from decomplex_bt.transport.loopback import loopback_pair
from decomplex_bt.transport.world_client import call_skill, wait_for_world
from decomplex_bt.world.simulation import WorldSimulation


def _round_trip(quick: bool) -> list[BenchRow]:
    world = load_world("apartment")
    keys = RobotKeys("bench")
    repeats = 30 if quick else 300
    with loopback_pair() as (server_session, client, _):
        bare_key = f"{keys.prefix}/bench/echo"
        bare = server_session.declare_queryable(bare_key, lambda q: q.reply(bare_key, q.payload or b"{}"))
        try:
            with WorldServer(server_session, world, robot="bench"):
                wait_for_world(client, RobotKeys("bench"))
                payload = json.dumps({"request_id": uuid.uuid4().hex, "args": ["mug", "on", "kitchen_table"]})

                def bare_get() -> None:
                    assert list(client.get(bare_key, payload=payload, timeout=5))

                def skill_get() -> None:
                    assert call_skill(client, RobotKeys("bench"), "check", ["mug", "on", "kitchen_table"], timeout_s=5)["outcome"] is True

                floor, median = _interleaved(bare_get, skill_get, repeats)
        finally:
            bare.undeclare()
    return [BenchRow("world", "skill request round trip (check) over Zenoh", median * 1e3, "ms",
                     "bare zenoh get/reply", floor * 1e3, f"{repeats} calls each, interleaved; loopback peer sessions")]


def _sdk_round_trip(quick: bool) -> list[BenchRow]:
    """A skill the SDK runs on its worker thread (a no-op navigate) vs. a bare get/reply: the SDK's own cost."""
    keys = RobotKeys("bench-sdk")
    repeats = 30 if quick else 300
    with loopback_pair() as (server_session, client, _):
        bare_key = f"{keys.prefix}/bench/echo"
        bare = server_session.declare_queryable(bare_key, lambda q: q.reply(bare_key, q.payload or b"{}"))
        server = SkillServer(server_session, robot=keys.robot, state=lambda: {"robot": {"at": "kitchen"}})
        server.add_skill("navigate", lambda run, place: None)
        try:
            with server:
                wait_for_world(client, keys)
                payload = json.dumps({"request_id": uuid.uuid4().hex, "args": ["kitchen"]})

                def bare_get() -> None:
                    assert list(client.get(bare_key, payload=payload, timeout=5))

                def skill_get() -> None:
                    assert call_skill(client, keys, "navigate", ["kitchen"], timeout_s=5)["result"] == "success"

                floor, median = _interleaved(bare_get, skill_get, repeats)
        finally:
            bare.undeclare()
    return [BenchRow("world", "skill request round trip through the SDK's worker thread (no-op navigate)",
                     median * 1e3, "ms", "bare zenoh get/reply", floor * 1e3,
                     f"{repeats} calls each, interleaved; loopback peer sessions; SkillServer without a simulator")]


def _interleaved(first: Callable[[], None], second: Callable[[], None], repeats: int) -> tuple[float, float]:
    """Median wall seconds of two calls timed turn about, so both see the same machine load."""
    for _ in range(10):
        first()
        second()
    a: list[float] = []
    b: list[float] = []
    for _ in range(repeats):
        for fn, samples in ((first, a), (second, b)):
            t0 = time.perf_counter()
            fn()
            samples.append(time.perf_counter() - t0)
    return statistics.median(a), statistics.median(b)


def _real_time_factor(setup: list[tuple[str, list[str]]], skill: str, args: list[str], quick: bool) -> float:
    """Median simulated/wall ratio of one skill, run after the ``setup`` skills in a fresh world."""
    world = load_world("apartment")
    factors = []
    for _ in range(3 if quick else 9):
        with WorldSimulation(world) as sim:
            for before, before_args in setup:
                reply = sim.execute(before, before_args)
                assert reply.ok, reply.message
            t0 = time.perf_counter()
            reply = sim.execute(skill, args)
            wall = time.perf_counter() - t0
            assert reply.ok, reply.message
            factors.append(reply.duration_sim / wall)
    factors.sort()
    return factors[len(factors) // 2]


def measure(quick: bool = False) -> list[BenchRow]:
    """The world's benchmark rows."""
    rows = _round_trip(quick) + _sdk_round_trip(quick)
    navigate = _real_time_factor([], "navigate", ["bathroom_shelf"], quick)
    rows.append(BenchRow("world", "navigate living room -> bathroom shelf, real-time factor", navigate, "x",
                         "real time", 1.0, "kinematic drive, no physics steps"))
    place = _real_time_factor([("navigate", ["counter"]), ("pick", ["apple", "counter"])], "place_on", ["apple", "counter"], quick)
    rows.append(BenchRow("world", "place_on (physics settling), real-time factor", place, "x",
                         "real time", 1.0, "60 Hz physics until the object rests"))
    return rows


if __name__ == "__main__":  # pragma: no cover
    for row in measure(quick=True):
        print(row)
