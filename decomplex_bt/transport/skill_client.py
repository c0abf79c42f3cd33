"""ZenohSkillClient: the skill protocol over Zenoh, for behaviours that must never wait.

A call is a Zenoh ``get`` on ``world/skill/<skill>`` with the
:class:`~decomplex_bt.contract.skills.SkillRequest` JSON as payload; the reply
arrives on a Zenoh thread and only lands in a locked slot, which
:meth:`ZenohSkillCall.poll` reads. A cancel is a ``put`` of the
:class:`~decomplex_bt.contract.skills.SkillCancel` JSON on ``world/cancel``.
The payloads are described in docs/skills.md.
"""

from __future__ import annotations

import json
import threading

import zenoh

from decomplex_bt.contract.errors import TransportError
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.skills import SkillCancel, SkillProgress, SkillReply, SkillRequest


class ZenohSkillCall:
    """One request in flight: filled from Zenoh's threads, polled from the ticking thread."""

    def __init__(self, request_id: str) -> None:
        self._request_id = request_id
        self._lock = threading.Lock()
        self._reply: SkillReply | None = None
        self._error: str | None = None
        self._ended = False

    @property
    def request_id(self) -> str:
        """The id the request was sent with."""
        return self._request_id

    def on_reply(self, reply: zenoh.Reply) -> None:
        """Zenoh's reply callback: decode and store, nothing else (it runs on a Zenoh thread)."""
        if reply.ok is not None:
            try:
                data = json.loads(reply.ok.payload.to_bytes())
            except ValueError as exc:
                self._store(error=f"the world sent a reply that is not JSON ({exc})")
                return
            if not isinstance(data, dict):
                self._store(error="the world sent a reply that is not a JSON object")
            elif data.get("request_id") not in (None, self._request_id):
                return  # an answer to someone else's request
            else:
                self._store(reply=SkillReply.from_dict(data))
        else:
            err = reply.err
            self._store(error=f"the world answered with an error: {err.payload.to_string() if err else 'none given'}")

    def on_close(self) -> None:
        """Zenoh's end-of-query callback (after the last reply, or on timeout)."""
        with self._lock:
            self._ended = True

    def _store(self, *, reply: SkillReply | None = None, error: str | None = None) -> None:
        with self._lock:  # keep the first reply or error; later ones are ignored
            if self._reply is None and self._error is None:
                self._reply, self._error = reply, error

    def poll(self) -> SkillProgress:
        """The reply, the error or the end of the query, as far as they came."""
        with self._lock:
            return SkillProgress(self._reply, self._error, self._ended)


class ZenohSkillClient:
    """Skill calls over one Zenoh session, under one robot's keys."""

    def __init__(self, session: zenoh.Session, keys: RobotKeys | None = None) -> None:
        self.session = session
        self._keys = keys or RobotKeys()

    @property
    def keys(self) -> RobotKeys:
        """The robot's key space."""
        return self._keys

    def call(self, skill: str, request: SkillRequest) -> ZenohSkillCall:
        """Send the request; Zenoh's query times out with the request's own ``timeout_s`` (if any)."""
        call = ZenohSkillCall(request.request_id)
        try:
            self.session.get(self._keys.skill(skill), zenoh.handlers.Callback(call.on_reply, call.on_close),
                             payload=json.dumps(request.to_dict()), timeout=request.timeout_s)
        except Exception as exc:  # zenoh raises ZError when the session is closed
            raise TransportError(str(exc)) from exc
        return call

    def cancel(self, cancel: SkillCancel) -> None:
        """Put the cancel on ``world/cancel`` (a closed session is ignored: the world is gone)."""
        try:
            self.session.put(self._keys.skill_cancel, json.dumps(cancel.to_dict()))
        except Exception:
            pass
