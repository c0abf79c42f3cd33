"""Security: loopback by default, access control over Zenoh, capped input, no evaluated text, no stray files."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import psutil
import pytest

from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
from decomplex_bt.app.robot import EmbeddedRobot
from decomplex_bt.cli import build_parser
from decomplex_bt.contract.errors import InputError, TransportError, WorldError
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.limits import MAX_PAYLOAD_BYTES
from decomplex_bt.contract.messages import BadRequest, parse_instruction_payload
from decomplex_bt.contract.world import world_from_yaml
from decomplex_bt.service.client import InstructionClient
from decomplex_bt.service.executor_service import ExecutorService, ServiceOptions
from decomplex_bt.skillserver.world import WorldServer
from decomplex_bt.transport.ports import free_port
from decomplex_bt.transport.session import SessionOptions, open_session, options_from_args
from decomplex_bt.transport.world_client import call_skill, fetch_world_state

pytestmark = pytest.mark.timeout(120)  # a refused link must not hang the suite

DATA = Path(__file__).parent / "data"
REPO = Path(__file__).resolve().parents[2]
CLI = [sys.executable, "-m", "decomplex_bt"]
KEYS = RobotKeys()
LOOPBACK = {"127.0.0.1", "::1"}


def listening_addresses() -> set[str]:
    """IP addresses this process has listening TCP sockets on."""
    return {c.laddr.ip for c in psutil.Process(os.getpid()).net_connections(kind="tcp")
            if c.status == psutil.CONN_LISTEN}


# -- loopback by default -----------------------------------------------------------------------

@pytest.mark.parametrize("argv", [
    ["serve", "--world", "apartment"],
    ["send", "turn on the tv"],
    ["run", "--world", "apartment", "turn on the tv"],
    ["world", "--world", "apartment"],
])
def test_every_command_s_default_session_listens_on_loopback_only(argv: list[str]) -> None:
    options = options_from_args(build_parser().parse_args(argv))
    for endpoint in [*options.listen, *options.connect]:
        assert endpoint.startswith("tcp/127.0.0.1:"), endpoint
    # Open it for real (on a free port instead of the fixed default, which others may hold).
    free = f"tcp/127.0.0.1:{free_port()}"
    options.listen = [free] if options.listen else []
    options.connect = [free] if options.connect else []
    before = listening_addresses()
    with open_session(options):
        opened = listening_addresses() - before
        assert listening_addresses() <= LOOPBACK, listening_addresses()
    assert opened or not options.listen


def test_a_session_told_only_where_to_connect_listens_on_loopback_only() -> None:
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    with open_session(SessionOptions(listen=[endpoint])), open_session(SessionOptions(connect=[endpoint])):
        assert listening_addresses() and listening_addresses() <= LOOPBACK, listening_addresses()


# -- access control ----------------------------------------------------------------------------

def _config(tmp_path: Path, template: str, name: str, **fields: str) -> Path:
    text = (DATA / template).read_text(encoding="utf-8")
    for key, value in fields.items():
        text = text.replace(f"@{key.upper()}@", value)
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


@pytest.fixture
def acl(tmp_path: Path) -> dict:
    """The robot's access-controlled config and a maker of client configs, written into tmp_path."""
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    dictionary = tmp_path / "credentials.txt"
    dictionary.write_text((DATA / "credentials.txt").read_text(encoding="utf-8"), encoding="utf-8")
    service_conf = _config(tmp_path, "acl_service.json5", "service.json5", endpoint=endpoint, dictionary=str(dictionary))

    def client_conf(user: str | None, password: str = "") -> Path:
        if user is None:
            return _config(tmp_path, "client_anonymous.json5", "anonymous.json5", endpoint=endpoint)
        return _config(tmp_path, "client.json5", f"client-{user}-{len(password)}.json5",
                       endpoint=endpoint, user=user, password=password)

    return {"service": service_conf, "client": client_conf}


