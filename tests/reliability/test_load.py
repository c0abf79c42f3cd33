"""Load: many instructions to one ``decomplex-bt serve`` process from several client processes at once.

Every instruction must reach exactly one terminal status, each client's in
the order it sent them, each with its recording; the service's memory is
sampled throughout and must level off rather than grow with the number of
instructions. The default run sends 100 from 3 clients; the slow one 1,000
from 5.
"""

from __future__ import annotations

import json
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import psutil
import pytest

from decomplex_bt.contract.limits import MAX_INSTRUCTION_CHARS
from decomplex_bt.transport.ports import free_port

pytestmark = pytest.mark.timeout(900)  # a lost instruction must fail the test, not hang it
#: a client gives up when no terminal status has come for this long while some are still due
STALL_S = 120.0

REPO = Path(__file__).resolve().parents[2]
LOAD_CLIENT = Path(__file__).parent / "data" / "load_client.py"
APARTMENT = str(REPO / "worlds" / "apartment.yaml")
MiB = 1024 * 1024


@dataclass
class MemorySampler:
    """Samples a process's resident memory every ``period_s`` on a thread of its own."""

    process: psutil.Process
    period_s: float = 0.1
    samples: list[tuple[float, int]] = field(default_factory=list)
    _stop: threading.Event = field(default_factory=threading.Event)

    def __enter__(self) -> MemorySampler:
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()
        return self

    def _run(self) -> None:
        while not self._stop.wait(self.period_s):
            try:
                self.samples.append((time.monotonic(), self.process.memory_info().rss))
            except psutil.Error:
                return

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join(timeout=5)

    @property
    def peak(self) -> int:
        return max(rss for _, rss in self.samples)

    def peak_in(self, first: float, last: float) -> int:
        """Peak RSS over the fraction [first, last) of the sampled time."""
        t0, t1 = self.samples[0][0], self.samples[-1][0]
        lo, hi = t0 + first * (t1 - t0), t0 + last * (t1 - t0)
        return max(rss for t, rss in self.samples if lo <= t < hi or (last == 1.0 and t == t1))


