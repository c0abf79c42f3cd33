"""Faults: a world killed or frozen mid-run, a service SIGKILLed mid-run, a client gone while its question is open.

Every fault here is real: processes are killed (SIGKILL) or frozen (SIGSTOP)
by the test, never simulated. The world runs as a ``decomplex-bt world``
child process paced at 2x real time, so a navigate is still running when the
fault strikes.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from decomplex_bt.app.pipeline import PipelineConfig
from decomplex_bt.contract.errors import RecordingError
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.recording.reader import read_recording
from decomplex_bt.service.client import InstructionClient
from decomplex_bt.service.executor_service import ServiceOptions
from decomplex_bt.transport.ports import free_port
from decomplex_bt.transport.session import SessionOptions, open_session
from decomplex_bt.transport.world_client import cancel_skill

pytestmark = pytest.mark.timeout(180)  # a fault must never hang the suite

REPO = Path(__file__).resolve().parents[2]
APARTMENT = str(REPO / "worlds" / "apartment.yaml")
KEYS = RobotKeys()
LONG_WALK = "go to the bathroom and then go to the kitchen and then go to the bedroom"


def world_args(*, connect: str | None = None, listen: str | None = None) -> list[str]:
    args = ["world", "--world", APARTMENT, "--pace", "2"]
    if connect:
        args += ["--connect", connect]
    if listen:
        args += ["--listen", listen]
    return args


def wait_running(log, instruction_id: str, timeout_s: float = 60.0) -> None:
    """Until ``instruction_id`` reports a running node (a skill is under way)."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if any(m["state"] == "running" and m.get("node") for m in log.by_id.get(instruction_id, [])):
            return
        assert not log.terminal(instruction_id), log.terminal(instruction_id)
        log.pump()
    raise AssertionError(f"{instruction_id} never started a skill")


#: a deadline for an ending that takes a few seconds: long enough for a loaded machine, short of a hang
ENDING_S = 60.0


def terminal_of(log, instruction_id: str, timeout_s: float = ENDING_S) -> dict:
    """The terminal status of ``instruction_id``; fails the test when none comes within ``timeout_s``."""
    log.expect_terminal([instruction_id], timeout_s)
    return log.terminal(instruction_id)


def test_world_killed_mid_run_fails_the_run_naming_the_skill_then_the_service_waits_for_a_world(
        tmp_path: Path, make_stack, spawn, status_log) -> None:
    options = ServiceOptions(world_wait_s=2.0)
    config = PipelineConfig(recordings_dir=tmp_path / "recordings", skill_timeout_s=5.0)
    with make_stack(options=options, config=config, with_world=False) as stack:
        world = spawn(world_args(connect=stack.endpoint), "ready")
        log = status_log(stack.session)
        try:
            stack.client.submit(LONG_WALK, "lost-1")
            wait_running(log, "lost-1")
            world.send_signal(signal.SIGKILL)
            world.wait(timeout=10)
            final = terminal_of(log, "lost-1")  # ended by the skill timeout, not a hang
            assert final["state"] == "failure", final
            assert "navigate(bathroom)" in final["error"], final["error"]

            # With no world at all the next instruction is rejected, saying so, after the wait.
            stack.client.submit("turn on the tv", "no-world")
            final = terminal_of(log, "no-world")
            assert final["state"] == "rejected" and "no world is serving" in final["error"], final
            assert f"waited {options.world_wait_s:.0f} s" in final["error"], final["error"]

            # A world that comes back while an instruction waits for it is used.
            stack.service.options.world_wait_s = 30.0  # the service reads its options per instruction
            stack.client.submit("turn on the tv", "world-back")
            spawn(world_args(connect=stack.endpoint), "ready")
            final = terminal_of(log, "world-back")
            assert final["state"] == "success", final
            assert final["final_state"]["objects"]["tv"]["powered"] is True
        finally:
            log.close()


def test_a_skill_that_never_answers_fails_after_the_skill_timeout(tmp_path: Path, make_stack, spawn,
                                                                  status_log) -> None:
    options = ServiceOptions(world_wait_s=2.0)
    config = PipelineConfig(recordings_dir=tmp_path / "recordings", skill_timeout_s=2.0, state_timeout_s=1.0)
    with make_stack(options=options, config=config, with_world=False) as stack:
        world = spawn(world_args(connect=stack.endpoint), "ready")
        log = status_log(stack.session)
        try:
            stack.client.submit(LONG_WALK, "frozen")
            wait_running(log, "frozen")
            # A frozen world keeps its link (well inside Zenoh's 10 s lease) and answers nothing.
            world.send_signal(signal.SIGSTOP)
            try:
                final = terminal_of(log, "frozen")  # ended by the skill timeout, well inside the lease
            finally:
                world.send_signal(signal.SIGCONT)
            assert final["state"] == "failure", final
            assert "navigate(bathroom)" in final["error"] and "2.0 s" in final["error"], final["error"]
            assert final.get("final_state") is None  # the frozen world could not be asked for it either
        finally:
            log.close()


