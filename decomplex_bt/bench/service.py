"""Service benchmarks: what the person waiting for the robot waits for, through the real service.

Every number goes through an :class:`ExecutorService` and a
:class:`WorldServer` on their own loopback Zenoh sessions, and a client on a
third, as three processes would have them:

* publish an instruction → its first skill request reaches the world's
  thread, after warm-up, against the work that must come first (interpret +
  plan + compile of the same text, in-process);
* publish a 5-task instruction → its terminal status, against the same run
  carried out in-process by ``Pipeline.run`` (what the service adds), with
  the run's real-time factor (simulated seconds per wall second).
"""

from __future__ import annotations

import itertools
import json
import queue
import statistics
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import zenoh

from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
from decomplex_bt.app.robot import EmbeddedRobot
from decomplex_bt.bench import BenchRow, median_time
from decomplex_bt.bench.bt import FIVE_TASKS, recorded_run_s
from decomplex_bt.contract.errors import ExecutionError, TransportError
from decomplex_bt.contract.status import is_terminal
from decomplex_bt.contract.world import WorldModel, load_world, resolve_world_path
from decomplex_bt.service.client import InstructionClient
from decomplex_bt.service.executor_service import ExecutorService, ServiceOptions
from decomplex_bt.skillserver.world import WorldServer
from decomplex_bt.transport.ports import free_endpoint
from decomplex_bt.transport.session import SessionOptions, open_session
from decomplex_bt.transport.world_client import fetch_world_state, wait_for_world

#: alternated so that every run has to move the robot
SHORT_TEXTS = ("go to the kitchen", "go to the bedroom")