def run_load(tmp_path: Path, spawn, total: int, clients: int) -> tuple[list[dict], MemorySampler, float, Path]:
    """Serve, start ``clients`` client processes, let them send ``total`` instructions between them."""
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    recordings = tmp_path / "recordings"
    service = spawn(["serve", "--world", APARTMENT, "-l", endpoint, "--recordings", str(recordings)], "serving")
    counts = [total // clients + (1 if k < total % clients else 0) for k in range(clients)]
    procs = [subprocess.Popen([sys.executable, str(LOAD_CLIENT), endpoint, f"c{k}", str(n), str(STALL_S)],
                              cwd=REPO, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
             for k, n in enumerate(counts)]
    try:
        for proc in procs:
            assert proc.stdout.readline().strip() == "ready"
        with MemorySampler(psutil.Process(service.pid)) as memory:
            t0 = time.monotonic()
            for proc in procs:  # go, all at once
                proc.stdin.write("\n")
                proc.stdin.flush()
            summaries = [json.loads(proc.stdout.readline()) for proc in procs]
            wall = time.monotonic() - t0
        for proc in procs:
            assert proc.wait(timeout=30) == 0
    finally:
        for proc in procs:
            if proc.poll() is None:
                proc.kill()
                proc.wait(timeout=10)
            proc.stdin.close()
            proc.stdout.close()
    return summaries, memory, wall, recordings


def check_load(summaries: list[dict], recordings: Path, total: int) -> None:
    for s in summaries:
        assert "error" not in s, s
        assert set(s["terminals"]) == set(s["ids"]), f"{s['name']}: {len(set(s['ids']) - set(s['terminals']))} never ended"
        assert all(n == 1 for n in s["terminals"].values()), f"{s['name']}: an instruction ended twice"
        assert s["order"] == s["ids"], f"{s['name']}: order not kept"
        assert s["unfinished_recordings"] == [], "a terminal status came before its recording was closed"
        for i, instruction_id in enumerate(s["ids"]):
            assert s["states"][instruction_id] == ("rejected" if i % 10 == 9 else "success"), instruction_id
    assert sum(len(s["ids"]) for s in summaries) == total
    assert len(list(recordings.glob("*.mcap"))) == total  # one per instruction, rejected ones too


def report(label: str, memory: MemorySampler, wall: float, total: int) -> None:
    print(f"\n{label}: {total} instructions in {wall:.1f} s ({total / wall:.1f}/s); service RSS "
          f"peak {memory.peak / MiB:.0f} MiB, first quarter {memory.peak_in(0, 0.25) / MiB:.0f} MiB, "
          f"last quarter {memory.peak_in(0.75, 1.0) / MiB:.0f} MiB")


def test_100_instructions_from_3_client_processes(tmp_path: Path, spawn) -> None:
    summaries, memory, wall, recordings = run_load(tmp_path, spawn, total=100, clients=3)
    report("load", memory, wall, 100)
    check_load(summaries, recordings, 100)
    assert memory.peak_in(0.75, 1.0) < memory.peak_in(0, 0.25) + 64 * MiB


@pytest.mark.slow
def test_1000_instructions_from_5_client_processes(tmp_path: Path, spawn) -> None:
    summaries, memory, wall, recordings = run_load(tmp_path, spawn, total=1000, clients=5)
    report("load", memory, wall, 1000)
    check_load(summaries, recordings, 1000)
    # Levels off: the last quarter's peak is within 64 MiB of the first quarter's.
    assert memory.peak_in(0.75, 1.0) < memory.peak_in(0, 0.25) + 64 * MiB


def test_a_cancel_that_overtakes_its_instruction_still_cancels_it(make_stack, status_log, put_reliably) -> None:
    # Zenoh orders samples per key only: a cancel put on `cancel` may arrive before the
    # instruction put just before it on `instruction`. Here it is sent first on purpose.
    with make_stack() as stack:
        log = status_log(stack.session)
        try:
            for n in range(5):
                put_reliably(stack.session, stack.client.keys.cancel, json.dumps({"id": f"early{n}"}))
                stack.client.submit("go to the bathroom", f"early{n}")
                stack.client.submit("turn on the tv", f"kept{n}")
                stack.client.cancel(f"kept{n}-never-sent")  # an id nobody uses: nothing happens to others
            ids = [f"early{n}" for n in range(5)] + [f"kept{n}" for n in range(5)]
            log.expect_terminal(ids, timeout_s=120)
        finally:
            log.close()
    for n in range(5):
        assert log.terminal(f"early{n}")["state"] == "failure" and log.terminal(f"early{n}")["cancelled"] is True
        assert log.terminal(f"kept{n}")["state"] == "success"
        assert len(log.terminals(f"early{n}")) == 1


def test_submit_then_cancel_under_load_always_cancels(make_stack, status_log) -> None:
    with make_stack() as stack:
        log = status_log(stack.session)
        try:
            ids = []
            for n in range(10):
                for i in range(4):
                    stack.client.submit("go to the kitchen" if i % 2 else "go to the bedroom", f"b{n}-{i}")
                stack.client.cancel(f"b{n}-3")
                ids += [f"b{n}-{i}" for i in range(4)]
            log.expect_terminal(ids, timeout_s=180)
        finally:
            log.close()
    for n in range(10):
        assert log.terminal(f"b{n}-3")["state"] == "failure" and log.terminal(f"b{n}-3").get("cancelled") is True
        assert all(log.terminal(f"b{n}-{i}")["state"] == "success" for i in range(3))


def test_a_burst_of_large_instructions_loses_none(make_stack, status_log) -> None:
    # Zenoh's default congestion control drops samples when a link's queue is full: a burst
    # of 60 KB instructions overflows it at once. Each must still be heard and answered.
    with make_stack() as stack:
        log = status_log(stack.session)
        try:
            ids = [f"big{i:04d}" for i in range(1000)]
            padding = "please " * 8500  # 60 KB: inside the payload cap, over the instruction limit
            for i in ids:
                stack.client.submit(f"turn on the tv {padding}", i)
            log.expect_terminal(ids, timeout_s=240)
        finally:
            log.close()
    assert all(log.terminal(i)["state"] == "rejected" and "limit" in log.terminal(i)["error"] for i in ids)
    assert log.terminal_order == ids


def test_long_interpret_queries_do_not_hold_up_instructions(make_stack, status_log) -> None:
    # as long as an instruction may be (longer ones are refused at once, which would prove nothing)
    text = ("go to the kitchen and turn on the tv, then bring me the apple. " * 200)[:MAX_INSTRUCTION_CHARS]
    with make_stack() as stack:
        log = status_log(stack.session)
        replies = []
        try:
            askers = [threading.Thread(target=lambda: replies.append(list(stack.session.get(
                stack.client.keys.interpret, payload=text, timeout=60)))) for _ in range(8)]
            for asker in askers:
                asker.start()
            time.sleep(0.3)  # the first query is likely being interpreted (not needed for what is asserted)
            stack.client.submit("turn on the tv", "not-held-up")
            log.wait_for(lambda: "not-held-up" in log.by_id, what="the instruction to be received")
            answered_before = len(replies)
            log.expect_terminal(["not-held-up"], timeout_s=60)
            for asker in askers:
                asker.join(timeout=120)
        finally:
            log.close()
    # The queries are answered one after the other: an instruction that waited behind them would be
    # received after the last answer; a loaded machine may let a few answers out first.
    assert answered_before <= 4, f"'received' came after {answered_before} of the 8 interpret answers"
    assert log.terminal("not-held-up")["state"] == "success"
    assert len(replies) == 8 and all(len(r) == 1 and r[0].ok is not None for r in replies)
    assert all(json.loads(r[0].ok.payload.to_bytes())["tasks"] for r in replies)  # interpreted, not refused
