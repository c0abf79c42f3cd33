"""What the tests share.

Slow tests (soak, load, faults) run only with --runslow. Tests wait on
events and conditions (:func:`wait_until`, handed out as the ``wait_until``
fixture), each with a generous deadline that only keeps a broken run from
hanging; they never assert how long something took. The shipped models,
the apartment, a service stack on loopback (what three processes would have:
the service's session listening on a free port, the world's and a client's
connected to it, with a real WorldServer and a real ExecutorService), a log
of status messages, and ``decomplex-bt`` child processes are handed out as
fixtures (test files cannot import a conftest under --import-mode=importlib).
"""

from __future__ import annotations

import contextlib
import json
import os
import queue
import subprocess
import sys
import time
import uuid
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import TypeVar

import pytest
import zenoh

from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.status import TERMINAL_STATES
from decomplex_bt.contract.world import WorldModel, load_world
from decomplex_bt.nlu.interpreter import Interpreter
from decomplex_bt.service.client import InstructionClient, latest_status
from decomplex_bt.service.executor_service import ExecutorService, ServiceOptions
from decomplex_bt.skillserver.world import WorldServer
from decomplex_bt.transport.credentials import CREDENTIALS_ENV, Credential, create_credential
from decomplex_bt.transport.ports import free_endpoint
from decomplex_bt.transport.session import SessionOptions, open_session, put_reliably
from decomplex_bt.transport.world_client import call_skill, fetch_world_state

REPO = Path(__file__).resolve().parents[1]
APARTMENT = REPO / "worlds" / "apartment.yaml"
CLI = [sys.executable, "-m", "decomplex_bt"]

T = TypeVar("T")

#: how long a test waits for something that normally takes well under a second (a deadline, not a measure)
PATIENCE_S = 60.0


def wait_until(condition: Callable[[], T], *, what: str, timeout_s: float = PATIENCE_S,
               interval_s: float = 0.02) -> T:
    """Call ``condition`` until it returns something true, and return that; fail naming ``what`` after ``timeout_s``.

    The deadline is only there so a broken run fails instead of hanging: make it
    generous, and assert on what was reached, never on how long it took.
    """
    end = time.monotonic() + timeout_s
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() >= end:
            raise AssertionError(f"gave up after {timeout_s:g} s waiting for {what}")
        time.sleep(interval_s)


@pytest.fixture(scope="session", autouse=True)
def test_credential(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Credential]:
    """The tests' own robot credential (never the user's): every session and child process picks it up.

    ``serve`` and ``world`` children inherit ``$DECOMPLEX_BT_CREDENTIALS``, so the
    suite runs secure by default, as a user's machine does.
    """
    path = tmp_path_factory.mktemp("credential") / "credentials"
    previous = os.environ.get(CREDENTIALS_ENV)
    os.environ[CREDENTIALS_ENV] = str(path)
    try:
        yield create_credential(path)
    finally:
        if previous is None:
            os.environ.pop(CREDENTIALS_ENV, None)
        else:
            os.environ[CREDENTIALS_ENV] = previous


@pytest.fixture(scope="session")
def interpreter() -> Interpreter:
    return Interpreter.load()


#: the extension pack the repository ships (docs/extensions.md)
HOUSEHOLD_PACK = REPO / "examples" / "extensions" / "household"