def test_service_killed_mid_run_leaves_a_readable_recording_and_serves_again_on_restart(
        tmp_path: Path, spawn, status_log, wait_until) -> None:
    recordings = tmp_path / "recordings"
    world_ep, service_ep = f"tcp/127.0.0.1:{free_port()}", f"tcp/127.0.0.1:{free_port()}"
    serve = ["serve", "--world", APARTMENT, "--no-world", "-e", world_ep, "-l", service_ep,
             "--recordings", str(recordings)]
    spawn(world_args(listen=world_ep), "ready")
    service = spawn(serve, "serving")
    with open_session(SessionOptions(connect=[service_ep, world_ep])) as session:
        log = status_log(session)
        try:
            assert InstructionClient(session).robot_present(10.0)
            InstructionClient(session).submit(LONG_WALK, "doomed")
            wait_running(log, "doomed")
            # Kill it once world-state samples after the request are on disk: the recording is
            # written as the run goes, not only when it ends.
            (path,) = wait_until(lambda: list(recordings.glob("*.mcap")), what="the recording to be started")
            written = wait_until(lambda: states_on_disk(path),
                                 what="world-state samples after the navigate request in the recording")
            service.send_signal(signal.SIGKILL)
            service.wait(timeout=10)
        finally:
            log.close()

        recording = read_recording(path)
        assert not recording.complete  # no summary: it was cut short
        assert recording.on("instruction")[0].data == {"id": "doomed", "text": LONG_WALK}
        assert recording.on("interpretation") and recording.on("plan") and recording.on("bt/tree")
        assert [m.data["state"] for m in recording.on("status/doomed")][:3] == ["received", "planned", "running"]
        (request,) = recording.on("world/skill/navigate/request")
        assert request.data["args"] == ["bathroom"]
        assert states_after_the_request(recording) >= written  # it reads back all it had written before the kill

        # The world is still walking for the dead service: stop it, by the request id on record.
        cancel_skill(session, KEYS, request.data["request_id"])

    spawn(serve, "serving")  # same ports, same recordings folder
    with open_session(SessionOptions(connect=[service_ep])) as session:
        client = InstructionClient(session)
        assert client.robot_present(10.0)
        final = client.run("turn on the tv", instruction_id="after-restart", timeout_s=60)
    assert final["state"] == "success", final
    assert read_recording(final["recording"]).complete


def states_after_the_request(recording) -> int:
    """How many world-state samples a recording holds after its first navigate request."""
    requests = recording.on("world/skill/navigate/request")
    if not requests:
        return 0
    return sum(1 for m in recording.on("world/state") if m.log_time_ns > requests[0].log_time_ns)


def states_on_disk(path: Path) -> int:
    """:func:`states_after_the_request` of a recording still being written (0 while it is not readable yet)."""
    try:
        return states_after_the_request(read_recording(path))
    except RecordingError:
        return 0


ASKER = textwrap.dedent("""
    import queue, sys
    from decomplex_bt.service.client import InstructionClient
    from decomplex_bt.transport.session import SessionOptions, open_session
    with open_session(SessionOptions(connect=[sys.argv[1]])) as session:
        client = InstructionClient(session)
        inbox = queue.SimpleQueue()
        sub = session.declare_subscriber(client.keys.question("gone-1"), lambda s: inbox.put(s.payload.to_bytes()))
        assert client.robot_present(30.0)  # a put before the link is up reaches nobody
        client.submit("open the drawer", "gone-1")
        inbox.get(timeout=60)
        print("asked", flush=True)
        sys.stdin.readline()  # killed here, question open
""")


def test_a_client_that_disappears_with_its_question_open_is_rejected_after_the_timeout(
        tmp_path: Path, make_stack, status_log) -> None:
    options = ServiceOptions(question_timeout_s=2.0, world_wait_s=2.0)
    with make_stack(options=options) as stack:
        log = status_log(stack.session)
        asker = subprocess.Popen([sys.executable, "-c", ASKER, stack.endpoint], cwd=REPO, stdin=subprocess.PIPE,
                                 stdout=subprocess.PIPE, text=True)
        try:
            assert asker.stdout.readline().strip() == "asked"
            os.kill(asker.pid, signal.SIGKILL)
            asker.wait(timeout=10)
            final = terminal_of(log, "gone-1")  # ended by the question timeout (2 s), not a hang
        finally:
            if asker.poll() is None:
                asker.kill()
                asker.wait(timeout=10)
            asker.stdin.close()
            asker.stdout.close()
            log.close()
        assert final["state"] == "rejected" and "Which drawer" in final["error"], final
        after = stack.client.run("turn on the tv", instruction_id="next-one", timeout_s=60)
        assert after["state"] == "success", after


