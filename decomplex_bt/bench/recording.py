"""Recording benchmarks: what MCAP recording costs a run, and how big a recording grows.

* a whole 5-task run through the service (publish → terminal status) with
  the McapRecorder on, against the same run with recording off, turn about,
  each in a fresh world (aim: at most 3 % more), with the world unpaced (the
  run takes ~0.2 s, so every message counts) and paced at 20x real time;
* bytes of a recording per simulated minute, against the bytes of the JSON
  messages alone (what the MCAP framing, schemas and summary add);
* one ``record()`` call of a typical world-state message (what the run's
  thread pays: the message is queued), against ``json.dumps`` of it; the
  note gives what the recorder's background writer spends on it, and a
  message's way to disk (``record()`` then ``flush()``).
"""

from __future__ import annotations

import json
import statistics
import tempfile
import time
from pathlib import Path

from decomplex_bt.app.pipeline import Pipeline
from decomplex_bt.bench import BenchRow, median_time
from decomplex_bt.bench.bt import FIVE_TASKS
from decomplex_bt.bench.service import run_through, service_stack, sim_seconds
from decomplex_bt.contract.world import load_world, resolve_world_path
from decomplex_bt.recording.reader import read_recording
from decomplex_bt.recording.recorder import McapRecorder

#: simulated seconds per wall second of the paced runs: a brisk robot, not a simulation flat out
PACE = 20.0


def _runs(pace: float | None, pairs: int, tmp: Path) -> tuple[dict[bool, list[float]], list[tuple[int, int, float]]]:
    """Wall seconds of recorded and unrecorded 5-task runs, turn about (one warm-up pair first);
    and (file bytes, JSON bytes, simulated minutes) of each recorded one."""
    world = load_world(resolve_world_path("apartment"))
    interpreter = Pipeline().interpreter
    walls: dict[bool, list[float]] = {True: [], False: []}
    files: list[tuple[int, int, float]] = []
    for i in range(2 * (pairs + 1)):
        record = i % 2 == 0  # turn about, so both see the same machine load
        with service_stack(world, interpreter, tmp, record=record, pace=pace) as stack:
            start_sim, _ = sim_seconds(stack)
            t0, t_end, final = run_through(stack, FIVE_TASKS)
            end_sim, _ = sim_seconds(stack)
        if i < 2:
            continue
        walls[record].append(t_end - t0)
        if record:
            path = Path(final["recording"])
            payload = sum(len(json.dumps(m.data, separators=(",", ":"))) for m in read_recording(path).messages)
            files.append((path.stat().st_size, payload, (end_sim - start_sim) / 60))
    return walls, files


def _cost_row(walls: dict[bool, list[float]], world_speed: str) -> BenchRow:
    on, off = statistics.median(walls[True]), statistics.median(walls[False])
    return BenchRow("recording", f"whole 5-task run through the service, recorded ({world_speed})", on, "s",
                    "same run, recording off", off,
                    f"{len(walls[True])} runs each, turn about; {(on / off - 1) * 100:+.1f} %; aim ≤ 3 %")


def _run_rows(quick: bool) -> list[BenchRow]:
    with tempfile.TemporaryDirectory(prefix="decomplex-bench-rec-") as tmp:
        unpaced, files = _runs(None, 2 if quick else 15, Path(tmp))
        paced, _ = _runs(PACE, 1 if quick else 4, Path(tmp))
    per_minute = statistics.median(size / minutes for size, _, minutes in files)
    payload_per_minute = statistics.median(payload / minutes for _, payload, minutes in files)
    return [
        _cost_row(unpaced, "world unpaced, ~200x real time"),
        _cost_row(paced, f"world paced at {PACE:g}x real time"),
        BenchRow("recording", "recording size per simulated minute", per_minute / 1024, "KiB",
                 "the JSON messages alone", payload_per_minute / 1024,
                 f"{statistics.median(f[0] for f in files) / 1024:.0f} KiB for "
                 f"{statistics.median(f[2] for f in files):.2f} simulated min; unchunked, uncompressed "
                 "(survives SIGKILL); state sampled at 5 Hz wall, so an unpaced run records few samples"),
    ]


def _record_call_row(quick: bool) -> BenchRow:
    world = load_world(resolve_world_path("apartment"))
    from decomplex_bt.world.simulation import WorldSimulation

    with WorldSimulation(world) as sim:
        message = sim.state()
    repeats = 2000 if quick else 20000
    with tempfile.TemporaryDirectory(prefix="decomplex-bench-rec-") as tmp, \
            McapRecorder(Path(tmp) / "calls.mcap") as recorder:
        recorder.record("decomplex/robot/world/state", message)
        recorder.flush()  # the channel exists: what follows is the steady state
        t0 = time.process_time()
        for _ in range(repeats):
            recorder.record("decomplex/robot/world/state", message)
        recorder.flush()
        per_message = (time.process_time() - t0) / repeats  # both threads: queueing, encoding, writing, flushing
        median = median_time(lambda: recorder.record("decomplex/robot/world/state", message), repeats, warmup=50)
        def to_disk_once() -> None:
            recorder.record("decomplex/robot/world/state", message)
            recorder.flush()

        to_disk = median_time(to_disk_once, repeats // 10, warmup=20)
        floor = median_time(lambda: json.dumps(message, separators=(",", ":")).encode(), repeats, warmup=50)
    size = len(json.dumps(message))
    return BenchRow("recording", "record() one world-state message", median * 1e6, "µs",
                    "json.dumps of it", floor * 1e6,
                    f"{size} bytes of JSON; queued: the background writer encodes and writes it, "
                    f"{per_message * 1e6:.0f} µs CPU a message in all; record() + flush() to disk "
                    f"{to_disk * 1e6:.0f} µs")


def measure(quick: bool = False) -> list[BenchRow]:
    """The recording benchmark rows."""
    return [*_run_rows(quick), _record_call_row(quick)]


if __name__ == "__main__":  # pragma: no cover
    for row in measure(quick=True):
        print(row)