@pytest.fixture(scope="session")
def household_models(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Models trained with ``decomplex-bt train --extra`` on the corpus and the household pack, once per session.

    It takes minutes (the whole corpus is parsed and six CRFs are trained: about
    2 min on an idle machine, 6 on a loaded one). Besides the pack's task types
    these models know the relative-motion roles (direction, distance, angle),
    which the shipped models learn only when they are next retrained.
    """
    out = tmp_path_factory.mktemp("household_models")
    # no training copies: half the training time, and these tests read task types and motion roles, not sloppy speech
    result = subprocess.run([*CLI, "train", "--extra", str(HOUSEHOLD_PACK), "--output", str(out), "--augment-share", "0"],
                            capture_output=True, text=True, cwd=REPO, timeout=3600)
    assert result.returncode == 0, result.stderr
    assert "of them from household" in result.stdout, result.stdout
    return out


@pytest.fixture(scope="session")
def household_interpreter(household_models: Path) -> Interpreter:
    """The interpreter of :func:`household_models`."""
    return Interpreter.load(models_dir=household_models)


@pytest.fixture(scope="session")
def household_pack_dir() -> Path:
    """Where the household extension pack is."""
    return HOUSEHOLD_PACK


@pytest.fixture(scope="session")
def apartment() -> WorldModel:
    return load_world(APARTMENT)


@pytest.fixture(scope="session")
def apartment_moved() -> WorldModel:
    """The apartment with things moved: the mug in the cupboard, the remote on the sofa."""
    return load_world("apartment_moved")


@pytest.fixture(scope="session")
def office() -> WorldModel:
    """The office: desks for the user, shared use and colleagues, a supply cupboard, a kitchenette."""
    return load_world("office")


def robot_at_rest(session: zenoh.Session, *, robot: str = "robot", timeout_s: float = PATIENCE_S) -> dict:
    """The robot's part of the world state once the world runs no skill (in the apartment).

    The world moves the robot only while a skill runs, and refuses a second
    request as "busy" meanwhile: once a check is answered, the robot is where
    it stopped. Fails naming the wait if the world is still busy after ``timeout_s``.
    """
    def answered() -> bool:
        reply = call_skill(session, RobotKeys(robot), "check", ["mug", "on", "kitchen_table"], timeout_s=5.0)
        return not str(reply.get("message") or "").startswith("busy")

    wait_until(answered, what=f"the world of {robot!r} to finish its skill")
    first = fetch_world_state(session, RobotKeys(robot)).to_dict()["robot"]
    assert fetch_world_state(session, RobotKeys(robot)).to_dict()["robot"] == first, "the robot moved while the world ran no skill"
    return first


class StatusLog:
    """Every status message a session sees on ``status/*``, grouped by instruction id."""

    def __init__(self, session: zenoh.Session, keys: RobotKeys | None = None) -> None:
        self.session, self.keys = session, keys or RobotKeys()
        self.inbox: queue.SimpleQueue[bytes] = queue.SimpleQueue()
        self.by_id: dict[str, list[dict]] = {}
        self.terminal_order: list[str] = []
        self._sub = session.declare_subscriber(self.keys.status("*"), lambda s: self.inbox.put(s.payload.to_bytes()))
        # A round trip to the service after the declaration: it travels the same link ahead of the
        # query, so by the reply the service knows the subscription (wait_terminal asks for what a
        # subscription that is late anyway would miss).
        latest_status(session, self.keys, f"status-log-{uuid.uuid4().hex}", timeout_s=10.0)

    def pump(self, timeout_s: float = 0.1) -> bool:
        """Take one message if one comes within ``timeout_s``; False when none came."""
        try:
            msg = json.loads(self.inbox.get(timeout=timeout_s))
        except queue.Empty:
            return False
        self._add(msg)
        return True

    def _add(self, msg: dict) -> None:
        seen = self.by_id.setdefault(msg["id"], [])
        if msg in seen:  # the same message, once heard and once asked for
            return
        seen.append(msg)
        if msg["state"] in TERMINAL_STATES:
            self.terminal_order.append(msg["id"])

    def wait_terminal(self, ids: list[str], timeout_s: float) -> bool:
        """Pump until every one of ``ids`` has a terminal status; False if some have none after ``timeout_s``.

        Check the result (``assert log.wait_terminal(...)``), or use :meth:`expect_terminal`.
        """
        end = time.monotonic() + timeout_s
        quiet_since = time.monotonic()
        while time.monotonic() < end and not all(self.terminal(i) for i in ids):
            if self.pump():
                quiet_since = time.monotonic()
            elif time.monotonic() - quiet_since > 2.0:
                # Nothing more is coming: ask for what a late subscription may have missed.
                quiet_since = time.monotonic()
                for i in ids:
                    if not self.terminal(i):
                        self._ask(i)
        return all(self.terminal(i) for i in ids)

    def expect_terminal(self, ids: list[str], timeout_s: float = 120.0) -> None:
        """:meth:`wait_terminal`, failing the test with the ids that never ended."""
        if not self.wait_terminal(ids, timeout_s):
            missing = [i for i in ids if not self.terminal(i)]
            raise AssertionError(f"{len(missing)} of {len(ids)} instructions had no terminal status after "
                                 f"{timeout_s:g} s: {missing[:10]}")

    def wait_for(self, condition: Callable[[], object], *, what: str, timeout_s: float = PATIENCE_S) -> None:
        """Pump messages until ``condition()`` holds; fail naming ``what`` after ``timeout_s``."""
        end = time.monotonic() + timeout_s
        while not condition():
            if time.monotonic() >= end:
                raise AssertionError(f"gave up after {timeout_s:g} s waiting for {what}")
            self.pump()

    def _ask(self, instruction_id: str) -> None:
        msg = latest_status(self.session, self.keys, instruction_id, timeout_s=1.0)
        if msg is not None and msg["state"] in TERMINAL_STATES:
            self._add(msg)

    def terminals(self, instruction_id: str) -> list[dict]:
        return [m for m in self.by_id.get(instruction_id, []) if m["state"] in TERMINAL_STATES]

    def terminal(self, instruction_id: str) -> dict | None:
        ends = self.terminals(instruction_id)
        return ends[0] if ends else None

    def close(self) -> None:
        self._sub.undeclare()


@dataclass
class Stack:
    """A running service with its world, and a client, on loopback."""

    service: ExecutorService
    client: InstructionClient
    session: zenoh.Session  # the client's
    service_session: zenoh.Session
    endpoint: str
    recordings: Path


@contextmanager
def service_stack(world: WorldModel, interpreter: Interpreter, recordings: Path, *,
                  options: ServiceOptions | None = None, config: PipelineConfig | None = None,
                  with_world: bool = True) -> Iterator[Stack]:
    """Service, world and client sessions on a free loopback port; all closed on exit.

    ``config`` is the pipeline's (default: recording into ``recordings``), ``options`` the service's waits.
    """
    endpoint = free_endpoint()
    options = options or ServiceOptions(question_timeout_s=2.0, world_wait_s=2.0)
    pipeline = Pipeline(config or PipelineConfig(recordings_dir=recordings), interpreter=interpreter)
    with open_session(SessionOptions(listen=[endpoint])) as service_session, \
            open_session(SessionOptions(connect=[endpoint])) as world_session, \
            open_session(SessionOptions(connect=[endpoint])) as client_session:
        world_ctx = WorldServer(world_session, world) if with_world else None
        if world_ctx is not None:
            world_ctx.start()
        try:
            with ExecutorService(service_session, world, pipeline, options=options) as service:
                client = InstructionClient(client_session)
                assert client.robot_present(10.0), "the service did not come up"
                yield Stack(service, client, client_session, service_session, endpoint, recordings)
        finally:
            if world_ctx is not None:
                world_ctx.close()


def start_process(args: list[str], ready: str, *, cwd: Path = REPO, timeout_s: float = 120.0,
                  program: list[str] = CLI) -> subprocess.Popen[str]:
    """Start ``decomplex-bt ARGS`` (or another ``program``) and wait for the line that says it is ready."""
    proc = subprocess.Popen(program + args, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    end = time.monotonic() + timeout_s
    seen: list[str] = []
    while time.monotonic() < end:
        line = proc.stdout.readline()
        if not line:
            break
        seen.append(line)
        if ready in line:
            return proc
    proc.kill()
    proc.wait(timeout=10)
    raise AssertionError(f"{args[0]} did not become ready: {''.join(seen)[-2000:]}")


def stop_process(proc: subprocess.Popen[str]) -> int:
    """Stop a child process (SIGTERM, then SIGKILL), close its pipe, and return its exit code."""
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(timeout=10)
    if proc.stdout is not None:
        proc.stdout.close()
    return proc.returncode


# Test files cannot import this module (--import-mode=importlib), so its helpers are handed out as fixtures.

@pytest.fixture
def make_stack(interpreter: Interpreter, apartment: WorldModel, tmp_path: Path):
    """``make_stack(options=..., with_world=...)``: :func:`service_stack` with the shared models, recording under tmp_path."""
    def make(*, recordings: Path | None = None, **kwargs) -> contextlib.AbstractContextManager[Stack]:
        return service_stack(kwargs.pop("world", apartment), interpreter, recordings or tmp_path / "recordings", **kwargs)

    return make


@pytest.fixture(scope="session")
def open_stack():
    """:func:`service_stack` itself, for fixtures wider than one test."""
    return service_stack


@pytest.fixture(name="wait_until")
def wait_until_fixture() -> Callable[..., object]:
    """:func:`wait_until`: ``wait_until(condition, what=..., timeout_s=...)``."""
    return wait_until


@pytest.fixture(name="put_reliably")
def put_reliably_fixture() -> Callable[[zenoh.Session, str, str | bytes], None]:
    """The package's ``put_reliably(session, key, payload)``: a put as clients and the service make it, never dropped.

    A plain ``session.put`` may be dropped when the link is busy; a test that
    sends raw payloads must not lose one and then wait for its answer.
    """
    return put_reliably


@pytest.fixture(name="robot_at_rest")
def robot_at_rest_fixture() -> Callable[..., dict]:
    """:func:`robot_at_rest`: ``robot_at_rest(session, robot=...)``."""
    return robot_at_rest


@pytest.fixture
def status_log() -> type[StatusLog]:
    """The :class:`StatusLog` class (construct it on a session; close it in ``finally``)."""
    return StatusLog


@pytest.fixture(scope="session")
def processes() -> tuple:
    """``(start_process, stop_process)``, for fixtures that manage child processes themselves."""
    return start_process, stop_process


@pytest.fixture
def spawn() -> Iterator:
    """``spawn(args, ready)`` starts ``decomplex-bt ARGS``; every process still running is stopped afterwards."""
    started: list[subprocess.Popen[str]] = []

    def start(args: list[str], ready: str, **kwargs) -> subprocess.Popen[str]:
        proc = start_process(args, ready, **kwargs)
        started.append(proc)
        return proc

    yield start
    for proc in started:
        stop_process(proc)


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--runslow", action="store_true", default=False, help="also run tests marked slow")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    if config.getoption("--runslow"):
        return
    deselected = [item for item in items if "slow" in item.keywords]
    if deselected:
        # Deselected, not skipped: a test that did not run is not counted at all.
        config.hook.pytest_deselected(items=deselected)
        items[:] = [item for item in items if "slow" not in item.keywords]