def test_a_recordings_folder_that_cannot_be_written_fails_the_instruction_by_name(
        tmp_path: Path, make_stack, status_log, caplog) -> None:
    blocked = tmp_path / "recordings"
    blocked.write_text("a file where the folder should be")
    with make_stack(options=ServiceOptions(world_wait_s=2.0), recordings=blocked) as stack:
        final = stack.client.run("turn on the tv", instruction_id="unrecordable", timeout_s=60)
        assert final["state"] == "failure"
        assert "cannot write recording" in final["error"] and str(blocked) in final["error"], final["error"]
        assert "internal error" not in final["error"]
        assert not any(r.exc_info for r in caplog.records)  # an operator's problem, not a traceback
        blocked.unlink()
        after = stack.client.run("turn on the tv", instruction_id="recordable", timeout_s=60)
    assert after["state"] == "success", after
    assert Path(after["recording"]).parent == blocked


FROZEN_LISTENER = textwrap.dedent("""
    import sys, threading
    from decomplex_bt.contract.keys import RobotKeys
    from decomplex_bt.transport.session import SessionOptions, open_session
    with open_session(SessionOptions(connect=[sys.argv[1]])) as session:
        sub = session.declare_subscriber(RobotKeys().status("*"), lambda s: None)
        while not any(r.ok is not None for r in session.liveliness().get(RobotKeys().alive, timeout=1.0)):
            pass  # linked to the service before saying so
        # a round trip to the service behind the subscription, on the same link: the service knows it now
        list(session.get(RobotKeys().status("frozen-listener-barrier"), timeout=10.0))
        print("listening", flush=True)
        sys.stdin.readline()
""")


def test_a_frozen_client_does_not_stall_the_service(tmp_path: Path, make_stack, status_log) -> None:
    # Statuses are sent with blocking congestion control (never dropped); a client that
    # stops reading must not hold the service up beyond Zenoh's link timeout.
    with make_stack() as stack:
        listener = subprocess.Popen([sys.executable, "-c", FROZEN_LISTENER, stack.endpoint], cwd=REPO,
                                    stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        log = status_log(stack.session)
        try:
            assert listener.stdout.readline().strip() == "listening"
            listener.send_signal(signal.SIGSTOP)
            ids = [f"while-frozen{i:03d}" for i in range(300)]
            padding = "please " * 8500  # each status echoes the 60 KB text back
            for i in ids:
                stack.client.submit(f"turn on the tv {padding}", i)
            # A stalled service would end none of them after the frozen client's link timed out.
            log.expect_terminal(ids, timeout_s=120)
            after = stack.client.run("turn on the tv", instruction_id="after-frozen", timeout_s=60)
        finally:
            listener.send_signal(signal.SIGCONT)
            listener.kill()
            listener.wait(timeout=10)
            listener.stdin.close()
            listener.stdout.close()
            log.close()
    assert after["state"] == "success"


def test_service_stopped_with_sigterm_mid_run_ends_every_instruction_and_closes_its_recording(
        tmp_path: Path, spawn, status_log) -> None:
    recordings = tmp_path / "recordings"
    world_ep, service_ep = f"tcp/127.0.0.1:{free_port()}", f"tcp/127.0.0.1:{free_port()}"
    spawn(world_args(listen=world_ep), "ready")
    service = spawn(["serve", "--world", APARTMENT, "--no-world", "-e", world_ep, "-l", service_ep,
                     "--recordings", str(recordings)], "serving")
    with open_session(SessionOptions(connect=[service_ep])) as session:
        log = status_log(session)
        try:
            client = InstructionClient(session)
            assert client.robot_present(10.0)
            client.submit(LONG_WALK, "interrupted")
            client.submit("turn on the tv", "queued-behind")
            wait_running(log, "interrupted")
            service.send_signal(signal.SIGTERM)
            log.expect_terminal(["interrupted", "queued-behind"], timeout_s=ENDING_S)
            assert service.wait(timeout=30) == 0
        finally:
            log.close()
    assert log.terminal("interrupted")["state"] == "failure" and log.terminal("interrupted")["cancelled"] is True
    assert log.terminal("interrupted")["error"] == "service stopped"
    assert log.terminal("queued-behind")["state"] == "failure"
    assert log.terminal("queued-behind")["error"] == "service stopped"
    (path,) = recordings.glob("*.mcap")
    recording = read_recording(path)
    assert recording.complete  # closed with its summary, not cut short
    assert recording.on("status/interrupted")[-1].data["state"] == "failure"
