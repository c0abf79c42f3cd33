"""The robot of a stand-alone run: an executor session and the simulated world, on loopback.

:class:`EmbeddedRobot` is what ``decomplex-bt run`` uses unless it is told
where a robot is on the network: a Zenoh peer session on a free loopback
port with the simulated world served on a second session (in this process,
or as a ``decomplex-bt world`` child process).
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import tempfile
from typing import TYPE_CHECKING, Any, Literal

import zenoh

from decomplex_bt.contract.errors import TransportError, WorldError
from decomplex_bt.contract.keys import DEFAULT_ROBOT, RobotKeys
from decomplex_bt.transport.credentials import Credential
from decomplex_bt.transport.ports import free_endpoint
from decomplex_bt.transport.session import AUTO, SessionOptions, open_session
from decomplex_bt.transport.world_client import wait_for_world

if TYPE_CHECKING:
    from decomplex_bt.contract.world import WorldModel

#: WorldServer keyword → the ``decomplex-bt world`` flag that sets it in a child process
_WORLD_FLAGS = {"pace": "--pace", "speed": "--speed", "state_rate_hz": "--state-rate"}


class EmbeddedRobot:
    """An executor session and the simulated world on loopback (a context manager).

    The executor's peer session listens on a free 127.0.0.1 port; the world
    (a :class:`~decomplex_bt.skillserver.world.WorldServer` on its own session in
    this process, or with ``world_process=True`` a ``decomplex-bt world``
    child process) connects to it. Entering waits (bounded) until the world
    answers; leaving stops the world and closes both sessions. ``credential``
    secures both sessions (``"auto"``: the user's credential, when there is one).
    """

    def __init__(self, world: WorldModel, *, robot: str = DEFAULT_ROBOT, world_process: bool = False,
                 ready_timeout_s: float = 20.0, server_options: dict[str, Any] | None = None,
                 credential: Credential | Literal["auto"] | None = AUTO) -> None:
        self.world = world
        self.keys = RobotKeys(robot)
        self.world_process = world_process
        self.ready_timeout_s = ready_timeout_s
        self.server_options = server_options or {}
        self.endpoint = free_endpoint()
        self.session: zenoh.Session = None  # type: ignore[assignment]
        self.credential: Credential | None = None
        self._credential_option = credential
        self.process: subprocess.Popen[bytes] | None = None
        self._stderr: Any = None
        self._contexts: list[Any] = []

    def __enter__(self) -> EmbeddedRobot:
        try:
            # the user's credential (by default, when there is one): a stranger's link to this port is refused
            self.credential = SessionOptions(credential=self._credential_option).resolved_credential()
            self.session = self._enter(open_session(SessionOptions(listen=[self.endpoint], credential=self.credential)))
            if self.world_process:
                self.process = self._spawn_world()
            else:
                from decomplex_bt.skillserver.world import WorldServer

                world_session = self._enter(open_session(SessionOptions(connect=[self.endpoint],
                                                                        credential=self.credential)))
                self._enter(WorldServer(world_session, self.world, robot=self.keys.robot, **self.server_options))
            process = self.process
            wait_for_world(self.session, self.keys, timeout_s=self.ready_timeout_s,
                           alive=(lambda: process.poll() is None) if process is not None else None)
        except TransportError as exc:
            detail = self._world_stderr()
            self.__exit__(None, None, None)
            raise TransportError(f"{exc}{': ' + detail if detail else ''}") from exc
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self

    def _enter(self, context: Any) -> Any:
        value = context.__enter__()
        self._contexts.append(context)
        return value

    def _spawn_world(self) -> subprocess.Popen[bytes]:
        if self.world.source is None:
            raise WorldError("a world child process needs a world loaded from a file")
        command = [sys.executable, "-m", "decomplex_bt", "world", "--world", str(self.world.source),
                   "--robot", self.keys.robot, "--connect", self.endpoint]
        command += ["--credentials", str(self.credential.path)] if self.credential is not None else ["--insecure"]
        for option, value in self.server_options.items():
            if option not in _WORLD_FLAGS:
                raise WorldError(f"the world process has no option {option!r} (known: {', '.join(_WORLD_FLAGS)})")
            if value is not None:
                command += [_WORLD_FLAGS[option], str(value)]
        self._stderr = tempfile.TemporaryFile()
        try:
            return subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                    stderr=self._stderr, env={**os.environ, "PYTHONUNBUFFERED": "1"})
        except OSError as exc:
            raise WorldError(f"could not start the world process: {exc}") from exc

    def _world_stderr(self) -> str:
        """The last line the world child process wrote to stderr (why it did not come up)."""
        if self._stderr is None:
            return ""
        self._stderr.seek(0)
        lines = self._stderr.read().decode("utf-8", "replace").strip().splitlines()
        return f"the world process said: {lines[-1]}" if lines else ""

    def kill_world(self) -> None:
        """SIGKILL the world child process (fault injection for tests and drills)."""
        if self.process is not None and self.process.poll() is None:
            self.process.send_signal(signal.SIGKILL)
            self.process.wait(timeout=10)

    def __exit__(self, *exc: object) -> None:
        if self.process is not None:
            if self.process.poll() is None:
                self.process.terminate()
                try:
                    self.process.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    self.process.kill()
                    self.process.wait(timeout=10)
        if self._stderr is not None:
            self._stderr.close()
            self._stderr = None
        while self._contexts:
            self._contexts.pop().__exit__(None, None, None)