class TimedWorldServer(WorldServer):
    """A WorldServer that notes (``perf_counter``) when each skill request reaches its thread."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.arrivals: queue.SimpleQueue[float] = queue.SimpleQueue()

    def __enter__(self) -> TimedWorldServer:
        super().__enter__()
        return self

    def _on_request(self, skill: str) -> None:
        self.arrivals.put(time.perf_counter())


@dataclass
class ServiceStack:
    """A running service, its world and a client session, all in this process on loopback."""

    service: ExecutorService
    world: TimedWorldServer
    client: InstructionClient
    statuses: StatusInbox


class StatusInbox:
    """Every status message seen by the client session (queued on Zenoh's thread, read here)."""

    def __init__(self, session: zenoh.Session, key: str) -> None:
        self.queue: queue.SimpleQueue[tuple[float, bytes]] = queue.SimpleQueue()
        self.subscriber = session.declare_subscriber(
            key, lambda s: self.queue.put((time.perf_counter(), s.payload.to_bytes())))

    def wait_terminal(self, instruction_id: str, timeout_s: float) -> tuple[float, dict[str, Any]]:
        """(arrival time, message) of ``instruction_id``'s terminal status; TransportError after ``timeout_s``."""
        end = time.monotonic() + timeout_s
        while (left := end - time.monotonic()) > 0:
            try:
                at, payload = self.queue.get(timeout=min(left, 0.25))
            except queue.Empty:
                continue
            msg = json.loads(payload)
            if msg.get("id") == instruction_id and is_terminal(msg.get("state")):
                return at, msg
        raise TransportError(f"no terminal status for {instruction_id} within {timeout_s:.0f} s")

    def close(self) -> None:
        self.subscriber.undeclare()


@contextmanager
def service_stack(world: WorldModel, interpreter: Any, recordings_dir: Path, *, record: bool = True,
                  robot: str = "robot", pace: float | None = None) -> Iterator[ServiceStack]:
    """Service (listening on a free port), world and client sessions; everything closed on exit.

    ``pace`` caps the world's simulated seconds per wall second (None: as fast as it can).
    """
    endpoint = free_endpoint()
    pipeline = Pipeline(PipelineConfig(robot=robot, recordings_dir=recordings_dir, record=record),
                        interpreter=interpreter)
    with open_session(SessionOptions(listen=[endpoint])) as service_session, \
            open_session(SessionOptions(connect=[endpoint])) as world_session, \
            open_session(SessionOptions(connect=[endpoint])) as client_session, \
            TimedWorldServer(world_session, world, robot=robot, pace=pace) as world_server, \
            ExecutorService(service_session, world, pipeline, options=ServiceOptions(world_wait_s=5.0)) as service:
        client = InstructionClient(client_session, robot)
        if not client.robot_present(10.0):
            raise TransportError("the benchmark's service did not come up")
        wait_for_world(client_session, client.keys, timeout_s=30.0)  # the client's own link to the world
        statuses = StatusInbox(client_session, client.keys.status("*"))
        try:
            yield ServiceStack(service, world_server, client, statuses)
        finally:
            statuses.close()


_ids = itertools.count()


def run_through(stack: ServiceStack, text: str, timeout_s: float = 300.0) -> tuple[float, float, dict[str, Any]]:
    """Publish ``text``; (publish time, terminal status time, terminal status). Raises unless it succeeded."""
    instruction_id = f"bench{next(_ids)}"
    while not stack.world.arrivals.empty():
        stack.world.arrivals.get()
    t0 = time.perf_counter()
    stack.client.submit(text, instruction_id)
    t_end, final = stack.statuses.wait_terminal(instruction_id, timeout_s)
    if final["state"] != "success":
        raise ExecutionError(f"benchmark instruction {text!r} ended {final['state']}: {final.get('error')}")
    return t0, t_end, final


def sim_seconds(stack: ServiceStack) -> tuple[float, float]:
    """(simulated seconds, the world's own real-time factor) as the world reports them now."""
    state = fetch_world_state(stack.client.session, stack.client.keys)
    return float(state.sim_time or 0.0), float(state.real_time_factor or 0.0)


def _first_request_row(world: WorldModel, interpreter: Any, recordings: Path, quick: bool) -> BenchRow:
    repeats = 10 if quick else 40
    firsts: list[float] = []
    with service_stack(world, interpreter, recordings, record=True) as stack:
        for i in range(3 + repeats):  # the first runs warm up planner and tree caches
            t0, _, _ = run_through(stack, SHORT_TEXTS[i % 2])
            arrived = stack.world.arrivals.get(timeout=5)
            if i >= 3:
                firsts.append((arrived - t0) * 1e3)
        state = fetch_world_state(stack.client.session, stack.client.keys)
    pipeline = Pipeline(interpreter=interpreter)

    def work_before_first_request() -> None:
        pipeline.compile(pipeline.plan(pipeline.interpret(SHORT_TEXTS[0]), world, state=state), world)

    floor = median_time(work_before_first_request, repeats) * 1e3
    return BenchRow("service", "publish instruction → first skill request at the world (warm)",
                    statistics.median(firsts), "ms", "interpret + plan + compile in-process", floor,
                    f"{repeats} runs of '{SHORT_TEXTS[0]}'/'{SHORT_TEXTS[1]}', recorded; aim < 50 ms")


def _in_process_run(world: WorldModel, interpreter: Any, recordings: Path) -> float:
    """Wall seconds of the same run without the service: Pipeline.run on an embedded robot, recorded."""
    pipeline = Pipeline(PipelineConfig(recordings_dir=recordings), interpreter=interpreter)
    with EmbeddedRobot(world) as robot:
        return recorded_run_s(pipeline, world, robot.session, f"in-process-{next(_ids)}")


def _whole_run_row(world: WorldModel, interpreter: Any, recordings: Path, quick: bool) -> BenchRow:
    walls, floors, sims = [], [], []
    for _ in range(2 if quick else 7):
        with service_stack(world, interpreter, recordings, record=True) as stack:
            start_sim, _ = sim_seconds(stack)
            t0, t_end, final = run_through(stack, FIVE_TASKS)
            end_sim, _ = sim_seconds(stack)
        walls.append(t_end - t0)
        sims.append(end_sim - start_sim)
        floors.append(_in_process_run(world, interpreter, recordings))
    wall, sim = statistics.median(walls), statistics.median(sims)
    return BenchRow("service", "publish 5-task instruction → terminal status", wall, "s",
                    "same run in-process (Pipeline.run, recorded)", statistics.median(floors),
                    f"{len(final['actions'])} actions, {sim:.1f} s simulated: real-time factor {sim / wall:.0f}x "
                    "(unpaced world); fresh world per run")


def measure(quick: bool = False) -> list[BenchRow]:
    """The service benchmark rows."""
    world = load_world(resolve_world_path("apartment"))
    interpreter = Pipeline().interpreter
    with tempfile.TemporaryDirectory(prefix="decomplex-bench-") as tmp:
        recordings = Path(tmp)
        return [_first_request_row(world, interpreter, recordings, quick),
                _whole_run_row(world, interpreter, recordings, quick)]


if __name__ == "__main__":  # pragma: no cover
    for row in measure(quick=True):
        print(row)