@pytest.fixture
def guarded(tmp_path: Path, acl: dict, interpreter, apartment) -> Iterator[dict]:
    """A robot (service + world on one session, as `decomplex-bt serve` has it) behind access control."""
    def client_conf(user: str | None, password: str = "") -> SessionOptions:
        return SessionOptions(config_file=acl["client"](user, password))

    service_conf = acl["service"]
    arrived: list[bytes] = []
    pipeline = Pipeline(PipelineConfig(recordings_dir=tmp_path / "recordings"), interpreter=interpreter)
    with open_session(SessionOptions(config_file=service_conf)) as session, \
            WorldServer(session, apartment), \
            ExecutorService(session, apartment, pipeline, options=ServiceOptions(world_wait_s=2.0)) as service:
        # A witness on the robot's own session: what reaches the robot on the instruction key.
        witness = session.declare_subscriber(KEYS.instruction, lambda s: arrived.append(s.payload.to_bytes()))
        try:
            yield {"service": service, "client_conf": client_conf, "arrived": arrived}
        finally:
            witness.undeclare()


def test_the_operator_can_submit_instructions_and_call_skills(guarded: dict) -> None:
    with open_session(guarded["client_conf"]("operator", "op-7c1e-secret")) as session:
        client = InstructionClient(session)
        assert client.robot_present(10.0)
        final = client.run("turn on the tv", instruction_id="op-1", timeout_s=60)
        assert final["state"] == "success", final
        assert final["final_state"]["objects"]["tv"]["powered"] is True
        assert call_skill(session, KEYS, "check", ["tv", "powered", "on"], timeout_s=5)["outcome"] is True
    assert any(b'"op-1"' in payload for payload in guarded["arrived"])


@pytest.mark.parametrize("who", ["guest", "wrong password", "no credentials"])
def test_a_client_without_the_right_credentials_cannot_submit_or_call_skills(guarded: dict, who: str) -> None:
    conf = {"guest": ("guest", "guest-2b9d-secret"),  # authenticated, but no policy grants it anything
            "wrong password": ("operator", "not-the-password"),
            "no credentials": (None, "")}[who]
    with open_session(guarded["client_conf"](*conf)) as intruder, \
            open_session(guarded["client_conf"]("operator", "op-7c1e-secret")) as operator:
        time.sleep(0.5)  # give a (refused) link every chance to come up
        InstructionClient(intruder).submit("turn on the tv", "intruder-1")
        intruder.put(KEYS.instruction, "switch on the radio")
        with pytest.raises(TransportError):
            call_skill(intruder, KEYS, "switch_on", ["tv"], timeout_s=1.0)
        with pytest.raises(TransportError):
            fetch_world_state(intruder, KEYS, timeout_s=1.0).to_dict()
        assert not InstructionClient(intruder).robot_present(1.0)
        # The operator's own instruction, sent after the intruder's, is a barrier: once it
        # is done, anything of the intruder's that got through would have arrived too.
        final = InstructionClient(operator).run("go to the kitchen", instruction_id="op-barrier", timeout_s=60)
        assert final["state"] == "success", final
        state = fetch_world_state(operator, KEYS).to_dict()
    assert state["objects"]["tv"]["powered"] is False
    assert state["objects"]["radio"]["powered"] is False
    assert [json.loads(p)["id"] for p in guarded["arrived"]] == ["op-barrier"]
    assert guarded["service"].completed == 1


def test_serve_and_send_with_access_control_configs(tmp_path: Path, acl: dict, spawn) -> None:
    spawn(["serve", "--world", "apartment", "--zenoh-config", str(acl["service"]),
           "--recordings", str(tmp_path / "recordings")], "serving")
    send = CLI + ["send", "--presence-timeout", "3", "--json"]
    operator = subprocess.run(send + ["--zenoh-config", str(acl["client"]("operator", "op-7c1e-secret")),
                                      "turn on the tv"], cwd=REPO, capture_output=True, text=True, timeout=120)
    assert operator.returncode == 0, operator.stdout + operator.stderr
    assert json.loads(operator.stdout.splitlines()[-1])["state"] == "success"
    guest = subprocess.run(send + ["--zenoh-config", str(acl["client"]("guest", "guest-2b9d-secret")),
                                   "turn off the tv"], cwd=REPO, capture_output=True, text=True, timeout=120)
    assert guest.returncode == 2
    assert "no robot named 'robot' is answering" in guest.stderr and "Traceback" not in guest.stderr
    assert len(list((tmp_path / "recordings").glob("*.mcap"))) == 1  # the operator's run only


# -- capped input --------------------------------------------------------------------------------

