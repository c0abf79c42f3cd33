"""Issue 15, finding 7: stopping ``serve`` ends every instruction; ``send`` notices a robot that is gone.

SIGINT or SIGTERM on ``serve`` ends the running instruction (also one waiting
on an open question) and every queued one with ``failure: service stopped``,
the running one's recording closed, within seconds. A ``send`` that waits
follows the robot's liveliness token and exits with a clear message when it
disappears; a ``send`` that cannot answer a question declines it at once.
"""

from __future__ import annotations

import json
import queue
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.recording.reader import read_recording
from decomplex_bt.service.client import InstructionClient
from decomplex_bt.transport.ports import free_port
from decomplex_bt.transport.session import SessionOptions, open_session

pytestmark = pytest.mark.timeout(240)

REPO = Path(__file__).resolve().parents[2]
APARTMENT = str(REPO / "worlds" / "apartment.yaml")
KEYS = RobotKeys()
CLI = [sys.executable, "-m", "decomplex_bt"]
LONG_WALK = "go to the bathroom and then go to the kitchen and then go to the bedroom"


@pytest.mark.parametrize("stop_signal", [signal.SIGINT, signal.SIGTERM])
def test_stopping_serve_with_a_question_open_ends_every_instruction_as_service_stopped(
        tmp_path: Path, spawn, status_log, stop_signal: signal.Signals) -> None:
    recordings = tmp_path / "recordings"
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    service = spawn(["serve", "--world", APARTMENT, "-l", endpoint, "--recordings", str(recordings),
                     "--question-timeout", "120"], "serving")
    with open_session(SessionOptions(connect=[endpoint])) as session:
        log = status_log(session)
        questions: queue.SimpleQueue[bytes] = queue.SimpleQueue()
        sub = session.declare_subscriber(KEYS.question("asking"), lambda s: questions.put(s.payload.to_bytes()))
        try:
            client = InstructionClient(session)
            assert client.robot_present(30.0)
            client.submit("open the drawer", "asking")
            client.submit("turn on the tv", "queued-1")
            client.submit("turn off the tv", "queued-2")
            assert "Which drawer" in json.loads(questions.get(timeout=60))["text"]
            service.send_signal(stop_signal)
            # Well inside the 120 s the question would otherwise wait.
            assert log.wait_terminal(["asking", "queued-1", "queued-2"], timeout_s=15), sorted(log.by_id)
            assert service.wait(timeout=30) == 0
        finally:
            sub.undeclare()
            log.close()
    for instruction_id in ("asking", "queued-1", "queued-2"):
        (final,) = log.terminals(instruction_id)
        assert final["state"] == "failure" and final["error"] == "service stopped", final
    (path,) = recordings.glob("*.mcap")
    recording = read_recording(path)
    assert recording.complete  # closed with its summary, not cut short
    recorded = [m.data for m in recording.on("status/asking")]
    assert [m["state"] for m in recorded if m["state"] in ("success", "failure", "rejected")] == ["failure"]
    assert recorded[-1]["error"] == "service stopped"
    assert recorded[-1] == log.terminal("asking")  # the recording holds the status that went out


def test_send_exits_with_a_clear_message_when_the_robot_disappears(tmp_path: Path, spawn) -> None:
    world_ep, service_ep = f"tcp/127.0.0.1:{free_port()}", f"tcp/127.0.0.1:{free_port()}"
    spawn(["world", "--world", APARTMENT, "--pace", "2", "-l", world_ep], "ready")
    service = spawn(["serve", "--world", APARTMENT, "--no-world", "-e", world_ep, "-l", service_ep,
                     "--recordings", str(tmp_path)], "serving")
    send = subprocess.Popen(CLI + ["send", "-e", service_ep, "--json", LONG_WALK], cwd=REPO, stdin=subprocess.DEVNULL,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        while True:  # until the walk is under way
            line = send.stdout.readline()
            assert line, send.stderr.read()
            if json.loads(line).get("node"):
                break
        service.send_signal(signal.SIGKILL)
        service.wait(timeout=10)
        _, stderr = send.communicate(timeout=60)  # not the 600 s of --timeout
    finally:
        if send.poll() is None:
            send.kill()
            send.communicate(timeout=10)
    assert send.returncode == 2, stderr
    assert "robot 'robot' went away" in stderr and "decomplex/robot/alive" in stderr, stderr
    assert "Traceback" not in stderr


@pytest.fixture(scope="module")
def asking_robot(processes, tmp_path_factory):
    """A ``serve`` that would wait 120 s for an answer."""
    start, stop = processes
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    service = start(["serve", "--world", APARTMENT, "-l", endpoint, "--no-record", "--question-timeout", "120"],
                    "serving")
    try:
        yield endpoint
    finally:
        assert stop(service) == 0


@pytest.mark.parametrize("flags", [[], ["--no-questions"]], ids=["no-terminal", "no-questions"])
def test_a_send_that_cannot_answer_a_question_declines_it_at_once(asking_robot: str, flags: list[str]) -> None:
    proc = subprocess.run(CLI + ["send", "-e", asking_robot, *flags, "open the drawer"], cwd=REPO,
                          stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=60)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 2, out
    assert "robot asks: \"Which drawer do you mean" in out and "not answered" in out, out
    assert "--answer TEXT" in out
    assert "--ask" not in out  # a flag send does not have
    assert "[rejected]" in out and "no answer" in out


def test_send_answers_with_answer_flag(asking_robot: str) -> None:
    proc = subprocess.run(CLI + ["send", "-e", asking_robot, "--answer", "the one in the bedroom", "open the drawer"],
                          cwd=REPO, stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert 'answered: "the one in the bedroom"' in proc.stdout
    subprocess.run(CLI + ["send", "-e", asking_robot, "close the bedroom drawer"], cwd=REPO,
                   stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=60)


def test_send_echoes_rejections_without_raw_control_characters(asking_robot: str) -> None:
    """Finding 8 at ``send``: the robot's rejection of a 5,000-character instruction full of escapes."""
    injection = ("\x1b[2J\x1b[31mbring me the mug \x07") * 200
    proc = subprocess.run(CLI + ["send", "-e", asking_robot, injection], cwd=REPO, stdin=subprocess.DEVNULL,
                          capture_output=True, text=True, timeout=60)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 2, out[:2000]
    assert "\x1b" not in out and "\x07" not in out
    assert all(len(line) < 300 for line in out.splitlines()), out[:2000]
    assert "[rejected]" in out and "the limit is 2000" in out
