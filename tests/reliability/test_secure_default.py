"""Secure by default on a shared host: serve makes a credential, authenticates every link and
controls access; a stranger's process (a real second Zenoh session without the credential) can
neither call skills, publish statuses, cancel, answer nor submit; ``--insecure`` says so loudly.
"""

from __future__ import annotations

import json
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from decomplex_bt.contract.errors import TransportError
from decomplex_bt.service.client import InstructionClient, latest_status
from decomplex_bt.transport.credentials import (
    CREDENTIALS_ENV,
    INSECURE_WARNING,
    create_credential,
    default_credential_path,
    load_credential,
)
from decomplex_bt.transport.ports import free_endpoint
from decomplex_bt.transport.session import SessionOptions, open_session
from decomplex_bt.transport.world_client import fetch_world_state

pytestmark = pytest.mark.timeout(240)

REPO = Path(__file__).resolve().parents[2]
STRANGER = Path(__file__).parent / "data" / "stranger.py"
CLI = [sys.executable, "-m", "decomplex_bt"]


def stranger(endpoint: str, victim: str) -> dict:
    """Run the stranger's process against ``endpoint``; what answered it."""
    done = subprocess.run([sys.executable, str(STRANGER), endpoint, victim], capture_output=True, text=True,
                          timeout=120, env={**os.environ, CREDENTIALS_ENV: "/nonexistent"})
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.splitlines()[-1])


# -- the credential ------------------------------------------------------------------------------

def test_the_credential_is_made_once_readable_only_by_its_user(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setenv(CREDENTIALS_ENV, str(tmp_path / "conf" / "decomplex_bt" / "credentials"))
    path = default_credential_path()
    made = create_credential()
    assert made.path == path and path.is_file()
    assert stat.S_IMODE(path.stat().st_mode) == 0o600
    assert stat.S_IMODE(path.parent.stat().st_mode) == 0o700
    assert create_credential() == made == load_credential()  # made once, then read
    assert made.password not in repr(made)


def test_without_the_variable_the_credential_lives_in_the_user_s_config_folder(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.delenv(CREDENTIALS_ENV)
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path))
    assert default_credential_path() == tmp_path / "decomplex_bt" / "credentials"


def test_a_credential_others_can_read_is_refused(tmp_path: Path) -> None:
    path = create_credential(tmp_path / "credentials").path
    path.chmod(0o644)
    with pytest.raises(TransportError, match="chmod 600"):
        load_credential(path)


def test_send_without_a_credential_says_where_it_looked(tmp_path: Path) -> None:
    missing = tmp_path / "nowhere"
    done = subprocess.run(CLI + ["send", "--credentials", str(missing), "turn on the tv"], cwd=REPO,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 2
    assert f"no credential file at {missing}" in done.stderr and "Traceback" not in done.stderr


# -- serve, secure by default, against a stranger ---------------------------------------------------

@pytest.fixture
def secure_robot(tmp_path: Path, spawn) -> str:
    """``serve`` with its defaults (the tests' credential from $DECOMPLEX_BT_CREDENTIALS), on a free port."""
    endpoint = free_endpoint()
    spawn(["serve", "--world", "apartment", "-l", endpoint, "--recordings", str(tmp_path / "recordings")],
          "serving")
    return endpoint


def test_a_stranger_s_process_has_no_effect_on_a_secure_robot(secure_robot: str, test_credential) -> None:
    victim = "legit-1"
    seen = stranger(secure_robot, victim)
    assert seen == {"answered": {key: [] for key in seen["answered"]}, "alive": 0}, seen
    with InstructionClient.open(connect=[secure_robot]) as client:  # the user's credential, picked up
        assert client.robot_present(10.0)
        statuses: list[dict] = []
        final = client.run("turn on the tv", instruction_id=victim, timeout_s=120, on_status=statuses.append)
        # the stranger's cancel of this id, put before it was sent, never reached the service
        assert final["state"] == "success", final
        assert not any(s.get("forged") for s in statuses)
        assert latest_status(client.session, client.keys, "stranger-1") is None  # its instruction never arrived
        objects = fetch_world_state(client.session, client.keys).to_dict()["objects"]
    assert objects["tv"]["powered"] is True and objects["radio"]["powered"] is False


def test_a_session_without_the_credential_cannot_see_the_robot(secure_robot: str) -> None:
    with open_session(SessionOptions(connect=[secure_robot], credential=None)) as plain:
        assert not InstructionClient(plain).robot_present(2.0)
    with open_session(SessionOptions(connect=[secure_robot])) as picked_up:
        assert InstructionClient(picked_up).robot_present(10.0)


# -- --insecure -------------------------------------------------------------------------------------

def test_insecure_serve_warns_once_and_its_world_still_answers_only_its_executor(tmp_path: Path) -> None:
    endpoint = free_endpoint()
    serve = subprocess.Popen(CLI + ["serve", "--world", "apartment", "-l", endpoint, "--insecure",
                                    "--recordings", str(tmp_path / "recordings")],
                             cwd=REPO, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True)
    try:
        before = []
        while not before or "serving" not in before[-1]:
            line = serve.stdout.readline()
            assert line, "".join(before)
            before.append(line)
        assert "".join(before).count(INSECURE_WARNING) == 1, before
        assert "INSECURE" in before[-1]
        seen = stranger(endpoint, "someone-else")
        assert seen["alive"] == 1  # insecure: the stranger sees the robot ...
        answered = seen["answered"]
        # ... but the embedded world's skills take queries from the robot's own session only (Zenoh locality)
        assert answered["decomplex/robot/world/skill/switch_on"] == []
        assert answered["decomplex/robot/world/skill/navigate"] == []
        assert answered["decomplex/robot/world/state"]  # reading the state is not driving the robot
        with InstructionClient.open(connect=[endpoint], credential=None) as client:
            assert client.run("turn on the tv", instruction_id="legit-2", timeout_s=120)["state"] == "success"
            objects = fetch_world_state(client.session, client.keys).to_dict()["objects"]
        assert objects["radio"]["powered"] is False
        send = subprocess.run(CLI + ["send", "-e", endpoint, "--insecure", "--no-wait", "turn off the tv"],
                              cwd=REPO, capture_output=True, text=True, timeout=120)
        assert send.returncode == 0 and send.stderr.count(INSECURE_WARNING) == 1, send.stderr
    finally:
        serve.terminate()
        serve.communicate(timeout=60)


def test_run_insecure_says_so_once_and_still_runs(tmp_path: Path) -> None:
    done = subprocess.run(CLI + ["run", "--world", "apartment", "--insecure", "--no-record", "--json", "turn on the tv"],
                          cwd=REPO, capture_output=True, text=True, timeout=180)
    assert done.returncode == 0, done.stderr
    assert done.stderr.count(INSECURE_WARNING) == 1, done.stderr
    assert json.loads(done.stdout)["status"] == "success"