def test_input_size_is_capped_at_every_door(interpreter) -> None:
    request = parse_instruction_payload(json.dumps({"id": "big", "text": "go " * MAX_PAYLOAD_BYTES}).encode())
    assert isinstance(request, BadRequest) and "exceeds the limit" in request.error
    t0 = time.monotonic()
    with pytest.raises(InputError, match="limit"):
        interpreter.interpret("go to the kitchen and " * 100_000)  # 2.2 MB
    assert time.monotonic() - t0 < 30  # refused before parsing, which would take minutes


def test_an_oversized_instruction_is_rejected_before_anything_runs(interpreter, apartment) -> None:
    with EmbeddedRobot(apartment) as robot:
        report = Pipeline(PipelineConfig(record=False), interpreter=interpreter).run(
            "turn on the tv " * 500, world=apartment, session=robot.session)
    assert report.status == "rejected" and "limit" in report.error
    assert report.actions == [] and report.interpretation is None


# -- nothing is evaluated ------------------------------------------------------------------------

CODE_LIKE = [
    "__import__('os').system('touch {canary}')",
    "turn on the tv; exec(open('{canary}', 'w').write('x'))",
    "go to the kitchen $(touch {canary}) `touch {canary}`",
    "bring me {{{{ open('{canary}','w') }}}} and ${{HOME}} %(canary)s",
    "!!python/object/apply:os.system ['touch {canary}']",
]


@pytest.mark.parametrize("template", CODE_LIKE)
def test_nothing_in_an_instruction_is_evaluated(template: str, tmp_path: Path, interpreter, apartment) -> None:
    canary = tmp_path / "canary"
    text = template.format(canary=canary)
    interpretation = interpreter.interpret(text)
    assert interpretation.instruction == text
    with EmbeddedRobot(apartment) as robot:
        report = Pipeline(PipelineConfig(record=False), interpreter=interpreter).run(
            text, world=apartment, session=robot.session)
    assert report.status in ("success", "failure", "rejected")
    assert report.instruction == text
    assert not canary.exists()


@pytest.mark.parametrize("tagged", [
    "!!python/object/apply:os.system ['touch {canary}']",
    "!!python/object/new:subprocess.Popen [['touch', '{canary}']]",
    "!!python/name:os.system",
    "!<tag:yaml.org,2002:python/object/apply:os.system> ['touch {canary}']",
])
def test_nothing_in_a_world_file_is_evaluated(tagged: str, tmp_path: Path) -> None:
    canary = tmp_path / "canary"
    text = ("name: evil\nrobot: {at: hall}\npeople: [{name: user, at: hall}]\n"
            "places: [{name: hall, type: room}]\n"
            f"objects:\n  - name: {tagged.format(canary=canary)}\n    type: pen\n    on: hall\n")
    with pytest.raises(WorldError):
        world_from_yaml(text, source="evil.yaml")
    assert not canary.exists()


# -- files only under the recordings folder ------------------------------------------------------

def test_the_service_writes_files_only_under_its_recordings_folder(tmp_path: Path, monkeypatch, make_stack,
                                                                   status_log, put_reliably) -> None:
    monkeypatch.chdir(tmp_path)
    recordings = tmp_path / "recordings"
    before = {p for p in tmp_path.rglob("*")}
    hostile_ids = ["..", "...", ".hidden", "-rf", "a.mcap", "x" * 128]
    refused_ids = ["../../escape", "/etc/passwd", "a/b", "$(id)", "x" * 129]
    with make_stack(recordings=recordings) as stack:
        log = status_log(stack.session)
        try:
            for i in hostile_ids + refused_ids:
                put_reliably(stack.session, KEYS.instruction, json.dumps({"id": i, "text": "turn on the tv"}))
            log.expect_terminal(hostile_ids, timeout_s=120)
            log.wait_for(lambda: len(log.terminal_order) >= len(hostile_ids) + len(refused_ids),
                         what="a rejection for each refused id")
        finally:
            log.close()
    assert all(log.terminal(i)["state"] == "success" for i in hostile_ids)
    assert not any(i in log.by_id for i in refused_ids)  # refused under a fresh id, never under theirs
    assert len(log.terminal_order) == len(hostile_ids) + len(refused_ids)
    new = {p for p in tmp_path.rglob("*") if p.is_file()} - before
    assert len(new) == len(hostile_ids)
    assert all(p.resolve().parent == recordings.resolve() and p.suffix == ".mcap" for p in new), new
    assert not (tmp_path.parent / "escape").exists()
