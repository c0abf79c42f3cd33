"""``decomplex-bt run``: the run report JSON of docs/run-report.md on stdout and the exit codes 0 / 1 / 2."""

from __future__ import annotations

import json
import signal
import subprocess
import sys

import pytest

from decomplex_bt.cli import main
from decomplex_bt.recording.reader import read_recording


def test_run_json_success_is_clean_json_on_stdout(tmp_path):
    record = tmp_path / "run.mcap"
    done = subprocess.run([sys.executable, "-m", "decomplex_bt", "run", "--world", "apartment", "--json",
                           "--recordings", str(tmp_path), "--record", str(record), "Bring me the milk"],
                          capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)  # nothing but the JSON (PyBullet's banner goes to stderr)
    assert out["status"] == "success" and "error" not in out
    assert out["recording"] == str(record)
    # issue 12, item 5: the fridge opened to take the milk is closed again
    assert [a["action"] for a in out["actions"]] == ["navigate", "open", "pick", "close", "navigate", "hand_over"]
    assert all(set(a) >= {"action", "args", "result"} for a in out["actions"])
    assert out["final_state"]["objects"]["milk"] == {"holder": "user"}
    assert out["final_state"]["robot"] == {"at": "living_room", "holding": None}
    recording = read_recording(record)
    assert recording.counts()["decomplex/robot/world/skill/open/request"] == 1
    # snapshots follow ticks, and how many skills end within one tick depends on the machine:
    # what is certain is the tree running first and successful last
    statuses = [m.data["status"] for m in recording.on("bt/snapshot")]
    assert statuses[0] == "running" and statuses[-1] == "success", statuses


def test_run_rejected_exits_2_with_an_error(capfd):
    code = main(["run", "--world", "apartment", "--json", "--no-record", "Bring me the unicorn"])
    out = json.loads(capfd.readouterr().out)
    assert code == 2
    assert out["status"] == "rejected" and "unicorn" in out["error"] and out["actions"] == []


def test_run_failure_exits_1(capfd):
    # A world at real time and an overall deadline far shorter than the navigate: the tree is stopped and fails.
    code = main(["run", "--world", "apartment", "--json", "--no-record", "--pace", "1", "--timeout", "0.3",
                 "Go to the bathroom"])
    out = json.loads(capfd.readouterr().out)
    assert code == 1
    assert out["status"] == "failure" and "did not finish" in out["error"]
    assert out["actions"][0]["message"] == "cancelled" and out["failed_node"] == "Navigate to bathroom"
    assert out["final_state"]["robot"]["at"] != "bathroom"


def test_run_without_json_shows_the_tree_and_a_summary(capfd):
    code = main(["run", "--world", "apartment", "--no-record", "--robot", "r2", "Switch on the fan"])
    out = capfd.readouterr().out
    assert code == 0
    assert "[✔] Switch on fan" in out  # the tree as it ended, with its statuses
    assert "SUCCESS: Switch on the fan" in out and "ok  switch_on(fan)" in out


def test_run_bad_world_is_one_line_not_a_traceback(capfd):
    code = main(["run", "--world", "no_such_world", "--json", "--no-record", "Go to the kitchen"])
    err = capfd.readouterr().err
    assert code == 2 and "Traceback" not in err and "no_such_world" in err


def test_run_with_a_zenoh_config_uses_the_world_already_on_the_network(capfd, tmp_path):
    from decomplex_bt.contract.keys import RobotKeys
    from decomplex_bt.contract.world import load_world, resolve_world_path
    from decomplex_bt.skillserver.world import WorldServer
    from decomplex_bt.transport.ports import free_port
    from decomplex_bt.transport.session import SessionOptions, open_session
    from decomplex_bt.transport.world_client import fetch_world_state

    port = free_port()
    config = tmp_path / "zenoh.json5"
    config.write_text(json.dumps({"mode": "peer", "connect": {"endpoints": [f"tcp/127.0.0.1:{port}"]},
                                  "scouting": {"multicast": {"enabled": False}}}))
    world = load_world(resolve_world_path("apartment"))
    # the config file names no credential: the world on the network is a plain one too
    with open_session(SessionOptions(listen=[f"tcp/127.0.0.1:{port}"], credential=None)) as session, \
            WorldServer(session, world, robot="netbot"):
        code = main(["run", "--world", "apartment", "--json", "--no-record", "--robot", "netbot",
                     "--zenoh-config", str(config), "Switch on the radio"])
        # the world that was already there is the one that changed
        assert fetch_world_state(session, RobotKeys("netbot")).objects["radio"].powered is True
    out = json.loads(capfd.readouterr().out)
    assert code == 0 and out["final_state"]["objects"]["radio"]["powered"] is True


@pytest.mark.slow
def test_sigterm_cancels_the_running_tree_and_the_recording_says_so(tmp_path, wait_until):
    record = tmp_path / "run.mcap"
    process = subprocess.Popen([sys.executable, "-m", "decomplex_bt", "run", "--world", "apartment", "--pace", "1",
                                "--json", "--recordings", str(tmp_path), "--record", str(record), "Go to the bathroom"],
                               stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        wait_until(lambda: record.exists() and read_recording(record).counts()["decomplex/robot/world/skill/navigate/request"],
                   what="the navigate request in the recording", interval_s=0.1)
        process.send_signal(signal.SIGTERM)
        _, err = process.communicate(timeout=30)
    finally:
        if process.poll() is None:
            process.kill()
            process.communicate()
    assert process.returncode == 130, err
    recording = read_recording(record)
    assert recording.counts()["decomplex/robot/world/cancel"] == 1
    terminal = [m.data for m in recording.messages if "/status/" in m.topic][-1]
    assert terminal["state"] == "failure" and "cancelled" in terminal["error"]


def test_a_recording_outside_the_recordings_folder_is_refused(tmp_path, capfd):
    outside = tmp_path / "elsewhere" / "run.mcap"
    code = main(["run", "--world", "apartment", "--recordings", str(tmp_path / "recordings"),
                 "--record", str(outside), "Switch on the fan"])
    err = capfd.readouterr().err
    assert code == 2
    assert "outside the recordings folder" in err and "Traceback" not in err
    assert not outside.exists()
