"""Recording benchmarks: what MCAP recording costs a run, and how big a recording grows.

* a whole 5-task run through the service (publish → terminal status) with
  the McapRecorder on, against the same run with recording off, turn about,
  each in a fresh world (aim: under 5 % more);
* bytes of a recording per simulated minute, against the bytes of the JSON
  messages alone (what the MCAP framing, schemas and summary add);
* one ``record()`` call of a typical world-state message, against
  ``json.dumps`` of it (the recorder writes unchunked and flushes each
  message so that a killed service keeps everything it wrote).
"""

from __future__ import annotations

import json
import statistics
import tempfile
from pathlib import Path

from decomplex_bt.bench import BenchRow, median_time
from decomplex_bt.bench.bt import FIVE_TASKS
from decomplex_bt.bench.service import run_through, service_stack, sim_seconds
from decomplex_bt.recording.reader import read_recording
from decomplex_bt.recording.recorder import McapRecorder
from decomplex_bt.runner import load_interpreter
from decomplex_bt.world.model import load_world, resolve_world_path


def _run_rows(quick: bool) -> list[BenchRow]:
    world = load_world(resolve_world_path("apartment"))
    interpreter = load_interpreter()
    walls: dict[bool, list[float]] = {True: [], False: []}
    sizes, payloads, sim_minutes = [], [], []
    with tempfile.TemporaryDirectory(prefix="decomplex-bench-rec-") as tmp:
        for i in range(4 if quick else 24):
            record = i % 2 == 0  # turn about, so both see the same machine load
            with service_stack(world, interpreter, Path(tmp), record=record) as stack:
                start_sim, _ = sim_seconds(stack)
                t0, t_end, final = run_through(stack, FIVE_TASKS)
                end_sim, _ = sim_seconds(stack)
            if i < 2:
                continue  # warm-up pair
            walls[record].append(t_end - t0)
            if record:
                path = Path(final["recording"])
                recording = read_recording(path)
                sizes.append(path.stat().st_size)
                payloads.append(sum(len(json.dumps(m.data, separators=(",", ":"))) for m in recording.messages))
                sim_minutes.append((end_sim - start_sim) / 60)
    on, off = statistics.median(walls[True]), statistics.median(walls[False])
    per_minute = statistics.median(s / m for s, m in zip(sizes, sim_minutes))
    payload_per_minute = statistics.median(p / m for p, m in zip(payloads, sim_minutes))
    return [
        BenchRow("recording", "whole 5-task run through the service, recorded", on, "s",
                 "same run, recording off", off,
                 f"{len(walls[True])} runs each, turn about; +{(on / off - 1) * 100:.1f} %; aim < 5 %"),
        BenchRow("recording", "recording size per simulated minute", per_minute / 1024, "KiB",
                 "the JSON messages alone", payload_per_minute / 1024,
                 f"{statistics.median(sizes) / 1024:.0f} KiB for {statistics.median(sim_minutes):.2f} simulated min; "
                 "unchunked, uncompressed (survives SIGKILL)"),
    ]


def _record_call_row(quick: bool) -> BenchRow:
    world = load_world(resolve_world_path("apartment"))
    from decomplex_bt.world.simulation import WorldSimulation

    with WorldSimulation(world) as sim:
        message = sim.state()
    repeats = 2000 if quick else 20000
    with tempfile.TemporaryDirectory(prefix="decomplex-bench-rec-") as tmp, \
            McapRecorder(Path(tmp) / "calls.mcap") as recorder:
        median = median_time(lambda: recorder.record("decomplex/robot/world/state", message), repeats, warmup=50)
        floor = median_time(lambda: json.dumps(message, separators=(",", ":")).encode(), repeats, warmup=50)
    size = len(json.dumps(message))
    return BenchRow("recording", "record() one world-state message", median * 1e6, "µs",
                    "json.dumps of it", floor * 1e6, f"{size} bytes of JSON; flushed per message")


def measure(quick: bool = False) -> list[BenchRow]:
    """The recording benchmark rows."""
    return [*_run_rows(quick), _record_call_row(quick)]


if __name__ == "__main__":  # pragma: no cover
    for row in measure(quick=True):
        print(row)
